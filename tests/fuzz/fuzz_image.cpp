// Fuzz target: the texture decoder (PNG, JPEG, BMP, GIF through stb_image; scenes/image_files).
// A decode either succeeds with a consistent image or fails with a one-line reason.
#include "scenes/image_files/texture_decoding.h"

#include <cstdint>
#include <cstdlib>
#include <new>

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    // Only rasterkit's own decoding path: formats for the OpenImageIO module are refused here.
    ::setenv("RASTERKIT_OIIO_MODULE", "/nonexistent/rasterkit_oiio.so", 1);
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    rk::DecodedImage image;
    std::string error;
    try {
        if (rk::decode_image_rgba8({data, size}, image, error)) {
            if (image.width <= 0 || image.height <= 0 ||
                image.rgba8.size() != std::size_t(image.width) * std::size_t(image.height) * 4)
                std::abort();
        } else if (error.empty() || error.find('\n') != std::string::npos) {
            std::abort();  // every failure has a one-line reason
        }
    } catch (const std::bad_alloc&) {
    }
    return 0;
}
