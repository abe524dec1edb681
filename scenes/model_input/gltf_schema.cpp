// The glTF JSON, parsed once and checked against the parts of the schema rasterkit reads
// (glTF 2.0 §5): the type and range of every member, and that every index points into the
// array it names (§3.3). Later stages read the checked document without further tests.
#include "scenes/model_input/gltf_document.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <optional>
#include <set>

namespace rk::detail::gltf {

std::string number_text(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.9g", v);
    return text;
}

std::string quoted_name(const std::string& name) { return "'" + one_line(name, 80) + "'"; }

bool starts_with(std::string_view s, std::string_view prefix) { return s.substr(0, prefix.size()) == prefix; }

namespace {

// Exact integers up to 2^53 survive in a JSON number; larger byte counts cannot be real.
constexpr std::int64_t max_json_size = std::int64_t(1) << 53;

// A JSON value for an error message: its type, and the value itself when short.
std::string describe(const json& v) {
    std::string text = v.dump();
    if (text.size() > 40) text = text.substr(0, 37) + "...";
    if (v.is_object()) return "an object";
    if (v.is_array()) return "an array";
    if (v.is_null()) return "null";
    return std::string(v.type_name()) + " " + text;
}

class SchemaChecker {
public:
    SchemaChecker(json& doc, Diagnostics& diagnostics) : doc_(doc), diagnostics_(diagnostics) {}

    Counts check() {
        check_document();
        return counts_;
    }

private:
    [[noreturn]] void fail(const std::string& what) const { diagnostics_.fail(what); }
    void warn(const std::string& what) { diagnostics_.warn(what); }

    static std::string field(const std::string& where, std::string_view key) {
        return where.empty() ? std::string(key) : where + "." + std::string(key);
    }

    static json* find(json& object, std::string_view key) {
        auto it = object.find(key);
        return it == object.end() ? nullptr : &*it;
    }

    json& require(json& object, std::string_view key, const std::string& where) {
        json* value = find(object, key);
        if (!value) fail(field(where, key) + " is missing (it is required, glTF 2.0 §5)");
        return *value;
    }

    // An optional object member; fails when present but not an object.
    json* object_member(json& object, std::string_view key, const std::string& where, bool required = false) {
        json* value = required ? &require(object, key, where) : find(object, key);
        if (value && !value->is_object()) fail(field(where, key) + " must be an object, not " + describe(*value));
        return value;
    }

    // A top-level (or nested) array of objects; returns its size, 0 when absent.
    std::size_t object_array(json& object, std::string_view key, const std::string& where, bool required = false) {
        json* value = required ? &require(object, key, where) : find(object, key);
        if (!value) return 0;
        if (!value->is_array()) fail(field(where, key) + " must be an array of objects, not " + describe(*value));
        for (std::size_t i = 0; i < value->size(); ++i)
            if (!(*value)[i].is_object())
                fail(field(where, key) + "[" + std::to_string(i) + "] must be an object, not " + describe((*value)[i]));
        return value->size();
    }

    // An integer member in [min, max]. Integral decimals such as 4.0 are allowed by glTF 2.0 §2.7
    // and are rewritten as integers so that the later stages read them with get<int>().
    std::optional<std::int64_t> integer(json& object, std::string_view key, const std::string& where, std::int64_t min,
                                        std::int64_t max, bool required = false) {
        json* value = required ? &require(object, key, where) : find(object, key);
        if (!value) return std::nullopt;
        std::int64_t result = 0;
        if (value->is_number_unsigned()) {
            const std::uint64_t u = value->get<std::uint64_t>();
            if (u > std::uint64_t(std::numeric_limits<std::int64_t>::max()))
                fail(field(where, key) + " is out of range: " + value->dump());
            result = std::int64_t(u);
        } else if (value->is_number_integer()) {
            result = value->get<std::int64_t>();
        } else if (value->is_number_float() && std::isfinite(value->get<double>()) &&
                   std::floor(value->get<double>()) == value->get<double>() &&
                   std::fabs(value->get<double>()) < 9.0e18) {
            result = std::int64_t(value->get<double>());
            *value = result;
        } else {
            fail(field(where, key) + " must be an integer, not " + describe(*value));
        }
        if (result < min || result > max) {
            // Wide ranges only guard against nonsense; name the bound that matters.
            if (max >= std::numeric_limits<std::int32_t>::max())
                fail(field(where, key) +
                     (result < min ? " must be at least " + std::to_string(min) : std::string(" is too large")) +
                     ", not " + std::to_string(result));
            fail(field(where, key) + " must be in [" + std::to_string(min) + ", " + std::to_string(max) + "], not " +
                 std::to_string(result));
        }
        return result;
    }

    // An index into another top-level array (glTF 2.0 §3.3: indices must point to elements).
    std::optional<int> index(json& object, std::string_view key, const std::string& where, std::size_t count,
                             const char* target, bool required = false) {
        const auto value = integer(object, key, where, 0, std::numeric_limits<std::int32_t>::max(), required);
        if (!value) return std::nullopt;
        if (std::size_t(*value) >= count)
            fail(field(where, key) + " refers to " + target + " " + std::to_string(*value) + ", but the file has " +
                 (count == 0 ? std::string("none") : "only " + std::to_string(count)));
        return int(*value);
    }

    std::optional<double> number(json& object, std::string_view key, const std::string& where, bool required = false) {
        json* value = required ? &require(object, key, where) : find(object, key);
        if (!value) return std::nullopt;
        if (!value->is_number()) fail(field(where, key) + " must be a number, not " + describe(*value));
        const double result = value->get<double>();
        // JSON has no NaN, but a literal such as 1e999 overflows to infinity when parsed.
        if (!std::isfinite(result)) fail(field(where, key) + " is not a finite number");
        return result;
    }

    std::optional<double> number_in(json& object, std::string_view key, const std::string& where, double min,
                                    double max, bool min_exclusive, bool required = false) {
        const auto value = number(object, key, where, required);
        if (value && (*value < min || *value > max || (min_exclusive && *value == min))) {
            std::string range = min_exclusive ? "(" : "[";
            range += number_text(min) + ", " + (std::isinf(max) ? std::string("inf)") : number_text(max) + "]");
            fail(field(where, key) + " must be in " + range + ", not " + number_text(*value));
        }
        return value;
    }

    std::optional<bool> boolean(json& object, std::string_view key, const std::string& where) {
        json* value = find(object, key);
        if (!value) return std::nullopt;
        if (!value->is_boolean()) fail(field(where, key) + " must be true or false, not " + describe(*value));
        return value->get<bool>();
    }

    std::optional<std::string> string(json& object, std::string_view key, const std::string& where,
                                      bool required = false) {
        json* value = required ? &require(object, key, where) : find(object, key);
        if (!value) return std::nullopt;
        if (!value->is_string()) fail(field(where, key) + " must be a string, not " + describe(*value));
        return value->get<std::string>();
    }

    std::optional<std::string> enumeration(json& object, std::string_view key, const std::string& where,
                                           std::initializer_list<const char*> allowed, bool required = false) {
        const auto value = string(object, key, where, required);
        if (!value) return std::nullopt;
        for (const char* name : allowed)
            if (*value == name) return value;
        std::string list;
        for (const char* name : allowed) list += (list.empty() ? "" : ", ") + std::string(name);
        fail(field(where, key) + " must be one of " + list + ", not '" + one_line(*value, 40) + "'");
    }

    void integer_enum(json& object, std::string_view key, const std::string& where, std::initializer_list<int> allowed,
                      bool required = false) {
        const auto value = integer(object, key, where, std::numeric_limits<std::int32_t>::min(),
                                   std::numeric_limits<std::int32_t>::max(), required);
        if (!value) return;
        for (int v : allowed)
            if (*value == v) return;
        std::string list;
        for (int v : allowed) list += (list.empty() ? "" : ", ") + std::to_string(v);
        fail(field(where, key) + " must be one of " + list + ", not " + std::to_string(*value));
    }

    // An array of exactly `size` numbers (any size when size == 0), each in [min, max].
    void number_array(json& object, std::string_view key, const std::string& where, std::size_t size,
                      double min = -std::numeric_limits<double>::infinity(),
                      double max = std::numeric_limits<double>::infinity()) {
        json* value = find(object, key);
        if (!value) return;
        const std::string name = field(where, key);
        if (!value->is_array()) fail(name + " must be an array of numbers, not " + describe(*value));
        if (size != 0 && value->size() != size)
            fail(name + " must have " + std::to_string(size) + " elements, not " + std::to_string(value->size()));
        for (std::size_t i = 0; i < value->size(); ++i) {
            const json& element = (*value)[i];
            if (!element.is_number())
                fail(name + "[" + std::to_string(i) + "] must be a number, not " + describe(element));
            const double v = element.get<double>();
            if (!std::isfinite(v)) fail(name + "[" + std::to_string(i) + "] is not a finite number");
            if (v < min || v > max)
                fail(name + "[" + std::to_string(i) + "] must be in [" + number_text(min) + ", " + number_text(max) +
                     "], not " + number_text(v));
        }
    }

    void index_array(json& object, std::string_view key, const std::string& where, std::size_t count,
                     const char* target, bool required = false) {
        json* value = required ? &require(object, key, where) : find(object, key);
        if (!value) return;
        const std::string name = field(where, key);
        if (!value->is_array()) fail(name + " must be an array of indices, not " + describe(*value));
        for (std::size_t i = 0; i < value->size(); ++i) {
            json& element = (*value)[i];
            const std::string element_name = name + "[" + std::to_string(i) + "]";
            if (element.is_number_float() && std::isfinite(element.get<double>()) &&
                std::floor(element.get<double>()) == element.get<double>() && std::fabs(element.get<double>()) < 9.0e18)
                element = std::int64_t(element.get<double>());  // glTF 2.0 §2.7: 1.0 is an integer
            if (!element.is_number_integer())
                fail(element_name + " must be an integer index, not " + describe(element));
            const std::int64_t v = element.get<std::int64_t>();
            if (v < 0 || std::uint64_t(v) >= count)
                fail(element_name + " refers to " + target + " " + std::to_string(v) + ", but the file has " +
                     (count == 0 ? std::string("none") : "only " + std::to_string(count)));
        }
    }

    void texture_info(json& object, std::string_view key, const std::string& where) {
        json* info = object_member(object, key, where);
        if (!info) return;
        const std::string name = field(where, key);
        index(*info, "index", name, counts_.textures, "texture", true);
        integer(*info, "texCoord", name, 0, 1 << 20);
        if (json* extensions = object_member(*info, "extensions", name))
            if (json* t = object_member(*extensions, "KHR_texture_transform", name + ".extensions")) {
                const std::string t_where = name + ".extensions.KHR_texture_transform";
                number_array(*t, "offset", t_where, 2);
                number_in(*t, "rotation", t_where, -std::numeric_limits<double>::infinity(),
                          std::numeric_limits<double>::infinity(), false);
                number_array(*t, "scale", t_where, 2);
                integer(*t, "texCoord", t_where, 0, 1 << 20);
            }
    }

    // Checks the document against the schema, as far as rasterkit reads it.
    void check_document() {
        // glTF 2.0 §3.2: the asset version decides whether we can read the file at all.
        json* asset = object_member(doc_, "asset", "", true);
        const std::string version = *string(*asset, "version", "asset", true);
        if (!starts_with(version, "2."))
            fail("asset.version is '" + one_line(version, 20) + "'; rasterkit reads glTF 2.x (glTF 2.0 §3.2)");
        if (const auto min_version = string(*asset, "minVersion", "asset"); min_version && *min_version != "2.0")
            fail("asset.minVersion is '" + one_line(*min_version, 20) +
                 "'; rasterkit supports glTF 2.0 only (glTF 2.0 §3.2)");

        check_extension_lists();

        counts_.accessors = object_array(doc_, "accessors", "");
        object_array(doc_, "animations", "");
        counts_.buffers = object_array(doc_, "buffers", "");
        counts_.buffer_views = object_array(doc_, "bufferViews", "");
        counts_.cameras = object_array(doc_, "cameras", "");
        counts_.images = object_array(doc_, "images", "");
        counts_.materials = object_array(doc_, "materials", "");
        counts_.meshes = object_array(doc_, "meshes", "");
        counts_.nodes = object_array(doc_, "nodes", "");
        counts_.samplers = object_array(doc_, "samplers", "");
        counts_.scenes = object_array(doc_, "scenes", "");
        counts_.textures = object_array(doc_, "textures", "");
        check_lights();

        check_buffers();
        check_accessors();
        check_images_textures_samplers();
        check_materials();
        check_meshes();
        check_nodes();
        check_scenes();
        check_cameras();
        if (doc_.contains("animations") && !doc_["animations"].empty())
            warn("animations are ignored; the scene is drawn in its rest pose");
    }

    void check_extension_lists() {
        for (const char* key : {"extensionsUsed", "extensionsRequired"}) {
            json* list = find(doc_, key);
            if (!list) continue;
            if (!list->is_array()) fail(std::string(key) + " must be an array of strings");
            for (const json& name : *list)
                if (!name.is_string()) fail(std::string(key) + " must contain only strings, not " + describe(name));
        }
        // glTF 2.0 §3.12: an asset that requires an extension must not be loaded without it.
        static const std::set<std::string> supported = {"KHR_lights_punctual", "KHR_materials_volume",
                                                        "KHR_materials_emissive_strength", "KHR_materials_unlit",
                                                        "KHR_texture_transform"};
        if (json* required = find(doc_, "extensionsRequired"))
            for (const json& name : *required)
                if (!supported.count(name.get<std::string>())) {
                    std::string list;
                    for (const std::string& s : supported) list += (list.empty() ? "" : ", ") + s;
                    fail("requires the extension " + name.get<std::string>() +
                         ", which rasterkit does not support (supported: " + list + ")");
                }
        if (json* used = find(doc_, "extensionsUsed"))
            for (const json& name : *used)
                if (!supported.count(name.get<std::string>()))
                    warn("the extension " + name.get<std::string>() + " is not supported; what it adds is ignored");
        if (json* extensions = object_member(doc_, "extensions", "")) {
            if (json* lights_ext = object_member(*extensions, "KHR_lights_punctual", "extensions"))
                counts_.lights = object_array(*lights_ext, "lights", "extensions.KHR_lights_punctual");
        }
    }

    void check_lights() {
        if (counts_.lights == 0) return;
        json& lights = doc_["extensions"]["KHR_lights_punctual"]["lights"];
        for (std::size_t i = 0; i < lights.size(); ++i) {
            json& light = lights[i];
            const std::string where = "KHR_lights_punctual.lights[" + std::to_string(i) + "]";
            string(light, "name", where);
            const std::string type = *enumeration(light, "type", where, {"directional", "point", "spot"}, true);
            number_array(light, "color", where, 3, 0.0, 1.0);
            number_in(light, "intensity", where, 0.0, std::numeric_limits<double>::infinity(), false);
            number_in(light, "range", where, 0.0, std::numeric_limits<double>::infinity(), true);
            json* spot = object_member(light, "spot", where, type == "spot");
            if (spot) {
                const std::string spot_where = where + ".spot";
                constexpr double half_pi = std::numbers::pi / 2.0;
                const double inner = number_in(*spot, "innerConeAngle", spot_where, 0.0, half_pi, false).value_or(0.0);
                const double outer =
                    number_in(*spot, "outerConeAngle", spot_where, 0.0, half_pi, true).value_or(std::numbers::pi / 4.0);
                if (inner >= outer)
                    fail(spot_where + ": innerConeAngle " + number_text(inner) + " must be less than outerConeAngle " +
                         number_text(outer) + " (KHR_lights_punctual)");
            }
        }
    }

    void check_buffers() {
        for (std::size_t i = 0; i < counts_.buffers; ++i) {
            json& buffer = doc_["buffers"][i];
            const std::string where = "buffers[" + std::to_string(i) + "]";
            integer(buffer, "byteLength", where, 1, max_json_size, true);
            string(buffer, "uri", where);
        }
        for (std::size_t i = 0; i < counts_.buffer_views; ++i) {
            json& view = doc_["bufferViews"][i];
            const std::string where = "bufferViews[" + std::to_string(i) + "]";
            const int buffer = *index(view, "buffer", where, counts_.buffers, "buffer", true);
            const std::int64_t offset = integer(view, "byteOffset", where, 0, max_json_size).value_or(0);
            const std::int64_t length = *integer(view, "byteLength", where, 1, max_json_size, true);
            if (const auto stride = integer(view, "byteStride", where, 4, 252); stride && *stride % 4)
                fail(where + ".byteStride must be a multiple of 4, not " + std::to_string(*stride) +
                     " (glTF 2.0 §5.11)");
            const std::int64_t buffer_length = doc_["buffers"][std::size_t(buffer)]["byteLength"];
            if (offset + length > buffer_length)
                fail(where + " (bytes " + std::to_string(offset) + " to " + std::to_string(offset + length) +
                     ") extends past the end of buffer " + std::to_string(buffer) + " (" +
                     std::to_string(buffer_length) + " bytes, glTF 2.0 §3.6.1.1)");
        }
    }

    void check_accessors() {
        for (std::size_t i = 0; i < counts_.accessors; ++i) {
            json& accessor = doc_["accessors"][i];
            const std::string where = "accessors[" + std::to_string(i) + "]";
            index(accessor, "bufferView", where, counts_.buffer_views, "bufferView");
            integer(accessor, "byteOffset", where, 0, max_json_size);
            integer_enum(accessor, "componentType", where,
                         {component_byte, component_unsigned_byte, component_short, component_unsigned_short,
                          component_unsigned_int, component_float},
                         true);
            boolean(accessor, "normalized", where);
            integer(accessor, "count", where, 1, std::numeric_limits<std::int32_t>::max(), true);
            enumeration(accessor, "type", where, {"SCALAR", "VEC2", "VEC3", "VEC4", "MAT2", "MAT3", "MAT4"}, true);
            if (json* sparse = object_member(accessor, "sparse", where)) {
                const std::string sparse_where = where + ".sparse";
                integer(*sparse, "count", sparse_where, 1, std::numeric_limits<std::int32_t>::max(), true);
                json* indices = object_member(*sparse, "indices", sparse_where, true);
                const std::string indices_where = sparse_where + ".indices";
                index(*indices, "bufferView", indices_where, counts_.buffer_views, "bufferView", true);
                integer(*indices, "byteOffset", indices_where, 0, std::numeric_limits<std::int32_t>::max());
                integer_enum(*indices, "componentType", indices_where,
                             {component_unsigned_byte, component_unsigned_short, component_unsigned_int}, true);
                json* values = object_member(*sparse, "values", sparse_where, true);
                const std::string values_where = sparse_where + ".values";
                index(*values, "bufferView", values_where, counts_.buffer_views, "bufferView", true);
                integer(*values, "byteOffset", values_where, 0, std::numeric_limits<std::int32_t>::max());
            }
        }
    }

    void check_images_textures_samplers() {
        for (std::size_t i = 0; i < counts_.images; ++i) {
            json& image = doc_["images"][i];
            const std::string where = "images[" + std::to_string(i) + "]";
            const auto uri = string(image, "uri", where);
            const auto view = index(image, "bufferView", where, counts_.buffer_views, "bufferView");
            if (uri.has_value() == view.has_value())
                fail(where + " must have exactly one of uri and bufferView (glTF 2.0 §3.8.3)");
        }
        for (std::size_t i = 0; i < counts_.samplers; ++i) {
            json& sampler = doc_["samplers"][i];
            const std::string where = "samplers[" + std::to_string(i) + "]";
            integer_enum(sampler, "wrapS", where, {33071, 33648, 10497});
            integer_enum(sampler, "wrapT", where, {33071, 33648, 10497});
            integer_enum(sampler, "magFilter", where, {9728, 9729});
            integer_enum(sampler, "minFilter", where, {9728, 9729, 9984, 9985, 9986, 9987});
        }
        for (std::size_t i = 0; i < counts_.textures; ++i) {
            json& texture = doc_["textures"][i];
            const std::string where = "textures[" + std::to_string(i) + "]";
            index(texture, "source", where, counts_.images, "image");
            index(texture, "sampler", where, counts_.samplers, "sampler");
        }
    }

    void check_materials() {
        for (std::size_t i = 0; i < counts_.materials; ++i) {
            json& material = doc_["materials"][i];
            const std::string where = "materials[" + std::to_string(i) + "]";
            string(material, "name", where);
            if (json* pbr = object_member(material, "pbrMetallicRoughness", where)) {
                const std::string pbr_where = where + ".pbrMetallicRoughness";
                number_array(*pbr, "baseColorFactor", pbr_where, 4, 0.0, 1.0);
                texture_info(*pbr, "baseColorTexture", pbr_where);
                number_in(*pbr, "metallicFactor", pbr_where, 0.0, 1.0, false);
                number_in(*pbr, "roughnessFactor", pbr_where, 0.0, 1.0, false);
                texture_info(*pbr, "metallicRoughnessTexture", pbr_where);
            }
            for (const char* t : {"normalTexture", "occlusionTexture", "emissiveTexture"})
                texture_info(material, t, where);
            if (json* normal = find(material, "normalTexture"); normal && normal->is_object())
                number_in(*normal, "scale", where + ".normalTexture", -std::numeric_limits<double>::infinity(),
                          std::numeric_limits<double>::infinity(), false);
            if (json* occlusion = find(material, "occlusionTexture"); occlusion && occlusion->is_object())
                number_in(*occlusion, "strength", where + ".occlusionTexture", 0.0, 1.0, false);
            number_array(material, "emissiveFactor", where, 3, 0.0, 1.0);
            enumeration(material, "alphaMode", where, {"OPAQUE", "MASK", "BLEND"});
            number_in(material, "alphaCutoff", where, 0.0, std::numeric_limits<double>::infinity(), false);
            boolean(material, "doubleSided", where);
            if (json* extensions = object_member(material, "extensions", where)) {
                const std::string ext_where = where + ".extensions";
                if (json* volume = object_member(*extensions, "KHR_materials_volume", ext_where)) {
                    const std::string volume_where = ext_where + ".KHR_materials_volume";
                    number_in(*volume, "attenuationDistance", volume_where, 0.0,
                              std::numeric_limits<double>::infinity(), true);
                    number_array(*volume, "attenuationColor", volume_where, 3, 0.0, 1.0);
                }
                if (json* strength = object_member(*extensions, "KHR_materials_emissive_strength", ext_where))
                    number_in(*strength, "emissiveStrength", ext_where + ".KHR_materials_emissive_strength", 0.0,
                              std::numeric_limits<double>::infinity(), false);
                object_member(*extensions, "KHR_materials_unlit", ext_where);
            }
        }
    }

    void check_meshes() {
        for (std::size_t m = 0; m < counts_.meshes; ++m) {
            json& mesh = doc_["meshes"][m];
            const std::string where = "meshes[" + std::to_string(m) + "]";
            string(mesh, "name", where);
            if (object_array(mesh, "primitives", where, true) == 0)
                fail(where + ".primitives must not be empty (glTF 2.0 §5.23)");
            json& primitives = mesh["primitives"];
            for (std::size_t p = 0; p < primitives.size(); ++p) {
                json& primitive = primitives[p];
                const std::string prim_where = where + ".primitives[" + std::to_string(p) + "]";
                json* attributes = object_member(primitive, "attributes", prim_where, true);
                for (auto& [semantic, value] : attributes->items()) {
                    (void)value;
                    index(*attributes, semantic, prim_where + ".attributes", counts_.accessors, "accessor");
                }
                index(primitive, "indices", prim_where, counts_.accessors, "accessor");
                index(primitive, "material", prim_where, counts_.materials, "material");
                integer(primitive, "mode", prim_where, 0, 6);
            }
        }
    }

    void check_nodes() {
        for (std::size_t n = 0; n < counts_.nodes; ++n) {
            json& node = doc_["nodes"][n];
            const std::string where = "nodes[" + std::to_string(n) + "]";
            string(node, "name", where);
            index(node, "camera", where, counts_.cameras, "camera");
            index(node, "mesh", where, counts_.meshes, "mesh");
            index_array(node, "children", where, counts_.nodes, "node");
            number_array(node, "matrix", where, 16);
            number_array(node, "translation", where, 3);
            number_array(node, "rotation", where, 4);
            number_array(node, "scale", where, 3);
            if (json* extensions = object_member(node, "extensions", where))
                if (json* light = object_member(*extensions, "KHR_lights_punctual", where + ".extensions"))
                    index(*light, "light", where + ".extensions.KHR_lights_punctual", counts_.lights,
                          "KHR_lights_punctual light", true);
        }
    }

    void check_scenes() {
        for (std::size_t s = 0; s < counts_.scenes; ++s) {
            json& scene = doc_["scenes"][s];
            const std::string where = "scenes[" + std::to_string(s) + "]";
            string(scene, "name", where);
            index_array(scene, "nodes", where, counts_.nodes, "node");
        }
        index(doc_, "scene", "", counts_.scenes, "scene");
    }

    void check_cameras() {
        constexpr double inf = std::numeric_limits<double>::infinity();
        for (std::size_t c = 0; c < counts_.cameras; ++c) {
            json& camera = doc_["cameras"][c];
            const std::string where = "cameras[" + std::to_string(c) + "]";
            string(camera, "name", where);
            const std::string type = *enumeration(camera, "type", where, {"perspective", "orthographic"}, true);
            if (type == "perspective") {
                json& p = *object_member(camera, "perspective", where, true);
                const std::string p_where = where + ".perspective";
                number_in(p, "aspectRatio", p_where, 0.0, inf, true);
                number_in(p, "yfov", p_where, 0.0, std::numbers::pi, true, true);
                const double znear = *number_in(p, "znear", p_where, 0.0, inf, true, true);
                if (const auto zfar = number_in(p, "zfar", p_where, 0.0, inf, true); zfar && *zfar <= znear)
                    fail(p_where + ": zfar " + number_text(*zfar) + " must be greater than znear " +
                         number_text(znear) + " (glTF 2.0 §5.13)");
            } else {
                json& o = *object_member(camera, "orthographic", where, true);
                const std::string o_where = where + ".orthographic";
                for (const char* key : {"xmag", "ymag"})
                    if (*number(o, key, o_where, true) == 0.0)
                        fail(o_where + "." + key + " must not be zero (glTF 2.0 §5.14)");
                const double znear = *number_in(o, "znear", o_where, 0.0, inf, false, true);
                const double zfar = *number_in(o, "zfar", o_where, 0.0, inf, true, true);
                if (zfar <= znear)
                    fail(o_where + ": zfar " + number_text(zfar) + " must be greater than znear " + number_text(znear) +
                         " (glTF 2.0 §5.14)");
            }
        }
    }

    json& doc_;
    Diagnostics& diagnostics_;
    Counts counts_;
};

}  // namespace

json parse_json(std::string_view text, Diagnostics& diagnostics) {
    json doc;
    try {
        doc = json::parse(text.begin(), text.end());
    } catch (const json::exception& e) {
        // nlohmann's messages start with "[json.exception.parse_error.101] ".
        std::string message = e.what();
        const std::size_t bracket = message.find("] ");
        if (starts_with(message, "[json.exception.") && bracket != std::string::npos)
            message = message.substr(bracket + 2);
        diagnostics.fail("malformed JSON: " + message);
    }
    if (!doc.is_object()) diagnostics.fail("the JSON root must be an object, not " + describe(doc));
    return doc;
}

Counts check_document(json& doc, Diagnostics& diagnostics) { return SchemaChecker(doc, diagnostics).check(); }

}  // namespace rk::detail::gltf
