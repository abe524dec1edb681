// The one parse of a glTF file, by tinygltf: the JSON, the GLB container (glTF 2.0 §4.4), and the
// buffers it fills from the BIN chunk, data: URIs (RFC 2397) and files relative to the .gltf
// (§2.8, §3.6.1). We give tinygltf three things: file access that reads only next to the model
// and says in one line why a file cannot be had, an image callback that keeps the encoded bytes
// for the conversion to decode (it decodes only the images it uses), and a net that turns
// tinygltf's multi-line messages and its exceptions into one line each.
#define TINYGLTF_IMPLEMENTATION  // once, here; TINYGLTF_NO_STB_IMAGE(_WRITE) come from scenes/CMakeLists.txt
#include "scenes/model/input/gltf_document.h"

#include <nlohmann/json.hpp>

#include <bit>
#include <limits>
#include <sstream>

namespace rk::detail::gltf {
namespace {

static_assert(std::endian::native == std::endian::little,
              "glTF buffers are little-endian (glTF 2.0 §3.6.1.1); reading them with memcpy "
              "needs a little-endian host");

constexpr std::uint32_t glb_magic = 0x46546C67;  // "glTF" (glTF 2.0 §4.4.2)

std::uint32_t read_u32(const std::uint8_t* p) {
    return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 | std::uint32_t(p[3]) << 24;
}

// What the callbacks learn while tinygltf runs.
struct ParseContext {
    std::string base_dir;                  // the .gltf's folder, with a trailing '/', or ""
    const tinygltf::Model* model;          // for the bounds of an image's buffer view
    std::vector<std::string> read_errors;  // one line each, in the order files were asked for
};

// tinygltf looks for a relative URI in the model's folder and then in ".": only the first is a
// place glTF 2.0 §2.8 allows. Every name there "exists", so that the read below says why not.
bool file_exists(const std::string& path, void* user) {
    const auto& context = *static_cast<const ParseContext*>(user);
    return context.base_dir.empty() || starts_with(path, context.base_dir);
}

std::string expand_file_path(const std::string& path, void*) { return path; }  // no ~ or $VAR expansion

bool read_whole_file(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
    auto& context = *static_cast<ParseContext*>(user);
    const std::string shown = quoted_name(path.substr(std::min(context.base_dir.size(), path.size())));
    const auto why = read_file(path, *out);
    if (!why) return true;
    const std::string error = *why == "no such file"
                                  ? shown + ": file not found (looked for " + one_line(path, 200) + ")"
                                  : shown + ": " + *why;
    context.read_errors.push_back(error);
    *err = error;
    return false;
}

bool write_whole_file(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
    *err = "rasterkit does not write glTF files";
    return false;
}

// Keeps an image's encoded bytes (Image::as_is); the conversion decodes the ones a material uses.
// An image in a buffer view reaches here with a pointer that tinygltf computed without checking
// the view against its buffer: the range is checked before a byte is read.
bool keep_encoded_image(tinygltf::Image* image, const int index, std::string* err, std::string*, int, int,
                        const unsigned char* bytes, int size, void* user) {
    const auto& context = *static_cast<const ParseContext*>(user);
    if (image->bufferView >= 0) {
        const tinygltf::BufferView& view = context.model->bufferViews[std::size_t(image->bufferView)];
        const std::size_t available = context.model->buffers[std::size_t(view.buffer)].data.size();
        if (view.byteOffset > available || view.byteLength > available - view.byteOffset ||
            view.byteLength > std::size_t(std::numeric_limits<int>::max())) {
            *err = "image " + std::to_string(index) + ": buffer view " + std::to_string(image->bufferView) +
                   " (bytes " + std::to_string(view.byteOffset) + " to " +
                   std::to_string(view.byteOffset + view.byteLength) + ") extends past the end of buffer " +
                   std::to_string(view.buffer) + " (" + std::to_string(available) + " bytes, glTF 2.0 §3.6.1.1)";
            return false;
        }
    }
    image->image.assign(bytes, bytes + size);
    image->as_is = true;
    image->width = image->height = 0;  // not decoded
    return true;
}

// tinygltf reports a JSON syntax error as nlohmann::json's "[json.exception.parse_error.101] ...".
// Everything else is tinygltf's own sentence, marked as such.
std::string parse_error_text(const std::string& err, bool binary) {
    std::string message = one_line(err);
    if (starts_with(message, "[json.exception.")) {
        const std::size_t bracket = message.find("] ");
        return "malformed JSON: " + message.substr(bracket == std::string::npos ? 0 : bracket + 2);
    }
    return std::string(binary ? "tinygltf (GLB): " : "tinygltf: ") + message;
}

// glTF 1.0's JSON, which tinygltf rejects for want of glTF 2.0's members: an asset.version of
// 1.x, or the top-level objects (meshes, accessors, nodes, ...) as dictionaries keyed by id where
// glTF 2.0 has arrays, or its shader objects (techniques, programs, shaders).
bool is_gltf1(const std::vector<std::uint8_t>& bytes) {
    const nlohmann::json doc = nlohmann::json::parse(bytes.begin(), bytes.end(), nullptr, false);
    if (!doc.is_object()) return false;
    if (const auto asset = doc.find("asset"); asset != doc.end() && asset->is_object())
        if (const auto version = asset->find("version"); version != asset->end() && version->is_string())
            return version->get<std::string>().rfind("1", 0) == 0;
    for (const char* name : {"techniques", "programs", "shaders"})
        if (doc.contains(name)) return true;
    for (const char* name : {"meshes", "accessors", "bufferViews", "buffers", "nodes", "scenes", "materials"})
        if (const auto member = doc.find(name); member != doc.end() && member->is_object()) return true;
    return false;
}

}  // namespace

tinygltf::Model parse(const std::vector<std::uint8_t>& bytes, bool binary, Diagnostics& diagnostics) {
    // A .gltf that is really a GLB (some tools get the extension wrong) is read as one.
    if (!binary && bytes.size() >= 4 && read_u32(bytes.data()) == glb_magic) {
        diagnostics.warn("the file is a binary GLB despite its .gltf extension");
        binary = true;
    }
    // tinygltf takes the file's length as 32 bits and does not look at a GLB's version field.
    if (bytes.size() > std::numeric_limits<std::uint32_t>::max())
        diagnostics.fail("the file is larger than 4 GiB, more than tinygltf (and a GLB's 32-bit length field, glTF "
                         "2.0 §4.4.2) can hold");
    if (binary && bytes.size() >= 8 && read_u32(bytes.data()) == glb_magic && read_u32(bytes.data() + 4) == 1)
        diagnostics.fail("glTF 1.0 is not supported (glTF 2.0 needed): a GLB of container version 1 is glTF 1.0's "
                         "binary glTF (KHR_binary_glTF)");
    if (binary && bytes.size() >= 8 && read_u32(bytes.data()) == glb_magic && read_u32(bytes.data() + 4) != 2)
        diagnostics.fail("GLB container version " + std::to_string(read_u32(bytes.data() + 4)) +
                         " is not supported (only version 2, glTF 2.0 §4.4.2)");

    tinygltf::Model model;
    ParseContext context{directory_of(diagnostics.path()), &model, {}};
    tinygltf::TinyGLTF loader;
    loader.SetFsCallbacks({file_exists, expand_file_path, read_whole_file, write_whole_file, &context});
    loader.SetImageLoader(keep_encoded_image, &context);
    std::string err, warn;
    bool ok = false;
    try {
        ok = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(), unsigned(bytes.size()),
                                                  context.base_dir)
                    : loader.LoadASCIIFromString(&model, &err, &warn, reinterpret_cast<const char*>(bytes.data()),
                                                 unsigned(bytes.size()), context.base_dir);
    } catch (const std::exception& e) {
        // tinygltf lets a few standard exceptions through (std::vector::at on an empty data: URI).
        diagnostics.fail(std::string("tinygltf: ") + e.what());
    }
    if (!ok) {
        // A buffer file that cannot be read: our reason, not tinygltf's wrapping of it.
        if (!context.read_errors.empty()) diagnostics.fail("buffer file " + context.read_errors.back());
        if (!binary && is_gltf1(bytes))
            diagnostics.fail("glTF 1.0 is not supported (glTF 2.0 needed): its top-level objects are keyed by name, "
                             "glTF 2.0's are arrays");
        diagnostics.fail(parse_error_text(err.empty() ? "the file was rejected without a reason" : err, binary));
    }
    // Warnings, one per line. A file read failure is reported by our own line (the image's
    // warning that follows names the image); tinygltf's wrapping of it would say it twice.
    for (const std::string& error : context.read_errors) diagnostics.warn(error);
    std::istringstream lines(warn);
    for (std::string line; std::getline(lines, line);)
        if (!line.empty() && !starts_with(line, "File read error : ")) diagnostics.warn(line);
    return model;
}

}  // namespace rk::detail::gltf
