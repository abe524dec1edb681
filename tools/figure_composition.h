// Figures made of other images, for `rasterkit figures`: a rendered frame beside the course's
// result image, or crops of renders magnified without filtering and set side by side. Images
// here are linear, premultiplied RGBA with the bottom row first, as a RenderedFrame's colour;
// rectangles are given in image coordinates with a top-left origin, as the PNG shows them.
#pragma once

#include "raster/image.h"

#include <glm/glm.hpp>

#include <span>
#include <string>

namespace rk::cli {

// An 8-bit image file (PNG, JPEG, ...) decoded and taken to linear colour (sRGB decode, opaque).
// Throws std::runtime_error naming the file.
Image2D<glm::vec4> read_image_linear(const std::string& path);

// The rectangle (x, y) .. (x + width, y + height) of `image`, top-left origin. Throws
// std::invalid_argument when it does not lie inside the image.
struct PixelRect {
    int x = 0, y = 0, width = 0, height = 0;
};
Image2D<glm::vec4> crop(const Image2D<glm::vec4>& image, const PixelRect& rect);

// Every pixel becomes a factor × factor block (nearest neighbour: the pixels stay visible).
Image2D<glm::vec4> magnify(const Image2D<glm::vec4>& image, int factor);

// The images left to right, top-aligned; a shorter one leaves black below it.
Image2D<glm::vec4> side_by_side(std::span<const Image2D<glm::vec4>> images);

}  // namespace rk::cli
