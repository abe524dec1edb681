// Encoding rendered images as files: PNG (sRGB-encoded 8-bit, stb_image_write) and OpenEXR
// (linear float or half, through the OpenImageIO module) with named extra channels (AOVs).
//
// Images are stored bottom row first (GL order); files are written top row first — the one flip
// happens here. The encoders return the file's bytes; whole_files.h puts them on disk whole or
// not at all. write_png / write_exr do both for one file.
#pragma once

#include "raster/image.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace rk {

// An extra single-float channel of an EXR file, e.g. {"Z", &depth} or {"N.X", &normal_x}.
struct ExrChannel {
    std::string name;
    const Image2D<float>* image;
};

// PNG: RGB, sRGB-encoded 8-bit (the colour as a GL window would show it; alpha is dropped).
std::vector<std::uint8_t> encode_png(const Image2D<glm::vec4>& color);
// PNG of one float channel, mapped linearly from [lo, hi] to 0..255 (no sRGB curve): masks, depth.
std::vector<std::uint8_t> encode_png_gray(const Image2D<float>& channel, float lo = 0.0f, float hi = 1.0f);

// EXR: R, G, B, A linear (when color is given) followed by the extra channels — the depth
// attachment is passed as {"Z", &depth}: the raw depth-buffer value, as GL stores it. `half`
// stores every channel but Z as half float. `path` is named in errors (a missing module, a
// channel of another size).
std::vector<std::uint8_t> encode_exr(const std::string& path, const Image2D<glm::vec4>* color,
                                     std::span<const ExrChannel> extra = {}, bool half = false);

void write_png(const std::string& path, const Image2D<glm::vec4>& color);
void write_png_gray(const std::string& path, const Image2D<float>& channel, float lo = 0.0f, float hi = 1.0f);
void write_exr(const std::string& path, const Image2D<glm::vec4>* color, std::span<const ExrChannel> extra = {},
               bool half = false);

// True if `path` ends in `ext` (".png", ".exr"; case-insensitive).
bool has_extension(const std::string& path, const std::string& ext);

}  // namespace rk
