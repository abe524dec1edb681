// Wavefront OBJ loader (with MTL materials), on top of tinyobjloader.
//
// tinyobjloader is lenient: a number it cannot parse becomes 0 (so "nan" and "abc" silently
// turn into 0), and a face index out of range is only a warning. The file is therefore scanned
// here first, line by line, so that malformed numbers, non-finite values and bad face indices
// are errors that name the line. tinyobjloader then parses the checked text and triangulates.
//
// OBJ is right-handed and y-up like glTF, with counter-clockwise front faces, so positions and
// winding are kept. Its texture coordinates start at the bottom-left of the image, glTF's (and
// rk::Mesh's) at the top-left: v becomes 1 - v.
#include "scenes/model.h"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <unordered_map>

namespace rk::detail {
namespace {

std::vector<std::string_view> split_whitespace(std::string_view line) {
    std::vector<std::string_view> tokens;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
        const std::size_t start = i;
        while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
        if (i > start) tokens.push_back(line.substr(start, i - start));
    }
    return tokens;
}

// Whole-token parse; accepts "nan" and "inf" so that the caller can report them as such.
bool parse_number(std::string_view token, double& value) {
    if (!token.empty() && token.front() == '+') token.remove_prefix(1);
    const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (error == std::errc::result_out_of_range) {
        value = std::numeric_limits<double>::infinity();
        return end == token.data() + token.size();
    }
    return error == std::errc() && end == token.data() + token.size();
}

bool parse_int(std::string_view token, long long& value) {
    if (!token.empty() && token.front() == '+') token.remove_prefix(1);
    const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
    return error == std::errc() && end == token.data() + token.size() && !token.empty();
}

// mtllib names are separated by spaces, with '\' escaping a space (as tinyobjloader reads them).
std::vector<std::string> split_mtllib(std::string_view rest) {
    std::vector<std::string> names;
    std::string name;
    bool escaping = false;
    for (char c : rest) {
        if (escaping) {
            name += c;
            escaping = false;
        } else if (c == '\\') {
            escaping = true;
        } else if (c == ' ' || c == '\t') {
            if (!name.empty()) names.push_back(std::move(name));
            name.clear();
        } else {
            name += c;
        }
    }
    if (!name.empty()) names.push_back(std::move(name));
    return names;
}

// 'text', shortened to one line, for messages.
std::string quoted(std::string_view text, std::size_t max_length) {
    std::string q;
    q += '\'';
    q += one_line(text, max_length);
    q += '\'';
    return q;
}

std::string read_text_file(const std::string& path, bool& ok) {
    std::error_code ec;
    ok = std::filesystem::is_regular_file(path, ec);
    if (!ok) return {};
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    ok = static_cast<bool>(in);
    return text.str();
}

// What the pre-scan learned about the file.
struct ObjScan {
    std::size_t positions = 0, texcoords = 0, normals = 0, faces = 0, lines_and_points = 0;
    std::vector<std::string> mtllibs;  // in order of appearance, without duplicates
};

class ObjLoader {
public:
    ObjLoader(const std::string& path, const std::vector<std::uint8_t>& bytes)
        : path_(path), text_(bytes.begin(), bytes.end()) {
        model_.path = path;
    }

    Model load() {
        scan();
        const std::string mtl_text = read_materials();
        parse_with_tinyobj(mtl_text);
        convert_materials();
        convert_shapes();
        return std::move(model_);
    }

private:
    [[noreturn]] void fail(const std::string& what) const { throw ModelError(path_, what); }
    void warn(const std::string& what) { model_.warnings.push_back(one_line(what)); }

    // ---- 1. the line-by-line check

    void scan() {
        if (text_.find('\0') != std::string::npos) fail("not a text OBJ file (it contains NUL bytes)");
        std::size_t line_number = 0;
        std::size_t begin = 0;
        while (begin <= text_.size()) {
            std::size_t end = text_.find('\n', begin);
            if (end == std::string::npos) end = text_.size();
            ++line_number;
            std::string_view line(text_.data() + begin, end - begin);
            if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
            scan_line(line, line_number);
            begin = end + 1;
        }
        if (scan_.lines_and_points > 0)
            warn("skipped " + std::to_string(scan_.lines_and_points) +
                 " line and point elements (only faces are drawn)");
    }

    void scan_line(std::string_view line, std::size_t number) {
        const std::vector<std::string_view> tokens = split_whitespace(line);
        if (tokens.empty() || tokens[0].front() == '#') return;
        const std::string_view keyword = tokens[0];
        // Message parts, built only on failure: the scan must stay cheap for large files.
        const auto at = [number] { return "line " + std::to_string(number) + ": "; };
        const auto shown = [line] { return quoted(line, 60); };
        if (keyword == "v" || keyword == "vt" || keyword == "vn") {
            // v x y z [w] or v x y z r g b (a common colour extension); vt u [v [w]]; vn x y z.
            const std::size_t count = tokens.size() - 1;
            const bool ok_count = keyword == "v"    ? (count >= 3 && count <= 7)
                                  : keyword == "vt" ? (count >= 1 && count <= 3)
                                                    : count == 3;
            const char* what = keyword == "v"    ? "vertex position"
                               : keyword == "vt" ? "texture coordinate"
                                                 : "vertex normal";
            const char* expected = keyword == "v" ? "'v x y z'" : keyword == "vt" ? "'vt u v'" : "'vn x y z'";
            if (!ok_count) fail(at() + "malformed " + what + " " + shown() + " (expected " + expected + ")");
            for (std::size_t i = 1; i < tokens.size(); ++i) {
                double value = 0.0;
                if (!parse_number(tokens[i], value))
                    fail(at() + "malformed " + what + " " + shown() + ": '" + one_line(tokens[i], 30) +
                         "' is not a number");
                if (!std::isfinite(value) || std::fabs(value) > std::numeric_limits<float>::max())
                    fail(at() + what + " " + shown() + " is not finite");
            }
            (keyword == "v" ? scan_.positions : keyword == "vt" ? scan_.texcoords : scan_.normals)++;
        } else if (keyword == "f") {
            if (tokens.size() < 4)
                fail(at() + "face " + shown() + " has " + std::to_string(tokens.size() - 1) +
                     " vertices; a face needs at least 3");
            for (std::size_t i = 1; i < tokens.size(); ++i) scan_face_vertex(tokens[i], number, line);
            ++scan_.faces;
        } else if (keyword == "l" || keyword == "p") {
            ++scan_.lines_and_points;
        } else if (keyword == "mtllib") {
            if (first_mtllib_ == std::string::npos) {
                first_mtllib_ = std::size_t(keyword.data() - text_.data());
            } else {
                // All libraries are handed to tinyobjloader as one text on the first mtllib line;
                // later mtllib lines would make it warn about an exhausted stream, so they become
                // comments (same length, so tinyobjloader's line numbers stay right).
                text_[std::size_t(keyword.data() - text_.data())] = '#';
            }
            const std::size_t rest = std::size_t(keyword.data() - line.data()) + keyword.size();
            for (std::string& name : split_mtllib(line.substr(rest)))
                if (std::find(scan_.mtllibs.begin(), scan_.mtllibs.end(), name) == scan_.mtllibs.end())
                    scan_.mtllibs.push_back(std::move(name));
        }
        // Everything else (o, g, s, usemtl, and statements we do not draw) is tinyobjloader's.
    }

    // v, v/t, v//n or v/t/n; 1-based, negative = relative to the end so far.
    void scan_face_vertex(std::string_view token, std::size_t number, std::string_view line) {
        const auto at = [number] { return "line " + std::to_string(number) + ": "; };
        const auto shown = [line] { return quoted(line, 60); };
        std::string_view parts[3];
        std::size_t part_count = 0;
        std::size_t start = 0;
        for (std::size_t i = 0; i <= token.size(); ++i)
            if (i == token.size() || token[i] == '/') {
                if (part_count == 3) fail(at() + "malformed face vertex " + quoted(token, 30) + " in " + shown());
                parts[part_count++] = token.substr(start, i - start);
                start = i + 1;
            }
        const std::size_t counts[3] = {scan_.positions, scan_.texcoords, scan_.normals};
        const char* names[3] = {"vertex", "texture coordinate", "normal"};
        for (std::size_t k = 0; k < part_count; ++k) {
            if (parts[k].empty()) {
                if (k == 0 || (k == 1 && part_count == 2))
                    fail(at() + "malformed face vertex " + quoted(token, 30) + " in " + shown());
                continue;  // v//n
            }
            long long index = 0;
            if (!parse_int(parts[k], index))
                fail(at() + "malformed face vertex " + quoted(token, 30) + " in " + shown());
            if (index == 0) fail(at() + "face index 0 in " + shown() + " is invalid (OBJ indices start at 1)");
            const long long count = static_cast<long long>(counts[k]);
            const long long resolved = index > 0 ? index : count + index + 1;
            if (resolved < 1 || resolved > count)
                fail(at() + "face refers to " + names[k] + " " + std::to_string(index) + ", but only " +
                     std::to_string(count) + " are defined before it (index out of range)");
        }
    }

    // ---- 2. materials

    // Concatenates every mtllib library (relative to the OBJ), remembering which directory each
    // material's texture paths are relative to.
    std::string read_materials() {
        std::string all;
        for (const std::string& name : scan_.mtllibs) {
            const std::string mtl_path = (!name.empty() && name.front() == '/') ? name : directory_of(path_) + name;
            bool ok = false;
            const std::string text = read_text_file(mtl_path, ok);
            if (!ok) {
                warn("material library '" + one_line(name, 80) + "' not found (looked for " + mtl_path +
                     "); its materials are drawn with the default material");
                continue;
            }
            const std::string directory = directory_of(mtl_path);
            std::istringstream lines(text);
            for (std::string line; std::getline(lines, line);) {
                const auto tokens = split_whitespace(line);
                if (tokens.size() >= 2 && tokens[0] == "newmtl") {
                    const std::size_t rest = std::size_t(tokens[1].data() - line.data());
                    std::string material = line.substr(rest);
                    while (!material.empty() && (material.back() == '\r' || material.back() == ' '))
                        material.pop_back();
                    material_directory_[material] = directory;
                }
            }
            all += text;
            all += '\n';
        }
        // Given no material at all, tinyobjloader would still invent a nameless black one when it
        // reaches mtllib; without an mtllib line it leaves faces at the default material (-1).
        if (material_directory_.empty() && first_mtllib_ != std::string::npos) text_[first_mtllib_] = '#';
        return all;
    }

    void parse_with_tinyobj(const std::string& mtl_text) {
        tinyobj::ObjReaderConfig config;
        config.triangulate = true;
        config.vertex_color = false;
        if (!reader_.ParseFromString(text_, mtl_text, config))
            fail("tinyobjloader rejected the file: " + one_line(reader_.Error()));
        if (!reader_.Error().empty()) warn("tinyobjloader: " + reader_.Error());
        if (!reader_.Warning().empty()) warn("tinyobjloader: " + reader_.Warning());
        const tinyobj::attrib_t& attrib = reader_.GetAttrib();
        if (attrib.vertices.size() != scan_.positions * 3 || attrib.texcoords.size() != scan_.texcoords * 2 ||
            attrib.normals.size() != scan_.normals * 3)
            fail("tinyobjloader read a different number of vertices than the file has");
    }

    void convert_materials() {
        std::map<std::string, int> texture_by_path;
        for (const tinyobj::material_t& source : reader_.GetMaterials()) {
            Material material;
            material.name = source.name;
            // MTL Kd is the diffuse colour, d the dissolve (1 = opaque); tinyobjloader maps Tr to d.
            material.base_color_factor =
                glm::vec4(source.diffuse[0], source.diffuse[1], source.diffuse[2], source.dissolve);
            if (source.dissolve < 1.0f) material.alpha_mode = Material::AlphaMode::blend;
            if (!source.diffuse_texname.empty()) {
                auto dir = material_directory_.find(source.name);
                std::string texture_path =
                    (dir != material_directory_.end() ? dir->second : directory_of(path_)) + source.diffuse_texname;
                std::error_code ec;
                if (!std::filesystem::exists(texture_path, ec) &&
                    source.diffuse_texname.find('\\') != std::string::npos) {
                    // Exporters on Windows write "textures\wood.png".
                    std::string forward = source.diffuse_texname;
                    std::replace(forward.begin(), forward.end(), '\\', '/');
                    texture_path = (dir != material_directory_.end() ? dir->second : directory_of(path_)) + forward;
                }
                if (auto it = texture_by_path.find(texture_path); it != texture_by_path.end()) {
                    material.base_color_texture = it->second;
                } else {
                    TextureImage texture;
                    texture.source = texture_path;
                    std::string error;
                    if (read_image_file(texture_path, texture, error)) {
                        model_.textures.push_back(std::move(texture));
                        material.base_color_texture = int(model_.textures.size()) - 1;
                    } else {
                        warn("material '" + one_line(source.name, 80) + "': map_Kd '" +
                             one_line(source.diffuse_texname, 80) + "' cannot be used (" + error +
                             "); it is drawn without a texture");
                    }
                    texture_by_path[texture_path] = material.base_color_texture;
                }
            }
            model_.materials.push_back(std::move(material));
        }
    }

    // ---- 3. geometry

    struct Corner {
        int v, t, n;
        bool operator==(const Corner&) const = default;
    };
    struct CornerHash {
        std::size_t operator()(const Corner& c) const {
            std::size_t h = std::hash<int>()(c.v);
            h = h * 1000003u ^ std::hash<int>()(c.t);
            return h * 1000003u ^ std::hash<int>()(c.n);
        }
    };
    struct MeshBuilder {
        Mesh mesh;
        std::unordered_map<Corner, std::uint32_t, CornerHash> vertex_of;
        std::size_t corners_with_normal = 0, corners_with_texcoord = 0, corners = 0;
    };

    void convert_shapes() {
        const tinyobj::attrib_t& attrib = reader_.GetAttrib();
        const auto& shapes = reader_.GetShapes();
        const int material_count = int(model_.materials.size());
        for (std::size_t s = 0; s < shapes.size(); ++s) {
            const tinyobj::mesh_t& source = shapes[s].mesh;
            const std::string shape_name = shapes[s].name.empty() ? "shape " + std::to_string(s) : shapes[s].name;
            // One Mesh per material used by the shape, in order of first use.
            std::vector<MeshBuilder> builders;
            std::map<int, std::size_t> builder_of;
            std::size_t first = 0;
            for (std::size_t f = 0; f < source.num_face_vertices.size(); ++f) {
                const std::size_t n = source.num_face_vertices[f];
                if (n != 3) fail("tinyobjloader left a face with " + std::to_string(n) + " vertices in " + shape_name);
                int material = f < source.material_ids.size() ? source.material_ids[f] : -1;
                if (material < 0 || material >= material_count) material = -1;
                auto [it, inserted] = builder_of.try_emplace(material, builders.size());
                if (inserted) {
                    builders.emplace_back();
                    builders.back().mesh.material = material;
                }
                MeshBuilder& builder = builders[it->second];
                for (std::size_t k = 0; k < 3; ++k) {
                    const tinyobj::index_t& index = source.indices[first + k];
                    builder.mesh.indices.push_back(vertex_for(builder, index, attrib, shape_name));
                }
                first += n;
            }
            for (MeshBuilder& builder : builders) {
                Mesh& mesh = builder.mesh;
                mesh.name = builders.size() > 1 && mesh.material >= 0
                                ? shape_name + "/" + model_.materials[std::size_t(mesh.material)].name
                                : shape_name;
                // Attributes are all-or-nothing per mesh (see Mesh); a mix is dropped with a warning.
                if (builder.corners_with_normal != builder.corners) {
                    if (builder.corners_with_normal > 0)
                        warn(quoted(mesh.name, 80) +
                             ": only some face vertices have normals; "
                             "normals are dropped and computed flat");
                    mesh.normals.clear();
                }
                if (builder.corners_with_texcoord != builder.corners) {
                    if (builder.corners_with_texcoord > 0)
                        warn(quoted(mesh.name, 80) +
                             ": only some face vertices have texture coordinates; they are dropped");
                    mesh.texcoords.clear();
                }
                model_.instances.push_back({int(model_.meshes.size()), glm::mat4(1.0f)});
                model_.meshes.push_back(std::move(mesh));
            }
        }
    }

    std::uint32_t vertex_for(MeshBuilder& builder, const tinyobj::index_t& index, const tinyobj::attrib_t& attrib,
                             const std::string& shape_name) {
        // The scan has checked the indices; this guards against tinyobjloader resolving them
        // differently.
        const auto in_range = [](int i, std::size_t size, std::size_t stride) {
            return i >= 0 && std::size_t(i) < size / stride;
        };
        if (!in_range(index.vertex_index, attrib.vertices.size(), 3) ||
            (index.texcoord_index >= 0 && !in_range(index.texcoord_index, attrib.texcoords.size(), 2)) ||
            (index.normal_index >= 0 && !in_range(index.normal_index, attrib.normals.size(), 3)))
            fail("a face of " + shape_name + " has an index out of range");
        ++builder.corners;
        if (index.normal_index >= 0) ++builder.corners_with_normal;
        if (index.texcoord_index >= 0) ++builder.corners_with_texcoord;
        const Corner key{index.vertex_index, index.texcoord_index, index.normal_index};
        auto [it, inserted] = builder.vertex_of.try_emplace(key, std::uint32_t(builder.mesh.positions.size()));
        if (!inserted) return it->second;
        Mesh& mesh = builder.mesh;
        const std::size_t v = std::size_t(index.vertex_index);
        mesh.positions.emplace_back(attrib.vertices[3 * v], attrib.vertices[3 * v + 1], attrib.vertices[3 * v + 2]);
        // Missing attributes get placeholders; the mesh drops the array if any corner lacks it.
        if (index.normal_index >= 0) {
            const std::size_t n = std::size_t(index.normal_index);
            mesh.normals.emplace_back(attrib.normals[3 * n], attrib.normals[3 * n + 1], attrib.normals[3 * n + 2]);
        } else {
            mesh.normals.emplace_back(0.0f);
        }
        if (index.texcoord_index >= 0) {
            const std::size_t t = std::size_t(index.texcoord_index);
            mesh.texcoords.emplace_back(attrib.texcoords[2 * t], 1.0f - attrib.texcoords[2 * t + 1]);
        } else {
            mesh.texcoords.emplace_back(0.0f);
        }
        return it->second;
    }

    std::string path_;
    std::string text_;
    ObjScan scan_;
    std::size_t first_mtllib_ = std::string::npos;  // offset of the first "mtllib" in text_
    std::map<std::string, std::string> material_directory_;
    tinyobj::ObjReader reader_;
    Model model_;
};

}  // namespace

Model load_obj(const std::string& path, const std::vector<std::uint8_t>& bytes) {
    return ObjLoader(path, bytes).load();
}

}  // namespace rk::detail
