// The environment a model is lit by (`--env FILE`): an equirectangular image of radiance (HDR,
// EXR, or any format OpenImageIO reads; through the dlopen'ed module, so only a run that reads
// one pays for OpenImageIO), prefiltered once for image-based lighting
// (pipeline/techniques/pbr/environment.h). Without --env the built-in studio is used.
#pragma once

#include "pipeline/techniques/pbr/environment.h"
#include "raster/image.h"
#include "scenes/image_files/float_image_reading.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace rk {

// An environment file read and its header checked, not yet decoded: what decoding it will cost
// is known before it begins.
struct EnvironmentFile {
    std::string path;
    std::vector<std::uint8_t> bytes;
    ImageHeader header;  // the declared size, within what a file of its size can hold
    // The memory decoding takes at its peak: the module's copy in the file's channels, the
    // decoded RGBA floats twice (file order, then rows flipped) and the file itself.
    std::uint64_t decoding_bytes() const;
};

// Reads `path` (a regular file: scenes/image_files/input_file.h) and its header. Throws
// std::runtime_error "<path>: <why>" (one line) when it cannot be read, is empty, its header
// cannot be read, or it declares more pixels than a file of its format and size can hold
// (scenes/image_files/declared_size.h: a "decompression bomb", refused before decoding).
EnvironmentFile open_environment(const std::string& path);
// The same checks on a file's bytes (read already; `path` names it and picks the format).
EnvironmentFile environment_from_bytes(const std::string& path, std::vector<std::uint8_t> bytes);

// The file's linear RGB radiance, rows bottom first (t = 1 is the top row: +Y). Throws
// std::runtime_error "<path>: <why>" (one line) when it cannot be decoded, or holds a
// negative or non-finite value.
Image2D<glm::vec4> read_environment(const EnvironmentFile& file);
Image2D<glm::vec4> read_environment(const std::string& path);  // open_environment, then that

// The environment halved (2×2 box filter) until it is at most `max_width` wide, so that the
// prefilter's cost stays bounded (its sharpest level, the mirror, is then max_width wide).
Image2D<glm::vec4> bounded_environment(Image2D<glm::vec4> env, int max_width = 1024);

}  // namespace rk
