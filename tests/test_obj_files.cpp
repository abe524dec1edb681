// OBJ files shaped like third-party ones (tests/data/third_party/, written by
// tests/data/make_third_party.py): MTL mapped the way established importers map it
// (scenes/model/input/obj_materials.h), and keyhole faces triangulated into the area they enclose
// (scenes/model/input/polygon_triangulation.h).
#include "pipeline/techniques/pbr/environment.h"
#include "scenes/model/model.h"
#include "scenes/model/input/polygon_triangulation.h"
#include "scenes/model/model_renderer.h"

#include <doctest/doctest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <numbers>
#include <string>

using namespace rk;

namespace {

const std::string dir = std::string(RASTERKIT_SOURCE_DIR) + "/tests/data/third_party/";

bool has_warning(const Model& model, const std::string& phrase) {
    for (const std::string& w : model.warnings)
        if (w.find(phrase) != std::string::npos) return true;
    return false;
}

const Material& material_named(const Model& model, const std::string& name) {
    for (const Material& m : model.materials)
        if (m.name == name) return m;
    FAIL("no material ", name);
    return model.materials.front();
}

}  // namespace

TEST_CASE("MTL: Kd is a dielectric's base colour, Ns a roughness, Ks the specular factor") {
    const Model model = load_model(dir + "skin.obj");
    const Material& skin = material_named(model, "Skin");
    CHECK(skin.base_color_factor == glm::vec4(1.0f));
    CHECK(skin.metallic_factor == 0.0f);  // not glTF's default 1: MTL has no metal without Pm
    // Ns 10: Blender's 1 − sqrt(Ns/1000).
    CHECK(skin.roughness_factor == doctest::Approx(1.0 - std::sqrt(0.01)).epsilon(1e-6));
    CHECK(skin.specular_factor == 0.0f);  // Ks 0: no specular reflection
    CHECK(skin.base_color_texture >= 0);
    CHECK(skin.alpha_mode == Material::AlphaMode::opaque);  // d 1 wins over Tr 0
    // The exporter writes both d 1 and Tr 0; tinyobjloader says that d wins. Nothing else.
    for (const std::string& w : model.warnings) CHECK(w.find("Use the value of `d`") != std::string::npos);
}

TEST_CASE("MTL: a white texture under Kd 1 comes out white (a white furnace)") {
    // Under an environment of radiance 1 everywhere, a white Lambertian surface reflects 1: the
    // Kd = 1 texture's quad must be white. As the rough metal that glTF's defaults made of it, it
    // reflected F0·A + B of the split sum, about 0.7 (the grey of the report).
    const Model model = load_model(dir + "skin.obj");
    static const pbr::PrefilteredEnvironment uniform =
        pbr::prefilter_environment(Image2D<glm::vec4>(64, 32, glm::vec4(1.0f)), 6, 128);
    ModelRenderOptions options;
    options.environment = &uniform;
    ModelView view;
    view.view = glm::lookAt(glm::vec3(0, 0, 5), glm::vec3(0), glm::vec3(0, 1, 0));
    view.projection = glm::ortho(-1.0f, 1.0f, -1.0f, 1.0f, 1.0f, 10.0f);
    view.orthographic = true;
    const RenderedFrame f = ModelRenderer(model).render(view, 16, 16, options);
    for (int y = 2; y < 14; y += 5)
        for (int x = 2; x < 14; x += 5) {
            const glm::vec4 c = f.color.at(x, y);
            INFO("pixel ", x, ", ", y);
            // SH irradiance of a constant is exact to 1.5e-5 (test_model_shading); margin 1e-4.
            CHECK(c.r == doctest::Approx(1.0).epsilon(1e-4));
            CHECK(c.g == doctest::Approx(1.0).epsilon(1e-4));
            CHECK(c.b == doctest::Approx(1.0).epsilon(1e-4));
        }
}

TEST_CASE("MTL's PBR extension: Pr, Pm, map_Pr and map_Pm, norm, Ke, Tr; map_Bump as a normal map") {
    const Model model = load_model(dir + "pbr.obj");
    const Material& brushed = material_named(model, "Brushed");
    CHECK(brushed.metallic_factor == 1.0f);                    // Pm 1
    CHECK(brushed.roughness_factor == doctest::Approx(0.35));  // Pr wins over the default Ns
    CHECK(brushed.specular_factor == doctest::Approx(0.5));    // 2·mean(Ks) = 2·0.25
    CHECK(brushed.base_color_factor == glm::vec4(0.8f, 0.7f, 0.6f, 0.75f));  // Tr 0.25 → alpha 0.75
    CHECK(brushed.alpha_mode == Material::AlphaMode::blend);
    CHECK(brushed.emissive_factor == glm::vec3(0.1f, 0.2f, 0.3f));
    REQUIRE(brushed.normal_texture >= 0);
    CHECK(brushed.normal_scale == 1.0f);
    CHECK_FALSE(model.textures[std::size_t(brushed.normal_texture)].srgb);
    // map_Pr (2×2 greys) in G, map_Pm (1×1, 200) in B, combined at 2×2, linear.
    REQUIRE(brushed.metallic_roughness_texture >= 0);
    const TextureImage& mr = model.textures[std::size_t(brushed.metallic_roughness_texture)];
    CHECK_FALSE(mr.srgb);
    REQUIRE(mr.width == 2);
    REQUIRE(mr.height == 2);
    const std::uint8_t greys[4] = {64, 128, 192, 255};
    for (int i = 0; i < 4; ++i) {
        CHECK(int(mr.rgba8[std::size_t(4 * i + 1)]) == greys[i]);
        CHECK(int(mr.rgba8[std::size_t(4 * i + 2)]) == 200);
    }
    CHECK(has_warning(model, "sheen (Ps) is not rendered"));

    const Material& bumpy = material_named(model, "Bumpy");
    CHECK(bumpy.roughness_factor == doctest::Approx(0.5));  // Ns 250: 1 − sqrt(0.25)
    CHECK(bumpy.specular_factor == doctest::Approx(1.0));   // Ks 0.5: the standard 4 %
    CHECK(bumpy.metallic_factor == 0.0f);
    CHECK(bumpy.normal_texture == brushed.normal_texture);  // the same file, loaded once
    CHECK(bumpy.normal_scale == 0.5f);                      // -bm 0.5

    // A grey bump map is a height map: not used, and said.
    const Material& height = material_named(model, "Heightmap");
    CHECK(height.normal_texture == -1);
    CHECK(has_warning(model, "height map"));
}

TEST_CASE("a keyhole face (a ring joined by a bridge edge) covers the ring, wound as the face") {
    // 66 corners: 32 on the outer circle (radius 1), back to the first, over the bridge, 32 on the
    // inner circle (radius 0.5) the other way round, and over the bridge again.
    const Model model = load_model(dir + "ring.obj");
    REQUIRE(model.meshes.size() == 1);
    const Mesh& mesh = model.meshes[0];
    // A ring of 32 + 32 corners needs 64 triangles (Euler: n + 2h − 2 for n corners, h holes).
    CHECK(mesh.triangle_count() == 64);
    double area = 0.0;
    for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
        const glm::dvec3 a(mesh.positions[mesh.indices[t]]), b(mesh.positions[mesh.indices[t + 1]]),
            c(mesh.positions[mesh.indices[t + 2]]);
        const double area2 = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
        INFO("triangle ", t / 3);
        CHECK(area2 > 0.0);  // counter-clockwise seen from +z, as the face
        area += 0.5 * area2;
        // Inside the ring, not across the hole: the centroid lies between the circles.
        const double r = glm::length(glm::dvec2((a + b + c) / 3.0));
        CHECK(r > 0.5 * std::cos(std::numbers::pi / 32));
        CHECK(r < 1.0);
    }
    // The polygons' areas: ½·32·sin(2π/32)·(1² − 0.5²). The file has 6 decimals: 1e-5 relative.
    const double expected = 0.5 * 32 * std::sin(2 * std::numbers::pi / 32) * (1.0 - 0.25);
    CHECK(area == doctest::Approx(expected).epsilon(1e-5));
}

TEST_CASE("polygon triangulation: convex fans, a notch, a face turned the other way, a face without area") {
    std::vector<std::uint32_t> t;
    std::string error;
    const std::vector<glm::vec3> square = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    REQUIRE(detail::triangulate_polygon(square, t, error));
    CHECK(t == std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3});
    // Clockwise seen from +z: the Newell normal points to −z, the triangles keep the face's order.
    const std::vector<glm::vec3> notch_cw = {{0, 3, 0}, {2, 1, 0}, {4, 3, 0}, {4, 0, 0}, {0, 0, 0}};
    REQUIRE(detail::triangulate_polygon(notch_cw, t, error));
    REQUIRE(t.size() == 9);
    double area = 0.0;
    for (std::size_t i = 0; i < t.size(); i += 3) {
        const glm::vec3 a = notch_cw[t[i]], b = notch_cw[t[i + 1]], c = notch_cw[t[i + 2]];
        const double area2 = double(b.x - a.x) * (c.y - a.y) - double(b.y - a.y) * (c.x - a.x);
        CHECK(area2 < 0.0);
        area -= 0.5 * area2;
    }
    CHECK(area == 8.0);
    CHECK(detail::newell_normal(notch_cw).z == doctest::Approx(-8.0));
    const std::vector<glm::vec3> line = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}};
    REQUIRE(detail::triangulate_polygon(line, t, error));
    CHECK(t.empty());
}
