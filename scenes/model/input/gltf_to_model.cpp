// The parsed and checked glTF file as an rk::Model: base colour materials and their textures
// (glTF 2.0 §3.8, §3.9), triangle primitives (§3.7.2), and the node hierarchy walked from the
// scene's roots (§3.5), which places the instances, cameras (§3.10) and KHR_lights_punctual lights.
#include "scenes/model/input/gltf_document.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <set>
#include <variant>

namespace rk::detail {
namespace gltf {
namespace {

constexpr int mode_points = 0, mode_lines = 1, mode_line_loop = 2, mode_line_strip = 3, mode_triangles = 4,
              mode_triangle_strip = 5, mode_triangle_fan = 6;  // glTF 2.0 §5.24.4

const char* mode_name(int mode) {
    switch (mode) {
        case mode_points:
            return "POINTS";
        case mode_lines:
            return "LINES";
        case mode_line_loop:
            return "LINE_LOOP";
        case mode_line_strip:
            return "LINE_STRIP";
        case mode_triangles:
            return "TRIANGLES";
        case mode_triangle_strip:
            return "TRIANGLE_STRIP";
        case mode_triangle_fan:
            return "TRIANGLE_FAN";
        default:
            return "unknown";
    }
}

// The name of an object of the file, "" when it has none.
template <class T>
const std::string& name_of(const T& object) {
    return object.name;
}

class ModelBuilder {
public:
    ModelBuilder(const std::string& path, std::vector<std::uint8_t> bytes, bool binary)
        : bytes_(std::move(bytes)), binary_(binary), diagnostics_(path, model_.warnings) {
        model_.path = path;
    }

    Model load() {
        const StandIns stand_ins = stand_in_for_tinygltf(bytes_);
        doc_ = parse(bytes_, binary_, diagnostics_);
        bytes_ = {};
        restore_stand_ins(doc_, stand_ins, diagnostics_);
        decode_meshopt(doc_, diagnostics_);
        check_model(doc_, diagnostics_);
        quantized_ = std::find(doc_.extensionsUsed.begin(), doc_.extensionsUsed.end(), "KHR_mesh_quantization") !=
                     doc_.extensionsUsed.end();
        convert_materials();
        convert_meshes();
        check_node_hierarchy();
        instantiate_scene();
        if (!doc_.animations.empty()) {
            keep_nodes();
            convert_animations();
        }
        return std::move(model_);
    }

    [[noreturn]] void fail(const std::string& what) const { diagnostics_.fail(what); }
    void warn(const std::string& what) { diagnostics_.warn(what); }

    const tinygltf::Node& node(int n) const { return doc_.nodes[std::size_t(n)]; }
    const std::vector<int>& children(int n) const { return node(n).children; }

    std::string mesh_label(int m) const {
        const std::string name = name_of(doc_.meshes[std::size_t(m)]);
        return name.empty() ? "mesh " + std::to_string(m) : "mesh " + quoted_name(name);
    }
    std::string node_label(int n) const {
        const std::string name = name_of(node(n));
        return "node " + std::to_string(n) + (name.empty() ? "" : " (" + quoted_name(name) + ")");
    }

    // ---- materials and textures

    TextureImage::Wrap wrap_mode(int gl) {
        switch (gl) {
            case 33071:
                return TextureImage::Wrap::clamp_to_edge;
            case 33648:
                return TextureImage::Wrap::mirrored_repeat;
            default:
                return TextureImage::Wrap::repeat;
        }
    }

    // GL's filter enums (glTF 2.0 §3.8.4.2: 9728 NEAREST, 9729 LINEAR, 9984..9987 the mipmapped
    // ones); tinygltf's -1 (absent) leaves the renderer's choice.
    static Filter filter_mode(int gl, Filter fallback) {
        switch (gl) {
            case 9728:
                return Filter::nearest;
            case 9729:
                return Filter::linear;
            case 9984:
                return Filter::nearest_mipmap_nearest;
            case 9985:
                return Filter::linear_mipmap_nearest;
            case 9986:
                return Filter::nearest_mipmap_linear;
            case 9987:
                return Filter::linear_mipmap_linear;
            default:
                return fallback;
        }
    }

    // The Model::textures index for glTF texture `t` decoded as sRGB colour or as linear data,
    // decoding its image on first use; -1 with a warning when the image cannot be had.
    int texture_for(int t, const std::string& user, bool srgb = true) {
        const std::pair<int, bool> key{t, srgb};
        if (auto it = texture_map_.find(key); it != texture_map_.end()) return it->second;
        int& slot = texture_map_[key];
        slot = -1;
        const tinygltf::Texture& texture = doc_.textures[std::size_t(t)];
        if (texture.source < 0) {
            warn("texture " + std::to_string(t) + " has no source image (glTF 2.0 §3.8.2); " + user +
                 " is drawn without it");
            return -1;
        }
        const int source = texture.source;
        const tinygltf::Image& image = doc_.images[std::size_t(source)];
        const std::string image_label = "image " + std::to_string(source);
        TextureImage result;
        std::string error;
        bool ok = image.as_is;  // parse() kept the encoded bytes, or warned why it could not
        if (!ok) error = "its bytes could not be read (see the warning before)";
        if (image.bufferView >= 0)
            result.source =
                diagnostics_.path() + " (" + image_label + ", bufferView " + std::to_string(image.bufferView) + ")";
        else if (starts_with(image.uri, "data:") || image.uri.empty())
            result.source = diagnostics_.path() + " (" + image_label + ", data: URI)";
        else
            result.source = directory_of(diagnostics_.path()) + image.uri;
        const std::vector<std::uint8_t>& encoded = image.image;
        if (ok) ok = decode_image(encoded, result, error);
        if (!ok) {
            warn(image_label + " cannot be used: " + error + "; " + user + " is drawn without it");
            return -1;
        }
        if (texture.sampler >= 0) {
            const tinygltf::Sampler& sampler = doc_.samplers[std::size_t(texture.sampler)];
            result.wrap_s = wrap_mode(sampler.wrapS);
            result.wrap_t = wrap_mode(sampler.wrapT);
            result.min_filter = filter_mode(sampler.minFilter, Filter::linear_mipmap_linear);
            result.mag_filter = filter_mode(sampler.magFilter, Filter::linear);
        }
        result.srgb = srgb;  // colour (base colour, emissive) or data (glTF 2.0 §3.9.2, §3.9.3)
        model_.textures.push_back(std::move(result));
        slot = int(model_.textures.size()) - 1;
        return slot;
    }

    // A textureInfo (glTF 2.0 §5.22): the texture, its texCoord set and KHR_texture_transform,
    //   uv' = T(offset)·R(rotation)·S(scale)·uv,  R = [cos r, sin r; −sin r, cos r]  (rows; glm is column-major)
    // whose own texCoord, when given, overrides the textureInfo's. Sets beyond TEXCOORD_1 are
    // not loaded: a warning, and TEXCOORD_0. (The rotation's sense is the one of the extension's
    // worked example; docs/model-rendering.md.)
    int texture_reference(int index, int texcoord, const tinygltf::ExtensionMap& extensions, const std::string& user,
                          const char* slot, bool srgb, TextureTransform& uv) {
        uv.texcoord = texcoord;
        if (const auto ext = extensions.find("KHR_texture_transform"); ext != extensions.end()) {
            const tinygltf::Value& t = ext->second;  // checked: an object of numbers
            const auto number = [&](const tinygltf::Value& v, int k, double fallback) {
                return v.IsArray() && v.ArrayLen() > std::size_t(k) ? v.Get(k).GetNumberAsDouble() : fallback;
            };
            const tinygltf::Value& offset = t.Get("offset");
            const tinygltf::Value& scale = t.Get("scale");
            const double r = t.Get("rotation").IsNumber() ? t.Get("rotation").GetNumberAsDouble() : 0.0;
            const float c = float(std::cos(r)), s = float(std::sin(r));
            const glm::mat3 translation(1, 0, 0, 0, 1, 0, float(number(offset, 0, 0.0)), float(number(offset, 1, 0.0)),
                                        1);
            const glm::mat3 rotation(c, -s, 0, s, c, 0, 0, 0, 1);
            const glm::mat3 scaling(float(number(scale, 0, 1.0)), 0, 0, 0, float(number(scale, 1, 1.0)), 0, 0, 0, 1);
            uv.matrix = translation * rotation * scaling;
            if (const tinygltf::Value& set = t.Get("texCoord"); set.IsNumber()) uv.texcoord = set.GetNumberAsInt();
        }
        if (uv.texcoord > 1) {
            warn(user + " samples its " + slot + " with TEXCOORD_" + std::to_string(uv.texcoord) +
                 "; only TEXCOORD_0 and TEXCOORD_1 are loaded, so it uses TEXCOORD_0");
            uv.texcoord = 0;
        }
        return texture_for(index, user, srgb);
    }

    void convert_materials() {
        const std::vector<tinygltf::Material>& materials = doc_.materials;
        for (std::size_t i = 0; i < materials.size(); ++i) {
            const tinygltf::Material& source = materials[i];
            Material material;
            const std::string name = name_of(source);
            material.name = name.empty() ? "material " + std::to_string(i) : name;
            const tinygltf::PbrMetallicRoughness& pbr = source.pbrMetallicRoughness;
            const std::vector<double>& factor = pbr.baseColorFactor;  // 4 elements: checked
            material.base_color_factor =
                glm::vec4(float(factor[0]), float(factor[1]), float(factor[2]), float(factor[3]));
            const std::string user = "material " + quoted_name(material.name);
            const auto reference = [&](const auto& info, const char* slot, bool srgb, TextureTransform& uv) {
                return info.index >= 0
                           ? texture_reference(info.index, info.texCoord, info.extensions, user, slot, srgb, uv)
                           : -1;
            };
            material.base_color_texture =
                reference(pbr.baseColorTexture, "baseColorTexture", true, material.base_color_uv);
            material.metallic_factor = float(pbr.metallicFactor);
            material.roughness_factor = float(pbr.roughnessFactor);
            material.metallic_roughness_texture = reference(pbr.metallicRoughnessTexture, "metallicRoughnessTexture",
                                                            false, material.metallic_roughness_uv);
            material.normal_texture = reference(source.normalTexture, "normalTexture", false, material.normal_uv);
            material.normal_scale = float(source.normalTexture.scale);
            material.occlusion_texture =
                reference(source.occlusionTexture, "occlusionTexture", false, material.occlusion_uv);
            material.occlusion_strength = float(source.occlusionTexture.strength);
            material.emissive_texture = reference(source.emissiveTexture, "emissiveTexture", true, material.emissive_uv);
            if (source.emissiveFactor.size() == 3)
                material.emissive_factor = glm::vec3(float(source.emissiveFactor[0]), float(source.emissiveFactor[1]),
                                                     float(source.emissiveFactor[2]));
            if (const auto ext = source.extensions.find("KHR_materials_emissive_strength");
                ext != source.extensions.end())
                if (const tinygltf::Value& e = ext->second.Get("emissiveStrength"); e.IsNumber())
                    material.emissive_strength = float(e.GetNumberAsDouble());
            material.unlit = source.extensions.count("KHR_materials_unlit") != 0;
            const std::string& alpha_mode = source.alphaMode;
            material.alpha_mode = alpha_mode == "MASK"    ? Material::AlphaMode::mask
                                  : alpha_mode == "BLEND" ? Material::AlphaMode::blend
                                                          : Material::AlphaMode::opaque;
            material.alpha_cutoff = float(source.alphaCutoff);
            material.double_sided = source.doubleSided;

            // KHR_materials_volume: light travelling a distance d through the medium keeps the
            // fraction attenuationColor of itself at d = attenuationDistance, so by Beer's law
            //   T(d) = exp(-sigma_t d)  with  sigma_t = -ln(attenuationColor) / attenuationDistance.
            if (const auto ext = source.extensions.find("KHR_materials_volume"); ext != source.extensions.end()) {
                const tinygltf::Value& volume = ext->second;  // an object, its members checked
                glm::vec3 color(1.0f);
                if (const tinygltf::Value& c = volume.Get("attenuationColor"); c.IsArray())
                    for (int k = 0; k < 3; ++k) color[k] = float(c.Get(k).GetNumberAsDouble());
                const tinygltf::Value& d = volume.Get("attenuationDistance");
                const double distance = d.IsNumber() ? d.GetNumberAsDouble() : std::numeric_limits<double>::infinity();
                glm::vec3 sigma(0.0f);
                for (int c = 0; c < 3; ++c) {
                    // A channel of 0 absorbs everything; the smallest normal float keeps sigma_t finite
                    // (about 87 / distance) so that exp(-sigma_t * 0) stays 1 rather than NaN.
                    const double channel = std::max(double(color[c]), double(std::numeric_limits<float>::min()));
                    sigma[c] = std::isinf(distance) ? 0.0f : float(-std::log(channel) / distance);
                }
                material.sigma_t = sigma;
            }
            model_.materials.push_back(std::move(material));
        }
    }

    // ---- 5c. meshes (glTF 2.0 §3.7.2)

    // Triangle lists from the vertex order of glTF 2.0 §3.7.2.1:
    //   triangles p_i = {v_3i, v_3i+1, v_3i+2}
    //   strips    p_i = {v_i, v_i+(1+i%2), v_i+(2-i%2)}   (keeps every triangle counter-clockwise)
    //   fans      p_i = {v_i+1, v_i+2, v_0}
    std::vector<std::uint32_t> assemble_triangles(int mode, const std::vector<std::uint32_t>& v,
                                                  const std::string& label) {
        std::vector<std::uint32_t> out;
        const std::size_t n = v.size();
        if (mode == mode_triangles) {
            if (n % 3 != 0)
                warn(label + ": " + std::to_string(n) +
                     " TRIANGLES vertices is not a multiple of 3 "
                     "(glTF 2.0 §3.7.2.1); the last " +
                     std::to_string(n % 3) + " are ignored");
            out.assign(v.begin(), v.begin() + std::ptrdiff_t(n - n % 3));
            return out;
        }
        if (n < 3) {
            warn(label + ": a " + mode_name(mode) + " needs at least 3 vertices, it has " + std::to_string(n) +
                 " (glTF 2.0 §3.7.2.1)");
            return out;
        }
        out.reserve((n - 2) * 3);
        for (std::size_t i = 0; i + 2 < n; ++i) {
            if (mode == mode_triangle_strip) {
                out.insert(out.end(), {v[i], v[i + 1 + i % 2], v[i + 2 - i % 2]});
            } else {
                out.insert(out.end(), {v[i + 1], v[i + 2], v[0]});
            }
        }
        return out;
    }

    // Points and segments from the vertex order of glTF 2.0 §3.7.2.1:
    //   points     p_i = {v_i}
    //   lines      p_i = {v_2i, v_2i+1}
    //   line strip p_i = {v_i, v_i+1}
    //   line loop  p_i = {v_i, v_i+1}, and {v_n-1, v_0}
    std::vector<std::uint32_t> assemble_lines(int mode, const std::vector<std::uint32_t>& v, const std::string& label) {
        const std::size_t n = v.size();
        if (mode == mode_points) return v;
        if (mode == mode_lines) {
            if (n % 2 != 0)
                warn(label + ": " + std::to_string(n) +
                     " LINES vertices is not a multiple of 2 (glTF 2.0 §3.7.2.1); the last is ignored");
            return std::vector<std::uint32_t>(v.begin(), v.begin() + std::ptrdiff_t(n - n % 2));
        }
        std::vector<std::uint32_t> out;
        if (n < 2) {
            warn(label + ": a " + std::string(mode_name(mode)) + " needs at least 2 vertices, it has " +
                 std::to_string(n) + " (glTF 2.0 §3.7.2.1)");
            return out;
        }
        for (std::size_t i = 0; i + 1 < n; ++i) out.insert(out.end(), {v[i], v[i + 1]});
        if (mode == mode_line_loop) out.insert(out.end(), {v[n - 1], v[0]});
        return out;
    }

    void convert_meshes() {
        const std::vector<tinygltf::Mesh>& meshes = doc_.meshes;
        mesh_map_.resize(meshes.size());
        line_mesh_map_.resize(meshes.size());
        for (std::size_t m = 0; m < meshes.size(); ++m) {
            const tinygltf::Mesh& source = meshes[m];
            for (std::size_t p = 0; p < source.primitives.size(); ++p) {
                const std::string label = mesh_label(int(m)) + " primitive " + std::to_string(p);
                auto converted = convert_primitive(source, int(m), p, label);
                if (Mesh* mesh = std::get_if<Mesh>(&converted)) {
                    mesh_map_[m].push_back(int(model_.meshes.size()));
                    model_.meshes.push_back(std::move(*mesh));
                } else if (LineMesh* lines = std::get_if<LineMesh>(&converted)) {
                    line_mesh_map_[m].push_back(int(model_.line_meshes.size()));
                    model_.line_meshes.push_back(std::move(*lines));
                }
            }
        }
    }

    // A triangle primitive as a Mesh, a point or line primitive as a LineMesh, or nothing (with a
    // warning) for one that draws nothing.
    std::variant<std::monostate, Mesh, LineMesh> convert_primitive(const tinygltf::Mesh& source, int m,
                                                                   std::size_t p, const std::string& label) {
        const std::vector<tinygltf::Primitive>& primitives = source.primitives;
        const tinygltf::Primitive& primitive = primitives[p];
        int mode = primitive.mode;  // tinygltf's default is TRIANGLES, as glTF's
        const auto attribute = [&](const char* semantic) {
            const auto it = primitive.attributes.find(semantic);
            return it != primitive.attributes.end() ? it->second : -1;
        };
        const int position = attribute("POSITION");
        if (position < 0) {
            warn(label + " has no POSITION attribute and is skipped (glTF 2.0 §3.7.2.1)");
            return {};
        }
        if (!primitive.targets.empty()) warn(label + ": morph targets are ignored; the base shape is drawn");
        const std::string of = " of " + label;

        Mesh mesh;
        const std::string name = name_of(source).empty() ? "mesh " + std::to_string(m) : name_of(source);
        mesh.name = primitives.size() > 1 ? name + "#" + std::to_string(p) : name;
        mesh.material = primitive.material;

        // POSITION and NORMAL: VEC3 float; TEXCOORD_0: VEC2, COLOR_0: VEC3/VEC4, float or
        // normalized unsigned byte/short (glTF 2.0 §3.7.2.1).
        AccessorReader accessors(doc_, diagnostics_);
        // A Draco-compressed attribute's values come from the decoded stream, the others from
        // their accessors (KHR_draco_mesh_compression keeps the accessors' type and count).
        const std::optional<DecodedPrimitive> draco = decode_draco(doc_, primitive, label, diagnostics_);
        const auto values_of = [&](const AccessorView& view, const char* semantic) {
            if (draco)
                if (const auto it = draco->attributes.find(semantic); it != draco->attributes.end()) {
                    if (draco->vertex_count != view.count)
                        fail(label + ": the Draco stream has " + std::to_string(draco->vertex_count) +
                             " vertices, but " + view.label + " has count " + std::to_string(view.count));
                    return it->second;
                }
            return accessors.finite_floats(view);
        };
        const AccessorView position_view = accessors.view(position, "POSITION" + of);
        // KHR_mesh_quantization widens the component types: POSITION any 8/16-bit integer (normalized
        // or not), NORMAL and TANGENT normalized signed ones, texture coordinates signed ones too.
        constexpr int byte = TINYGLTF_COMPONENT_TYPE_BYTE, ubyte = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                      short_ = TINYGLTF_COMPONENT_TYPE_SHORT, ushort = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                      float_ = TINYGLTF_COMPONENT_TYPE_FLOAT;
        const auto expect_direction = [&](const AccessorView& view, int type) {
            if (quantized_)
                accessors.expect_format(view, {type}, {float_, byte, short_}, true);
            else
                accessors.expect_format(view, {type}, {float_}, false);
        };
        const auto expect_texcoord = [&](const AccessorView& view) {
            if (quantized_)
                accessors.expect_format(view, {TINYGLTF_TYPE_VEC2}, {float_, byte, ubyte, short_, ushort}, false);
            else
                accessors.expect_format(view, {TINYGLTF_TYPE_VEC2}, {float_, ubyte, ushort}, true);
        };
        if (quantized_)
            accessors.expect_format(position_view, {TINYGLTF_TYPE_VEC3}, {float_, byte, ubyte, short_, ushort}, false);
        else
            accessors.expect_format(position_view, {TINYGLTF_TYPE_VEC3}, {float_}, false);
        const std::vector<float> positions = values_of(position_view, "POSITION");
        const std::size_t vertex_count = position_view.count;
        mesh.positions.resize(vertex_count);
        std::memcpy(mesh.positions.data(), positions.data(), positions.size() * sizeof(float));

        const auto same_count = [&](const AccessorView& view) {
            if (view.count != vertex_count)
                fail(view.label + " has " + std::to_string(view.count) + " elements but POSITION has " +
                     std::to_string(vertex_count) +
                     " (all attributes of a primitive must have the same "
                     "count, glTF 2.0 §3.7.2.1)");
        };
        if (const int normal = attribute("NORMAL"); normal >= 0) {
            const AccessorView view = accessors.view(normal, "NORMAL" + of);
            expect_direction(view, TINYGLTF_TYPE_VEC3);
            same_count(view);
            const std::vector<float> values = values_of(view, "NORMAL");
            mesh.normals.resize(vertex_count);
            std::memcpy(mesh.normals.data(), values.data(), values.size() * sizeof(float));
        }
        if (const int texcoord = attribute("TEXCOORD_0"); texcoord >= 0) {
            const AccessorView view = accessors.view(texcoord, "TEXCOORD_0" + of);
            expect_texcoord(view);
            same_count(view);
            const std::vector<float> values = values_of(view, "TEXCOORD_0");
            mesh.texcoords.resize(vertex_count);
            std::memcpy(mesh.texcoords.data(), values.data(), values.size() * sizeof(float));
        }
        if (const int texcoord = attribute("TEXCOORD_1"); texcoord >= 0) {
            const AccessorView view = accessors.view(texcoord, "TEXCOORD_1" + of);
            expect_texcoord(view);
            same_count(view);
            const std::vector<float> values = values_of(view, "TEXCOORD_1");
            mesh.texcoords1.resize(vertex_count);
            std::memcpy(mesh.texcoords1.data(), values.data(), values.size() * sizeof(float));
        }
        if (const int tangent = attribute("TANGENT"); tangent >= 0) {
            const AccessorView view = accessors.view(tangent, "TANGENT" + of);
            expect_direction(view, TINYGLTF_TYPE_VEC4);
            same_count(view);
            const std::vector<float> values = values_of(view, "TANGENT");
            mesh.tangents.resize(vertex_count);
            std::memcpy(mesh.tangents.data(), values.data(), values.size() * sizeof(float));
        }
        if (const int color = attribute("COLOR_0"); color >= 0) {
            const AccessorView view = accessors.view(color, "COLOR_0" + of);
            accessors.expect_format(view, {TINYGLTF_TYPE_VEC3, TINYGLTF_TYPE_VEC4},
                                    {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                                     TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT},
                                    true);
            same_count(view);
            const std::vector<float> values = values_of(view, "COLOR_0");
            mesh.colors.resize(vertex_count);
            const std::size_t n = std::size_t(view.components);
            for (std::size_t i = 0; i < vertex_count; ++i)
                mesh.colors[i] = glm::vec4(values[i * n], values[i * n + 1], values[i * n + 2],
                                           n == 4 ? values[i * n + 3] : 1.0f);  // VEC3: alpha 1
        }

        std::vector<std::uint32_t> vertices;
        if (draco) {
            vertices = draco->indices;  // a triangle list whatever the mode (the extension's spec)
            mode = mode_triangles;
        } else if (primitive.indices >= 0) {
            vertices = accessors.indices(primitive.indices, "indices" + of, vertex_count);
        } else {
            vertices.resize(vertex_count);
            for (std::size_t i = 0; i < vertex_count; ++i) vertices[i] = std::uint32_t(i);
        }
        if (mode <= mode_line_strip) {
            LineMesh lines{mesh.name,           mode == mode_points, std::move(mesh.positions),
                           std::move(mesh.colors), assemble_lines(mode, vertices, label), mesh.material};
            if (lines.indices.empty()) {
                warn(label + " has no " + (lines.points ? "points" : "line segments") + " and is skipped");
                return {};
            }
            return lines;
        }
        mesh.indices = assemble_triangles(mode, vertices, label);
        if (mesh.indices.empty()) {
            warn(label + " has no triangles and is skipped");
            return {};
        }
        return mesh;
    }

    // ---- the node hierarchy (glTF 2.0 §3.5)

    // glTF 2.0 §3.5.2: the hierarchy must be disjoint strict trees — no node with two parents,
    // no cycles. Checked with parent links and an iterative walk, so a hostile file can neither
    // hang the loader nor overflow its stack.
    void check_node_hierarchy() {
        const std::size_t count = doc_.nodes.size();
        parent_.assign(count, -1);
        for (std::size_t n = 0; n < count; ++n)
            for (int child : children(int(n))) {
                if (std::size_t(child) == n)
                    fail(node_label(int(n)) +
                         " is its own ancestor: it lists itself as a child "
                         "(the node hierarchy must not contain cycles, glTF 2.0 §3.5.2)");
                if (parent_[std::size_t(child)] >= 0)
                    fail(node_label(child) + " is a child of both node " + std::to_string(parent_[std::size_t(child)]) +
                         " and node " + std::to_string(n) +
                         " (each node must have at most one parent, glTF 2.0 §3.5.2)");
                parent_[std::size_t(child)] = int(n);
            }
        enum : std::uint8_t { unvisited, on_walk, done };
        std::vector<std::uint8_t> state(count, unvisited);
        std::vector<int> walk;
        for (std::size_t start = 0; start < count; ++start) {
            walk.clear();
            int n = int(start);
            while (n >= 0 && state[std::size_t(n)] == unvisited) {
                state[std::size_t(n)] = on_walk;
                walk.push_back(n);
                n = parent_[std::size_t(n)];
            }
            if (n >= 0 && state[std::size_t(n)] == on_walk) {
                // `n` was reached again through its own parents: report the loop n -> ... -> n.
                std::string chain = std::to_string(n);
                for (int a = parent_[std::size_t(n)];; a = parent_[std::size_t(a)]) {
                    chain += " -> " + std::to_string(a);
                    if (a == n || chain.size() > 200) break;
                }
                fail(node_label(n) + " is its own ancestor (parent chain " + chain +
                     "; the node hierarchy must not contain cycles, glTF 2.0 §3.5.2)");
            }
            for (int w : walk) state[std::size_t(w)] = done;
        }
    }

    // The local matrix of a node: `matrix`, or T * R * S (glTF 2.0 §3.5.3).
    glm::dmat4 local_transform(int n) {
        const tinygltf::Node& source = node(n);
        const std::vector<double>&matrix = source.matrix, &translation = source.translation,
              &rotation = source.rotation, &scale = source.scale;  // sizes checked
        if (matrix.size() == 16) {
            if (!translation.empty() || !rotation.empty() || !scale.empty())
                warn(node_label(n) + " has both matrix and TRS properties; the matrix is used");
            const glm::dmat4 m = glm::make_mat4(matrix.data());  // column-major, as glTF
            if (m[0][3] != 0.0 || m[1][3] != 0.0 || m[2][3] != 0.0 || m[3][3] != 1.0)
                fail(node_label(n) +
                     " has a matrix whose last row is not (0, 0, 0, 1); node matrices "
                     "must be decomposable to TRS (glTF 2.0 §3.5.3)");
            return m;
        }
        glm::dmat4 t(1.0), r(1.0), s(1.0);
        if (translation.size() == 3)
            t = glm::translate(glm::dmat4(1.0), glm::dvec3(translation[0], translation[1], translation[2]));
        if (rotation.size() == 4) {
            // glTF stores XYZW with W the scalar; glm::dquat takes (w, x, y, z).
            glm::dquat q(rotation[3], rotation[0], rotation[1], rotation[2]);
            const double length = glm::length(q);
            if (!(length > 1e-12))
                fail(node_label(n) +
                     " has a zero rotation quaternion (it must be a unit quaternion, "
                     "glTF 2.0 §3.5.3)");
            if (std::fabs(length - 1.0) > 1e-3)
                warn(node_label(n) + " rotation quaternion has length " + number_text(length) +
                     "; it is normalized (glTF 2.0 §3.5.3 requires unit quaternions)");
            r = glm::mat4_cast(q / length);
        }
        if (scale.size() == 3) s = glm::scale(glm::dmat4(1.0), glm::dvec3(scale[0], scale[1], scale[2]));
        return t * r * s;
    }

    int choose_scene() {
        if (doc_.scenes.empty()) return -1;
        return std::max(doc_.defaultScene, 0);  // §3.5.1: `scene` may be undefined
    }

    void instantiate_scene() {
        std::vector<int> roots;
        const int scene = choose_scene();
        if (scene >= 0) {
            std::set<int> seen;
            for (int root : doc_.scenes[std::size_t(scene)].nodes) {
                if (parent_[std::size_t(root)] >= 0)
                    fail("scene " + std::to_string(scene) + " lists " + node_label(root) +
                         " as a root, but it is a child of node " + std::to_string(parent_[std::size_t(root)]) +
                         " (scene nodes must be root nodes, glTF 2.0 §3.5.1)");
                if (!seen.insert(root).second)
                    fail("scene " + std::to_string(scene) + " lists " + node_label(root) + " twice");
                roots.push_back(root);
            }
        } else if (!doc_.nodes.empty()) {
            warn("the file has no scenes; drawing every root node");
            for (std::size_t n = 0; n < doc_.nodes.size(); ++n)
                if (parent_[n] < 0) roots.push_back(int(n));
        } else {
            if (!model_.meshes.empty()) warn("the file has no nodes; drawing every mesh untransformed");
            for (std::size_t m = 0; m < model_.meshes.size(); ++m)
                model_.instances.push_back({int(m), glm::mat4(1.0f)});
            return;
        }

        model_.roots = roots;
        // Depth-first with an explicit stack: world = parent world * local (glTF 2.0 §3.5.3).
        struct Pending {
            int node;
            glm::dmat4 parent_world;
        };
        std::vector<Pending> stack;
        for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.push_back({*it, glm::dmat4(1.0)});
        while (!stack.empty()) {
            const Pending item = stack.back();
            stack.pop_back();
            const glm::dmat4 world = item.parent_world * local_transform(item.node);
            const glm::mat4 world_f(world);
            for (int c = 0; c < 4; ++c)
                for (int r = 0; r < 4; ++r)
                    if (!std::isfinite(world_f[c][r]))
                        fail(node_label(item.node) + " has a world transform that is not finite");
            visit_node(item.node, world_f);
            const std::vector<int>& below = children(item.node);
            for (auto it = below.rbegin(); it != below.rend(); ++it) stack.push_back({*it, world});
        }
    }

    void visit_node(int n, const glm::mat4& world) {
        const tinygltf::Node& node_json = node(n);
        if (node_json.mesh >= 0) {
            if (node_json.skin >= 0) warn(node_label(n) + ": skinning is ignored; the mesh is drawn in its bind pose");
            for (int mesh : mesh_map_[std::size_t(node_json.mesh)]) model_.instances.push_back({mesh, world});
            for (int mesh : line_mesh_map_[std::size_t(node_json.mesh)])
                model_.line_instances.push_back({mesh, world});
        }
        if (node_json.camera >= 0) add_camera(n, world);
        if (const auto ext = node_json.extensions.find("KHR_lights_punctual"); ext != node_json.extensions.end())
            add_light(ext->second.Get("light").Get<int>(), n, world);
    }

    // ---- animation (glTF 2.0 §3.11): the hierarchy kept for posing, the channels as sampled curves

    void keep_nodes() {
        model_.nodes.resize(doc_.nodes.size());
        for (std::size_t n = 0; n < doc_.nodes.size(); ++n) {
            const tinygltf::Node& source = doc_.nodes[n];
            ModelNode& out = model_.nodes[n];
            out.name = source.name;
            out.children = source.children;
            if (source.mesh >= 0) {
                out.meshes = mesh_map_[std::size_t(source.mesh)];
                out.line_meshes = line_mesh_map_[std::size_t(source.mesh)];
            }
            out.has_matrix = source.matrix.size() == 16;
            if (out.has_matrix) out.matrix = glm::mat4(glm::make_mat4(source.matrix.data()));  // checked by the walk
            if (source.translation.size() == 3)
                out.translation = glm::vec3(source.translation[0], source.translation[1], source.translation[2]);
            if (source.rotation.size() == 4)
                out.rotation = glm::normalize(
                    glm::quat(float(source.rotation[3]), float(source.rotation[0]), float(source.rotation[1]),
                              float(source.rotation[2])));  // checked non-zero by local_transform
            if (source.scale.size() == 3) out.scale = glm::vec3(source.scale[0], source.scale[1], source.scale[2]);
        }
    }

    void convert_animations() {
        AccessorReader accessors(doc_, diagnostics_);
        for (std::size_t a = 0; a < doc_.animations.size(); ++a) {
            const tinygltf::Animation& source = doc_.animations[a];
            Animation animation;
            animation.name = source.name.empty() ? "animation " + std::to_string(a) : source.name;
            const std::string where = "animation " + std::to_string(a) +
                                      (source.name.empty() ? "" : " (" + quoted_name(source.name) + ")");
            for (std::size_t c = 0; c < source.channels.size(); ++c) {
                const tinygltf::AnimationChannel& channel = source.channels[c];
                const std::string at = where + " channel " + std::to_string(c);
                if (channel.target_node < 0) continue;  // §3.11: a target without node is ignored
                if (std::size_t(channel.target_node) >= doc_.nodes.size())
                    fail(at + " targets node " + std::to_string(channel.target_node) + ", which does not exist");
                if (channel.sampler < 0 || std::size_t(channel.sampler) >= source.samplers.size())
                    fail(at + " uses sampler " + std::to_string(channel.sampler) + ", which does not exist");
                AnimationChannel out;
                out.node = channel.target_node;
                const std::string& path = channel.target_path;
                if (path == "weights") {
                    warn(at + ": morph target weights are not animated");
                    continue;
                }
                if (path != "translation" && path != "rotation" && path != "scale")
                    fail(at + " has target.path '" + one_line(path, 40) +
                         "'; it must be translation, rotation, scale or weights (glTF 2.0 §5.4)");
                out.path = path == "translation" ? AnimationChannel::Path::translation
                           : path == "rotation"  ? AnimationChannel::Path::rotation
                                                 : AnimationChannel::Path::scale;
                if (model_.nodes[std::size_t(out.node)].has_matrix)
                    fail(at + " animates " + node_label(out.node) +
                         ", which has a matrix (animated nodes must use TRS, glTF 2.0 §3.11)");
                const tinygltf::AnimationSampler& sampler = source.samplers[std::size_t(channel.sampler)];
                const std::string& interpolation = sampler.interpolation;
                out.interpolation = interpolation == "STEP"          ? AnimationChannel::Interpolation::step
                                    : interpolation == "CUBICSPLINE" ? AnimationChannel::Interpolation::cubic_spline
                                    : interpolation == "LINEAR" || interpolation.empty()
                                        ? AnimationChannel::Interpolation::linear
                                        : (fail(at + " has interpolation '" + one_line(interpolation, 40) +
                                                "'; it must be LINEAR, STEP or CUBICSPLINE (glTF 2.0 §5.6)"),
                                           AnimationChannel::Interpolation::linear);
                for (int index : {sampler.input, sampler.output})
                    if (index < 0 || std::size_t(index) >= doc_.accessors.size())
                        fail(at + ": its sampler refers to accessor " + std::to_string(index) +
                             ", which does not exist");
                const AccessorView input = accessors.view(sampler.input, "input of " + at);
                accessors.expect_format(input, {TINYGLTF_TYPE_SCALAR}, {TINYGLTF_COMPONENT_TYPE_FLOAT}, false);
                out.times = accessors.finite_floats(input);
                for (std::size_t k = 0; k < out.times.size(); ++k)
                    if (out.times[k] < 0.0f || (k > 0 && !(out.times[k] > out.times[k - 1])))
                        fail(input.label + " element " + std::to_string(k) + " is " + number_text(out.times[k]) +
                             "; keyframe times must be non-negative and strictly increasing (glTF 2.0 §3.11)");
                const AccessorView output = accessors.view(sampler.output, "output of " + at);
                const bool rotation = out.path == AnimationChannel::Path::rotation;
                accessors.expect_format(output, {rotation ? TINYGLTF_TYPE_VEC4 : TINYGLTF_TYPE_VEC3},
                                        rotation ? std::initializer_list<int>{TINYGLTF_COMPONENT_TYPE_FLOAT,
                                                                              TINYGLTF_COMPONENT_TYPE_BYTE,
                                                                              TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                                                                              TINYGLTF_COMPONENT_TYPE_SHORT,
                                                                              TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT}
                                                 : std::initializer_list<int>{TINYGLTF_COMPONENT_TYPE_FLOAT},
                                        true);
                const std::size_t per_key =
                    out.interpolation == AnimationChannel::Interpolation::cubic_spline ? 3 : 1;
                if (output.count != out.times.size() * per_key)
                    fail(output.label + " has " + std::to_string(output.count) + " elements; " +
                         std::to_string(out.times.size()) + " keyframes of " + interpolation + " need " +
                         std::to_string(out.times.size() * per_key) + " (glTF 2.0 §3.11)");
                out.values = accessors.finite_floats(output);
                animation.duration = std::max(animation.duration, out.times.back());
                animation.channels.push_back(std::move(out));
            }
            model_.animations.push_back(std::move(animation));
        }
    }

    void add_camera(int n, const glm::mat4& world) {
        const int index = node(n).camera;
        const tinygltf::Camera& source = doc_.cameras[std::size_t(index)];
        ModelCamera camera;
        const std::string camera_name = name_of(source), node_name = name_of(node(n));
        camera.name = !camera_name.empty() ? camera_name
                      : !node_name.empty() ? node_name
                                           : "camera " + std::to_string(index);
        camera.world = world;
        camera.perspective = source.type == "perspective";
        if (camera.perspective) {
            const tinygltf::PerspectiveCamera& p = source.perspective;
            camera.yfov_radians = float(p.yfov);
            camera.aspect = float(p.aspectRatio);  // 0 when absent
            camera.znear = float(p.znear);
            camera.zfar = float(p.zfar);  // 0 when absent = infinite (§3.10.3)
        } else {
            const tinygltf::OrthographicCamera& o = source.orthographic;
            camera.xmag = float(o.xmag);
            camera.ymag = float(o.ymag);
            camera.znear = float(o.znear);
            camera.zfar = float(o.zfar);
        }
        model_.cameras.push_back(std::move(camera));
    }

    void add_light(int l, int n, const glm::mat4& world) {
        const tinygltf::Light& source = doc_.lights[std::size_t(l)];
        ModelLight light;
        const std::string node_name = name_of(node(n));
        light.name = !source.name.empty() ? source.name : node_name.empty() ? "light " + std::to_string(l) : node_name;
        const std::string& type = source.type;
        light.type = type == "directional" ? ModelLight::Type::directional
                     : type == "spot"      ? ModelLight::Type::spot
                                           : ModelLight::Type::point;
        if (source.color.size() == 3)
            for (int c = 0; c < 3; ++c) light.color[c] = float(source.color[std::size_t(c)]);
        light.intensity = float(source.intensity);
        light.range = float(source.range);
        if (light.type == ModelLight::Type::spot) {
            light.inner_cone = float(source.spot.innerConeAngle);
            light.outer_cone = float(source.spot.outerConeAngle);
        }
        // The light sits at the node's origin and shines along its local -Z.
        light.position = glm::vec3(world[3]);
        const glm::vec3 direction = glm::mat3(world) * glm::vec3(0.0f, 0.0f, -1.0f);
        if (!(glm::length(direction) > 0.0f))
            fail(node_label(n) + " places a light with a degenerate (zero-scale) transform");
        light.direction = glm::normalize(direction);
        model_.lights.push_back(std::move(light));
    }

    std::vector<std::uint8_t> bytes_;
    bool binary_;
    Model model_;
    Diagnostics diagnostics_;
    tinygltf::Model doc_;
    std::vector<std::vector<int>> mesh_map_;  // glTF mesh → indices into model_.meshes
    bool quantized_ = false;  // the file uses KHR_mesh_quantization
    std::vector<std::vector<int>> line_mesh_map_;  // glTF mesh → indices into model_.line_meshes
    std::map<std::pair<int, bool>, int> texture_map_;  // (glTF texture, sRGB) → index into model_.textures
    std::vector<int> parent_;
};

}  // namespace
}  // namespace gltf

Model load_gltf(const std::string& path, std::vector<std::uint8_t> bytes, bool binary) {
    return gltf::ModelBuilder(path, std::move(bytes), binary).load();
}

}  // namespace rk::detail
