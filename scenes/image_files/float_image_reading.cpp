#include "scenes/image_files/float_image_reading.h"

#include "scenes/image_files/oiio_module.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>

namespace rk {

namespace {

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

}  // namespace

// OpenEXR 3.1 allocates an attribute's value as its size field declares (up to 2 GiB) before it
// reads it, and its tile buffers as the tiles attribute declares: a 760-byte header declaring a 1.7 GB attribute costs
// that allocation (3.5 s under ASan; found by fuzz_env). A header is a list of attributes — name\0 type\0 int32 size,
// value — ended by a null byte; a multi-part file has several, ended by an empty one (OpenEXR's file layout). Every
// attribute must fit in the file. Returns why not, or nothing (also for a file that is not an EXR: its reader says what
// is wrong).
std::optional<std::string> exr_header_problem(std::span<const std::uint8_t> b) {
    if (b.size() < 8 || b[0] != 0x76 || b[1] != 0x2f || b[2] != 0x31 || b[3] != 0x01) return std::nullopt;
    const bool multipart = (b[5] & 0x10) != 0;  // version field bit 12
    std::size_t i = 8;
    const auto c_string = [&](std::string& out) {
        const auto* end = static_cast<const std::uint8_t*>(std::memchr(b.data() + i, 0, b.size() - i));
        if (!end) return false;
        out.assign(reinterpret_cast<const char*>(b.data() + i), reinterpret_cast<const char*>(end));
        i = std::size_t(end - b.data()) + 1;
        return true;
    };
    const std::string truncated = "the file ends within its header: it is truncated";
    std::uint64_t window_pixels = 0;
    std::uint32_t tile_width = 0, tile_height = 0;
    while (true) {  // headers
        if (i >= b.size()) return truncated;
        if (b[i] == 0) {  // an empty header: the end of a multi-part file's headers
            if (multipart && i > 8) return std::nullopt;
            return std::string("the header holds no attributes");
        }
        while (true) {  // attributes
            if (i >= b.size()) return truncated;
            if (b[i] == 0) {
                ++i;
                break;
            }
            std::string name, type;
            if (!c_string(name) || !c_string(type) || b.size() - i < 4) return truncated;
            const std::uint32_t size = std::uint32_t(b[i]) | std::uint32_t(b[i + 1]) << 8 |
                                       std::uint32_t(b[i + 2]) << 16 | std::uint32_t(b[i + 3]) << 24;
            i += 4;
            if (size > b.size() - i)
                return "its header attribute '" + name + "' declares " + std::to_string(size) +
                       " bytes, more than the file holds";
            const auto u32 = [&](std::size_t at) {
                return std::uint32_t(b[at]) | std::uint32_t(b[at + 1]) << 8 | std::uint32_t(b[at + 2]) << 16 |
                       std::uint32_t(b[at + 3]) << 24;
            };
            if (name == "dataWindow" && type == "box2i" && size == 16) {
                const auto span = [&](std::size_t lo, std::size_t hi) {
                    return std::uint64_t(std::max<std::int64_t>(
                        0, std::int64_t(std::int32_t(u32(hi))) - std::int64_t(std::int32_t(u32(lo))) + 1));
                };
                window_pixels = span(i, i + 8) * span(i + 4, i + 12);
            }
            if (name == "tiles" && type == "tiledesc" && size == 9) {
                tile_width = u32(i);
                tile_height = u32(i + 4);
            }
            i += size;
        }
        // OpenEXR allocates its tile buffers as the tiles attribute declares, when the file is
        // opened: a 641-byte 16 × 16 image declaring 65544 × 2560 tiles took 2.1 GB (found by
        // fuzz_env). A tile larger than the image and than 1M pixels is refused.
        if (std::uint64_t(tile_width) * tile_height > std::max<std::uint64_t>(window_pixels, 1u << 20))
            return "its tiles of " + std::to_string(tile_width) + "x" + std::to_string(tile_height) +
                   " pixels are larger than the image";
        if (!multipart) return std::nullopt;
    }
}

namespace {

// The decoder's message about `path`, which the module read from memory under the internal
// name `memory_name`: a missing reader said as such, and the file's own name where it names it.
std::string decoder_message(const std::string& message, const std::string& memory_name, const std::string& path) {
    const std::string ext = lower(std::filesystem::path(path).extension().string());
    if (message.find("not the name of an image format") != std::string::npos) {
        const bool model = ext == ".glb" || ext == ".gltf" || ext == ".obj";
        return "OpenImageIO reads no '" + ext + "' images" + (model ? " (a " + ext + " file is a 3D model)" : "");
    }
    const std::string file = std::filesystem::path(path).filename().string();
    std::string named;
    std::size_t from = 0;
    for (std::size_t at = message.find(memory_name); at != std::string::npos; at = message.find(memory_name, from)) {
        named += message.substr(from, at - from) + file;
        from = at + memory_name.size();
    }
    return named + message.substr(from);
}

}  // namespace

bool read_float_image_header(const std::string& path, std::span<const std::uint8_t> encoded, ImageHeader& out,
                             std::string& error) {
    if (const std::optional<std::string> problem = exr_header_problem(encoded)) {
        error = *problem;
        return false;
    }
    const RkOiioModule& oiio = oiio_module(path, "reading " + std::filesystem::path(path).extension().string());
    const std::string name = "memory" + lower(std::filesystem::path(path).extension().string());
    RkImageHeader header{};
    char message[512] = "";
    if (!oiio.read_header(encoded.data(), encoded.size(), name.c_str(), &header, message, sizeof message)) {
        error = decoder_message(message, name, path);
        return false;
    }
    out = ImageHeader{header.width, header.height, header.channels};
    return true;
}

bool read_float_image(const std::string& path, std::span<const std::uint8_t> encoded, Image2D<glm::vec4>& out,
                      std::string& error) {
    if (const std::optional<std::string> problem = exr_header_problem(encoded)) {
        error = *problem;
        return false;
    }
    const RkOiioModule& oiio = oiio_module(path, "reading " + std::filesystem::path(path).extension().string());
    struct Target {
        Image2D<glm::vec4> file_order;
    } target;
    RkFloatSink sink{&target, [](void* context, int width, int height) -> float* {
                         try {
                             auto* t = static_cast<Target*>(context);
                             t->file_order = Image2D<glm::vec4>(width, height);
                             return &t->file_order.texels[0][0];
                         } catch (const std::exception&) {
                             return nullptr;
                         }
                     }};
    char message[512] = "";
    const std::string name = "memory" + lower(std::filesystem::path(path).extension().string());
    if (!oiio.decode_rgba_float(encoded.data(), encoded.size(), name.c_str(), max_image_size, &sink, message,
                                sizeof message)) {
        error = decoder_message(message, name, path);
        return false;
    }
    // File rows top first; Image2D rows bottom first (GL order).
    const Image2D<glm::vec4>& f = target.file_order;
    out = Image2D<glm::vec4>(f.width, f.height);
    for (int y = 0; y < f.height; ++y)
        for (int x = 0; x < f.width; ++x) out.at(x, y) = f.at(x, f.height - 1 - y);
    for (const glm::vec4& t : out.texels)
        for (int c = 0; c < 4; ++c)
            if (!std::isfinite(t[c])) {
                error = "holds a value that is not finite";
                return false;
            }
    return true;
}

}  // namespace rk
