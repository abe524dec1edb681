// load_model: the file checks every format shares, dispatch on the extension, and the
// finishing steps (bounds, the no-triangles check). Images are decoded by scenes/image_files.
#include "scenes/model/model.h"

#include "scenes/image_files/input_file.h"
#include "scenes/image_files/texture_decoding.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <limits>
#include <utility>

namespace rk {

namespace {

std::string without_newlines(std::string_view text) { return detail::one_line(text, 1000); }

std::string lowercase_extension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

// The model file itself: read_file's reasons, and an empty file refused.
std::vector<std::uint8_t> read_model_file(const std::string& path) {
    std::vector<std::uint8_t> bytes;
    if (const auto why = detail::read_file(path, bytes))
        throw ModelError(path, *why == "is a directory" ? "is a directory, not a model file" : *why);
    if (bytes.empty()) throw ModelError(path, "the file is empty (0 bytes)");
    return bytes;
}

}  // namespace

ModelError::ModelError(const std::string& path, const std::string& detail)
    : std::runtime_error(without_newlines(path + ": " + detail)), path_(path), detail_(detail) {}

glm::mat4 ModelCamera::view_matrix() const {
    // Strip the scale from the rotation columns, keep the origin.
    glm::mat4 rigid = world;
    for (int c = 0; c < 3; ++c) {
        const float length = glm::length(glm::vec3(world[c]));
        if (length > 0.0f) rigid[c] = glm::vec4(glm::vec3(world[c]) / length, 0.0f);
    }
    return glm::inverse(rigid);
}

std::size_t Model::triangle_count() const {
    std::size_t count = 0;
    for (const MeshInstance& instance : instances)
        if (instance.mesh >= 0 && std::size_t(instance.mesh) < meshes.size())
            count += meshes[std::size_t(instance.mesh)].triangle_count();
    return count;
}

Mesh mesh_from(const TriangleMesh& triangles, std::string name, int material) {
    Mesh m;
    m.name = std::move(name);
    m.positions.reserve(triangles.vertices.size());
    m.normals.reserve(triangles.vertices.size());
    for (const MeshVertex& v : triangles.vertices) {
        m.positions.push_back(v.position);
        m.normals.push_back(v.normal);
    }
    m.indices = triangles.indices;
    m.material = material;
    return m;
}

namespace {

// Grows [lo, hi] by the world positions of the vertices that the instances' primitives use (glTF
// accessors may carry vertices no index refers to).
template <class MeshType>
void grow_bounds(const std::vector<MeshInstance>& instances, const std::vector<MeshType>& meshes, glm::vec3& lo,
                 glm::vec3& hi) {
    std::vector<bool> used;
    for (const MeshInstance& instance : instances) {
        if (instance.mesh < 0 || std::size_t(instance.mesh) >= meshes.size()) continue;
        const MeshType& mesh = meshes[std::size_t(instance.mesh)];
        used.assign(mesh.positions.size(), false);
        for (std::uint32_t index : mesh.indices)
            if (index < used.size()) used[index] = true;
        for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
            if (!used[v]) continue;
            const glm::vec3 p = glm::vec3(instance.world * glm::vec4(mesh.positions[v], 1.0f));
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
    }
}

}  // namespace

void Model::update_bounds() {
    constexpr float inf = std::numeric_limits<float>::infinity();
    glm::vec3 lo(inf), hi(-inf);
    grow_bounds(instances, meshes, lo, hi);
    grow_bounds(line_instances, line_meshes, lo, hi);
    if (lo.x > hi.x) lo = hi = glm::vec3(0.0f);  // nothing drawn
    bounds_min = lo;
    bounds_max = hi;
}

Model load_model(const std::string& path) {
    // The file's existence and size are checked first: "no such file" is the more useful message.
    const std::string ext = lowercase_extension(path);
    std::vector<std::uint8_t> bytes = read_model_file(path);
    if (ext != ".gltf" && ext != ".glb" && ext != ".obj")
        throw ModelError(
            path, (ext.empty() ? std::string("has no file extension") : "unsupported file extension '" + ext + "'") +
                      " (supported: .gltf, .glb, .obj)");
    Model model;
    try {
        model =
            ext == ".obj" ? detail::load_obj(path, bytes) : detail::load_gltf(path, std::move(bytes), ext == ".glb");
    } catch (const std::bad_alloc&) {
        throw ModelError(path, "out of memory while loading");
    }
    detail::finish_model(model);
    return model;
}

namespace detail {

namespace {

// A textured material on a mesh without the coordinate set a texture reads draws that texture at
// (0, 0), its first texel, everywhere: said once per mesh.
void warn_missing_texcoords(Model& model) {
    for (const Mesh& mesh : model.meshes) {
        if (mesh.material < 0 || std::size_t(mesh.material) >= model.materials.size()) continue;
        const Material& m = model.materials[std::size_t(mesh.material)];
        const std::pair<int, const TextureTransform*> slots[] = {
            {m.base_color_texture, &m.base_color_uv}, {m.metallic_roughness_texture, &m.metallic_roughness_uv},
            {m.normal_texture, &m.normal_uv},         {m.occlusion_texture, &m.occlusion_uv},
            {m.emissive_texture, &m.emissive_uv}};
        const char* names[] = {"base colour", "metallic-roughness", "normal", "occlusion", "emissive"};
        std::string missing;
        int set = 0;
        for (std::size_t i = 0; i < std::size(slots); ++i) {
            if (slots[i].first < 0) continue;
            const int k = slots[i].second->texcoord;
            if (!(k == 0 ? mesh.texcoords : mesh.texcoords1).empty()) continue;
            missing += (missing.empty() ? "" : ", ") + std::string(names[i]);
            set = k;
        }
        if (!missing.empty())
            model.warnings.push_back("mesh '" + one_line(mesh.name, 80) + "': material '" + one_line(m.name, 80) +
                                     "' has textures (" + missing + ") but the mesh has no TEXCOORD_" +
                                     std::to_string(set) + "; they are read at (0, 0), their first texel");
    }
}

}  // namespace

void finish_model(Model& model) {
    bool draws_lines = false;
    for (const MeshInstance& instance : model.line_instances)
        draws_lines = draws_lines || !model.line_meshes[std::size_t(instance.mesh)].indices.empty();
    if (model.triangle_count() == 0 && !draws_lines) {
        std::string why;
        if (model.meshes.empty())
            why = "no mesh has a triangle primitive";
        else if (model.instances.empty())
            why = "no node of the scene instantiates a mesh";
        else
            why = "every instantiated mesh is empty";
        if (!model.warnings.empty()) why += "; " + model.warnings.front();
        throw ModelError(model.path, "contains no triangles (" + why + ")");
    }
    warn_missing_texcoords(model);
    model.update_bounds();
}

namespace {

void take_pixels(DecodedImage& decoded, TextureImage& out) {
    out.width = decoded.width;
    out.height = decoded.height;
    out.rgba8 = std::move(decoded.rgba8);
}

}  // namespace

bool decode_image(std::span<const std::uint8_t> encoded, TextureImage& out, std::string& error) {
    DecodedImage decoded;
    if (!decode_image_rgba8(encoded, decoded, error)) return false;
    take_pixels(decoded, out);
    return true;
}

bool read_image_file(const std::string& path, TextureImage& out, std::string& error) {
    DecodedImage decoded;
    if (!read_image_file_rgba8(path, decoded, error)) return false;
    take_pixels(decoded, out);
    return true;
}

std::string one_line(std::string_view text, std::size_t max_length) {
    std::string line;
    line.reserve(std::min(text.size(), max_length + 3));
    bool pending_separator = false;
    for (char c : text) {
        if (c == '\n' || c == '\r') {
            pending_separator = !line.empty();
            continue;
        }
        if (pending_separator) {
            // Lines that already end in punctuation need only a space.
            const char last = line.back();
            line += (last == '.' || last == ';' || last == ':' || last == ',') ? " " : "; ";
            pending_separator = false;
        }
        line += (static_cast<unsigned char>(c) < 0x20 && c != '\t') ? '?' : c;
        if (line.size() >= max_length) {
            line += "...";
            break;
        }
    }
    while (!line.empty() && (line.back() == ' ' || line.back() == '\t')) line.pop_back();
    return line;
}

std::optional<std::string> read_file(const std::string& path, std::vector<std::uint8_t>& bytes) {
    return read_input_file(path, bytes);
}

std::string directory_of(const std::string& path) {
    const std::size_t slash = path.find_last_of('/');
    return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

}  // namespace detail
}  // namespace rk
