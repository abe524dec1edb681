#include "scenes/model/model_environment.h"

#include "scenes/image_files/declared_size.h"
#include "scenes/image_files/file_extension.h"
#include "scenes/image_files/input_file.h"
#include "scenes/model/model.h"

#include <optional>
#include <stdexcept>

namespace rk {

namespace {

// One line, as a model file's errors (ModelError): a path, a decoder's message or a name it
// quotes from the file may hold a newline (found by fuzz_env: an EXR attribute's name).
std::runtime_error environment_error(const std::string& path, const std::string& why) {
    return std::runtime_error(detail::one_line(path + ": " + why, 1000));
}

// The format whose bound applies, by the extension that also picks OpenImageIO's reader.
std::optional<EncodedFormat> bounded_format(const std::string& path) {
    if (has_extension(path, ".hdr")) return EncodedFormat::hdr;
    if (has_extension(path, ".exr")) return EncodedFormat::exr;
    if (has_extension(path, ".png")) return EncodedFormat::png;
    if (has_extension(path, ".jpg") || has_extension(path, ".jpeg")) return EncodedFormat::jpeg;
    if (has_extension(path, ".gif")) return EncodedFormat::gif;
    if (has_extension(path, ".bmp")) return EncodedFormat::bmp;
    return std::nullopt;
}

}  // namespace

std::uint64_t EnvironmentFile::decoding_bytes() const {
    const std::uint64_t pixels = std::uint64_t(header.width) * std::uint64_t(header.height);
    return pixels * (4u * std::uint64_t(header.channels) + 2u * sizeof(glm::vec4)) + bytes.size();
}

EnvironmentFile open_environment(const std::string& path) {
    std::vector<std::uint8_t> bytes;
    if (const std::optional<std::string> why = read_input_file(path, bytes))
        throw environment_error(path, *why == "is a directory" ? "is a directory, not an environment image" : *why);
    return environment_from_bytes(path, std::move(bytes));
}

EnvironmentFile environment_from_bytes(const std::string& path, std::vector<std::uint8_t> bytes) {
    EnvironmentFile file;
    file.path = path;
    file.bytes = std::move(bytes);
    if (file.bytes.empty()) throw environment_error(path, "the environment file is empty");
    std::string error;
    if (!read_float_image_header(path, file.bytes, file.header, error))
        throw environment_error(path, "not a usable environment image: " + error);
    const ImageHeader& h = file.header;
    if (h.width < 1 || h.height < 1 || h.width > max_image_size || h.height > max_image_size)
        throw environment_error(path, "not a usable environment image: unsupported image size " +
                                          std::to_string(h.width) + "x" + std::to_string(h.height) + " (1.." +
                                          std::to_string(max_image_size) + " per side)");
    const std::uint64_t pixels = std::uint64_t(h.width) * std::uint64_t(h.height);
    if (const std::optional<EncodedFormat> format = bounded_format(path);
        format && pixels > max_encodable_pixels(*format, file.bytes.size()))
        throw environment_error(path, "not a usable environment image: its header declares " + std::to_string(h.width) +
                                          "x" + std::to_string(h.height) + " pixels, more than a file of " +
                                          std::to_string(file.bytes.size()) + " bytes can hold");
    return file;
}

Image2D<glm::vec4> read_environment(const EnvironmentFile& file) {
    Image2D<glm::vec4> env;
    std::string error;
    if (!read_float_image(file.path, file.bytes, env, error))
        throw environment_error(file.path, "not a usable environment image: " + error);
    for (glm::vec4& t : env.texels) {
        if (t.r < 0.0f || t.g < 0.0f || t.b < 0.0f)
            throw environment_error(file.path, "the environment holds a negative radiance");
        t.a = 1.0f;
    }
    return env;
}

Image2D<glm::vec4> read_environment(const std::string& path) { return read_environment(open_environment(path)); }

Image2D<glm::vec4> bounded_environment(Image2D<glm::vec4> env, int max_width) {
    while (env.width > max_width && env.height >= 2) {
        Image2D<glm::vec4> half(env.width / 2, env.height / 2);
        for (int y = 0; y < half.height; ++y)
            for (int x = 0; x < half.width; ++x)
                half.at(x, y) = 0.25f * (env.at(2 * x, 2 * y) + env.at(2 * x + 1, 2 * y) + env.at(2 * x, 2 * y + 1) +
                                         env.at(2 * x + 1, 2 * y + 1));
        env = std::move(half);
    }
    return env;
}

}  // namespace rk
