#include "tools/output/image_output.h"

#include "raster/color.h"
#include "scenes/image_files/file_extension.h"
#include "scenes/image_files/oiio_module.h"
#include "scenes/image_files/png_codec.h"
#include "tools/output/whole_files.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <new>
#include <stdexcept>

namespace rk {

namespace {

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

int append_bytes(void* context, const void* data, std::size_t size) {
    try {
        auto* out = static_cast<std::vector<std::uint8_t>*>(context);
        const auto* p = static_cast<const std::uint8_t*>(data);
        out->insert(out->end(), p, p + size);
        return 1;
    } catch (const std::bad_alloc&) {
        return 0;
    }
}

}  // namespace

std::vector<std::uint8_t> encode_png(const Image2D<glm::vec4>& color) {
    const int w = color.width, h = color.height;
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(w) * h * 3);
    for (int y = 0; y < h; ++y) {
        const glm::vec4* src = color.row(h - 1 - y);  // file rows top first
        std::uint8_t* dst = bytes.data() + static_cast<std::size_t>(y) * w * 3;
        for (int x = 0; x < w; ++x) {
            const Rgba8 c = linear_to_srgb8_alpha8(src[x]);
            dst[3 * x + 0] = c.r;
            dst[3 * x + 1] = c.g;
            dst[3 * x + 2] = c.b;
        }
    }
    return encode_png(w, h, 3, bytes.data());
}

std::vector<std::uint8_t> encode_png_rgba(const Image2D<glm::vec4>& color) {
    const int w = color.width, h = color.height;
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(w) * h * 4);
    for (int y = 0; y < h; ++y) {
        const glm::vec4* src = color.row(h - 1 - y);  // file rows top first
        std::uint8_t* dst = bytes.data() + static_cast<std::size_t>(y) * w * 4;
        for (int x = 0; x < w; ++x) {
            const float a = std::clamp(src[x].a, 0.0f, 1.0f);
            const glm::vec4 straight = a > 0.0f ? glm::vec4(glm::vec3(src[x]) / a, a) : glm::vec4(0.0f);
            const Rgba8 c = linear_to_srgb8_alpha8(straight);
            dst[4 * x + 0] = c.r;
            dst[4 * x + 1] = c.g;
            dst[4 * x + 2] = c.b;
            dst[4 * x + 3] = c.a;
        }
    }
    return encode_png(w, h, 4, bytes.data());
}

std::vector<std::uint8_t> encode_png_gray(const Image2D<float>& channel, float lo, float hi) {
    const int w = channel.width, h = channel.height;
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(w) * h);
    const float scale = hi != lo ? 1.0f / (hi - lo) : 0.0f;
    for (int y = 0; y < h; ++y) {
        const float* src = channel.row(h - 1 - y);
        for (int x = 0; x < w; ++x) bytes[static_cast<std::size_t>(y) * w + x] = float_to_unorm8((src[x] - lo) * scale);
    }
    return encode_png(w, h, 1, bytes.data());
}

std::vector<std::uint8_t> encode_exr(const std::string& path, const Image2D<glm::vec4>* color,
                                     std::span<const ExrChannel> extra, bool half, const ExrOptions& options) {
    int w = color ? color->width : 0, h = color ? color->height : 0;
    for (const ExrChannel& c : extra) {
        if (!c.image) throw std::invalid_argument(path + ": channel '" + c.name + "' has no image");
        if (!w) w = c.image->width, h = c.image->height;
        if (c.image->width != w || c.image->height != h)
            throw std::invalid_argument(path + ": channel '" + c.name + "' differs in size");
    }
    if (!w) throw std::invalid_argument(path + ": nothing to write");
    const RkOiioModule& oiio = oiio_module(path, "writing EXR");

    std::vector<std::string> names;
    if (color) names = {"R", "G", "B", "A"};
    for (const ExrChannel& c : extra) names.push_back(c.name);
    const int nc = static_cast<int>(names.size());
    std::vector<float> pixels(static_cast<std::size_t>(w) * h * nc);
    for (int y = 0; y < h; ++y) {
        const int src_y = h - 1 - y;
        float* dst = pixels.data() + static_cast<std::size_t>(y) * w * nc;
        for (int x = 0; x < w; ++x, dst += nc) {
            int k = 0;
            if (color) {
                const glm::vec4& c = color->at(x, src_y);
                dst[k++] = c.r, dst[k++] = c.g, dst[k++] = c.b, dst[k++] = c.a;
            }
            for (const ExrChannel& c : extra) dst[k++] = c.image->at(x, src_y);
        }
    }
    std::vector<const char*> name_pointers;
    // The depth channel stays full float even in a half file: 2^-11 steps would hide the
    // differences it exists to show.
    std::vector<unsigned char> half_flags;
    int z_channel = -1;
    for (int i = 0; i < nc; ++i) {
        const std::string& n = names[std::size_t(i)];
        name_pointers.push_back(n.c_str());
        half_flags.push_back(half && n != "Z" ? 1 : 0);
        if (n == "Z") z_channel = i;
    }
    const RkExrImage image{w,
                           h,
                           nc,
                           name_pointers.data(),
                           half_flags.data(),
                           color ? 3 : -1,
                           z_channel,
                           pixels.data(),
                           options.compression.c_str(),
                           options.world_to_camera ? &(*options.world_to_camera)[0][0] : nullptr,
                           options.world_to_ndc ? &(*options.world_to_ndc)[0][0] : nullptr,
                           options.date_time ? options.date_time->c_str() : nullptr};
    std::vector<std::uint8_t> bytes;
    RkByteSink sink{&bytes, append_bytes};
    char error[512] = "";
    if (!oiio.encode_exr(&image, &sink, error, sizeof error))
        throw std::runtime_error(path + ": cannot write: " + error);
    return bytes;
}

std::vector<std::uint8_t> encode_plain_image(const std::string& path, const Image2D<glm::vec4>& color) {
    const int w = color.width, h = color.height;
    const bool hdr = has_extension(path, ".hdr");
    const RkOiioModule& oiio = oiio_module(path, "writing " + std::filesystem::path(path).extension().string());
    const int nc = has_extension(path, ".tif") || has_extension(path, ".tiff") ? 4 : 3;  // JPEG, HDR: no alpha
    std::vector<unsigned char> bytes;
    std::vector<float> floats;
    if (hdr)
        floats.resize(std::size_t(w) * h * 3);
    else
        bytes.resize(std::size_t(w) * h * std::size_t(nc));
    for (int y = 0; y < h; ++y) {
        const glm::vec4* src = color.row(h - 1 - y);  // file rows top first
        for (int x = 0; x < w; ++x) {
            const std::size_t i = std::size_t(y) * w + x;
            if (hdr) {
                for (int c = 0; c < 3; ++c) floats[i * 3 + std::size_t(c)] = src[x][c];
                continue;
            }
            const Rgba8 c = linear_to_srgb8_alpha8(src[x]);
            const std::uint8_t v[4] = {c.r, c.g, c.b, c.a};
            for (int k = 0; k < nc; ++k) bytes[i * std::size_t(nc) + std::size_t(k)] = v[k];
        }
    }
    const RkPlainImage image{w, h, hdr ? 3 : nc, hdr ? nullptr : bytes.data(), hdr ? floats.data() : nullptr};
    std::vector<std::uint8_t> out;
    RkByteSink sink{&out, append_bytes};
    char error[512] = "";
    const std::string name = "memory" + lower(std::filesystem::path(path).extension().string());
    if (!oiio.encode_image(&image, name.c_str(), &sink, error, sizeof error))
        throw std::runtime_error(path + ": cannot write: " + error);
    return out;
}

void write_png(const std::string& path, const Image2D<glm::vec4>& color) { write_whole_file(path, encode_png(color)); }

void write_png_gray(const std::string& path, const Image2D<float>& channel, float lo, float hi) {
    write_whole_file(path, encode_png_gray(channel, lo, hi));
}

void write_exr(const std::string& path, const Image2D<glm::vec4>* color, std::span<const ExrChannel> extra, bool half) {
    write_whole_file(path, encode_exr(path, color, extra, half));
}

}  // namespace rk
