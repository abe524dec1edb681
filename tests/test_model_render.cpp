// The model renderer (scenes/model/model_renderer.*): glTF's material rules as frames show them —
// texture orientation, alpha modes, culling and mirrored instances, flat normals, the AOVs,
// the stage's shadow — on small models built here, each with a value worked out by hand.
#include "raster/color.h"
#include "scenes/model/model_renderer.h"
#include "scenes/model/model_scene.h"

#include <doctest/doctest.h>

#include <glm/gtc/matrix_transform.hpp>

using namespace rk;

namespace {

constexpr int size = 64;

// A quad [x0, x1] × [y0, y1] at depth z, counter-clockwise seen from +z (unless `clockwise`),
// with glTF texture coordinates (origin top left: v = 0 at the top edge).
Mesh quad(float x0, float y0, float x1, float y1, float z, int material, bool clockwise = false, bool normals = true) {
    Mesh m;
    m.name = "quad";
    m.positions = {{x0, y0, z}, {x1, y0, z}, {x1, y1, z}, {x0, y1, z}};
    if (normals) m.normals.assign(4, glm::vec3(0, 0, clockwise ? -1.0f : 1.0f));
    m.texcoords = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
    m.indices = clockwise ? std::vector<std::uint32_t>{0, 2, 1, 0, 3, 2} : std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3};
    m.material = material;
    return m;
}

// Unlit (KHR_materials_unlit): these tests are about which base colour reaches a pixel, so the
// pixel is the base colour itself; the lit shading has its own tests (test_model_shading.cpp).
Material material(glm::vec4 factor, Material::AlphaMode mode = Material::AlphaMode::opaque, bool double_sided = false) {
    Material m;
    m.unlit = true;
    m.base_color_factor = factor;
    m.alpha_mode = mode;
    m.double_sided = double_sided;
    return m;
}

Model model_of(std::vector<Mesh> meshes, std::vector<Material> materials) {
    Model model;
    model.meshes = std::move(meshes);
    model.materials = std::move(materials);
    for (std::size_t i = 0; i < model.meshes.size(); ++i) model.instances.push_back({int(i), glm::mat4(1.0f)});
    model.update_bounds();
    return model;
}

// Looking down −z at the unit square [0, 1]², which exactly fills the frame: pixel (x, y) sees
// the point ((x + ½)/64, (y + ½)/64).
ModelView front_view() {
    ModelView v;
    v.view = glm::lookAt(glm::vec3(0.5f, 0.5f, 5.0f), glm::vec3(0.5f, 0.5f, 0.0f), glm::vec3(0, 1, 0));
    v.projection = glm::ortho(-0.5f, 0.5f, -0.5f, 0.5f, 1.0f, 10.0f);
    v.orthographic = true;
    return v;
}

RenderedFrame render(const Model& model, ModelRenderOptions options = {}) {
    options.background = glm::vec3(0.0f);
    return ModelRenderer(model).render(front_view(), size, size, options);
}

void check_color(const glm::vec4& c, const glm::vec3& expected) {
    CHECK(c.r == doctest::Approx(expected.r).epsilon(1e-5));
    CHECK(c.g == doctest::Approx(expected.g).epsilon(1e-5));
    CHECK(c.b == doctest::Approx(expected.b).epsilon(1e-5));
}

const Image2D<float>& channel(const RenderedFrame& f, const std::string& name) {
    for (const auto& [n, image] : f.aovs)
        if (n == name) return image;
    FAIL("no channel ", name);
    return f.depth;
}

}  // namespace

TEST_CASE("a base colour texture shows the right way up (glTF's top-left texture origin)") {
    // 2×2 texels, top row first as in the file: red, green / blue, white.
    TextureImage t;
    t.width = t.height = 2;
    t.rgba8 = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255};
    // Clamped, so that bilinear filtering near a texel centre reads that texel only.
    t.wrap_s = t.wrap_t = TextureImage::Wrap::clamp_to_edge;
    Model m = model_of({quad(0, 0, 1, 1, 0, 0)}, {material(glm::vec4(1.0f))});
    m.materials[0].base_color_texture = 0;
    m.textures.push_back(t);
    const RenderedFrame f = render(m);
    // Pixels 15 and 48 of 64 are within a sixtieth of a texel of the centres of the outer texels
    // (beyond them towards the edge, where clamping reads the same texel). GL's y is up: y = 48
    // is the upper half.
    check_color(f.color.at(15, 48), {1, 0, 0});  // top left: red
    check_color(f.color.at(48, 48), {0, 1, 0});  // top right: green
    check_color(f.color.at(15, 15), {0, 0, 1});  // bottom left: blue
    check_color(f.color.at(48, 15), {1, 1, 1});  // bottom right: white
}

TEST_CASE("sRGB texels are decoded to linear and multiplied by the factor and COLOR_0") {
    TextureImage t;
    t.width = t.height = 1;
    t.rgba8 = {128, 64, 255, 255};
    Mesh q = quad(0, 0, 1, 1, 0, 0);
    q.colors.assign(4, glm::vec4(0.5f, 1.0f, 1.0f, 1.0f));
    Model m = model_of({q}, {material(glm::vec4(1.0f, 0.5f, 1.0f, 1.0f))});
    m.materials[0].base_color_texture = 0;
    m.textures.push_back(t);
    const RenderedFrame f = render(m);
    check_color(f.color.at(30, 30), {srgb8_to_linear(128) * 0.5f, srgb8_to_linear(64) * 0.5f, 1.0f});
}

TEST_CASE("alpha modes: OPAQUE ignores alpha, MASK cuts at alphaCutoff, BLEND is premultiplied over") {
    const glm::vec3 blue(0.0f, 0.0f, 0.8f);
    SUBCASE("OPAQUE: alpha 0.1 still draws fully") {
        const RenderedFrame f = render(model_of({quad(0, 0, 1, 1, 0, 0)}, {material(glm::vec4(blue, 0.1f))}));
        check_color(f.color.at(30, 30), blue);
        CHECK(f.color.at(30, 30).a == 1.0f);
    }
    SUBCASE("MASK: alpha 0.4 is discarded at cutoff 0.5, drawn opaque at cutoff 0.3") {
        Material mask = material(glm::vec4(blue, 0.4f), Material::AlphaMode::mask);
        mask.alpha_cutoff = 0.5f;
        const RenderedFrame cut = render(model_of({quad(0, 0, 1, 1, 0, 0)}, {mask}));
        CHECK(cut.depth.at(30, 30) == 1.0f);
        check_color(cut.color.at(30, 30), {0, 0, 0});
        mask.alpha_cutoff = 0.3f;
        const RenderedFrame kept = render(model_of({quad(0, 0, 1, 1, 0, 0)}, {mask}));
        check_color(kept.color.at(30, 30), blue);
        CHECK(kept.color.at(30, 30).a == 1.0f);
    }
    SUBCASE("BLEND in front of an opaque quad: c = a·src + (1 − a)·dst, no depth write") {
        // The blended quad is listed first: it must still be drawn after the opaque one.
        const Model m = model_of({quad(0, 0, 0.5f, 1, 0.5f, 1), quad(0, 0, 1, 1, 0, 0)},
                                 {material(glm::vec4(blue, 1.0f)),
                                  material(glm::vec4(1.0f, 1.0f, 1.0f, 0.25f), Material::AlphaMode::blend)});
        const RenderedFrame f = render(m);
        check_color(f.color.at(10, 30), 0.25f * glm::vec3(1.0f) + 0.75f * blue);
        CHECK(f.color.at(10, 30).a == doctest::Approx(1.0f));
        check_color(f.color.at(50, 30), blue);  // the right half has no glass
        // Depth holds the opaque quad (z = 0 is the middle of near 1 .. far 10 at distance 5).
        CHECK(f.depth.at(10, 30) == doctest::Approx(f.depth.at(50, 30)));
    }
    SUBCASE("BLEND back to front: the far pane first, whatever the file's order") {
        const Model m = model_of({quad(0, 0, 1, 1, 0.5f, 0), quad(0, 0, 1, 1, 0.0f, 1)},
                                 {material(glm::vec4(1, 0, 0, 0.5f), Material::AlphaMode::blend),
                                  material(glm::vec4(0, 1, 0, 0.5f), Material::AlphaMode::blend)});
        const RenderedFrame f = render(m);
        // green (far) over black, then red (near) over that: r = 0.5, g = 0.5·0.5 (drawn the
        // other way round it would be r = 0.25, g = 0.5).
        check_color(f.color.at(30, 30), {0.5f, 0.25f, 0.0f});
    }
}

TEST_CASE("culling: one-sided back faces vanish, double-sided ones are lit from the front, mirrors flip") {
    ModelRenderOptions aov;
    aov.normal_aov = true;
    SUBCASE("a clockwise (back-facing) one-sided quad is culled") {
        const RenderedFrame f = render(model_of({quad(0, 0, 1, 1, 0, 0, true)}, {material(glm::vec4(1.0f))}), aov);
        CHECK(f.depth.at(30, 30) == 1.0f);
    }
    SUBCASE("double-sided: drawn, its normal turned towards the viewer") {
        const RenderedFrame f = render(
            model_of({quad(0, 0, 1, 1, 0, 0, true)}, {material(glm::vec4(1.0f), Material::AlphaMode::opaque, true)}),
            aov);
        CHECK(f.depth.at(30, 30) < 1.0f);
        CHECK(channel(f, "N.Z").at(30, 30) == doctest::Approx(1.0f));
    }
    SUBCASE("a mirrored instance (scale x −1) of a front-facing quad still faces the camera") {
        Model m = model_of({quad(-1, 0, 0, 1, 0, 0)}, {material(glm::vec4(1.0f))});
        m.instances[0].world = glm::scale(glm::mat4(1.0f), glm::vec3(-1, 1, 1));  // → [0, 1]², clockwise
        m.update_bounds();
        REQUIRE(m.instances[0].mirrored());
        const RenderedFrame f = render(m, aov);
        CHECK(f.depth.at(30, 30) < 1.0f);
        CHECK(channel(f, "N.Z").at(30, 30) == doctest::Approx(1.0f));  // (M⁻¹)ᵀ·n keeps it outward
    }
}

TEST_CASE("missing normals: flat normals of each triangle") {
    // A quad tilted about x by 45° (its top edge is further away), without normals.
    Mesh q = quad(0, 0, 1, 1, 0, 0, false, false);
    q.positions = {{0, 0, 0.5f}, {1, 0, 0.5f}, {1, 1, -0.5f}, {0, 1, -0.5f}};
    ModelRenderOptions aov;
    aov.normal_aov = true;
    aov.position_aov = true;
    const RenderedFrame f = render(model_of({q}, {material(glm::vec4(1.0f))}), aov);
    const float s = std::sqrt(0.5f);
    CHECK(channel(f, "N.X").at(20, 40) == doctest::Approx(0.0f));
    CHECK(channel(f, "N.Y").at(20, 40) == doctest::Approx(s));
    CHECK(channel(f, "N.Z").at(20, 40) == doctest::Approx(s));
    // The position AOV is the world point under the pixel: y = (40 + ½)/64, z = 0.5 − y.
    const float y = 40.5f / 64.0f;
    CHECK(channel(f, "P.Y").at(20, 40) == doctest::Approx(y).epsilon(1e-4));
    CHECK(channel(f, "P.Z").at(20, 40) == doctest::Approx(0.5f - y).epsilon(1e-4));
}

TEST_CASE("frames do not depend on the number of threads") {
    Model m = model_of({quad(0, 0, 1, 1, 0, 0), quad(0.2f, 0.1f, 0.7f, 0.9f, 0.3f, 1)},
                       {material(glm::vec4(0.3f, 0.6f, 0.9f, 1.0f)),
                        material(glm::vec4(1, 0.5f, 0, 0.5f), Material::AlphaMode::blend)});
    ModelRenderOptions one, three;
    one.threads = 1;
    three.threads = 3;
    one.stage = three.stage = true;
    one.albedo_aov = three.albedo_aov = true;
    const RenderedFrame a = render(m, one), b = render(m, three);
    CHECK(a.color.texels == b.color.texels);
    CHECK(a.depth.texels == b.depth.texels);
    CHECK(channel(a, "albedo.R").texels == channel(b, "albedo.R").texels);
}

TEST_CASE("the stage: a ground under the model and the model's shadow on it") {
    // A 1×1×1 box floating at height 1..2 above the ground (y = 0 is the bottom of the bounds:
    // a small marker quad lies there).
    const Mesh box = mesh_from(make_box({-0.5f, 1.0f, -0.5f}, {0.5f, 2.0f, 0.5f}), "box", 0);
    Mesh marker = quad(3, 0, 3.01f, 0.01f, 0, -1);  // far off, at y = 0: it sets the ground height
    marker.positions = {{3, 0, 3}, {3.01f, 0, 3}, {3.01f, 0, 2.99f}, {3, 0, 2.99f}};
    marker.normals.assign(4, glm::vec3(0, 1, 0));
    Model m = model_of({box, marker}, {material(glm::vec4(0.8f))});
    m.materials[0].unlit = false;
    ModelRenderOptions options;
    options.stage = true;
    options.position_aov = true;
    ModelRenderer renderer(m);
    // Looking straight down from above.
    ModelView top;
    top.view = glm::lookAt(glm::vec3(0.0f, 20.0f, 0.0f), glm::vec3(0.0f), glm::vec3(0, 0, -1));
    top.projection = glm::ortho(-4.0f, 4.0f, -4.0f, 4.0f, 1.0f, 40.0f);
    top.orthographic = true;
    const RenderedFrame f = renderer.render(top, size, size, options);
    // The box's shadow centre: its centre (0, 1.5, 0) moved along the sun to the ground.
    const glm::vec3 d = stage_sun_direction;
    const glm::vec3 shadow = glm::vec3(0, 1.5f, 0) + (1.5f / -d.y) * d;
    const auto pixel_of = [&](const glm::vec3& p) {
        const glm::vec4 c = top.projection * top.view * glm::vec4(p, 1.0f);
        return glm::ivec2(int((c.x * 0.5f + 0.5f) * size), int((c.y * 0.5f + 0.5f) * size));
    };
    const glm::ivec2 in_shadow = pixel_of(shadow), lit = pixel_of(glm::vec3(-shadow.x, 0.0f, -shadow.z));
    // Both pixels see the ground (not the box), one in the shadow, the other in the sun.
    CHECK(channel(f, "P.Y").at(in_shadow.x, in_shadow.y) == doctest::Approx(0.0f).epsilon(1e-4));
    CHECK(channel(f, "P.Y").at(lit.x, lit.y) == doctest::Approx(0.0f).epsilon(1e-4));
    const float shadowed = f.color.at(in_shadow.x, in_shadow.y).g, sunny = f.color.at(lit.x, lit.y).g;
    INFO("shadowed ", shadowed, ", sunny ", sunny);
    CHECK(shadowed < 0.6f * sunny);
    REQUIRE(f.passes.size() == 2);  // the AOVs are in the colour pass (multiple render targets)
    CHECK(f.passes[0].name == "shadow map");
    CHECK(f.passes[1].name == "colour");
    CHECK(f.passes[0].stats.triangles_submitted == 14);  // the box's 12 and the marker's 2

    // A KHR_lights_punctual directional light shining downwards takes the sun's place: the
    // shadow falls along its direction instead (here down and towards +x, −z).
    Model lit_model = m;
    ModelLight light;
    light.type = ModelLight::Type::directional;
    light.intensity = 3.5f;
    light.direction = glm::normalize(glm::vec3(-0.6f, -1.0f, 0.3f));
    lit_model.lights.push_back(light);
    const RenderedFrame k = ModelRenderer(lit_model).render(top, size, size, options);
    const glm::vec3 khr_shadow = glm::vec3(0, 1.5f, 0) + (1.5f / -light.direction.y) * light.direction;
    const glm::ivec2 under = pixel_of(khr_shadow), away = pixel_of(glm::vec3(-khr_shadow.x, 0.0f, -khr_shadow.z));
    CHECK(channel(k, "P.Y").at(under.x, under.y) == doctest::Approx(0.0f).epsilon(1e-4));
    CHECK(channel(k, "P.Y").at(away.x, away.y) == doctest::Approx(0.0f).epsilon(1e-4));
    const float khr_shadowed = k.color.at(under.x, under.y).g, khr_sunny = k.color.at(away.x, away.y).g;
    INFO("KHR light: shadowed ", khr_shadowed, ", sunny ", khr_sunny);
    CHECK(khr_shadowed < 0.6f * khr_sunny);
    // ... and where the stage's own sun would have put the shadow, the ground is lit.
    CHECK(k.color.at(in_shadow.x, in_shadow.y).g > 0.9f * khr_sunny);
}

TEST_CASE("a model is a Scene: the same frame as its renderer, turned by time, one report per pass") {
    const Model m = model_of({quad(0, 0, 0.5f, 1, 0, 0), quad(0.5f, 0, 1, 1, 0, 1)},
                             {material(glm::vec4(1, 0, 0, 1)), material(glm::vec4(0, 0, 1, 1))});
    ModelRenderOptions options;
    options.background = glm::vec3(0.0f);
    options.albedo_aov = true;
    ModelScene scene(m, options);
    scene.set_view(front_view(), glm::vec3(0.5f, 0.5f, 0.0f));
    FrameRequest request;
    request.width = request.height = size;
    const RenderedFrame direct = ModelRenderer(m).render(front_view(), size, size, options);
    const RenderedFrame f = scene.render(request);
    CHECK(f.color.texels == direct.color.texels);
    CHECK(channel(f, "albedo.R").texels == channel(direct, "albedo.R").texels);
    // One pass: the AOVs are draw buffers 1..3 of the colour pass (multiple render targets).
    REQUIRE(f.passes.size() == 1);
    CHECK(f.passes[0].name == "colour");
    CHECK(f.total().fragments_shaded == f.passes[0].stats.fragments_shaded);

    // Half a turn (6 s at 30°/s) about the pivot shows the quads from behind: culled, so only
    // the background remains where they were.
    request.time = 6.0;
    const RenderedFrame turned = scene.render(request);
    CHECK(turned.color.at(32, 32) == glm::vec4(0, 0, 0, 1));

    request.time = 0.0;
    request.frame = "other";
    CHECK_THROWS_WITH_AS(scene.render(request), "scene 'model' has no frame 'other' (frames: model)",
                         std::invalid_argument);
    request.frame = "model";
    request.camera = "top";
    CHECK_THROWS_WITH_AS(scene.render(request), "scene 'model' has no camera 'top' (cameras: view)",
                         std::invalid_argument);
}

TEST_CASE("MASK with alpha to coverage: the cutoff's edge spread over one pixel, the cut-out in place") {
    // COLOR_0's alpha rises along x from 0.4 to 0.6, 0.2/64 per pixel; the cutoff lies a quarter
    // pixel left of the centre of column 32: α − cutoff = (0.2/64)·(x − 31.25) at column x's
    // centre. alpha' = (α − cutoff)/fwidth(α) + ½ = x − 30.75 clamped: 0 up to column 30, 0.25 at
    // column 31 (one of 4 samples), 1 from column 32 on. The hard cut keeps columns 32.. only.
    Material mask = material(glm::vec4(0, 0, 1, 1), Material::AlphaMode::mask);
    mask.alpha_cutoff = 0.5f - 0.2f * 0.25f / 64.0f;
    Model m = model_of({quad(0, 0, 1, 1, 0, 0)}, {mask});
    m.meshes[0].colors = {{1, 1, 1, 0.4f}, {1, 1, 1, 0.6f}, {1, 1, 1, 0.6f}, {1, 1, 1, 0.4f}};
    ModelRenderOptions o;
    o.samples = 4;
    o.background_alpha = 0.0f;  // the resolved alpha is the covered fraction
    const RenderedFrame hard = render(m, o);
    o.alpha_to_coverage = true;
    const RenderedFrame soft = render(m, o);
    int wrong = 0;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const float expected_hard = x >= 32 ? 1.0f : 0.0f;
            const float expected_soft = x >= 32 ? 1.0f : x == 31 ? 0.25f : 0.0f;
            wrong += hard.color.at(x, y) != glm::vec4(0, 0, expected_hard, expected_hard);
            wrong += soft.color.at(x, y) != glm::vec4(0, 0, expected_soft, expected_soft);
        }
    CHECK(wrong == 0);
    // One sample has no samples to choose: the renderer cuts as without alpha to coverage.
    o.samples = 1;
    const RenderedFrame single = render(m, o);
    o.alpha_to_coverage = false;
    const RenderedFrame single_hard = render(m, o);
    int differing = 0;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) differing += single.color.at(x, y) != single_hard.color.at(x, y);
    CHECK(differing == 0);
}
