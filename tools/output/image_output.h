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
#include <optional>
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
// PNG RGBA 8-bit from premultiplied colour: straight alpha, as PNG requires (PNG spec §12.8):
// rgb/a sRGB-encoded, a linear; a = 0 pixels are transparent black.
std::vector<std::uint8_t> encode_png_rgba(const Image2D<glm::vec4>& color);
// PNG of one float channel, mapped linearly from [lo, hi] to 0..255 (no sRGB curve): masks, depth.
std::vector<std::uint8_t> encode_png_gray(const Image2D<float>& channel, float lo = 0.0f, float hi = 1.0f);

// EXR: R, G, B, A linear (when color is given) followed by the extra channels — the depth
// attachment is passed as {"Z", &depth}: the raw depth-buffer value, as GL stores it. `half`
// stores every channel but Z as half float. `path` is named in errors (a missing module, a
// channel of another size).
// EXR compression (zip by default, as before), the standard camera attributes worldToCamera
// and worldToNDC (glm matrices; their memory layout is Imath's M44f for the same transform) and
// the capDate attribute ("YYYY:MM:DD HH:MM:SS"; without it, the time of writing).
struct ExrOptions {
    std::string compression = "zip";  // zip, piz, dwaa, none
    std::optional<glm::mat4> world_to_camera, world_to_ndc;
    std::optional<std::string> date_time;
};
std::vector<std::uint8_t> encode_exr(const std::string& path, const Image2D<glm::vec4>* color,
                                     std::span<const ExrChannel> extra = {}, bool half = false,
                                     const ExrOptions& options = {});

// JPEG (.jpg/.jpeg), TIFF (.tif/.tiff, RGBA) as sRGB 8-bit, HDR (.hdr, Radiance RGBE) linear,
// through the OpenImageIO module. Throws std::runtime_error naming `path`.
std::vector<std::uint8_t> encode_plain_image(const std::string& path, const Image2D<glm::vec4>& color);

void write_png(const std::string& path, const Image2D<glm::vec4>& color);
void write_png_gray(const std::string& path, const Image2D<float>& channel, float lo = 0.0f, float hi = 1.0f);
void write_exr(const std::string& path, const Image2D<glm::vec4>* color, std::span<const ExrChannel> extra = {},
               bool half = false);

}  // namespace rk
