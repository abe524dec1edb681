// The model renderer's lit shading (scenes/model/model_shaders.h) against values worked out by hand:
// the white furnace (a white rough dielectric under a uniform environment reflects what it
// receives), F0 at normal incidence, KHR_lights_punctual's falloff and cone, emissive with
// KHR_materials_emissive_strength, KHR_texture_transform, TEXCOORD_1, a NEAREST sampler, a
// normal texture with generated tangents.
#include "pipeline/techniques/pbr/brdf.h"
#include "pipeline/techniques/pbr/environment.h"
#include "tools/output/image_output.h"
#include "scenes/model/model_environment.h"
#include "scenes/model/model_renderer.h"
#include "scenes/model/tangent_frames.h"

#include <doctest/doctest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <filesystem>

using namespace rk;

namespace {

constexpr int size = 32;

// The unit square [0, 1]² at z = 0, facing +z, texture coordinates (u, v) = (x, 1 − y) and
// TEXCOORD_1 = (1 − x, y) (mirrored both ways, so that a read of the wrong set shows).
Mesh quad(int material) {
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    m.normals.assign(4, glm::vec3(0, 0, 1));
    m.texcoords = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
    m.texcoords1 = {{1, 0}, {0, 0}, {0, 1}, {1, 1}};
    m.indices = {0, 1, 2, 0, 2, 3};
    m.material = material;
    return m;
}

Model model_of(const Material& material) {
    Model model;
    model.meshes = {quad(0)};
    model.materials = {material};
    model.instances.push_back({0, glm::mat4(1.0f)});
    model.update_bounds();
    return model;
}

// Looking down −z at the unit square, which fills the frame (orthographic: V = +z everywhere).
ModelView front_view() {
    ModelView v;
    v.view = glm::lookAt(glm::vec3(0.5f, 0.5f, 5.0f), glm::vec3(0.5f, 0.5f, 0.0f), glm::vec3(0, 1, 0));
    v.projection = glm::ortho(-0.5f, 0.5f, -0.5f, 0.5f, 1.0f, 10.0f);
    v.orthographic = true;
    return v;
}

// A uniform environment of radiance L, prefiltered.
const pbr::PrefilteredEnvironment& uniform_environment() {
    static const pbr::PrefilteredEnvironment env =
        pbr::prefilter_environment(Image2D<glm::vec4>(64, 32, glm::vec4(1.0f)), 6, 128);
    return env;
}

RenderedFrame render(const Model& model, ModelRenderOptions options) {
    options.background = glm::vec3(0.0f);
    return ModelRenderer(model).render(front_view(), size, size, options);
}

ModelRenderOptions furnace() {
    ModelRenderOptions o;
    o.environment = &uniform_environment();
    return o;
}

ModelRenderOptions no_image_light() {
    ModelRenderOptions o;
    o.environment_intensity = 0.0f;
    return o;
}

Material lit(glm::vec3 base, float metallic, float roughness) {
    Material m;
    m.base_color_factor = glm::vec4(base, 1.0f);
    m.metallic_factor = metallic;
    m.roughness_factor = roughness;
    return m;
}

// A 2×2 texture, top row first: red, green / blue, white; linear (not sRGB) so texels are exact.
TextureImage four_texels(Filter filter = Filter::linear) {
    TextureImage t;
    t.width = t.height = 2;
    t.rgba8 = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255};
    t.srgb = false;
    t.wrap_s = t.wrap_t = Wrap::clamp_to_edge;
    t.min_filter = t.mag_filter = filter;
    return t;
}

// eps 0: exactly (a NEAREST texel read by an unlit material is the texel).
void check_rgb(const glm::vec4& c, const glm::vec3& expected, double eps) {
    if (eps == 0.0) {
        CHECK(glm::vec3(c) == expected);
        return;
    }
    CHECK(c.r == doctest::Approx(expected.r).epsilon(eps));
    CHECK(c.g == doctest::Approx(expected.g).epsilon(eps));
    CHECK(c.b == doctest::Approx(expected.b).epsilon(eps));
}

const Image2D<float>& channel(const RenderedFrame& f, const std::string& name) {
    for (const auto& [n, image] : f.aovs)
        if (n == name) return image;
    FAIL("no channel ", name);
    return f.depth;
}

}  // namespace

TEST_CASE("white furnace: a white rough dielectric under a uniform environment of radiance 1 reflects 1") {
    // Split sum: diffuse E/π·(1 − (0.04A + B)) + L·(0.04A + B) with E = π (SH of a constant is
    // exact up to float sums) and L = 1: exactly 1 whatever A and B. Observed 1 − 1.5e-5 at
    // every pixel (the 9 SH coefficients summed over the 64×32 texels' cells); allowed 3e-5.
    const RenderedFrame f = render(model_of(lit(glm::vec3(1.0f), 0.0f, 1.0f)), furnace());
    for (const glm::ivec2 p : {glm::ivec2(3, 3), glm::ivec2(16, 16), glm::ivec2(28, 20)})
        check_rgb(f.color.at(p.x, p.y), glm::vec3(1.0f), 1.5e-5);  // doctest: eps·(1 + |x|) = 3e-5
    // A white rough metal: F0 = 1, so F0·A + B = A + B, which is below 1 by the energy that
    // single-scattering GGX loses at roughness 1 (the split-sum table's A + B at n·v = 1).
    const glm::vec2 ab = pbr::brdf_lut_lookup(uniform_environment().brdf_lut, 1.0f, 1.0f);
    const RenderedFrame metal = render(model_of(lit(glm::vec3(1.0f), 1.0f, 1.0f)), furnace());
    check_rgb(metal.color.at(16, 16), glm::vec3(ab.x + ab.y), 1e-5);  // observed equal to 1e-7
    CHECK(ab.x + ab.y < 0.95f);
}

TEST_CASE("at normal incidence a smooth surface under radiance 1 reflects F0: base colour for metal, 0.04 else") {
    // Roughness 0, n·v = 1: the table's A ≈ 1, B ≈ 0 (the Fresnel weight (1 − v·h)⁵ is 0 for
    // h = n), and the mirror level of the prefiltered environment is the environment, 1.
    // Observed: F0 to float precision (printed equal to 6 digits); allowed 1e-5·(1 + |x|).
    const glm::vec3 gold(1.0f, 0.766f, 0.336f);
    const RenderedFrame metal = render(model_of(lit(gold, 1.0f, 0.0f)), furnace());
    check_rgb(metal.color.at(16, 16), gold, 1e-5);
    // A black dielectric: no diffuse, the specular F0 = 0.04.
    const RenderedFrame black = render(model_of(lit(glm::vec3(0.0f), 0.0f, 0.0f)), furnace());
    check_rgb(black.color.at(16, 16), glm::vec3(0.04f), 1e-5);
}

TEST_CASE("KHR_lights_punctual: directional lux, point inverse square with the range window, spot cone") {
    const Material white = lit(glm::vec3(1.0f), 0.0f, 1.0f);
    const pbr::MetallicRoughness mr{glm::vec3(1.0f), 0.0f, 1.0f};
    SUBCASE("a directional light along −z of 2 lux: f(n, n)·2") {
        Model m = model_of(white);
        ModelLight l;
        l.type = ModelLight::Type::directional;
        l.intensity = 2.0f;
        l.direction = {0, 0, -1};
        m.lights.push_back(l);
        const glm::vec3 n(0, 0, 1);
        const glm::vec3 expected = pbr::gltf_brdf(mr, n, n, n) * 2.0f;
        check_rgb(render(m, no_image_light()).color.at(16, 16), expected, 1e-5);
    }
    SUBCASE("a point light 2 above the quad's centre: I/d² at the centre, the window (1 − (d/r)⁴) with range") {
        Model m = model_of(white);
        ModelLight l;
        l.type = ModelLight::Type::point;
        l.intensity = 8.0f;
        l.position = {0.5f, 0.5f, 2.0f};
        m.lights.push_back(l);
        // Pixel (16, 16) sees (16.5/32, 16.5/32, 0): d² = 2·(0.5/32)² + 4.
        const glm::vec3 p(16.5f / 32.0f, 16.5f / 32.0f, 0.0f);
        const glm::vec3 to_light = l.position - p;
        const float d = glm::length(to_light);
        const glm::vec3 ldir = to_light / d, n(0, 0, 1), v(0, 0, 1);
        const glm::vec3 unwindowed = pbr::gltf_brdf(mr, n, v, ldir) * (8.0f / (d * d)) * glm::dot(n, ldir);
        check_rgb(render(m, no_image_light()).color.at(16, 16), unwindowed, 1e-5);
        m.lights[0].range = 4.0f;
        const float q = d / 4.0f;
        check_rgb(render(m, no_image_light()).color.at(16, 16), unwindowed * (1.0f - q * q * q * q), 1e-5);
    }
    SUBCASE("a spot straight down at the centre: full inside the inner cone, dark outside the outer") {
        Model m = model_of(white);
        ModelLight l;
        l.type = ModelLight::Type::spot;
        l.intensity = 8.0f;
        l.position = {0.5f, 0.5f, 1.0f};
        l.direction = {0, 0, -1};
        l.inner_cone = 0.1f;  // tan 0.1 ≈ 0.1: radius 0.1 on the quad
        l.outer_cone = 0.3f;  // tan 0.3 ≈ 0.31
        m.lights.push_back(l);
        const RenderedFrame f = render(m, no_image_light());
        CHECK(f.color.at(16, 16).r > 0.0f);
        // Pixel 30 is at x = 0.95: 0.45 from the axis, outside the outer cone: no light.
        CHECK(f.color.at(30, 16).r == 0.0f);
        // Between the cones (x = 0.5 + 0.2 → angle atan 0.2 = 0.197): the squared ramp in cos θ.
        const int px = int(0.7f * 32.0f);
        const glm::vec3 p((px + 0.5f) / 32.0f, 16.5f / 32.0f, 0.0f);
        const glm::vec3 to_light = l.position - p;
        const float d = glm::length(to_light);
        const float cos_theta = glm::dot(l.direction, -to_light / d);
        const float t = (cos_theta - std::cos(0.3f)) / (std::cos(0.1f) - std::cos(0.3f));
        const glm::vec3 ldir = to_light / d, n(0, 0, 1);
        const glm::vec3 expected = pbr::gltf_brdf(mr, n, n, ldir) * (8.0f / (d * d) * t * t) * glm::dot(n, ldir);
        check_rgb(f.color.at(px, 16), expected, 1e-4);
    }
}

TEST_CASE("emissive: emissiveFactor × KHR_materials_emissive_strength × emissive texture, added to the light") {
    Material m = lit(glm::vec3(0.0f), 0.0f, 1.0f);
    m.emissive_factor = {1.0f, 0.5f, 0.25f};
    m.emissive_strength = 4.0f;
    Model model = model_of(m);
    check_rgb(render(model, no_image_light()).color.at(16, 16), {4.0f, 2.0f, 1.0f}, 1e-6);
    // With a texture (top left red): only the red channel remains there.
    model.textures.push_back(four_texels(Filter::nearest));
    model.materials[0].emissive_texture = 0;
    check_rgb(render(model, no_image_light()).color.at(4, 28), {4.0f, 0.0f, 0.0f}, 1e-6);
}

TEST_CASE("textures: NEAREST magnification, KHR_texture_transform, TEXCOORD_1") {
    Material m;
    m.unlit = true;
    m.base_color_texture = 0;
    Model model = model_of(m);
    model.textures.push_back(four_texels(Filter::nearest));
    const ModelRenderOptions none = no_image_light();
    SUBCASE("NEAREST: each quarter exactly its texel, up to the pixels next to the middle") {
        const RenderedFrame f = render(model, none);
        check_rgb(f.color.at(15, 16), {1, 0, 0}, 0);  // top left (GL's y is up)
        check_rgb(f.color.at(16, 16), {0, 1, 0}, 0);  // top right
        check_rgb(f.color.at(15, 15), {0, 0, 1}, 0);  // bottom left
        check_rgb(f.color.at(16, 15), {1, 1, 1}, 0);  // bottom right
    }
    SUBCASE("offset (0.5, 0): the right column of texels moves to the left half") {
        // uv' = uv + (0.5, 0): u < 0.5 reads 0.5..1 (right texels), u > 0.5 clamps to the right column.
        model.materials[0].base_color_uv.matrix = glm::mat3(1, 0, 0, 0, 1, 0, 0.5f, 0, 1);
        const RenderedFrame f = render(model, none);
        check_rgb(f.color.at(4, 28), {0, 1, 0}, 0);
        check_rgb(f.color.at(4, 4), {1, 1, 1}, 0);
    }
    SUBCASE("rotation 90° about the origin: u' = v, v' = −u, so the image turns clockwise (the extension's example)") {
        // With offset (0, 1): u' = v, v' = 1 − u. The top-left pixel (u≈0, v≈0) reads (0, 1):
        // the bottom-left texel, blue; the top-right (u≈1, v≈0) reads (0, 0): red.
        const float r = 1.5707963f;
        const float c = std::cos(r), s = std::sin(r);
        const glm::mat3 translation(1, 0, 0, 0, 1, 0, 0, 1, 1);
        const glm::mat3 rotation(c, -s, 0, s, c, 0, 0, 0, 1);
        model.materials[0].base_color_uv.matrix = translation * rotation;
        const RenderedFrame f = render(model, none);
        check_rgb(f.color.at(4, 28), {0, 0, 1}, 0);
        check_rgb(f.color.at(28, 28), {1, 0, 0}, 0);
    }
    SUBCASE("TEXCOORD_1 (mirrored both ways here) is read when texCoord is 1") {
        model.materials[0].base_color_uv.texcoord = 1;
        const RenderedFrame f = render(model, none);
        check_rgb(f.color.at(4, 28), {1, 1, 1}, 0);  // top left reads the bottom-right texel
        check_rgb(f.color.at(28, 4), {1, 0, 0}, 0);
    }
}

TEST_CASE("normal texture: the texel's tangent-space normal in the generated tangent frame") {
    // The quad's u runs along +x and v along −y (glTF's v is down the image): T = +x, and the
    // bitangent points up the image, +y = N × T, so w = +1 (an ordinary, unmirrored layout).
    const Mesh q = quad(0);
    const std::vector<glm::vec4> t = generate_tangents(q.positions, q.normals, q.texcoords, q.indices);
    for (const glm::vec4& v : t) {
        CHECK(v.x == doctest::Approx(1.0f));
        CHECK(v.y == doctest::Approx(0.0f));
        CHECK(v.z == doctest::Approx(0.0f));
        CHECK(v.w == 1.0f);
    }
    // One texel (0.5 + 0.5·sin 30°, 0.5, 0.5 + 0.5·cos 30°) in bytes: tangent-space (sin, 0, cos)
    // tilts the normal towards +T = +x by 30°. 8-bit quantisation moves it: observed N within
    // 3.9e-3 of (0.5, 0, 0.866) (the y byte 128 is 0.0039); allowed 5e-3·(1 + |x|).
    TextureImage tex;
    tex.width = tex.height = 1;
    const float s30 = 0.5f, c30 = std::sqrt(3.0f) / 2.0f;
    tex.rgba8 = {std::uint8_t(std::lround((0.5f + 0.5f * s30) * 255)), 128,
                 std::uint8_t(std::lround((0.5f + 0.5f * c30) * 255)), 255};
    tex.srgb = false;
    Material m = lit(glm::vec3(1.0f), 0.0f, 1.0f);
    m.normal_texture = 0;
    Model model = model_of(m);
    model.textures.push_back(tex);
    ModelRenderOptions o = no_image_light();
    o.normal_aov = true;
    const RenderedFrame f = render(model, o);
    CHECK(channel(f, "N.X").at(16, 16) == doctest::Approx(s30).epsilon(0.005));
    CHECK(channel(f, "N.Y").at(16, 16) == doctest::Approx(0.0f).epsilon(0.005));
    CHECK(channel(f, "N.Z").at(16, 16) == doctest::Approx(c30).epsilon(0.005));
    // Green is +Y, up the image (OpenGL's convention): a texel (0.5, 0.5 + 0.5·sin 30°, …) tilts
    // the normal towards +y here.
    model.textures[0].rgba8 = {128, std::uint8_t(std::lround((0.5f + 0.5f * s30) * 255)),
                               std::uint8_t(std::lround((0.5f + 0.5f * c30) * 255)), 255};
    const RenderedFrame up = render(model, o);
    CHECK(channel(up, "N.X").at(16, 16) == doctest::Approx(0.0f).epsilon(0.005));
    CHECK(channel(up, "N.Y").at(16, 16) == doctest::Approx(s30).epsilon(0.005));
    // normalTexture.scale 0 flattens it back to the geometric normal.
    model.materials[0].normal_scale = 0.0f;
    const RenderedFrame flat = render(model, o);
    CHECK(channel(flat, "N.X").at(16, 16) == doctest::Approx(0.0f));
    CHECK(channel(flat, "N.Z").at(16, 16) == doctest::Approx(1.0f));
}

TEST_CASE("occlusion darkens the image light only: 1 + strength·(R − 1)") {
    TextureImage tex;
    tex.width = tex.height = 1;
    tex.rgba8 = {51, 0, 0, 255};  // R = 0.2
    tex.srgb = false;
    Material m = lit(glm::vec3(1.0f), 0.0f, 1.0f);
    m.occlusion_texture = 0;
    m.occlusion_strength = 0.5f;
    Model model = model_of(m);
    model.textures.push_back(tex);
    // The furnace's 1 times 1 + 0.5·(0.2 − 1) = 0.6.
    check_rgb(render(model, furnace()).color.at(16, 16), glm::vec3(0.6f), 1e-5);
}

TEST_CASE("--env: an EXR environment read back through the module, halved to a bound, lights the furnace") {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "rasterkit_test_env";
    std::filesystem::create_directories(dir);
    const std::string path = (dir / "uniform.exr").string();
    // 64×32 of radiance 1 except one brighter texel (to see that rows keep their order).
    Image2D<glm::vec4> written(64, 32, glm::vec4(1.0f));
    written.at(5, 30) = glm::vec4(4.0f, 2.0f, 1.0f, 1.0f);
    write_exr(path, &written);
    const Image2D<glm::vec4> env = read_environment(path);
    REQUIRE(env.width == 64);
    REQUIRE(env.height == 32);
    CHECK(env.at(5, 30) == glm::vec4(4.0f, 2.0f, 1.0f, 1.0f));  // rows bottom first, as written
    CHECK(env.at(5, 1) == glm::vec4(1.0f));
    const Image2D<glm::vec4> half = bounded_environment(env, 32);
    CHECK(half.width == 32);
    CHECK(half.at(2, 15) == glm::vec4(1.75f, 1.25f, 1.0f, 1.0f));  // the 2×2 box average
    // The uniform part: a furnace again (the bright texel is 1/2048 of the sphere's texels).
    Image2D<glm::vec4> uniform(64, 32, glm::vec4(1.0f));
    write_exr(path, &uniform);
    const pbr::PrefilteredEnvironment prefiltered = pbr::prefilter_environment(read_environment(path));
    ModelRenderOptions o;
    o.environment = &prefiltered;
    check_rgb(render(model_of(lit(glm::vec3(1.0f), 0.0f, 1.0f)), o).color.at(16, 16), glm::vec3(1.0f), 1.5e-5);
    CHECK_THROWS_WITH_AS(read_environment((dir / "missing.exr").string()),
                         doctest::Contains("missing.exr: no such file"), std::runtime_error);
    std::filesystem::remove_all(dir);
}
