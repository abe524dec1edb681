// Model loading: the glTF and OBJ loaders of scenes/, on the files of tests/data/models/
// (well-formed, written by tests/data/make_models.py) and tests/data/bad/ (one defect each).
#include "scenes/model/model.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

const std::string models_dir = std::string(RASTERKIT_SOURCE_DIR) + "/tests/data/models/";
const std::string bad_dir = std::string(RASTERKIT_SOURCE_DIR) + "/tests/data/bad/";

// A scratch directory for files the tests generate.
std::string scratch_dir() {
    const std::string dir = std::string(RASTERKIT_BINARY_DIR) + "/model_loading_scratch/";
    std::filesystem::create_directories(dir);
    return dir;
}

void write_file(const std::string& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
}

glm::vec3 transform(const glm::mat4& m, const glm::vec3& p) { return glm::vec3(m * glm::vec4(p, 1.0f)); }

void check_near(const glm::vec3& a, const glm::vec3& b) {
    CHECK(a.x == doctest::Approx(b.x).epsilon(1e-5));
    CHECK(a.y == doctest::Approx(b.y).epsilon(1e-5));
    CHECK(a.z == doctest::Approx(b.z).epsilon(1e-5));
}

// Twice the signed area of each triangle in the xy plane: > 0 = counter-clockwise.
void check_all_ccw_in_xy(const rk::Mesh& mesh) {
    REQUIRE(mesh.indices.size() % 3 == 0);
    for (std::size_t i = 0; i < mesh.indices.size(); i += 3) {
        const glm::vec3 a = mesh.positions[mesh.indices[i]];
        const glm::vec3 b = mesh.positions[mesh.indices[i + 1]];
        const glm::vec3 c = mesh.positions[mesh.indices[i + 2]];
        const float area2 = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
        INFO("mesh ", mesh.name, " triangle ", i / 3);
        CHECK(area2 > 0.0f);
    }
}

const rk::Mesh& mesh_named(const rk::Model& model, const std::string& name) {
    for (const rk::Mesh& mesh : model.meshes)
        if (mesh.name == name) return mesh;
    FAIL("no mesh named ", name);
    return model.meshes.front();
}

bool has_warning(const rk::Model& model, const std::string& phrase) {
    for (const std::string& w : model.warnings)
        if (w.find(phrase) != std::string::npos) return true;
    return false;
}

// The 2x2 PNG written by make_models.py, top row first.
const std::vector<std::uint8_t> checker_rgba = {255, 0, 0, 255, 0, 255, 0, 128, 0, 0, 255, 255, 255, 255, 255, 0};

}  // namespace

TEST_CASE("glTF with an external .bin: node hierarchy, TRS order and bounds") {
    const rk::Model model = rk::load_model(models_dir + "hierarchy.gltf");
    CHECK(model.warnings.empty());
    REQUIRE(model.meshes.size() == 1);
    REQUIRE(model.instances.size() == 1);
    const rk::Mesh& quad = model.meshes[0];
    CHECK(quad.name == "Quad");
    CHECK(quad.positions == std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
    CHECK(quad.normals == std::vector<glm::vec3>(4, glm::vec3(0, 0, 1)));
    CHECK(quad.texcoords == std::vector<glm::vec2>{{0, 1}, {1, 1}, {1, 0}, {0, 0}});
    CHECK(quad.colors.empty());
    CHECK(quad.indices == std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3});
    CHECK(quad.material == 0);
    CHECK(model.triangle_count() == 2);

    // world = T(10,0,0) R_z(90°) S(2) · T(0,1,0): scale first, then rotate, then translate.
    const rk::MeshInstance& instance = model.instances[0];
    CHECK_FALSE(instance.mirrored());
    check_near(transform(instance.world, {0, 0, 0}), {8, 0, 0});
    check_near(transform(instance.world, {1, 0, 0}), {8, 2, 0});
    check_near(transform(instance.world, {1, 1, 0}), {6, 2, 0});
    check_near(transform(instance.world, {0, 1, 0}), {6, 0, 0});
    check_near(model.bounds_min, {6, 0, 0});
    check_near(model.bounds_max, {8, 2, 0});
}

TEST_CASE("glTF cameras: perspective and orthographic, placed by their nodes") {
    const rk::Model model = rk::load_model(models_dir + "hierarchy.gltf");
    REQUIRE(model.cameras.size() == 2);
    const rk::ModelCamera& lens = model.cameras[0];
    CHECK(lens.name == "Lens");
    CHECK(lens.perspective);
    CHECK(lens.yfov_radians == doctest::Approx(0.8f));
    CHECK(lens.aspect == doctest::Approx(1.5f));
    CHECK(lens.znear == doctest::Approx(0.1f));
    CHECK(lens.zfar == doctest::Approx(100.0f));
    check_near(glm::vec3(lens.world[3]), {0, 0, 5});
    check_near(transform(lens.view_matrix(), {0, 0, 5}), {0, 0, 0});
    check_near(transform(lens.view_matrix(), {0, 0, 0}), {0, 0, -5});  // in front: -Z

    const rk::ModelCamera& ortho = model.cameras[1];
    CHECK(ortho.name == "OrthoNode");  // an unnamed camera takes its node's name
    CHECK_FALSE(ortho.perspective);
    CHECK(ortho.xmag == 2.0f);
    CHECK(ortho.ymag == 1.0f);
    CHECK(ortho.znear == doctest::Approx(0.01f));
    CHECK(ortho.zfar == 50.0f);
}

TEST_CASE("KHR_lights_punctual: spot and directional lights, direction = node -Z") {
    const rk::Model model = rk::load_model(models_dir + "hierarchy.gltf");
    REQUIRE(model.lights.size() == 2);
    const rk::ModelLight& spot = model.lights[0];
    CHECK(spot.name == "Spot");
    CHECK(spot.type == rk::ModelLight::Type::spot);
    CHECK(spot.color == glm::vec3(1.0f, 0.5f, 0.25f));
    CHECK(spot.intensity == 20.0f);
    CHECK(spot.range == 10.0f);
    CHECK(spot.inner_cone == doctest::Approx(0.2f));
    CHECK(spot.outer_cone == doctest::Approx(0.6f));
    check_near(spot.position, {0, 3, 0});
    check_near(spot.direction, {0, -1, 0});  // -90° about X turns -Z into -Y

    const rk::ModelLight& sun = model.lights[1];
    CHECK(sun.name == "SunNode");
    CHECK(sun.type == rk::ModelLight::Type::directional);
    CHECK(sun.intensity == 3.0f);
    CHECK(sun.range == 0.0f);
    CHECK(sun.color == glm::vec3(1.0f));
    check_near(sun.direction, {0, 0, -1});
}

TEST_CASE("glTF materials: factors, alpha modes, texture and KHR_materials_volume") {
    const rk::Model model = rk::load_model(models_dir + "hierarchy.gltf");
    REQUIRE(model.materials.size() == 2);
    const rk::Material& checker = model.materials[0];
    CHECK(checker.name == "Checker");
    CHECK(checker.base_color_factor == glm::vec4(1.0f, 0.5f, 0.25f, 1.0f));
    CHECK(checker.alpha_mode == rk::Material::AlphaMode::mask);
    CHECK(checker.alpha_cutoff == doctest::Approx(0.3f));
    CHECK(checker.double_sided);
    CHECK_FALSE(checker.sigma_t.has_value());
    REQUIRE(checker.base_color_texture == 0);

    REQUIRE(model.textures.size() == 1);
    const rk::TextureImage& texture = model.textures[0];
    CHECK(texture.width == 2);
    CHECK(texture.height == 2);
    CHECK(texture.srgb);
    CHECK(texture.rgba8 == checker_rgba);  // straight alpha, top row first
    CHECK(texture.wrap_s == rk::TextureImage::Wrap::clamp_to_edge);
    CHECK(texture.wrap_t == rk::TextureImage::Wrap::mirrored_repeat);
    CHECK(texture.source.find("checker.png") != std::string::npos);

    // sigma_t = -ln(attenuationColor) / attenuationDistance, per channel.
    const rk::Material& glass = model.materials[1];
    CHECK(glass.name == "Glass");
    CHECK(glass.alpha_mode == rk::Material::AlphaMode::blend);
    CHECK_FALSE(glass.double_sided);
    CHECK(glass.base_color_texture == -1);
    CHECK(glass.base_color_factor == glm::vec4(1.0f));
    REQUIRE(glass.sigma_t.has_value());
    CHECK(glass.sigma_t->x == doctest::Approx(-std::log(0.5) / 2.0));
    CHECK(glass.sigma_t->y == doctest::Approx(-std::log(0.25) / 2.0));
    CHECK(glass.sigma_t->z == 0.0f);  // attenuationColor 1: no absorption
}

TEST_CASE("glTF with a data: URI buffer: strip and fan winding, index and colour conversion") {
    const rk::Model model = rk::load_model(models_dir + "primitives.gltf");
    REQUIRE(model.meshes.size() == 4);  // the LINES primitive is a line mesh
    REQUIRE(model.line_meshes.size() == 1);
    CHECK_FALSE(model.line_meshes[0].points);
    CHECK(model.line_meshes[0].indices.size() % 2 == 0);
    CHECK(model.triangle_count() == 3 + 3 + 1 + 1);

    SUBCASE("TRIANGLE_STRIP: p_i = {v_i, v_i+(1+i%2), v_i+(2-i%2)}, u16 normalized VEC3 colour") {
        const rk::Mesh& strip = mesh_named(model, "Strip");
        CHECK(strip.indices == std::vector<std::uint32_t>{0, 1, 2, 1, 3, 2, 2, 3, 4});
        check_all_ccw_in_xy(strip);
        REQUIRE(strip.colors.size() == 5);
        CHECK(strip.colors[0] == glm::vec4(0.0f, 1.0f, 32768.0f / 65535.0f, 1.0f));  // VEC3: a = 1
        CHECK(strip.normals.empty());
        CHECK(strip.texcoords.empty());
        CHECK(strip.material == -1);
    }
    SUBCASE("a PNG in a data: URI") {
        REQUIRE(model.materials.size() == 1);
        CHECK(mesh_named(model, "Fan").material == 0);
        REQUIRE(model.materials[0].base_color_texture == 0);
        REQUIRE(model.textures.size() == 1);
        CHECK(model.textures[0].rgba8 == checker_rgba);
    }
    SUBCASE("TRIANGLE_FAN through u8 indices: p_i = {v_i+1, v_i+2, v_0}") {
        const rk::Mesh& fan = mesh_named(model, "Fan");
        // Index list [4, 0, 1, 2, 3]: triangles {0,1,4}, {1,2,4}, {2,3,4}.
        CHECK(fan.indices == std::vector<std::uint32_t>{0, 1, 4, 1, 2, 4, 2, 3, 4});
        check_all_ccw_in_xy(fan);
        // Interleaved u8 COLOR_0 and TEXCOORD_0 in one view with byteStride 8: c / 255.
        REQUIRE(fan.colors.size() == 5);
        CHECK(fan.colors[0] == glm::vec4(1, 0, 0, 1));
        CHECK(fan.colors[3] == glm::vec4(51.0f / 255.0f, 102.0f / 255.0f, 153.0f / 255.0f, 204.0f / 255.0f));
        CHECK(fan.colors[4] == glm::vec4(1, 1, 1, 0));
        REQUIRE(fan.texcoords.size() == 5);
        CHECK(fan.texcoords[0] == glm::vec2(0, 1));
        CHECK(fan.texcoords[2] == glm::vec2(1, 0));
        CHECK(fan.texcoords[4] == glm::vec2(51.0f / 255.0f, 102.0f / 255.0f));
    }
    SUBCASE("u32 indices and float colours; a mesh with two primitives") {
        const rk::Mesh& mixed = mesh_named(model, "Mixed#1");
        CHECK(mixed.indices == std::vector<std::uint32_t>{2, 1, 0});
        CHECK(mixed.colors == std::vector<glm::vec4>(3, glm::vec4(0.25f, 0.5f, 0.75f, 1.0f)));
    }
    SUBCASE("sparse accessor without a bufferView: zeros, then substituted elements") {
        const rk::Mesh& sparse = mesh_named(model, "Sparse");
        CHECK(sparse.positions == std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
        CHECK(sparse.indices == std::vector<std::uint32_t>{0, 1, 2});  // non-indexed: 0..n-1
    }
    SUBCASE("node matrix (column-major) and bounds") {
        // No "scene" property: scene 0 is used. Node 0's matrix scales by 2 then moves (1, 2, 3).
        REQUIRE(model.instances.size() == 4);
        const rk::MeshInstance& strip = model.instances[0];
        CHECK(model.meshes[std::size_t(strip.mesh)].name == "Strip");
        CHECK(transform(strip.world, {1, 0, 0}) == glm::vec3(3, 2, 3));
        CHECK(model.bounds_min == glm::vec3(-1, 0, 0));
        CHECK(model.bounds_max == glm::vec3(3, 6, 3));
    }
}

TEST_CASE("GLB: BIN chunk buffer, PNG in a bufferView, mirrored instance") {
    const rk::Model model = rk::load_model(models_dir + "textured.glb");
    CHECK(model.warnings.empty());
    REQUIRE(model.meshes.size() == 1);
    const rk::Mesh& triangle = model.meshes[0];
    CHECK(triangle.positions == std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    CHECK(triangle.texcoords == std::vector<glm::vec2>{{0, 0}, {1, 0}, {0, 1}});
    CHECK(triangle.indices == std::vector<std::uint32_t>{0, 1, 2});
    REQUIRE(model.materials.size() == 1);
    REQUIRE(model.materials[0].base_color_texture == 0);
    REQUIRE(model.textures.size() == 1);
    CHECK(model.textures[0].rgba8 == checker_rgba);
    CHECK(model.textures[0].wrap_s == rk::TextureImage::Wrap::repeat);  // no sampler: repeat
    REQUIRE(model.instances.size() == 1);
    CHECK(model.instances[0].mirrored());  // scale (1, 1, -1): determinant < 0 (glTF §3.7.4)
    CHECK(model.bounds_min == glm::vec3(0, 0, 0));
    CHECK(model.bounds_max == glm::vec3(1, 1, 0));
}

TEST_CASE("the extension is matched case-insensitively") {
    const std::string upper = scratch_dir() + "TEXTURED.GLB";
    std::filesystem::copy_file(models_dir + "textured.glb", upper, std::filesystem::copy_options::overwrite_existing);
    const rk::Model model = rk::load_model(upper);
    CHECK(model.triangle_count() == 1);
    CHECK(model.path == upper);
}

TEST_CASE("OBJ with MTL: materials, triangulation, deduplication, texcoord flip") {
    const rk::Model model = rk::load_model(models_dir + "panel.obj");
    REQUIRE(model.materials.size() == 2);
    const rk::Material& red = model.materials[0];
    CHECK(red.name == "Red");
    CHECK(red.base_color_factor == glm::vec4(1, 0, 0, 1));
    CHECK(red.alpha_mode == rk::Material::AlphaMode::opaque);
    REQUIRE(red.base_color_texture == 0);
    const rk::Material& glass = model.materials[1];
    CHECK(glass.name == "Glass");
    CHECK(glass.base_color_factor == glm::vec4(0.5f, 0.5f, 1.0f, 0.25f));  // Kd, d
    CHECK(glass.alpha_mode == rk::Material::AlphaMode::blend);             // d < 1
    CHECK(glass.base_color_texture == -1);
    REQUIRE(model.textures.size() == 1);  // map_Kd, relative to the MTL
    CHECK(model.textures[0].rgba8 == checker_rgba);
    CHECK(has_warning(model, "line and point elements"));

    REQUIRE(model.meshes.size() == 4);
    REQUIRE(model.instances.size() == 4);
    for (const rk::MeshInstance& instance : model.instances) CHECK(instance.world == glm::mat4(1.0f));
    for (const rk::Mesh& mesh : model.meshes) check_all_ccw_in_xy(mesh);

    const rk::Mesh& red_quad = mesh_named(model, "Panel/Red");
    CHECK(red_quad.material == 0);
    CHECK(red_quad.positions.size() == 4);  // a quad: 4 distinct (v, vt, vn), 2 triangles
    CHECK(red_quad.indices.size() == 6);
    CHECK(red_quad.normals == std::vector<glm::vec3>(4, glm::vec3(0, 0, 1)));

    // Relative indices -5 -2 -1 -4 after 6 vertices = vertices 2 5 6 3.
    const rk::Mesh& glass_quad = mesh_named(model, "Panel/Glass");
    CHECK(glass_quad.material == 1);
    std::vector<glm::vec3> sorted = glass_quad.positions;
    std::sort(sorted.begin(), sorted.end(),
              [](const glm::vec3& a, const glm::vec3& b) { return a.x != b.x ? a.x < b.x : a.y < b.y; });
    CHECK(sorted == std::vector<glm::vec3>{{1, 0, 0}, {1, 1, 0}, {2, 0, 0}, {2, 1, 0}});

    // f 1/1/1 2/2/1 3/3/1 and f 1/5/1 3/3/1 4/4/1: vertex 1 appears with two texcoords.
    const rk::Mesh& shared = mesh_named(model, "Shared");
    CHECK(shared.positions.size() == 5);
    CHECK(shared.indices == std::vector<std::uint32_t>{0, 1, 2, 3, 2, 4});
    CHECK(shared.positions[0] == shared.positions[3]);
    // OBJ's v runs up from the bottom of the image; rk uses glTF's top-left origin: v' = 1 - v.
    CHECK(shared.texcoords[0] == glm::vec2(0, 1));
    CHECK(shared.texcoords[2] == glm::vec2(1, 0));
    CHECK(shared.texcoords[3] == glm::vec2(0.25f, 0.25f));

    const rk::Mesh& pentagon = mesh_named(model, "Pentagon");
    CHECK(pentagon.indices.size() == 9);
    CHECK(pentagon.normals.empty());
    CHECK(pentagon.texcoords.empty());

    CHECK(model.bounds_min == glm::vec3(-0.5f, -2, 0));
    CHECK(model.bounds_max == glm::vec3(2, 1, 0));
}

TEST_CASE("a missing texture is a warning, not an error") {
    const std::string dir = scratch_dir();
    std::filesystem::copy_file(models_dir + "hierarchy.bin", dir + "hierarchy.bin",
                               std::filesystem::copy_options::overwrite_existing);
    write_file(dir + "missing_texture.gltf", R"({
    "asset": {"version": "2.0"},
    "buffers": [{"uri": "hierarchy.bin", "byteLength": 140}],
    "bufferViews": [{"buffer": 0, "byteLength": 48},
                    {"buffer": 0, "byteOffset": 128, "byteLength": 12}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3"},
                  {"bufferView": 1, "componentType": 5123, "count": 6, "type": "SCALAR"}],
    "images": [{"uri": "no%20such%20image.png"}],
    "textures": [{"source": 0}],
    "materials": [{"name": "Lost", "pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "material": 0}]}],
    "nodes": [{"mesh": 0}],
    "scenes": [{"nodes": [0]}]
  })");
    const rk::Model model = rk::load_model(dir + "missing_texture.gltf");
    REQUIRE(model.materials.size() == 1);
    CHECK(model.materials[0].base_color_texture == -1);
    CHECK(model.textures.empty());
    CHECK(has_warning(model, "no such image.png"));  // percent-decoded
    CHECK(has_warning(model, "file not found"));
}

TEST_CASE("OBJ: every library of every mtllib line is read once, in order") {
    // tinyobjloader alone stops at the first library of a line that it can read; the loader
    // reads them all (glTF-like: every material the file names is there).
    const std::string dir = scratch_dir();
    write_file(dir + "one.mtl", "newmtl A\nKd 1 0 0\n");
    write_file(dir + "two.mtl", "newmtl B\nKd 0 1 0\n");
    write_file(dir + "three.mtl", "newmtl C\nKd 0 0 1\n");
    write_file(dir + "libraries.obj",
               "mtllib one.mtl two.mtl\n"
               "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
               "mtllib three.mtl one.mtl\n"
               "usemtl C\nf 1 2 3\n");
    const rk::Model model = rk::load_model(dir + "libraries.obj");
    REQUIRE(model.materials.size() == 3);
    CHECK(model.materials[0].name == "A");
    CHECK(model.materials[1].name == "B");
    CHECK(model.materials[2].name == "C");
    REQUIRE(model.meshes.size() == 1);
    CHECK(model.meshes[0].material == 2);
    CHECK(model.warnings.empty());
}

TEST_CASE("OBJ: a concave face is triangulated without a fan across its notch; vertex colours become COLOR_0") {
    // A 4×3 rectangle with a notch down to (2, 1) at the top, counter-clockwise; the notch's
    // corner (2, 1) is reflex. Area 8 (shoelace). A fan from the first corner would cover the
    // notch with a clockwise triangle: its unsigned areas would sum to 10.
    const std::string dir = scratch_dir();
    write_file(dir + "notch.obj",
               "v 0 0 0 1 0 0\nv 4 0 0 0 1 0\nv 4 3 0 0 0 1\nv 2 1 0 1 1 1\nv 0 3 0 0.5 0.5 0.5\n"
               "f 1 2 3 4 5\n");
    const rk::Model model = rk::load_model(dir + "notch.obj");
    REQUIRE(model.meshes.size() == 1);
    const rk::Mesh& mesh = model.meshes[0];
    REQUIRE(mesh.indices.size() == 9);  // 3 triangles
    check_all_ccw_in_xy(mesh);
    float area = 0.0f;
    for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
        const glm::vec3 a = mesh.positions[mesh.indices[t]], b = mesh.positions[mesh.indices[t + 1]],
                        c = mesh.positions[mesh.indices[t + 2]];
        area += 0.5f * std::abs((b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y));
    }
    CHECK(area == 8.0f);
    REQUIRE(mesh.colors.size() == mesh.positions.size());
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        const glm::vec3 p = mesh.positions[i];
        const glm::vec4 expected = p == glm::vec3(0, 0, 0)   ? glm::vec4(1, 0, 0, 1)
                                   : p == glm::vec3(4, 0, 0) ? glm::vec4(0, 1, 0, 1)
                                   : p == glm::vec3(4, 3, 0) ? glm::vec4(0, 0, 1, 1)
                                   : p == glm::vec3(2, 1, 0) ? glm::vec4(1, 1, 1, 1)
                                                             : glm::vec4(0.5f, 0.5f, 0.5f, 1);
        CHECK(mesh.colors[i] == expected);
    }
    // Without colours on every v line, none.
    write_file(dir + "some_colours.obj", "v 0 0 0 1 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    CHECK(rk::load_model(dir + "some_colours.obj").meshes[0].colors.empty());
}

TEST_CASE("OBJ: a missing MTL and a mix of corners with and without normals are warnings") {
    const std::string dir = scratch_dir();
    write_file(dir + "partial.obj",
               "mtllib nope.mtl\n"
               "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvn 0 0 1\n"
               "usemtl Missing\n"
               "f 1//1 2//1 3//1\n"
               "f 2 4 3\n");
    const rk::Model model = rk::load_model(dir + "partial.obj");
    CHECK(has_warning(model, "material library 'nope.mtl' not found"));
    CHECK(has_warning(model, "only some face vertices have normals"));
    CHECK(model.materials.empty());
    REQUIRE(model.meshes.size() == 1);
    CHECK(model.meshes[0].material == -1);
    CHECK(model.meshes[0].normals.empty());
    CHECK(model.meshes[0].positions.size() == 6);  // deduplicated by (v, vt, vn): 2//1 != 2
    CHECK(model.triangle_count() == 2);
}

TEST_CASE("a GLB named .gltf is read as a GLB") {
    const std::string misnamed = scratch_dir() + "misnamed.gltf";
    std::filesystem::copy_file(models_dir + "textured.glb", misnamed,
                               std::filesystem::copy_options::overwrite_existing);
    const rk::Model model = rk::load_model(misnamed);
    CHECK(model.triangle_count() == 1);
    CHECK(has_warning(model, "binary GLB despite its .gltf extension"));
}

TEST_CASE("deep and cyclic node hierarchies neither overflow the stack nor hang") {
    // A chain of 100000 nodes, each translating by (1, 0, 0), with the mesh at the bottom.
    constexpr int depth = 100000;
    const std::string dir = scratch_dir();
    std::filesystem::copy_file(models_dir + "hierarchy.bin", dir + "hierarchy.bin",
                               std::filesystem::copy_options::overwrite_existing);
    auto write_chain = [&](const std::string& name, bool close_loop) {
        std::string nodes;
        for (int i = 0; i < depth; ++i) {
            const bool last = i == depth - 1;
            nodes += std::string(i ? "," : "") + "{\"translation\":[1,0,0]";
            if (!last) nodes += ",\"children\":[" + std::to_string(i + 1) + "]";
            if (last && close_loop) nodes += ",\"children\":[0]";
            if (last) nodes += ",\"mesh\":0";
            nodes += "}";
        }
        write_file(dir + name, R"({"asset": {"version": "2.0"},
      "buffers": [{"uri": "hierarchy.bin", "byteLength": 140}],
      "bufferViews": [{"buffer": 0, "byteLength": 48}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
      "nodes": [)" + nodes + R"(],
      "scenes": [{"nodes": [)" + (close_loop ? "" : "0") +
                                   R"(]}]})");
    };
    write_chain("chain.gltf", false);
    const rk::Model model = rk::load_model(dir + "chain.gltf");
    REQUIRE(model.instances.size() == 1);
    CHECK(model.instances[0].world[3].x == float(depth));

    write_chain("loop.gltf", true);
    try {
        rk::load_model(dir + "loop.gltf");
        FAIL("a cyclic hierarchy loaded");
    } catch (const rk::ModelError& e) {
        CHECK(std::string(e.what()).find("is its own ancestor") != std::string::npos);
    }
}

TEST_CASE("every malformed input is a one-line ModelError naming the file and the defect") {
    struct Case {
        const char* file;
        const char* phrase;
    };
    const Case cases[] = {
        {"does_not_exist.gltf", "no such file"},
        {"directory.gltf", "is a directory"},
        {"empty.gltf", "the file is empty"},
        {"empty.obj", "the file is empty"},
        {"model.fbx", "unsupported file extension '.fbx' (supported: .gltf, .glb, .obj)"},
        {"truncated.glb", "tinygltf (GLB): Invalid glTF binary"},
        {"bad_magic.glb", "tinygltf (GLB): Invalid magic"},
        {"malformed_json.gltf", "malformed JSON"},
        {"wrong_types.gltf", "contains no triangles"},
        {"wrong_field_type.gltf", "tinygltf: 'count' property is not a positive integer"},
        {"version_1.gltf", "glTF 1.0 is not supported (glTF 2.0 needed)"},
        {"required_extension.gltf", "requires the extension KHR_texture_basisu (Basis Universal (KTX2) textures)"},
        {"bad_reference.gltf", "refers to accessor 9"},
        {"index_out_of_range.gltf", "index out of range"},
        {"accessor_past_end.gltf", "reads past the end of buffer view 0"},
        {"bufferview_past_buffer.gltf", "extends past the end of buffer 0"},
        {"wrong_component_type.gltf", "it must be FLOAT"},
        {"missing_bin.gltf", "'nowhere.bin': file not found"},
        {"short_bin.gltf", "requestedBytes 42, but got 20"},
        {"nan_position.gltf", "is not finite (1, nan, 0)"},
        {"inf_position.gltf", "is not finite (1, inf, 0)"},
        {"recursive_nodes.gltf", "is its own ancestor"},
        {"self_child.gltf", "is its own ancestor"},
        {"two_parents.gltf", "is a child of both node 0 and node 1"},
        {"no_triangles.gltf", "contains no triangles"},
        {"bad_face_index.obj", "line 4: face refers to vertex 7"},
        {"bad_number.obj", "line 2: malformed vertex position"},
        {"nan_vertex.obj", "line 2: vertex position 'v nan 0 0' is not finite"},
        {"short_face.obj", "a face needs at least 3"},
        {"zero_index.obj", "OBJ indices start at 1"},
        {"no_faces.obj", "contains no triangles"},
    };
    for (const Case& c : cases) {
        const std::string path = bad_dir + c.file;
        INFO("file: ", c.file);
        try {
            rk::load_model(path);
            FAIL("loaded without an error");
        } catch (const rk::ModelError& e) {
            const std::string message = e.what();
            INFO("message: ", message);
            CHECK(message.rfind(path + ": ", 0) == 0);  // starts with the file name
            CHECK(message.find(c.phrase) != std::string::npos);
            CHECK(message.find('\n') == std::string::npos);
            CHECK(e.path() == path);
            CHECK(message == path + ": " + e.detail());
        }
    }
}

TEST_CASE("Model::update_bounds and triangle_count follow the instances") {
    rk::Model model;
    rk::Mesh mesh;
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {100, 100, 100}};  // last one unused
    mesh.indices = {0, 1, 2};
    model.meshes.push_back(mesh);
    model.instances.push_back({0, glm::mat4(1.0f)});
    model.instances.push_back({0, glm::mat4(1.0f) * glm::mat4(glm::vec4(1, 0, 0, 0), glm::vec4(0, 1, 0, 0),
                                                              glm::vec4(0, 0, 1, 0), glm::vec4(-5, 0, 2, 1))});
    model.update_bounds();
    CHECK(model.triangle_count() == 2);
    CHECK(model.bounds_min == glm::vec3(-5, 0, 0));
    CHECK(model.bounds_max == glm::vec3(1, 1, 2));
}
