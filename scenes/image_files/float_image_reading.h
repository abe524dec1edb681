// Reading float image files (an environment map: .hdr, .exr, anything OpenImageIO reads)
// through the OpenImageIO module, with the checks made before any pixel is decoded.
#pragma once

#include "raster/image.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <optional>
#include <span>
#include <string>

namespace rk {

// A float image file (an environment: .hdr, .exr, anything OpenImageIO reads) decoded through
// the module into linear RGBA, rows bottom first. False with a one-line reason (also for
// values that are not finite).
bool read_float_image(const std::string& path, std::span<const std::uint8_t> encoded, Image2D<glm::vec4>& out,
                      std::string& error);

// What such a file's header declares, read without decoding its pixels (so that its size can be
// checked first). False with a one-line reason.
struct ImageHeader {
    int width = 0, height = 0, channels = 0;
};
bool read_float_image_header(const std::string& path, std::span<const std::uint8_t> encoded, ImageHeader& out,
                             std::string& error);

// Why an OpenEXR file's header cannot be read safely (an attribute that does not fit in the
// file), or nothing: checked before OpenEXR allocates what the header declares.
std::optional<std::string> exr_header_problem(std::span<const std::uint8_t> bytes);

}  // namespace rk
