#include "tools/bench/frame_comparison.h"

#include <cstdio>
#include <cstring>

namespace rk::bench {

namespace {

std::string format_texel(float v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", double(v));  // 9 digits: every float reads back exactly
    return buf;
}

std::string format_texel(const glm::vec4& v) {
    // Appended to "(" rather than `"(" + format_texel(v.r) + ...`: GCC 12 reports a false -Wrestrict
    // on `const char* + std::string&&`.
    std::string text = "(";
    text += format_texel(v.r) + ", " + format_texel(v.g) + ", " + format_texel(v.b) + ", " + format_texel(v.a);
    text += ')';
    return text;
}

template <class T>
std::string compare_images(const char* what, const Image2D<T>& reference, const Image2D<T>& image) {
    if (reference.width != image.width || reference.height != image.height)
        return std::string(what) + ": " + std::to_string(image.width) + "x" + std::to_string(image.height) +
               ", reference " + std::to_string(reference.width) + "x" + std::to_string(reference.height);
    std::size_t differing = 0, first = 0;
    for (std::size_t i = 0; i < image.texels.size(); ++i)
        if (std::memcmp(&image.texels[i], &reference.texels[i], sizeof(T)) != 0 && differing++ == 0) first = i;
    if (differing == 0) return {};
    const std::size_t w = std::size_t(image.width);
    return std::string(what) + ": " + std::to_string(differing) + " of " + std::to_string(image.texels.size()) +
           " pixels differ, the first at (" + std::to_string(first % w) + ", " + std::to_string(first / w) +
           "): " + format_texel(image.texels[first]) + ", reference " + format_texel(reference.texels[first]);
}

}  // namespace

std::string compare_frames(const RenderedFrame& reference, const RenderedFrame& frame) {
    std::string colour = compare_images("colour", reference.color, frame.color);
    std::string depth = compare_images("depth", reference.depth, frame.depth);
    if (colour.empty()) return depth;
    return depth.empty() ? colour : colour + "; " + depth;
}

}  // namespace rk::bench
