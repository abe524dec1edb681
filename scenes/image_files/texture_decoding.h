// Decoding texture images to 8-bit RGBA: PNG, BMP and GIF with stb_image, JPEG with
// libjpeg-turbo (both in-process, no shared library), every other format (WebP, TIFF, OpenEXR, ...) through the OpenImageIO
// module (oiio_module.h). Every failure is a one-line reason; nothing is printed.
#pragma once

#include "scenes/image_files/png_codec.h"

#include <cstdint>
#include <span>
#include <string>

namespace rk {

// An image held in memory (glTF's embedded and buffer-view images: PNG, JPEG, or WebP).
bool decode_image_rgba8(std::span<const std::uint8_t> encoded, DecodedImage& out, std::string& error);

// An image file (OBJ materials name files of any format; the reader is chosen by the content,
// else by the extension).
bool read_image_file_rgba8(const std::string& path, DecodedImage& out, std::string& error);

}  // namespace rk
