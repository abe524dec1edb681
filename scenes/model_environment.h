// The environment a model is lit by (`--env FILE`): an equirectangular image of radiance (HDR,
// EXR, or any format OpenImageIO reads; through the dlopen'ed module, so only a run that reads
// one pays for OpenImageIO), prefiltered once for image-based lighting
// (pipeline/techniques/pbr/environment.h). Without --env the built-in studio is used.
#pragma once

#include "pipeline/techniques/pbr/environment.h"
#include "raster/image.h"

#include <glm/glm.hpp>

#include <string>

namespace rk {

// The file's linear RGB radiance, rows bottom first (t = 1 is the top row: +Y). Throws
// std::runtime_error "<path>: <why>" (one line) when it cannot be read, is empty, or holds a
// negative or non-finite value.
Image2D<glm::vec4> read_environment(const std::string& path);

// The environment halved (2×2 box filter) until it is at most `max_width` wide, so that the
// prefilter's cost stays bounded (its sharpest level, the mirror, is then max_width wide).
Image2D<glm::vec4> bounded_environment(Image2D<glm::vec4> env, int max_width = 1024);

}  // namespace rk
