// The parsed file checked against the parts of glTF 2.0 rasterkit reads (§5), next to the parse:
// tinygltf checks the JSON types of what it requires and the GLB's chunks, but not that an index
// points into the array it names (§3.3), nor most ranges. After this check the conversion reads
// the tinygltf::Model without further tests. What tinygltf does with a member of the wrong JSON
// type that glTF marks optional is to ignore it (the default applies); docs/command-line.md says so.
#include "scenes/model/input/gltf_document.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <numbers>
#include <set>

namespace rk::detail::gltf {

std::string number_text(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.9g", v);
    return text;
}

// Appended to a string that starts with the quote rather than `"'" + one_line(...)`: GCC 12 reports
// a false -Wrestrict on `const char* + std::string&&`.
std::string quoted_name(const std::string& name) {
    std::string quoted = "'";
    quoted += one_line(name, 80);
    quoted += '\'';
    return quoted;
}

bool starts_with(std::string_view s, std::string_view prefix) { return s.substr(0, prefix.size()) == prefix; }

const char* type_name(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR:
            return "SCALAR";
        case TINYGLTF_TYPE_VEC2:
            return "VEC2";
        case TINYGLTF_TYPE_VEC3:
            return "VEC3";
        case TINYGLTF_TYPE_VEC4:
            return "VEC4";
        case TINYGLTF_TYPE_MAT2:
            return "MAT2";
        case TINYGLTF_TYPE_MAT3:
            return "MAT3";
        case TINYGLTF_TYPE_MAT4:
            return "MAT4";
        default:
            return "unknown";
    }
}

const char* component_type_name(int type) {
    switch (type) {
        case TINYGLTF_COMPONENT_TYPE_BYTE:
            return "BYTE";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return "UNSIGNED_BYTE";
        case TINYGLTF_COMPONENT_TYPE_SHORT:
            return "SHORT";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
            return "UNSIGNED_SHORT";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
            return "UNSIGNED_INT";
        case TINYGLTF_COMPONENT_TYPE_FLOAT:
            return "FLOAT";
        default:
            return "unknown";
    }
}

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

class ModelChecker {
public:
    ModelChecker(const tinygltf::Model& model, Diagnostics& diagnostics) : m_(model), diagnostics_(diagnostics) {}

    void check() {
        check_asset_and_extensions();
        check_buffers();
        check_accessors();
        check_images_textures_samplers();
        check_materials();
        check_meshes();
        check_nodes();
        check_scenes();
        check_cameras();
        check_lights();
    }

private:
    [[noreturn]] void fail(const std::string& what) const { diagnostics_.fail(what); }
    void warn(const std::string& what) { diagnostics_.warn(what); }

    static std::string at(const char* array, std::size_t i) {
        return std::string(array) + "[" + std::to_string(i) + "]";
    }

    // An index into another array (glTF 2.0 §3.3); -1 is tinygltf's "absent".
    void index(int value, const std::string& where, std::size_t count, const char* target, bool required = false) {
        if (value == -1 && !required) return;
        if (value < 0 || std::size_t(value) >= count)
            fail(where + " refers to " + target + " " + std::to_string(value) + ", but the file has " +
                 std::to_string(count) + " (glTF 2.0 §3.3)");
    }
    void in_range(double value, const std::string& where, double min, double max, bool min_open = false,
                  bool max_open = false) {
        const bool ok =
            std::isfinite(value) && (min_open ? value > min : value >= min) && (max_open ? value < max : value <= max);
        if (!ok)
            fail(where + " must be in " + (min_open ? "(" : "[") + number_text(min) + ", " + number_text(max) +
                 (max_open ? ")" : "]") + ", not " + number_text(value));
    }
    void numbers(const std::vector<double>& values, const std::string& where, std::initializer_list<std::size_t> sizes,
                 double min = -inf, double max = inf) {
        bool size_ok = false;
        for (std::size_t s : sizes) size_ok = size_ok || values.size() == s;
        if (!size_ok)
            fail(where + " must have " + std::to_string(*(sizes.end() - 1)) + " elements, not " +
                 std::to_string(values.size()));
        for (std::size_t i = 0; i < values.size(); ++i) {
            if (!std::isfinite(values[i])) fail(where + "[" + std::to_string(i) + "] is not a finite number");
            in_range(values[i], where + "[" + std::to_string(i) + "]", min, max);
        }
    }

    // What a well-known extension that rasterkit lacks is, for the messages: " (Draco-compressed meshes)".
    static std::string what_it_is(const std::string& extension) {
        static const std::map<std::string, std::string> known = {
            {"KHR_draco_mesh_compression", "Draco-compressed meshes"},
            {"EXT_meshopt_compression", "meshoptimizer-compressed buffers"},
            {"KHR_mesh_quantization", "quantized vertex attributes"},
            {"KHR_texture_basisu", "Basis Universal (KTX2) textures"},
            {"EXT_texture_webp", "WebP textures"},
            {"KHR_materials_pbrSpecularGlossiness", "the specular-glossiness material"},
        };
        const auto it = known.find(extension);
        return it == known.end() ? std::string() : " (" + it->second + ")";
    }

    void check_asset_and_extensions() {
        // glTF 2.0 §3.2: the asset version decides whether we can read the file at all.
        const std::string& version = m_.asset.version;
        if (starts_with(version, "1.") || version == "1")
            fail("glTF 1.0 is not supported (glTF 2.0 needed): asset.version is '" + one_line(version, 20) + "'");
        if (!starts_with(version, "2.") || version.size() < 3)
            fail("asset.version is '" + one_line(version, 20) + "'; rasterkit reads glTF 2.x (glTF 2.0 §3.2)");
        if (!m_.asset.minVersion.empty() && m_.asset.minVersion != "2.0")
            fail("asset.minVersion is '" + one_line(m_.asset.minVersion, 20) +
                 "'; rasterkit reads glTF 2.0 (glTF 2.0 §3.2)");
        // glTF 2.0 §3.12: an asset that requires an extension must not be loaded without it.
        static const std::set<std::string> supported = {
            "KHR_lights_punctual",          "KHR_materials_volume",    "KHR_materials_emissive_strength",
            "KHR_materials_unlit",          "KHR_texture_transform",   "KHR_draco_mesh_compression",
            "EXT_meshopt_compression",      "KHR_mesh_quantization"};
        std::string list;
        for (const std::string& s : supported) list += (list.empty() ? "" : ", ") + s;
        for (const std::string& name : m_.extensionsRequired)
            if (!supported.count(name))
                fail("requires the extension " + one_line(name, 80) + what_it_is(name) +
                     ", which rasterkit does not support (supported: " + list + ")");
        for (const std::string& name : m_.extensionsUsed)
            if (!supported.count(name))
                warn("the extension " + one_line(name, 80) + " is not supported; what it adds is ignored");
    }

    void check_buffers() {
        for (std::size_t i = 0; i < m_.bufferViews.size(); ++i) {
            const tinygltf::BufferView& view = m_.bufferViews[i];
            const std::string where = at("bufferViews", i);
            index(view.buffer, where + ".buffer", m_.buffers.size(), "buffer", true);
            if (view.byteStride != 0 && (view.byteStride < 4 || view.byteStride > 252 || view.byteStride % 4))
                fail(where + ".byteStride must be a multiple of 4 in [4, 252], not " + std::to_string(view.byteStride) +
                     " (glTF 2.0 §5.11)");
            const std::size_t length = m_.buffers[std::size_t(view.buffer)].data.size();
            if (view.byteLength == 0) fail(where + ".byteLength must be at least 1 (glTF 2.0 §5.11)");
            if (view.byteOffset > length || view.byteLength > length - view.byteOffset)
                fail(where + " (bytes " + std::to_string(view.byteOffset) + " to " +
                     std::to_string(view.byteOffset + view.byteLength) + ") extends past the end of buffer " +
                     std::to_string(view.buffer) + " (" + std::to_string(length) + " bytes, glTF 2.0 §3.6.1.1)");
        }
    }

    void check_accessors() {
        static const std::set<int> types = {TINYGLTF_TYPE_SCALAR, TINYGLTF_TYPE_VEC2, TINYGLTF_TYPE_VEC3,
                                            TINYGLTF_TYPE_VEC4,   TINYGLTF_TYPE_MAT2, TINYGLTF_TYPE_MAT3,
                                            TINYGLTF_TYPE_MAT4};
        static const std::set<int> components = {
            TINYGLTF_COMPONENT_TYPE_BYTE,         TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
            TINYGLTF_COMPONENT_TYPE_SHORT,        TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
            TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_COMPONENT_TYPE_FLOAT};
        static const std::set<int> index_components = {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                                                       TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                                                       TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT};
        for (std::size_t i = 0; i < m_.accessors.size(); ++i) {
            const tinygltf::Accessor& a = m_.accessors[i];
            const std::string where = at("accessors", i);
            index(a.bufferView, where + ".bufferView", m_.bufferViews.size(), "bufferView");
            if (!components.count(a.componentType))
                fail(where + ".componentType " + std::to_string(a.componentType) +
                     " is not one of glTF 2.0's (§3.6.2.2)");
            if (!types.count(a.type)) fail(where + ".type is not one of SCALAR, VEC2 .. MAT4 (glTF 2.0 §3.6.2.2)");
            if (a.count < 1 || a.count > std::size_t(std::numeric_limits<std::int32_t>::max()))
                fail(where + ".count must be in [1, 2147483647], not " + std::to_string(a.count));
            if (!a.sparse.isSparse) continue;
            const std::string sparse = where + ".sparse";
            if (a.sparse.count < 1) fail(sparse + ".count must be at least 1, not " + std::to_string(a.sparse.count));
            index(a.sparse.indices.bufferView, sparse + ".indices.bufferView", m_.bufferViews.size(), "bufferView",
                  true);
            index(a.sparse.values.bufferView, sparse + ".values.bufferView", m_.bufferViews.size(), "bufferView", true);
            if (a.sparse.indices.byteOffset < 0 || a.sparse.values.byteOffset < 0)
                fail(sparse + ": a byteOffset must not be negative");
            if (!index_components.count(a.sparse.indices.componentType))
                fail(sparse + ".indices.componentType must be UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT, not " +
                     std::to_string(a.sparse.indices.componentType) + " (glTF 2.0 §5.4)");
        }
    }

    void check_images_textures_samplers() {
        for (std::size_t i = 0; i < m_.images.size(); ++i)
            index(m_.images[i].bufferView, at("images", i) + ".bufferView", m_.bufferViews.size(), "bufferView");
        for (std::size_t i = 0; i < m_.samplers.size(); ++i)
            for (const int wrap : {m_.samplers[i].wrapS, m_.samplers[i].wrapT})
                if (wrap != TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE && wrap != TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT &&
                    wrap != TINYGLTF_TEXTURE_WRAP_REPEAT)
                    fail(at("samplers", i) + ": wrap mode " + std::to_string(wrap) +
                         " must be one of 33071, 33648, 10497 (glTF 2.0 §5.26)");
        for (std::size_t i = 0; i < m_.samplers.size(); ++i) {
            const int mag = m_.samplers[i].magFilter, min = m_.samplers[i].minFilter;
            if (mag != -1 && mag != 9728 && mag != 9729)
                fail(at("samplers", i) + ".magFilter " + std::to_string(mag) +
                     " must be 9728 or 9729 (glTF 2.0 §5.26)");
            if (min != -1 && (min < 9728 || (min > 9729 && min < 9984) || min > 9987))
                fail(at("samplers", i) + ".minFilter " + std::to_string(min) +
                     " must be one of 9728, 9729, 9984 .. 9987 (glTF 2.0 §5.26)");
        }
        for (std::size_t i = 0; i < m_.textures.size(); ++i) {
            index(m_.textures[i].source, at("textures", i) + ".source", m_.images.size(), "image");
            index(m_.textures[i].sampler, at("textures", i) + ".sampler", m_.samplers.size(), "sampler");
        }
    }

    void check_materials() {
        for (std::size_t i = 0; i < m_.materials.size(); ++i) {
            const tinygltf::Material& material = m_.materials[i];
            const std::string where = at("materials", i);
            const std::string pbr = where + ".pbrMetallicRoughness";
            numbers(material.pbrMetallicRoughness.baseColorFactor, pbr + ".baseColorFactor", {4}, 0.0, 1.0);
            const auto texture_info = [&](const auto& info, const std::string& info_where) {
                index(info.index, info_where + ".index", m_.textures.size(), "texture");
                if (info.index >= 0 && info.texCoord < 0) fail(info_where + ".texCoord must not be negative");
                const auto t = info.extensions.find("KHR_texture_transform");
                if (t == info.extensions.end()) return;
                const std::string t_where = info_where + ".extensions.KHR_texture_transform";
                if (!t->second.IsObject()) fail(t_where + " must be an object");
                for (const char* key : {"offset", "scale"})
                    if (const tinygltf::Value& v = t->second.Get(key); v.Type() != tinygltf::NULL_TYPE) {
                        std::vector<double> values;
                        for (std::size_t k = 0; v.IsArray() && k < v.ArrayLen(); ++k)
                            values.push_back(v.Get(int(k)).IsNumber() ? v.Get(int(k)).GetNumberAsDouble() : NAN);
                        numbers(values, t_where + "." + key, {2});
                    }
                if (const tinygltf::Value& r = t->second.Get("rotation"); r.Type() != tinygltf::NULL_TYPE)
                    in_range(r.IsNumber() ? r.GetNumberAsDouble() : NAN, t_where + ".rotation", -inf, inf);
                if (const tinygltf::Value& c = t->second.Get("texCoord"); c.Type() != tinygltf::NULL_TYPE)
                    in_range(c.IsNumber() ? c.GetNumberAsDouble() : NAN, t_where + ".texCoord", 0.0, 1 << 20);
            };
            texture_info(material.pbrMetallicRoughness.baseColorTexture, pbr + ".baseColorTexture");
            texture_info(material.pbrMetallicRoughness.metallicRoughnessTexture, pbr + ".metallicRoughnessTexture");
            texture_info(material.normalTexture, where + ".normalTexture");
            texture_info(material.occlusionTexture, where + ".occlusionTexture");
            texture_info(material.emissiveTexture, where + ".emissiveTexture");
            in_range(material.pbrMetallicRoughness.metallicFactor, pbr + ".metallicFactor", 0.0, 1.0);
            in_range(material.pbrMetallicRoughness.roughnessFactor, pbr + ".roughnessFactor", 0.0, 1.0);
            in_range(material.normalTexture.scale, where + ".normalTexture.scale", -inf, inf);
            in_range(material.occlusionTexture.strength, where + ".occlusionTexture.strength", 0.0, 1.0);
            numbers(material.emissiveFactor, where + ".emissiveFactor", {3}, 0.0, 1.0);
            if (const auto e = material.extensions.find("KHR_materials_emissive_strength");
                e != material.extensions.end()) {
                const std::string e_where = where + ".extensions.KHR_materials_emissive_strength";
                if (!e->second.IsObject()) fail(e_where + " must be an object");
                if (const tinygltf::Value& v = e->second.Get("emissiveStrength"); v.Type() != tinygltf::NULL_TYPE)
                    in_range(v.IsNumber() ? v.GetNumberAsDouble() : NAN, e_where + ".emissiveStrength", 0.0, inf);
            }
            if (material.alphaMode != "OPAQUE" && material.alphaMode != "MASK" && material.alphaMode != "BLEND")
                fail(where + ".alphaMode must be one of OPAQUE, MASK, BLEND, not '" + one_line(material.alphaMode, 40) +
                     "'");
            in_range(material.alphaCutoff, where + ".alphaCutoff", 0.0, inf);
            const auto volume = material.extensions.find("KHR_materials_volume");
            if (volume == material.extensions.end()) continue;
            const std::string v_where = where + ".extensions.KHR_materials_volume";
            if (!volume->second.IsObject()) fail(v_where + " must be an object");
            if (const tinygltf::Value& d = volume->second.Get("attenuationDistance"); d.IsNumber())
                in_range(d.GetNumberAsDouble(), v_where + ".attenuationDistance", 0.0, inf, true);
            if (const tinygltf::Value& c = volume->second.Get("attenuationColor"); c.Type() != tinygltf::NULL_TYPE) {
                std::vector<double> color;
                for (std::size_t k = 0; c.IsArray() && k < c.ArrayLen(); ++k)
                    color.push_back(c.Get(int(k)).IsNumber() ? c.Get(int(k)).GetNumberAsDouble() : -1.0);
                numbers(color, v_where + ".attenuationColor", {3}, 0.0, 1.0);
            }
        }
    }

    void check_meshes() {
        for (std::size_t m = 0; m < m_.meshes.size(); ++m) {
            const std::string where = at("meshes", m);
            if (m_.meshes[m].primitives.empty()) fail(where + ".primitives must not be empty (glTF 2.0 §5.23)");
            for (std::size_t p = 0; p < m_.meshes[m].primitives.size(); ++p) {
                const tinygltf::Primitive& primitive = m_.meshes[m].primitives[p];
                const std::string prim = where + ".primitives[" + std::to_string(p) + "]";
                for (const auto& [semantic, accessor] : primitive.attributes)
                    index(accessor, prim + ".attributes." + one_line(semantic, 40), m_.accessors.size(), "accessor",
                          true);
                index(primitive.indices, prim + ".indices", m_.accessors.size(), "accessor");
                index(primitive.material, prim + ".material", m_.materials.size(), "material");
                if (primitive.mode < 0 || primitive.mode > 6)
                    fail(prim + ".mode must be in [0, 6], not " + std::to_string(primitive.mode));
                if (const auto draco = primitive.extensions.find("KHR_draco_mesh_compression");
                    draco != primitive.extensions.end())
                    check_draco(draco->second, primitive, prim + ".extensions.KHR_draco_mesh_compression");
            }
        }
    }

    // KHR_draco_mesh_compression: {"bufferView": i, "attributes": {"POSITION": id, ...}}, each
    // semantic one of the primitive's attributes (the extension's schema).
    void check_draco(const tinygltf::Value& draco, const tinygltf::Primitive& primitive, const std::string& where) {
        if (!draco.IsObject()) fail(where + " must be an object");
        const tinygltf::Value& view = draco.Get("bufferView");
        if (!view.IsInt()) fail(where + ".bufferView must be an integer");
        index(view.Get<int>(), where + ".bufferView", m_.bufferViews.size(), "buffer view", true);
        const tinygltf::Value& attributes = draco.Get("attributes");
        if (!attributes.IsObject()) fail(where + ".attributes must be an object");
        for (const std::string& semantic : attributes.Keys()) {
            const std::string a_where = where + ".attributes." + one_line(semantic, 40);
            if (!attributes.Get(semantic).IsInt() || attributes.Get(semantic).Get<int>() < 0)
                fail(a_where + " must be a non-negative integer (a Draco attribute id)");
            if (!primitive.attributes.count(semantic))
                fail(a_where + " names an attribute that the primitive does not have");
        }
    }

    void check_nodes() {
        for (std::size_t n = 0; n < m_.nodes.size(); ++n) {
            const tinygltf::Node& node = m_.nodes[n];
            const std::string where = at("nodes", n);
            index(node.camera, where + ".camera", m_.cameras.size(), "camera");
            index(node.mesh, where + ".mesh", m_.meshes.size(), "mesh");
            for (const int child : node.children) index(child, where + ".children", m_.nodes.size(), "node", true);
            numbers(node.matrix, where + ".matrix", {0, 16});
            numbers(node.translation, where + ".translation", {0, 3});
            numbers(node.rotation, where + ".rotation", {0, 4});
            numbers(node.scale, where + ".scale", {0, 3});
            const auto light = node.extensions.find("KHR_lights_punctual");
            if (light == node.extensions.end()) continue;
            const tinygltf::Value& l = light->second.Get("light");
            if (!l.IsInt()) fail(where + ".extensions.KHR_lights_punctual.light must be an integer");
            index(l.Get<int>(), where + ".extensions.KHR_lights_punctual.light", m_.lights.size(),
                  "KHR_lights_punctual light", true);
        }
    }

    void check_scenes() {
        for (std::size_t s = 0; s < m_.scenes.size(); ++s)
            for (const int node : m_.scenes[s].nodes)
                index(node, at("scenes", s) + ".nodes", m_.nodes.size(), "node", true);
        index(m_.defaultScene, "scene", m_.scenes.size(), "scene");
    }

    void check_cameras() {
        for (std::size_t c = 0; c < m_.cameras.size(); ++c) {
            const tinygltf::Camera& camera = m_.cameras[c];
            const std::string where = at("cameras", c);
            if (camera.type == "perspective") {
                const tinygltf::PerspectiveCamera& p = camera.perspective;
                const std::string p_where = where + ".perspective";
                in_range(p.aspectRatio, p_where + ".aspectRatio", 0.0, inf);  // 0: tinygltf's "absent"
                in_range(p.yfov, p_where + ".yfov", 0.0, std::numbers::pi, true, true);
                in_range(p.znear, p_where + ".znear", 0.0, inf, true);
                in_range(p.zfar, p_where + ".zfar", 0.0, inf);  // 0: absent, an infinite projection
                if (p.zfar != 0.0 && p.zfar <= p.znear)
                    fail(p_where + ": zfar " + number_text(p.zfar) + " must be greater than znear " +
                         number_text(p.znear) + " (glTF 2.0 §5.13)");
            } else if (camera.type == "orthographic") {
                const tinygltf::OrthographicCamera& o = camera.orthographic;
                const std::string o_where = where + ".orthographic";
                if (!std::isfinite(o.xmag) || !std::isfinite(o.ymag) || o.xmag == 0.0 || o.ymag == 0.0)
                    fail(o_where + ": xmag and ymag must be finite and not zero (glTF 2.0 §5.14)");
                in_range(o.znear, o_where + ".znear", 0.0, inf);
                in_range(o.zfar, o_where + ".zfar", 0.0, inf, true);
                if (o.zfar <= o.znear)
                    fail(o_where + ": zfar " + number_text(o.zfar) + " must be greater than znear " +
                         number_text(o.znear) + " (glTF 2.0 §5.14)");
            } else {
                fail(where + ".type must be perspective or orthographic, not '" + one_line(camera.type, 40) + "'");
            }
        }
    }

    void check_lights() {
        for (std::size_t i = 0; i < m_.lights.size(); ++i) {
            const tinygltf::Light& light = m_.lights[i];
            const std::string where = at("KHR_lights_punctual.lights", i);
            if (light.type != "directional" && light.type != "point" && light.type != "spot")
                fail(where + ".type must be directional, point or spot, not '" + one_line(light.type, 40) + "'");
            numbers(light.color, where + ".color", {0, 3}, 0.0, 1.0);
            in_range(light.intensity, where + ".intensity", 0.0, inf);
            in_range(light.range, where + ".range", 0.0, inf);  // 0: absent, no range window
            if (light.type != "spot") continue;
            constexpr double half_pi = std::numbers::pi / 2.0;
            in_range(light.spot.innerConeAngle, where + ".spot.innerConeAngle", 0.0, half_pi);
            in_range(light.spot.outerConeAngle, where + ".spot.outerConeAngle", 0.0, half_pi, true);
            if (light.spot.innerConeAngle >= light.spot.outerConeAngle)
                fail(where + ".spot: innerConeAngle " + number_text(light.spot.innerConeAngle) +
                     " must be less than outerConeAngle " + number_text(light.spot.outerConeAngle) +
                     " (KHR_lights_punctual)");
        }
    }

    const tinygltf::Model& m_;
    Diagnostics& diagnostics_;
};

}  // namespace

void check_model(const tinygltf::Model& model, Diagnostics& diagnostics) { ModelChecker(model, diagnostics).check(); }

}  // namespace rk::detail::gltf
