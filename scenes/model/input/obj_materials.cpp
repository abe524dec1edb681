// MTL → Material (see obj_materials.h for the mapping and where it comes from).
#include "scenes/model/input/obj_materials.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

namespace rk::detail {

void scan_mtl_statements(const std::string& mtl_text, MtlStatements& out) {
    std::istringstream in(mtl_text);
    std::string line;
    std::set<std::string>* current = nullptr;
    while (std::getline(in, line)) {
        std::istringstream words(line);
        std::string keyword;
        if (!(words >> keyword) || keyword.front() == '#') continue;
        if (keyword == "newmtl") {
            std::string name;
            std::getline(words >> std::ws, name);
            while (!name.empty() && (name.back() == '\r' || name.back() == ' ' || name.back() == '\t')) name.pop_back();
            current = &out[name];
        } else if (current) {
            current->insert(keyword);
        }
    }
}

namespace {

// KHR_texture_transform's matrix for MTL's "-o u v" and "-s u v" (uv' = s·uv + o in the file's
// bottom-left-origin space), carried into the mesh's top-left origin (v_mesh = 1 − v_file):
//   u' = s_u·u + o_u,   v' = s_v·v + (1 − s_v − o_v).
TextureTransform mtl_transform(const tinyobj::texture_option_t& option) {
    TextureTransform t;
    const float su = option.scale[0], sv = option.scale[1], ou = option.origin_offset[0],
                ov = option.origin_offset[1];
    if (su == 1.0f && sv == 1.0f && ou == 0.0f && ov == 0.0f) return t;
    t.matrix = glm::mat3(glm::vec3(su, 0.0f, 0.0f), glm::vec3(0.0f, sv, 0.0f), glm::vec3(ou, 1.0f - sv - ov, 1.0f));
    return t;
}

bool is_grey(const TextureImage& image) {
    for (std::size_t i = 0; i + 3 < image.rgba8.size(); i += 4)
        if (image.rgba8[i] != image.rgba8[i + 1] || image.rgba8[i] != image.rgba8[i + 2]) return false;
    return true;
}

class MtlConverter {
public:
    MtlConverter(const std::function<std::string(const std::string&)>& directory_of_material,
                 const std::function<void(const std::string&)>& warn, Model& model)
        : directory_of_material_(directory_of_material), warn_(warn), model_(model) {}

    Material convert(const tinyobj::material_t& source, const std::set<std::string>& has) {
        Material m;
        m.name = source.name;
        material_ = &source.name;
        name_ = one_line(source.name, 80);
        m.base_color_factor = glm::vec4(source.diffuse[0], source.diffuse[1], source.diffuse[2], source.dissolve);
        if (source.dissolve < 1.0f) m.alpha_mode = Material::AlphaMode::blend;
        m.metallic_factor = has.count("Pm") ? std::clamp(float(source.metallic), 0.0f, 1.0f) : 0.0f;
        if (has.count("Pr")) {
            m.roughness_factor = std::clamp(float(source.roughness), 0.0f, 1.0f);
        } else if (!source.roughness_texname.empty()) {
            m.roughness_factor = 1.0f;  // the texture alone, as glTF's factor 1
        } else {
            const float ns = has.count("Ns") ? std::clamp(float(source.shininess), 0.0f, 1000.0f) : 0.0f;
            m.roughness_factor = 1.0f - std::sqrt(ns / 1000.0f);
        }
        const float ks = (source.specular[0] + source.specular[1] + source.specular[2]) / 3.0f;
        m.specular_factor = std::clamp(2.0f * ks, 0.0f, 1.0f);
        m.emissive_factor = glm::vec3(source.emission[0], source.emission[1], source.emission[2]);

        m.base_color_texture = load(source.diffuse_texname, "map_Kd", true);
        m.base_color_uv = mtl_transform(source.diffuse_texopt);
        m.emissive_texture = load(source.emissive_texname, "map_Ke", true);
        m.emissive_uv = mtl_transform(source.emissive_texopt);
        if (m.emissive_texture >= 0 && !has.count("Ke")) m.emissive_factor = glm::vec3(1.0f);
        if (!source.normal_texname.empty()) {
            m.normal_texture = load(source.normal_texname, "norm", false);
            m.normal_uv = mtl_transform(source.normal_texopt);
        } else if (!source.bump_texname.empty()) {
            m.normal_texture = load(source.bump_texname, "map_Bump", false, [](const TextureImage& t) { return !is_grey(t); });
            if (m.normal_texture < 0 && !read_failed_)
                warn("map_Bump '" + one_line(source.bump_texname, 80) +
                     "' is a grey height map; height bump maps are not used (a normal map is)");
            m.normal_uv = mtl_transform(source.bump_texopt);
            m.normal_scale = source.bump_texopt.bump_multiplier;
        }
        m.metallic_roughness_texture = metallic_roughness(source);
        const std::pair<const std::string*, const char*> unused[] = {
            {&source.specular_texname, "map_Ks"},   {&source.specular_highlight_texname, "map_Ns"},
            {&source.alpha_texname, "map_d"},       {&source.displacement_texname, "disp"},
            {&source.reflection_texname, "refl"},   {&source.sheen_texname, "map_Ps"},
            {&source.ambient_texname, "map_Ka"},
        };
        for (const auto& [texname, statement] : unused)
            if (!texname->empty()) warn(std::string(statement) + " '" + one_line(*texname, 80) + "' is not used");
        if (has.count("Ps") && source.sheen > 0.0f) warn("sheen (Ps) is not rendered");
        return m;
    }

private:
    void warn(const std::string& what) { warn_("material '" + name_ + "': " + what); }

    std::string resolve(const std::string& name) const {
        const std::string directory = directory_of_material_(*material_);
        std::string path = directory + name;
        std::error_code ec;
        if (!std::filesystem::exists(path, ec) && name.find('\\') != std::string::npos) {
            // Exporters on Windows write "textures\wood.png".
            std::string forward = name;
            std::replace(forward.begin(), forward.end(), '\\', '/');
            path = directory + forward;
        }
        return path;
    }

    // Reads the image that a map statement names; false (with a warning) when it cannot be read.
    bool read(const std::string& name, const char* statement, bool srgb, TextureImage& texture) {
        texture.source = resolve(name);
        texture.srgb = srgb;
        std::string error;
        read_failed_ = false;
        if (read_image_file(texture.source, texture, error)) return true;
        read_failed_ = true;
        warn(std::string(statement) + " '" + one_line(name, 80) + "' cannot be used (" + error +
             "); it is drawn without it");
        return false;
    }

    // The texture's index in model.textures (each file once per colour space), or -1. A
    // texture that `usable` refuses is not added (`usable` says why).
    int load(const std::string& name, const char* statement, bool srgb,
             bool (*usable)(const TextureImage&) = nullptr) {
        if (name.empty()) return -1;
        const std::pair<std::string, bool> key{resolve(name), srgb};
        if (auto it = loaded_.find(key); it != loaded_.end()) return it->second;
        TextureImage texture;
        int index = -1;
        if (read(name, statement, srgb, texture) && (!usable || usable(texture))) {
            model_.textures.push_back(std::move(texture));
            index = int(model_.textures.size()) - 1;
        }
        loaded_[key] = index;
        return index;
    }

    // map_Pr and map_Pm (grey images, their red channel read) as one linear texture with
    // roughness in G and metalness in B, glTF's layout; a missing one is 1 there (its factor
    // alone). Images of different sizes are combined at the larger size, nearest texel.
    int metallic_roughness(const tinyobj::material_t& source) {
        if (source.roughness_texname.empty() && source.metallic_texname.empty()) return -1;
        const std::pair<std::string, bool> key{
            (source.roughness_texname.empty() ? "" : resolve(source.roughness_texname)) + "\n" +
                (source.metallic_texname.empty() ? "" : resolve(source.metallic_texname)),
            false};
        if (auto it = combined_.find(key); it != combined_.end()) return it->second;
        TextureImage rough, metal;
        const bool has_rough = !source.roughness_texname.empty() && read(source.roughness_texname, "map_Pr", false, rough);
        const bool has_metal = !source.metallic_texname.empty() && read(source.metallic_texname, "map_Pm", false, metal);
        int index = -1;
        if (has_rough || has_metal) {
            TextureImage combined;
            combined.source = std::string(has_rough ? rough.source : "") + (has_rough && has_metal ? " + " : "") +
                              (has_metal ? metal.source : "");
            combined.srgb = false;
            combined.width = std::max(has_rough ? rough.width : 0, has_metal ? metal.width : 0);
            combined.height = std::max(has_rough ? rough.height : 0, has_metal ? metal.height : 0);
            combined.rgba8.assign(std::size_t(combined.width) * std::size_t(combined.height) * 4, 255);
            const auto red = [&](const TextureImage& image, int x, int y) {
                const int sx = int(std::int64_t(x) * image.width / combined.width);
                const int sy = int(std::int64_t(y) * image.height / combined.height);
                return image.rgba8[(std::size_t(sy) * std::size_t(image.width) + std::size_t(sx)) * 4];
            };
            for (int y = 0; y < combined.height; ++y)
                for (int x = 0; x < combined.width; ++x) {
                    std::uint8_t* texel =
                        &combined.rgba8[(std::size_t(y) * std::size_t(combined.width) + std::size_t(x)) * 4];
                    texel[0] = 0;
                    if (has_rough) texel[1] = red(rough, x, y);
                    if (has_metal) texel[2] = red(metal, x, y);
                }
            model_.textures.push_back(std::move(combined));
            index = int(model_.textures.size()) - 1;
        }
        combined_[key] = index;
        return index;
    }

    const std::function<std::string(const std::string&)>& directory_of_material_;
    const std::function<void(const std::string&)>& warn_;
    Model& model_;
    const std::string* material_ = nullptr;
    bool read_failed_ = false;  // the last read's outcome
    std::string name_;
    std::map<std::pair<std::string, bool>, int> loaded_, combined_;
};

}  // namespace

void convert_mtl_materials(const std::vector<tinyobj::material_t>& sources, const MtlStatements& statements,
                           const std::function<std::string(const std::string&)>& directory_of_material,
                           const std::function<void(const std::string&)>& warn, Model& model) {
    MtlConverter converter(directory_of_material, warn, model);
    static const std::set<std::string> none;
    for (const tinyobj::material_t& source : sources) {
        const auto it = statements.find(source.name);
        model.materials.push_back(converter.convert(source, it != statements.end() ? it->second : none));
    }
}

}  // namespace rk::detail
