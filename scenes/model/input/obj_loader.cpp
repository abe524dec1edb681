// Wavefront OBJ loader (with MTL materials), on top of tinyobjloader.
//
// tinyobjloader is lenient: a number it cannot parse becomes 0 (so "nan" and "abc" silently
// turn into 0), and a face index out of range is only a warning. The file is read once:
// tinyobjloader pulls its lines through a stream buffer that checks each line as it hands it
// over, so that malformed numbers, non-finite values and bad face indices are errors that name
// the line; tinyobjloader parses the lines that pass. Faces are kept as polygons and
// triangulated here (polygon_triangulation.h: convex faces as fans, concave and keyhole faces by
// the GLU tessellator), because tinyobjloader's ear clipping gets keyhole faces wrong (a ring
// with a bridge edge came out as a half disc of mixed winding). Its callback interface would
// not do: the callbacks receive numbers already parsed (and "abc" already 0).
//
// OBJ is right-handed and y-up like glTF, with counter-clockwise front faces, so positions and
// winding are kept. Its texture coordinates start at the bottom-left of the image, glTF's (and
// rk::Mesh's) at the top-left: v becomes 1 - v.
#include "scenes/model/model.h"
#include "scenes/model/input/obj_materials.h"
#include "scenes/model/input/polygon_triangulation.h"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <span>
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

// What the line check has counted so far.
struct ObjScan {
    std::size_t positions = 0, texcoords = 0, normals = 0, faces = 0, lines_and_points = 0;
};

// The OBJ text as tinyobjloader's input stream, one line per refill of the get area: `check`
// sees each line (without its line ending) before tinyobjloader does. A line that fails ends
// the stream, and the failure is kept for the caller to throw once tinyobjloader has returned.
class CheckedLines : public std::streambuf {
public:
    using Check = void (*)(void* user, std::string_view line, std::size_t number);
    CheckedLines(std::string& text, Check check, void* user) : text_(text), check_(check), user_(user) {}
    const std::optional<ModelError>& failure() const { return failure_; }
    std::string_view current_line() const { return current_; }

protected:
    int_type underflow() override {
        if (failure_ || next_ >= text_.size()) return traits_type::eof();
        const std::size_t begin = next_;
        const std::size_t newline = text_.find('\n', begin);
        const std::size_t end = newline == std::string::npos ? text_.size() : newline;
        current_ = std::string_view(text_.data() + begin, end - begin);
        if (!current_.empty() && current_.back() == '\r') current_.remove_suffix(1);
        try {
            check_(user_, current_, ++line_number_);
        } catch (const ModelError& e) {
            failure_ = e;
            return traits_type::eof();
        }
        next_ = newline == std::string::npos ? end : end + 1;
        setg(text_.data() + begin, text_.data() + begin, text_.data() + next_);
        return traits_type::to_int_type(*gptr());
    }

private:
    std::string& text_;
    Check check_;
    void* user_;
    std::size_t next_ = 0, line_number_ = 0;
    std::string_view current_;
    std::optional<ModelError> failure_;
};

class ObjLoader {
public:
    ObjLoader(const std::string& path, const std::vector<std::uint8_t>& bytes)
        : path_(path), text_(bytes.begin(), bytes.end()) {
        model_.path = path;
    }

    Model load() {
        parse_checked();
        convert_materials();
        convert_shapes();
        if (faces_without_area_ > 0)
            warn("skipped " + std::to_string(faces_without_area_) +
                 " faces of more than three corners that enclose no area");
        return std::move(model_);
    }

private:
    [[noreturn]] void fail(const std::string& what) const { throw ModelError(path_, what); }
    void warn(const std::string& what) { model_.warnings.push_back(one_line(what)); }

    // ---- 1. the line-by-line check, as tinyobjloader reads the lines

    void parse_checked() {
        CheckedLines lines(
            text_,
            [](void* self, std::string_view line, std::size_t number) {
                static_cast<ObjLoader*>(self)->scan_line(line, number);
            },
            this);
        std::istream in(&lines);
        MaterialLibraries libraries(*this, lines);
        std::string warning, error;
        const bool ok = tinyobj::LoadObj(&attrib_, &shapes_, &materials_, &warning, &error, &in, &libraries,
                                         /*triangulate=*/false, /*default_vcols_fallback=*/false);
        if (lines.failure()) throw *lines.failure();
        if (!ok) fail("tinyobjloader rejected the file: " + one_line(error));
        if (!error.empty()) warn("tinyobjloader: " + error);
        if (!warning.empty()) warn("tinyobjloader: " + warning);
        if (attrib_.vertices.size() != scan_.positions * 3 || attrib_.texcoords.size() != scan_.texcoords * 2 ||
            attrib_.normals.size() != scan_.normals * 3)
            fail("tinyobjloader read a different number of vertices than the file has");
        if (scan_.lines_and_points > 0)
            warn("skipped " + std::to_string(scan_.lines_and_points) +
                 " line and point elements (only faces are drawn)");
    }

    void scan_line(std::string_view line, std::size_t number) {
        if (line.find('\0') != std::string_view::npos) fail("not a text OBJ file (it contains NUL bytes)");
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
        }
        // Everything else (o, g, s, usemtl, mtllib, and statements we do not draw) is tinyobjloader's.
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

    // tinyobjloader asks for the libraries of an mtllib line one name at a time and stops at the
    // first it can read; every library of the line is read here on that first request (the line
    // is the one the stream has just handed over), each relative to the OBJ, remembering which
    // directory each material's texture paths are relative to.
    class MaterialLibraries : public tinyobj::MaterialReader {
    public:
        MaterialLibraries(ObjLoader& loader, const CheckedLines& lines) : loader_(loader), lines_(lines) {}
        bool operator()(const std::string&, std::vector<tinyobj::material_t>* materials,
                        std::map<std::string, int>* material_map, std::string* warn, std::string* err) override {
            const std::string_view line = lines_.current_line();
            const std::size_t keyword = line.find("mtllib");
            for (const std::string& name : split_mtllib(line.substr(keyword + 6))) {
                if (!loaded_.insert(name).second) continue;
                const std::string& obj_path = loader_.path_;
                const std::string mtl_path =
                    (!name.empty() && name.front() == '/') ? name : directory_of(obj_path) + name;
                std::vector<std::uint8_t> bytes;
                if (const auto why = read_file(mtl_path, bytes)) {
                    loader_.warn("material library '" + one_line(name, 80) + "' " +
                                 (*why == "no such file" ? "not found" : "cannot be read: " + *why) + " (looked for " +
                                 mtl_path + "); its materials are drawn with the default material");
                    continue;
                }
                const std::string text(bytes.begin(), bytes.end());
                // A library without a material would make tinyobjloader invent a nameless one.
                if (text.find("newmtl") == std::string::npos) continue;
                const std::size_t first = materials->size();
                std::istringstream in(text);
                tinyobj::LoadMtl(material_map, materials, &in, warn, err);
                scan_mtl_statements(text, loader_.mtl_statements_);
                for (std::size_t m = first; m < materials->size(); ++m)
                    loader_.material_directory_[(*materials)[m].name] = directory_of(mtl_path);
            }
            return true;  // what could not be read has been said above
        }

    private:
        ObjLoader& loader_;
        const CheckedLines& lines_;
        std::set<std::string> loaded_;
    };

    void convert_materials() {
        convert_mtl_materials(
            materials_, mtl_statements_,
            [this](const std::string& material) {
                const auto dir = material_directory_.find(material);
                return dir != material_directory_.end() ? dir->second : directory_of(path_);
            },
            [this](const std::string& what) { warn(what); }, model_);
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
        const tinyobj::attrib_t& attrib = attrib_;
        const auto& shapes = shapes_;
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
                const std::span<const tinyobj::index_t> face(source.indices.data() + first, n);
                first += n;
                const std::vector<std::uint32_t>& triangles = triangulate(face, attrib, shape_name);
                if (triangles.empty()) continue;
                int material = f < source.material_ids.size() ? source.material_ids[f] : -1;
                if (material < 0 || material >= material_count) material = -1;
                auto [it, inserted] = builder_of.try_emplace(material, builders.size());
                if (inserted) {
                    builders.emplace_back();
                    builders.back().mesh.material = material;
                }
                MeshBuilder& builder = builders[it->second];
                for (const std::uint32_t corner : triangles)
                    builder.mesh.indices.push_back(vertex_for(builder, face[corner], attrib, shape_name));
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

    // The face's triangles as indices into `face` (polygon_triangulation.h); a triangle as it is.
    const std::vector<std::uint32_t>& triangulate(std::span<const tinyobj::index_t> face,
                                                  const tinyobj::attrib_t& attrib, const std::string& shape_name) {
        triangles_.clear();
        if (face.size() == 3) {
            triangles_ = {0, 1, 2};
            return triangles_;
        }
        corners_.clear();
        for (const tinyobj::index_t& index : face) {
            if (index.vertex_index < 0 || std::size_t(index.vertex_index) >= attrib.vertices.size() / 3)
                fail("a face of " + shape_name + " has an index out of range");
            const float* p = &attrib.vertices[3 * std::size_t(index.vertex_index)];
            corners_.emplace_back(p[0], p[1], p[2]);
        }
        std::string why;
        if (!triangulate_polygon(corners_, triangles_, why)) {
            if (!triangulation_warned_)
                warn("faces with more than three corners that are not convex are drawn as fans: " + why);
            triangulation_warned_ = true;
            triangles_.clear();
            for (std::uint32_t i = 1; i + 1 < face.size(); ++i) triangles_.insert(triangles_.end(), {0, i, i + 1});
        } else if (triangles_.empty()) {
            ++faces_without_area_;
        }
        return triangles_;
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
        // Vertex colours, the common extension "v x y z r g b": tinyobjloader keeps them only
        // when every v line has them (then colors matches vertices), so they are all or nothing.
        // They become COLOR_0, taken as linear RGB with alpha 1 as glTF's COLOR_0 is.
        if (attrib.colors.size() == attrib.vertices.size())
            mesh.colors.emplace_back(attrib.colors[3 * v], attrib.colors[3 * v + 1], attrib.colors[3 * v + 2], 1.0f);
        return it->second;
    }

    std::string path_;
    std::string text_;
    ObjScan scan_;
    std::map<std::string, std::string> material_directory_;
    MtlStatements mtl_statements_;
    std::vector<glm::vec3> corners_;
    std::vector<std::uint32_t> triangles_;
    bool triangulation_warned_ = false;
    std::size_t faces_without_area_ = 0;
    tinyobj::attrib_t attrib_;
    std::vector<tinyobj::shape_t> shapes_;
    std::vector<tinyobj::material_t> materials_;
    Model model_;
};

}  // namespace

Model load_obj(const std::string& path, const std::vector<std::uint8_t>& bytes) {
    return ObjLoader(path, bytes).load();
}

}  // namespace rk::detail
