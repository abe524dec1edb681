#include "tools/figure_composition.h"

#include "raster/color.h"
#include "scenes/image_files/texture_decoding.h"

#include <algorithm>
#include <stdexcept>

namespace rk::cli {

Image2D<glm::vec4> read_image_linear(const std::string& path) {
    DecodedImage decoded;
    std::string error;
    if (!read_image_file_rgba8(path, decoded, error)) throw std::runtime_error(path + ": " + error);
    Image2D<glm::vec4> image(decoded.width, decoded.height);
    for (int y = 0; y < decoded.height; ++y)
        for (int x = 0; x < decoded.width; ++x) {
            const std::uint8_t* p = &decoded.rgba8[(std::size_t(y) * std::size_t(decoded.width) + std::size_t(x)) * 4];
            // Files are top row first, images bottom row first.
            image.at(x, decoded.height - 1 - y) =
                glm::vec4(srgb8_to_linear(p[0]), srgb8_to_linear(p[1]), srgb8_to_linear(p[2]), 1.0f);
        }
    return image;
}

Image2D<glm::vec4> crop(const Image2D<glm::vec4>& image, const PixelRect& r) {
    if (r.width < 1 || r.height < 1 || r.x < 0 || r.y < 0 || r.x + r.width > image.width ||
        r.y + r.height > image.height)
        throw std::invalid_argument("crop " + std::to_string(r.width) + "x" + std::to_string(r.height) + " at (" +
                                    std::to_string(r.x) + ", " + std::to_string(r.y) + ") is outside the " +
                                    std::to_string(image.width) + "x" + std::to_string(image.height) + " image");
    Image2D<glm::vec4> out(r.width, r.height);
    for (int y = 0; y < r.height; ++y)
        for (int x = 0; x < r.width; ++x)
            out.at(x, r.height - 1 - y) = image.at(r.x + x, image.height - 1 - (r.y + y));
    return out;
}

Image2D<glm::vec4> magnify(const Image2D<glm::vec4>& image, int factor) {
    Image2D<glm::vec4> out(image.width * factor, image.height * factor);
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x) out.at(x, y) = image.at(x / factor, y / factor);
    return out;
}

Image2D<glm::vec4> side_by_side(std::span<const Image2D<glm::vec4>> images) {
    int width = 0, height = 0;
    for (const Image2D<glm::vec4>& i : images) {
        width += i.width;
        height = std::max(height, i.height);
    }
    Image2D<glm::vec4> out(width, height, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    int left = 0;
    for (const Image2D<glm::vec4>& i : images) {
        for (int y = 0; y < i.height; ++y)  // top-aligned: row y from the top of both
            for (int x = 0; x < i.width; ++x) out.at(left + x, height - 1 - y) = i.at(x, i.height - 1 - y);
        left += i.width;
    }
    return out;
}

}  // namespace rk::cli
