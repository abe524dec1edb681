#include "scenes/image_files/texture_decoding.h"

#include "scenes/image_files/float_image_reading.h"
#include "scenes/image_files/input_file.h"
#include "scenes/image_files/jpeg_codec.h"
#include "scenes/image_files/oiio_module.h"

#include <cstring>
#include <new>
#include <stdexcept>

namespace rk {

namespace {

unsigned char* allocate_rgba8(void* context, int width, int height) {
    auto* out = static_cast<DecodedImage*>(context);
    try {
        out->rgba8.resize(std::size_t(width) * std::size_t(height) * 4);
    } catch (const std::bad_alloc&) {
        return nullptr;
    }
    out->width = width;
    out->height = height;
    return out->rgba8.data();
}

bool decode_with_module(std::span<const std::uint8_t> encoded, const std::string& name, DecodedImage& out,
                        std::string& error) {
    // An EXR texture gets the header walk an environment gets (float_image_reading.h) before
    // OpenEXR allocates what its header declares.
    if (const std::optional<std::string> problem = exr_header_problem(encoded)) {
        error = *problem;
        return false;
    }
    try {
        const RkOiioModule& oiio = oiio_module(name, "decoding this image");
        RkPixelSink sink{&out, allocate_rgba8};
        char message[512] = "";
        if (oiio.decode_rgba8(encoded.data(), encoded.size(), name.c_str(), max_decoded_side, &sink, message,
                              sizeof message))
            return true;
        error = message;
    } catch (const std::runtime_error& e) {
        error = e.what();
    }
    return false;
}

bool is_webp(std::span<const std::uint8_t> b) {
    return b.size() >= 12 && std::memcmp(b.data(), "RIFF", 4) == 0 && std::memcmp(b.data() + 8, "WEBP", 4) == 0;
}

}  // namespace

bool decode_image_rgba8(std::span<const std::uint8_t> encoded, DecodedImage& out, std::string& error) {
    if (stb_reads(encoded)) return decode_with_stb(encoded, out, error);
    if (is_jpeg(encoded)) return decode_jpeg(encoded, out, error);
    if (is_webp(encoded)) return decode_with_module(encoded, "memory.webp", out, error);
    error = "not a PNG, JPEG, BMP, GIF or WebP image";
    return false;
}

bool read_image_file_rgba8(const std::string& path, DecodedImage& out, std::string& error) {
    std::vector<std::uint8_t> bytes;
    if (const std::optional<std::string> why = read_input_file(path, bytes)) {
        error = *why == "no such file" ? "file not found" : *why;
        return false;
    }
    if (stb_reads(bytes)) return decode_with_stb(bytes, out, error);
    if (is_jpeg(bytes)) return decode_jpeg(bytes, out, error);
    return decode_with_module(bytes, path, out, error);
}

}  // namespace rk
