// rasterkit info FILE: what a model contains — meshes, triangles, materials, textures, cameras,
// lights, bounds, the loader's warnings — and what of it rasterkit uses when rendering it.
#include "scenes/model/model.h"
#include "tools/commands.h"

#include <glm/gtc/constants.hpp>

#include <cmath>
#include <cstdio>
#include <algorithm>
#include <string>

namespace rk::cli {

namespace {

// Long lists are cut: a model with thousands of meshes should not flood the terminal.
constexpr std::size_t max_listed = 20;

// %g, with float noise around zero (1e-16 from a rotation matrix) and −0 shown as 0.
std::string num(double v) {
    if (std::abs(v) < 1e-9) v = 0.0;
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}
std::string vec(const glm::vec3& v) { return "(" + num(v.x) + ", " + num(v.y) + ", " + num(v.z) + ")"; }
std::string vec(const glm::vec4& v) {
    return "(" + num(v.x) + ", " + num(v.y) + ", " + num(v.z) + ", " + num(v.w) + ")";
}
std::string degrees(float radians) { return num(std::round(glm::degrees(radians) * 10.0f) / 10.0f) + "°"; }

// "1 triangle", "2 triangles".
std::string count(std::size_t n, const char* noun) { return std::to_string(n) + " " + noun + (n == 1 ? "" : "s"); }

std::string vertex_count(std::size_t n) { return std::to_string(n) + (n == 1 ? " vertex" : " vertices"); }

void line(const std::string& text) { std::printf("%s\n", text.c_str()); }

void more(std::size_t count) {
    if (count > max_listed) line("    ... and " + std::to_string(count - max_listed) + " more");
}

const char* mode_name(Material::AlphaMode m) {
    switch (m) {
        case Material::AlphaMode::opaque:
            return "OPAQUE";
        case Material::AlphaMode::mask:
            return "MASK";
        case Material::AlphaMode::blend:
            return "BLEND";
    }
    return "?";
}

const char* wrap_name(TextureImage::Wrap w) {
    switch (w) {
        case TextureImage::Wrap::repeat:
            return "repeat";
        case TextureImage::Wrap::clamp_to_edge:
            return "clamp";
        case TextureImage::Wrap::mirrored_repeat:
            return "mirror";
        case TextureImage::Wrap::clamp_to_border:
            return "border";
    }
    return "?";
}

const char* light_type(ModelLight::Type t) {
    switch (t) {
        case ModelLight::Type::directional:
            return "directional";
        case ModelLight::Type::point:
            return "point";
        case ModelLight::Type::spot:
            return "spot";
    }
    return "?";
}

std::string material_name(const Model& m, int index) {
    if (index < 0 || std::size_t(index) >= m.materials.size()) return "default material";
    return "material " + std::to_string(index) + " '" + m.materials[std::size_t(index)].name + "'";
}

void print_meshes(const Model& m) {
    std::size_t vertices = 0;
    for (const Mesh& mesh : m.meshes) vertices += mesh.positions.size();
    line("  meshes     " + std::to_string(m.meshes.size()) + " (" + vertex_count(vertices) + "), " +
         count(m.instances.size(), "instance") + " in the scene");
    for (std::size_t i = 0; i < m.meshes.size() && i < max_listed; ++i) {
        const Mesh& mesh = m.meshes[i];
        std::string attributes = "POSITION";
        attributes += mesh.normals.empty() ? " (no normals: flat-shaded)" : ", NORMAL";
        if (!mesh.texcoords.empty()) attributes += ", TEXCOORD_0";
        if (!mesh.colors.empty()) attributes += ", COLOR_0";
        line("    " + std::to_string(i) + " '" + mesh.name + "': " + count(mesh.triangle_count(), "triangle") + ", " +
             vertex_count(mesh.positions.size()) + ", " + attributes + "; " + material_name(m, mesh.material));
    }
    more(m.meshes.size());
    std::size_t mirrored = 0;
    for (const MeshInstance& inst : m.instances) mirrored += inst.mirrored();
    line("  triangles  " + std::to_string(m.triangle_count()) + " drawn" +
         (mirrored ? " (" + count(mirrored, "mirrored instance") + ": front faces flipped)" : ""));
    if (m.line_meshes.empty()) return;
    line("  lines      " + std::to_string(m.line_meshes.size()) + " point and line primitives");
    for (std::size_t i = 0; i < m.line_meshes.size() && i < max_listed; ++i) {
        const LineMesh& lines = m.line_meshes[i];
        line("    " + std::to_string(i) + " '" + lines.name + "': " +
             (lines.points ? count(lines.indices.size(), "point") : count(lines.indices.size() / 2, "segment")));
    }
    more(m.line_meshes.size());
}

void print_animations(const Model& m) {
    if (m.animations.empty()) return;
    line("  animations " + std::to_string(m.animations.size()) + " (a sequence plays the first; --animation)");
    for (std::size_t i = 0; i < m.animations.size() && i < max_listed; ++i) {
        const Animation& a = m.animations[i];
        line("    " + std::to_string(i) + " '" + a.name + "': " + count(a.channels.size(), "node channel") + ", " +
             num(a.duration) + " s");
    }
    more(m.animations.size());
}

void print_materials(const Model& m) {
    line("  materials  " + std::to_string(m.materials.size()));
    for (std::size_t i = 0; i < m.materials.size() && i < max_listed; ++i) {
        const Material& mat = m.materials[i];
        std::string text =
            "    " + std::to_string(i) + " '" + mat.name + "': base colour " + vec(mat.base_color_factor);
        if (mat.base_color_texture >= 0) text += " x texture " + std::to_string(mat.base_color_texture);
        if (mat.unlit) {
            text += ", unlit";
        } else {
            text += ", metallic " + num(mat.metallic_factor) + " roughness " + num(mat.roughness_factor);
            if (mat.metallic_roughness_texture >= 0)
                text += " x texture " + std::to_string(mat.metallic_roughness_texture);
            if (mat.specular_factor != 1.0f) text += ", specular " + num(mat.specular_factor);
        }
        if (mat.normal_texture >= 0) text += ", normal texture " + std::to_string(mat.normal_texture);
        if (mat.occlusion_texture >= 0) text += ", occlusion texture " + std::to_string(mat.occlusion_texture);
        if (mat.emissive_factor != glm::vec3(0.0f))
            text += ", emissive " + vec(mat.emissive_factor * mat.emissive_strength) +
                    (mat.emissive_texture >= 0 ? " x texture " + std::to_string(mat.emissive_texture) : "");
        text += std::string(", ") + mode_name(mat.alpha_mode);
        if (mat.alpha_mode == Material::AlphaMode::mask) text += " cutoff " + num(mat.alpha_cutoff);
        text += mat.double_sided ? ", double-sided" : ", one-sided";
        if (mat.sigma_t) text += "; volume sigma_t " + vec(*mat.sigma_t) + "/m (not used for models)";
        line(text);
    }
    more(m.materials.size());
    line("  textures   " + std::to_string(m.textures.size()));
    for (std::size_t i = 0; i < m.textures.size() && i < max_listed; ++i) {
        const TextureImage& t = m.textures[i];
        line("    " + std::to_string(i) + " " + t.source + ": " + std::to_string(t.width) + "x" +
             std::to_string(t.height) + (t.srgb ? ", sRGB" : ", linear") + ", wrap " + wrap_name(t.wrap_s) + "/" +
             wrap_name(t.wrap_t));
    }
    more(m.textures.size());
}

void print_cameras_and_lights(const Model& m) {
    line("  cameras    " + std::to_string(m.cameras.size()) +
         (m.cameras.empty() ? "" : " (use: render --camera NAME|INDEX)"));
    for (std::size_t i = 0; i < m.cameras.size() && i < max_listed; ++i) {
        const ModelCamera& c = m.cameras[i];
        std::string text = "    " + std::to_string(i) + " '" + c.name + "': ";
        if (c.perspective)
            text += "perspective, yfov " + degrees(c.yfov_radians) + (c.aspect > 0 ? ", aspect " + num(c.aspect) : "") +
                    ", near " + num(c.znear) + ", far " + (c.zfar > 0 ? num(c.zfar) : std::string("infinite"));
        else
            text += "orthographic, xmag " + num(c.xmag) + ", ymag " + num(c.ymag) + ", near " + num(c.znear) +
                    ", far " + num(c.zfar);
        line(text + ", at " + vec(glm::vec3(c.world[3])));
    }
    more(m.cameras.size());
    line("  lights     " + std::to_string(m.lights.size()) +
         (m.lights.empty() ? "" : " (KHR_lights_punctual; with --stage the first downward directional one casts the shadow)"));
    for (std::size_t i = 0; i < m.lights.size() && i < max_listed; ++i) {
        const ModelLight& l = m.lights[i];
        std::string text = "    " + std::to_string(i) + " '" + l.name + "': " + light_type(l.type) + ", colour " +
                           vec(l.color) + ", intensity " + num(l.intensity);
        if (l.type != ModelLight::Type::directional) text += ", at " + vec(l.position);
        if (l.type != ModelLight::Type::point) text += ", pointing " + vec(l.direction);
        if (l.type == ModelLight::Type::spot) text += ", cone " + degrees(l.inner_cone) + ".." + degrees(l.outer_cone);
        line(text);
    }
    more(m.lights.size());
}

}  // namespace

CLI::App* add_info_command(CLI::App& app, InfoArgs& a) {
    CLI::App* cmd = app.add_subcommand("info", "show what a model file contains and what of it rasterkit uses");
    cmd->add_option("file", a.file, "model file: .gltf, .glb or .obj")->required();
    cmd->footer("\nExample: rasterkit info model.glb");
    return cmd;
}

void run_info(const InfoArgs& a) {
    const Model m = load_model(a.file);  // a ModelError is the one-line error
    line(a.file);
    print_meshes(m);
    print_materials(m);
    print_cameras_and_lights(m);
    print_animations(m);
    const glm::vec3 size = m.bounds_max - m.bounds_min;
    line("  bounds     " + vec(m.bounds_min) + " .. " + vec(m.bounds_max) + ", size " + vec(size) + ", centre " +
         vec(0.5f * (m.bounds_min + m.bounds_max)));
    const bool uses_volume =
        std::any_of(m.materials.begin(), m.materials.end(), [](const Material& mat) { return mat.sigma_t.has_value(); });
    line("  warnings   " + std::to_string(m.warnings.size()));
    for (const std::string& w : m.warnings) line("    " + w);
    line(
        "  rasterkit renders: every triangle of the scene's meshes with POSITION, NORMAL (flat normals when "
        "missing), TANGENT (generated when missing), TEXCOORD_0/1 and COLOR_0; glTF metallic-roughness with "
        "base colour, metallic-roughness, normal, occlusion and emissive textures, KHR_texture_transform, "
        "KHR_materials_emissive_strength, KHR_materials_unlit; OPAQUE, MASK and BLEND; double-sided; the "
        "samplers' wraps and filters; KHR_lights_punctual and an environment's image light; the cameras; "
        "points and lines (unlit); KHR_draco_mesh_compression, EXT_meshopt_compression, KHR_mesh_quantization; "
        "node animations (translation, rotation, scale). Not used: " +
        std::string(uses_volume ? "KHR_materials_volume (checked and listed above); " : "") +
        "skins, morph targets, animated cameras and lights, and accessor min/max (not read, so not checked).");
}

}  // namespace rk::cli
