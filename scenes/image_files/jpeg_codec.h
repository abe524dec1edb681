// JPEG decoding with libjpeg-turbo (linked statically: no shared library is loaded by runs
// that read no JPEG). Debian 12's stb_image 2.27, which decodes PNG, BMP and GIF here, is not
// used for JPEG: fuzzing found four faults of its JPEG reader on corrupt files, one an
// out-of-bounds read that no check before decoding can prevent (docs/robustness.md).
#pragma once

#include "scenes/image_files/png_codec.h"

#include <cstdint>
#include <span>
#include <string>

namespace rk {

// True if `encoded` starts with a JPEG's SOI marker followed by another marker.
bool is_jpeg(std::span<const std::uint8_t> encoded);

// Decodes a baseline or progressive JPEG (grey, YCbCr/RGB, CMYK/YCCK) to 8-bit RGBA with alpha
// 255. Strict: a warning of the decoder (truncated or corrupt entropy-coded data, which
// libjpeg would decode as grey) fails the decode, as TurboJPEG's "stop on warning" does.
// Returns false with a one-line reason.
bool decode_jpeg(std::span<const std::uint8_t> encoded, DecodedImage& out, std::string& error);

}  // namespace rk
