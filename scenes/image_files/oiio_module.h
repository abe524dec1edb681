// The OpenImageIO module: EXR writing and the image formats stb_image does not read (WebP,
// TIFF, OpenEXR, HDR, ... as textures), in a small shared object of the project
// (rasterkit_oiio.so, built from oiio_plugin.cpp) that is loaded with dlopen on first use.
//
// Why a module: OpenImageIO links 262 shared libraries; when the executable links it, every
// process — even `rasterkit --help` — spends 0.2–0.5 s in the dynamic loader and 130 MB of
// resident memory before main(). Loaded on demand, only a run that reads or writes such a file
// pays for it.
//
// The interface is C (plain structs and function pointers, versioned) so that nothing of
// OpenImageIO's C++ types crosses it and a stale module is recognised instead of misused.
#pragma once

#include <cstddef>
#include <string>

extern "C" {

inline constexpr int rk_oiio_abi_version = 3;

// Where encoded bytes go; append returns 0 when it could not store them (out of memory).
struct RkByteSink {
    void* context;
    int (*append)(void* context, const void* data, std::size_t size);
};

// Where decoded pixels go: allocate returns width·height·4 bytes (RGBA8), or null.
struct RkPixelSink {
    void* context;
    unsigned char* (*allocate)(void* context, int width, int height);
};

// An EXR to encode: `channels` interleaved float channels, rows top first.
struct RkExrImage {
    int width, height, channels;
    const char* const* names;   // channels names, e.g. R G B A Z N.X
    const unsigned char* half;  // per channel: 1 = store as half float
    int alpha_channel;          // or -1
    int z_channel;              // or -1
    const float* pixels;
    const char* compression;         // "zip", "piz", "dwaa", "none"
    const float* world_to_camera;    // 16 floats (Imath's M44f layout = glm's) or null
    const float* world_to_ndc;       // 16 floats or null
    const char* date_time;           // "YYYY:MM:DD HH:MM:SS" for the capDate attribute, or null: now
};

// What an image file's header declares.
struct RkImageHeader {
    int width, height, channels;
};

// Where decoded float pixels go: allocate returns width·height·4 floats (RGBA), or null.
struct RkFloatSink {
    void* context;
    float* (*allocate)(void* context, int width, int height);
};

// An image to encode in another format (JPEG, TIFF, HDR...): `channels` interleaved values per
// pixel, rows top first, 8-bit (`bytes`) or float (`floats`), one of them non-null.
struct RkPlainImage {
    int width, height, channels;
    const unsigned char* bytes;
    const float* floats;
};

struct RkOiioModule {
    int abi_version;  // rk_oiio_abi_version
    // Returns 1, or 0 with a message in error (NUL-terminated, at most error_size bytes).
    int (*encode_exr)(const RkExrImage* image, RkByteSink* sink, char* error, std::size_t error_size);
    // `name` picks the reader by its extension (a file's name, or "memory.webp").
    int (*decode_rgba8)(const unsigned char* data, std::size_t size, const char* name, int max_side,
                        RkPixelSink* sink, char* error, std::size_t error_size);
    // As decode_rgba8, to linear float RGBA as stored (HDR, EXR: radiance values; alpha 1 if none).
    int (*decode_rgba_float)(const unsigned char* data, std::size_t size, const char* name, int max_side,
                             RkFloatSink* sink, char* error, std::size_t error_size);
    // Reads only the header of an image held in memory (`name` picks the reader, as above).
    int (*read_header)(const unsigned char* data, std::size_t size, const char* name, RkImageHeader* header,
                       char* error, std::size_t error_size);
    // `name` ("memory.jpg", "memory.tif", "memory.hdr") picks the writer.
    int (*encode_image)(const RkPlainImage* image, const char* name, RkByteSink* sink, char* error,
                        std::size_t error_size);
};

// The module's one exported symbol.
const RkOiioModule* rasterkit_oiio_module(void);
}

namespace rk {

// The file name of the module, and the environment variable that overrides where it is found.
inline constexpr const char* oiio_module_file = "rasterkit_oiio.so";
inline constexpr const char* oiio_module_variable = "RASTERKIT_OIIO_MODULE";

// The loaded module (loaded once, on the first call; thread-safe). Looked for at
// $RASTERKIT_OIIO_MODULE if set, else next to the executable, in its parent folder (the build
// tree's tests) and in ../lib/rasterkit/ (an installation). Throws std::runtime_error
// "<path>: <what> needs the OpenImageIO module (...), which cannot be loaded: <why>".
const RkOiioModule& oiio_module(const std::string& path, const std::string& what);

}  // namespace rk
