// The mesh codecs module: glTF's compressed geometry decoded by the reference libraries, Google's
// Draco (KHR_draco_mesh_compression, Debian's libdraco) and meshoptimizer (EXT_meshopt_compression,
// Debian's libmeshoptimizer), in a small shared object of the project (rasterkit_mesh_codecs.so,
// built from codecs/mesh_codecs_plugin.cpp) that is opened with dlopen on the first compressed file
// (scenes/image_files/project_module.h): a run that reads none loads neither library.
//
// The interface is C (plain structs and function pointers, versioned), as the OpenImageIO
// module's: nothing of Draco's C++ types crosses it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" {

inline constexpr int rk_mesh_codecs_abi_version = 1;

// A Draco mesh's attribute to decode: the id the glTF extension gives it (its unique id in the
// Draco stream) and the components per vertex its accessor declares.
struct RkDracoAttribute {
    int unique_id;
    int components;
};

// Where a decoded Draco mesh goes. allocate_* return room for the given number of values, or null
// (out of memory). Attribute k's values are floats (normalized integers divided out, quantized
// positions dequantized), `components` per vertex, vertex i at [i·components].
struct RkDracoSink {
    void* context;
    float* (*allocate_attribute)(void* context, int k, std::size_t vertices);
    std::uint32_t* (*allocate_indices)(void* context, std::size_t indices);
};

// EXT_meshopt_compression's modes and filters as numbers.
enum RkMeshoptMode { rk_meshopt_attributes = 0, rk_meshopt_triangles = 1, rk_meshopt_indices = 2 };
enum RkMeshoptFilter {
    rk_meshopt_none = 0,
    rk_meshopt_octahedral = 1,
    rk_meshopt_quaternion = 2,
    rk_meshopt_exponential = 3
};

struct RkMeshCodecs {
    int abi_version;  // rk_mesh_codecs_abi_version
    // Decodes a Draco triangle mesh. Returns 1, or 0 with a message in error (NUL-terminated, at
    // most error_size bytes).
    int (*decode_draco)(const std::uint8_t* data, std::size_t size, const RkDracoAttribute* attributes,
                        int attribute_count, RkDracoSink* sink, char* error, std::size_t error_size);
    // Decodes `count` elements of `stride` bytes into `destination` (count·stride bytes), then
    // applies the filter. The caller has checked the stride against the mode and filter.
    int (*decode_meshopt)(void* destination, std::size_t count, std::size_t stride, const std::uint8_t* source,
                          std::size_t source_size, int mode, int filter, char* error, std::size_t error_size);
};

// The module's one exported symbol.
const RkMeshCodecs* rasterkit_mesh_codecs(void);
}

namespace rk::detail {

inline constexpr const char* mesh_codecs_file = "rasterkit_mesh_codecs.so";
inline constexpr const char* mesh_codecs_variable = "RASTERKIT_MESH_CODECS_MODULE";

// The loaded module (once, on the first call; thread-safe), or null with the reason in `failure`.
const RkMeshCodecs* mesh_codecs(std::string& failure);

}  // namespace rk::detail
