// Shadows of KHR_lights_punctual point and spot lights on the stage (scenes/model/model_renderer.*,
// pipeline/techniques/cube_shadow.h): a box floating under a light throws a shadow whose outline
// is the box's silhouette projected from the light, worked out here by similar triangles; a post
// beside it throws one that crosses from the cube's −Y face into its +X face. The ground's
// colour is Lambert's base/π·E (scenes/model/model_shaders.h, GroundShader), so a lit ground pixel has a
// value known up to the checker's base (0.44 .. 0.5) and a shadowed one, lit by nothing else, is 0.
#include "pipeline/techniques/cube_shadow.h"
#include "pipeline/techniques/shadow_bias.h"
#include "scenes/model/model_renderer.h"

#include <doctest/doctest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

using namespace rk;

namespace {

constexpr int size = 128;
constexpr float light_height = 4.0f;

// An axis-aligned box [lo, hi] with material 0.
Mesh box(const glm::vec3& lo, const glm::vec3& hi) { return mesh_from(make_box(lo, hi), "box", 0); }

// The floating box (x, z in [−½, ½], y in [1, 2]) under the light at (0, 4, 0), and a thin post
// (x in [2.9, 3.1], z in [−0.1, 0.1], y in [0, 2]) whose foot sets the ground at y = 0.
// Lights: `light` and a directional one of 0 lux shining down (it stands in for the stage's
// sun, so that the light under test is the only one).
Model shadow_model(const ModelLight& light) {
    Model m;
    m.meshes = {box({-0.5f, 1.0f, -0.5f}, {0.5f, 2.0f, 0.5f}), box({2.9f, 0.0f, -0.1f}, {3.1f, 2.0f, 0.1f})};
    m.materials = {Material{}};
    m.instances = {{0, glm::mat4(1.0f)}, {1, glm::mat4(1.0f)}};
    ModelLight dark;
    dark.type = ModelLight::Type::directional;
    dark.intensity = 0.0f;
    dark.direction = {0.0f, -1.0f, 0.0f};
    m.lights = {dark, light};
    m.update_bounds();
    return m;
}

ModelLight point_light() {
    ModelLight l;
    l.type = ModelLight::Type::point;
    l.intensity = 16.0f;
    l.position = {0.0f, light_height, 0.0f};
    return l;
}

// Shining straight down; the inner cone (20°) reaches the ground at radius 4·tan 20° = 1.46.
ModelLight spot_light() {
    ModelLight l = point_light();
    l.type = ModelLight::Type::spot;
    l.direction = {0.0f, -1.0f, 0.0f};
    l.inner_cone = glm::radians(20.0f);
    l.outer_cone = glm::radians(30.0f);
    return l;
}

// Looking straight down at x in [−2, 6], z in [−4, 4]: 1/16 unit per pixel.
ModelView top_view() {
    ModelView v;
    v.view = glm::lookAt(glm::vec3(2.0f, 20.0f, 0.0f), glm::vec3(2.0f, 0.0f, 0.0f), glm::vec3(0, 0, -1));
    v.projection = glm::ortho(-4.0f, 4.0f, -4.0f, 4.0f, 1.0f, 40.0f);
    v.orthographic = true;
    return v;
}

ModelRenderOptions stage_options() {
    ModelRenderOptions o;
    o.stage = true;
    o.environment_intensity = 0.0f;  // no image light: the ground sees the light under test only
    o.position_aov = true;
    o.threads = 2;
    return o;
}

const Image2D<float>& channel(const RenderedFrame& f, const char* name) {
    for (const auto& [n, image] : f.aovs)
        if (n == name) return image;
    FAIL("no channel ", name);
    return f.aovs.front().second;
}

struct GroundSample {
    glm::vec3 world;  // the ground point under the pixel (the position AOV)
    float green;      // its linear colour (green: the ground is grey, the light white)
};

// The pixel over ground point (x, 0, z).
GroundSample ground_at(const RenderedFrame& f, float x, float z) {
    const glm::vec4 c = top_view().projection * top_view().view * glm::vec4(x, 0.0f, z, 1.0f);
    const int px = int((c.x * 0.5f + 0.5f) * size), py = int((c.y * 0.5f + 0.5f) * size);
    const glm::vec3 p(channel(f, "P.X").at(px, py), channel(f, "P.Y").at(px, py), channel(f, "P.Z").at(px, py));
    return {p, f.color.at(px, py).g};
}

// Lambert under a point light of intensity I at height h: E = I·cos θ/d² = I·h/d³.
float ground_irradiance(const glm::vec3& p) {
    const float d = glm::length(glm::vec3(0.0f, light_height, 0.0f) - p);
    return point_light().intensity * light_height / (d * d * d);
}

// A lit ground pixel: base/π·E with the checker's base between 0.44 and 0.5.
void check_lit(const GroundSample& s) {
    INFO("at (", s.world.x, ", ", s.world.y, ", ", s.world.z, "): ", s.green);
    CHECK(s.world.y == doctest::Approx(0.0f).epsilon(1e-4));
    const float e = ground_irradiance(s.world) / pbr::pi;
    CHECK(s.green >= 0.44f * e * 0.999f);
    CHECK(s.green <= 0.50f * e * 1.001f);
}

void check_shadowed(const GroundSample& s) {
    INFO("at (", s.world.x, ", ", s.world.y, ", ", s.world.z, "): ", s.green);
    CHECK(s.world.y == doctest::Approx(0.0f).epsilon(1e-4));  // the ground, not a caster
    CHECK(s.green == 0.0f);
}

}  // namespace

TEST_CASE("cube faces: GL's major-axis rule, and each face's frustum holds its directions with the margin") {
    CHECK(cube_face({2, 1, -1}) == 0);
    CHECK(cube_face({-2, 1, -1}) == 1);
    CHECK(cube_face({0.1f, 3, -1}) == 2);
    CHECK(cube_face({0.1f, -3, -1}) == 3);
    CHECK(cube_face({0.1f, 0.3f, 1}) == 4);
    CHECK(cube_face({0.1f, 0.3f, -1}) == 5);
    // Any direction lands inside the map of the face it selects, `margin` texels from its sides:
    // the face's frustum has tan(fov/2) = 1 + 2·3/1024, so a direction at 45° (the worst case)
    // projects to NDC 1/(1 + 6/1024) = 1 − 0.005825, i.e. 0.005825·512 = 2.98 texels inside.
    const glm::vec3 light(0.5f, 1.0f, -2.0f);
    const float margin_texels = 3.0f;
    const int map_size = 1024;
    float closest = 1.0f;
    for (int i = 0; i < 2000; ++i) {
        // Directions spread over the sphere (a Fibonacci lattice), including the cube's edges.
        const float y = 1.0f - 2.0f * (float(i) + 0.5f) / 2000.0f;
        const float r = std::sqrt(1.0f - y * y), phi = 2.39996323f * float(i);
        const glm::vec3 d(r * std::cos(phi), y, r * std::sin(phi));
        const int face = cube_face(d);
        const LightMatrices m = cube_face_matrices(light, face, 0.1f, 10.0f, map_size, margin_texels);
        const glm::vec4 clip = m.projection * m.view * glm::vec4(light + 3.0f * d, 1.0f);
        const glm::vec3 ndc = glm::vec3(clip) / clip.w;
        closest = std::min(closest, 1.0f - std::max(std::abs(ndc.x), std::abs(ndc.y)));
        // The view depth in the face is the major-axis coordinate: what the comparison relies on.
        CHECK(-(m.view * glm::vec4(light + 3.0f * d, 1.0f)).z == doctest::Approx(3.0f * glm::abs(d)[face / 2]));
    }
    INFO("closest to a side, NDC: ", closest);
    CHECK(closest * 512.0f >= 2.98f);
}

TEST_CASE("perspective depth bias: the orthographic bias's view-depth shift, in the hyperbolic window depth") {
    // z_w = f/(f − n)·(1 − n/z_v); a shift of b·(f − n) in z_v at z_v changes z_w by about b·f·n/z_v².
    const float n = 0.5f, f = 10.0f, z = 4.0f, b = 0.002f;
    const auto window = [&](float zv) { return f / (f - n) * (1.0f - n / zv); };
    const double exact = window(z + b * (f - n)) - window(z);
    CHECK(perspective_depth_bias(b, n, f, z) == doctest::Approx(exact).epsilon(0.01));  // first order: 0.5 %
}

TEST_CASE("a point light's cube shadow map: the box's shadow below it and the post's across two faces") {
    const ModelRenderer renderer(shadow_model(point_light()));
    const RenderedFrame f = renderer.render(top_view(), size, size, stage_options());
    REQUIRE(f.passes.size() == 3);
    CHECK(f.passes[0].name == "shadow map");  // the 0-lux directional light's
    CHECK(f.passes[1].name == "point shadow");
    CHECK(f.passes[1].stats.triangles_submitted == 6 * 24);  // both boxes into each of six faces
    CHECK(f.passes[2].name == "colour");
    // The box's shadow: its top face (y = 2, half-width ½) seen from the light 2 above it reaches
    // the ground 4 below the light at half-width ½·4/2 = 1 (its bottom face's shadow, ½·4/3, is
    // inside). Inside: shadowed; a little outside: lit, by exactly what Lambert says.
    check_shadowed(ground_at(f, 0.0f, -0.75f));  // (the box itself hides |x|, |z| < ½ from above)
    check_shadowed(ground_at(f, 0.8f, 0.8f));
    check_shadowed(ground_at(f, -0.8f, 0.0f));
    check_lit(ground_at(f, 1.2f, 0.0f));
    check_lit(ground_at(f, 0.0f, -1.2f));
    check_lit(ground_at(f, -1.2f, 1.2f));
    // The post's shadow runs from its foot (x = 3) outwards to its top's shadow at x = 3·4/2 = 6.
    // Ground points with x < 4 are in the cube's −Y face (|y| = 4 > x), beyond it in +X.
    check_shadowed(ground_at(f, 3.5f, 0.0f));  // −Y face
    check_shadowed(ground_at(f, 4.0f, 0.0f));  // on the seam
    check_shadowed(ground_at(f, 4.6f, 0.0f));  // +X face
    check_shadowed(ground_at(f, 5.5f, 0.0f));
    // Beside the post's shadow (it is 0.2·(1 .. 2) wide) the ground is lit in both faces.
    check_lit(ground_at(f, 3.5f, 0.5f));
    check_lit(ground_at(f, 4.6f, -0.5f));
}

TEST_CASE("a spot light's perspective shadow map: the box's shadow inside the cone") {
    const ModelRenderer renderer(shadow_model(spot_light()));
    const RenderedFrame f = renderer.render(top_view(), size, size, stage_options());
    REQUIRE(f.passes.size() == 3);
    CHECK(f.passes[1].name == "spot shadow");
    CHECK(f.passes[1].stats.triangles_submitted == 24);  // one map
    check_shadowed(ground_at(f, 0.0f, -0.75f));  // (the box itself hides |x|, |z| < ½ from above)
    check_shadowed(ground_at(f, 0.8f, -0.8f));
    // Inside the inner cone (radius 1.46 on the ground) the spot is a point light.
    check_lit(ground_at(f, 1.2f, 0.0f));
    check_lit(ground_at(f, 0.0f, 1.2f));
    // Outside the outer cone (radius 4·tan 30° = 2.31): no light at all, so black like a shadow.
    CHECK(ground_at(f, 2.5f, -1.0f).green == 0.0f);
}

TEST_CASE("a spot light wider than 60° is shadowed with the cube") {
    ModelLight wide = spot_light();
    wide.inner_cone = glm::radians(70.0f);
    wide.outer_cone = glm::radians(80.0f);  // reaches the ground at radius 4·tan 70° = 11 at full strength
    const RenderedFrame f = ModelRenderer(shadow_model(wide)).render(top_view(), size, size, stage_options());
    REQUIRE(f.passes.size() == 3);
    CHECK(f.passes[1].name == "spot shadow");
    CHECK(f.passes[1].stats.triangles_submitted == 6 * 24);  // six faces
    check_shadowed(ground_at(f, 0.8f, -0.8f));
    check_shadowed(ground_at(f, 4.6f, 0.0f));  // the post's shadow in the cube's +X face
    check_lit(ground_at(f, 1.2f, 0.0f));
    check_lit(ground_at(f, 4.6f, -0.5f));
}

TEST_CASE("the point and spot maps are reused while light and casters stay, and frames equal fresh ones") {
    for (const ModelLight& light : {point_light(), spot_light()}) {
        const Model m = shadow_model(light);
        const ModelRenderer sequence(m);
        const char* fresh_name = light.type == ModelLight::Type::point ? "point shadow" : "spot shadow";
        const char* reused_name = light.type == ModelLight::Type::point ? "point reused" : "spot reused";
        for (int frame = 0; frame < 3; ++frame) {
            CAPTURE(frame);
            ModelView view = top_view();
            view.view = glm::lookAt(glm::vec3(2.0f + float(frame), 20.0f, 0.5f * float(frame)),
                                    glm::vec3(2.0f, 0.0f, 0.0f), glm::vec3(0, 0, -1));
            const RenderedFrame reused = sequence.render(view, 64, 64, stage_options());
            const RenderedFrame fresh = ModelRenderer(m).render(view, 64, 64, stage_options());
            REQUIRE(reused.passes.size() == 3);
            CHECK(fresh.passes[1].name == std::string(fresh_name));
            CHECK(reused.passes[1].name == std::string(frame == 0 ? fresh_name : reused_name));
            if (frame > 0) CHECK(reused.passes[1].stats.triangles_submitted == 0);
            CHECK(reused.color.texels == fresh.color.texels);
        }
        // A moved light renders its maps again.
        Model moved = m;
        moved.lights[1].position.x += 0.25f;
        const ModelRenderer other(moved);
        CHECK(other.render(top_view(), 64, 64, stage_options()).passes[1].name == std::string(fresh_name));
    }
}

TEST_CASE("without the stage no light casts, and a light whose range ends before the casters casts nothing") {
    ModelRenderOptions no_stage = stage_options();
    no_stage.stage = false;
    const RenderedFrame f = ModelRenderer(shadow_model(point_light())).render(top_view(), size, size, no_stage);
    REQUIRE(f.passes.size() == 1);
    CHECK(f.passes[0].name == "colour");
    ModelLight short_range = point_light();
    short_range.range = 1.0f;  // the box is 2 away
    const RenderedFrame g = ModelRenderer(shadow_model(short_range)).render(top_view(), size, size, stage_options());
    REQUIRE(g.passes.size() == 2);
    CHECK(g.passes[1].name == "colour");
}
