// Shadow mapping end to end (pipeline/techniques/shadow_pass.*, shadow_bias.h, texture_space.h, spot_light.h
// and the "shadow" scene):
//   - the homogeneous texture-space matrix and the projected lookup land exactly on the light
//     pass's pixel centres and depths (dyadic inputs);
//   - shadow acne as a measured invariant on a plane under a grazing light, with and without bias;
//   - a box hovering over a plane: every camera pixel's shadow test agrees with the analytic
//     shadow except within one shadow-map texel of the analytic boundary;
//   - the course's scene against OpenGL: GL renders the same light pass and the same lookup
//     (sampler2DShadow in GLSL) and the shadow masks agree except within one texel of shadow edges.
#include "pipeline/techniques/shadow_bias.h"
#include "pipeline/techniques/shadow_pass.h"
#include "pipeline/techniques/spot_light.h"
#include "pipeline/techniques/texture_space.h"
#include "pipeline/world_position_shader.h"
#include "scenes/meshes.h"
#include "scenes/shadow_scene.h"

#include "mirror_draw.h"

#include <doctest/doctest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <optional>
#include <span>
#include <string>
#include <vector>

using namespace rk;
using namespace rk::test;

namespace {

// ---- A receiver shader for the tests: the pipeline's shadow test, nothing else -----------------

using ReceiverVaryings = ShadowReceiverVaryings;
using ReceiverVertexShader = ShadowReceiverVertexShader<MeshVertex>;

// Writes (visibility, id, world x, world z): the object id tells the plane (1) from a caster (2).
struct ReceiverShader {
    const ShadowMap* map;
    ShadowSampler sampler;
    ShadowBias bias;
    glm::vec3 light_position;
    float id;
    void operator()(const ReceiverVaryings& in, const FragmentIn&, FragmentOut& out) const {
        const glm::vec3 n = glm::normalize(in.normal);
        const float n_dot_l = glm::dot(n, glm::normalize(light_position - in.world));
        glm::vec4 q = in.shadow_coord;
        if (bias.normal_offset_texels != 0.0f)
            q = map->world_to_texture() *
                glm::vec4(normal_offset_position(bias, in.world, n, shadow_texel_world_size(*map, in.world)), 1.0f);
        const float v = shadow_visibility(map->depth, sampler, 1, q, shadow_bias(bias, n_dot_l));
        out.color0 = glm::vec4(v, id, in.world.x, in.world.z);
    }
};

struct Object {
    TriangleMesh mesh;
    float id;
};

ShadowMap render_shadow_map(const LightMatrices& light, const std::vector<Object>& objects, const ShadowBias& bias,
                            int size = 1024) {
    ShadowMap map = make_shadow_map(size, light);
    ShadowPass pass(map, bias.polygon_offset);
    for (const Object& o : objects)
        pass.draw(std::span<const MeshVertex>(o.mesh.vertices), std::span<const std::uint32_t>(o.mesh.indices));
    pass.finish();
    return map;
}

Image2D<glm::vec4> render_receivers(const ShadowMap& map, const std::vector<Object>& objects, const ShadowBias& bias,
                                    const SpotLight& light, const Camera& camera, int size) {
    Image2D<glm::vec4> color(size, size, glm::vec4(0.0f));
    Image2D<float> depth(size, size, 1.0f);
    RenderPass pass(Framebuffer{&color, &depth});
    RenderState state;
    state.depth.test = true;
    state.raster.cull = CullFace::back;
    const ReceiverVertexShader vs{camera.projection(1.0f) * camera.view(), map.world_to_texture()};
    for (const Object& o : objects)
        pass.draw(std::span<const MeshVertex>(o.mesh.vertices), std::span<const std::uint32_t>(o.mesh.indices), vs,
                  ReceiverShader{&map, ShadowSampler{}, bias, light.position, o.id}, state);
    pass.finish();
    return color;
}

// The shadow-map coordinate (s, t, D_ref) of a world point, in double, and whether it lies in the
// light's frustum.
struct MapCoord {
    glm::dvec3 str;
    bool inside;
};
MapCoord map_coord(const ShadowMap& map, const glm::dvec3& p) {
    const glm::dvec4 q = glm::dmat4(map.world_to_texture()) * glm::dvec4(p, 1.0);
    const glm::dvec3 s = glm::dvec3(q) / q.w;
    return {s, q.w > 0 && s.x >= 0 && s.x <= 1 && s.y >= 0 && s.y <= 1 && s.z >= 0 && s.z <= 1};
}

// The point of the plane y = height seen through shadow-map coordinate (s, t): the light's ray
// through that texel position, intersected with the plane.
std::optional<glm::dvec3> plane_point_at(const ShadowMap& map, const glm::dvec3& light_pos, glm::dvec2 st, double height) {
    const glm::dmat4 inv = glm::inverse(glm::dmat4(map.view_projection()));
    const glm::dvec4 h = inv * glm::dvec4(2.0 * st.x - 1.0, 2.0 * st.y - 1.0, 0.0, 1.0);
    const glm::dvec3 on_ray = glm::dvec3(h) / h.w;
    const glm::dvec3 d = on_ray - light_pos;
    if (std::abs(d.y) < 1e-12) return std::nullopt;
    const double t = (height - light_pos.y) / d.y;
    if (t <= 0) return std::nullopt;
    return light_pos + t * d;
}

// Does the segment from p to the light cross the box [lo, hi]? (slab test, Kay & Kajiya)
bool segment_hits_box(const glm::dvec3& p, const glm::dvec3& light, const glm::dvec3& lo, const glm::dvec3& hi) {
    const glm::dvec3 d = light - p;
    double t0 = 0.0, t1 = 1.0;
    for (int a = 0; a < 3; ++a) {
        if (std::abs(d[a]) < 1e-15) {
            if (p[a] < lo[a] || p[a] > hi[a]) return false;
            continue;
        }
        double ta = (lo[a] - p[a]) / d[a], tb = (hi[a] - p[a]) / d[a];
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
        if (t0 > t1) return false;
    }
    return true;
}

// The course's spot light frustum (n = 10, f = 65, 45°), at a given place.
SpotLight course_like_light(glm::vec3 position, glm::vec3 target) {
    SpotLight l;
    l.position = position;
    l.direction = glm::normalize(target - position);
    l.up = std::abs(l.direction.y) > 0.99f ? glm::vec3(0, 0, -1) : glm::vec3(0, 1, 0);
    l.fov_degrees = 45.0f;
    l.near_plane = 10.0f;
    l.far_plane = 65.0f;
    return l;
}

ShadowBias make_bias(DepthBias kind, float constant = 0.003f) {
    ShadowBias b;
    b.depth = kind;
    b.constant = constant;
    return b;
}

}  // namespace

// ---- Homogeneous texture space ---------------------------------------------------------------------

TEST_CASE("homogeneous texture space: the slide's matrix, and the shadow variant maps z too") {
    const glm::vec4 c(3.0f, -5.0f, 7.0f, 2.0f);  // (a', b', d', d)
    const glm::vec4 t = homogeneous_texture_space() * c;
    CHECK(t == glm::vec4(0.5f * 3.0f + 0.5f * 2.0f, 0.5f * -5.0f + 0.5f * 2.0f, 7.0f, 2.0f));
    const glm::vec4 s = shadow_texture_space() * c;
    CHECK(s == glm::vec4(t.x, t.y, 0.5f * 7.0f + 0.5f * 2.0f, 2.0f));
    // After the division: NDC → [0, 1]: (0.5·a'/d + 0.5, 0.5·b'/d + 0.5, 0.5·d'/d + 0.5).
    CHECK(dehomogenize(s) == glm::vec3(0.5f * 1.5f + 0.5f, 0.5f * -2.5f + 0.5f, 0.5f * 3.5f + 0.5f));
}

TEST_CASE("projected lookup: a point's shadow-map coordinate is its pixel centre in the light pass (exact)") {
    constexpr int size = 16;
    SUBCASE("perspective light (w varies): light-facing plane") {
        // A perspective projection with dyadic entries: 90° field of view, n = 1, f = 3:
        //   z_ndc = (−2z − 3)/(−z), w = −z. The plane z = −2 has w = 2 and z_w = 0.75.
        LightMatrices light;
        light.projection = glm::mat4(0.0f);
        light.projection[0][0] = 1.0f;
        light.projection[1][1] = 1.0f;
        light.projection[2][2] = -2.0f;
        light.projection[2][3] = -1.0f;
        light.projection[3][2] = -3.0f;
        light.near_plane = 1.0f;
        light.far_plane = 3.0f;
        ShadowMap map = make_shadow_map(size, light);
        {
            ShadowPass pass(map);
            const TriangleMesh quad = make_box({-8.0f, -8.0f, -3.0f}, {8.0f, 8.0f, -2.0f});
            pass.draw(std::span<const MeshVertex>(quad.vertices), std::span<const std::uint32_t>(quad.indices));
            pass.finish();
        }
        int exact = 0;
        for (int j = 0; j < size; ++j)
            for (int i = 0; i < size; ++i) {
                // The world point seen through pixel centre (i + ½, j + ½) at z = −2.
                const float x_ndc = (2.0f * i + 1.0f) / size - 1.0f, y_ndc = (2.0f * j + 1.0f) / size - 1.0f;
                const glm::vec3 p(2.0f * x_ndc, 2.0f * y_ndc, -2.0f);
                const glm::vec4 q = map.world_to_texture() * glm::vec4(p, 1.0f);
                REQUIRE(q.w == 2.0f);
                const glm::vec3 str = dehomogenize(q);
                CHECK(str.x * size == i + 0.5f);
                CHECK(str.y * size == j + 0.5f);
                CHECK(str.z == 0.75f);
                CHECK(map.depth.at(i, j) == str.z);  // the depth the light pass stored there
                // Without bias the lookup compares the stored depth with itself: LEQUAL passes,
                // LESS fails — the reference lands exactly on the texel's depth.
                ShadowSampler less;
                less.compare_func = CompareFunc::less;
                exact += shadow_visibility(map.depth, ShadowSampler{}, 1, q, 0.0f) == 1.0f &&
                         shadow_visibility(map.depth, less, 1, q, 0.0f) == 0.0f;
            }
        CHECK(exact == size * size);
    }
    SUBCASE("orthographic light (w = 1): tilted plane") {
        // ortho(−8, 8, −8, 8, 1, 17): dyadic. The plane z = −9 + x/4 has z_w = 0.5 − x/64.
        LightMatrices light;
        light.projection = glm::ortho(-8.0f, 8.0f, -8.0f, 8.0f, 1.0f, 17.0f);
        light.perspective = false;
        ShadowMap map = make_shadow_map(size, light);
        {
            ShadowPass pass(map);
            TriangleMesh quad;
            for (glm::vec2 c : {glm::vec2(-8, -8), glm::vec2(8, -8), glm::vec2(8, 8), glm::vec2(-8, 8)})
                quad.vertices.push_back({glm::vec3(c, -9.0f + c.x / 4.0f), glm::vec3(0, 0, 1)});
            quad.indices = {0, 1, 2, 0, 2, 3};
            pass.draw(std::span<const MeshVertex>(quad.vertices), std::span<const std::uint32_t>(quad.indices));
            pass.finish();
        }
        for (int j = 0; j < size; ++j)
            for (int i = 0; i < size; ++i) {
                const float x = ((2.0f * i + 1.0f) / size - 1.0f) * 8.0f, y = ((2.0f * j + 1.0f) / size - 1.0f) * 8.0f;
                const glm::vec3 p(x, y, -9.0f + x / 4.0f);
                const glm::vec4 q = map.world_to_texture() * glm::vec4(p, 1.0f);
                REQUIRE(q.w == 1.0f);  // orthographic: dehomogenising is a no-op
                const glm::vec3 str = dehomogenize(q);
                CHECK(str.x * size == i + 0.5f);
                CHECK(str.y * size == j + 0.5f);
                CHECK(str.z == 0.5f - x / 64.0f);
                CHECK(map.depth.at(i, j) == str.z);
            }
    }
}

// ---- Shadow acne, measured -------------------------------------------------------------------------

TEST_CASE("bias rules: each DepthBias mode is its formula of N·L") {
    ShadowBias b;
    b.constant = 0.004f;
    b.slope_scale = 0.01f;
    b.slope_min = 0.001f;
    b.grazing_scale = 3.0f;
    b.depth = DepthBias::none;
    CHECK(shadow_bias(b, 0.3f) == 0.0f);
    b.depth = DepthBias::constant;
    CHECK(shadow_bias(b, 0.3f) == 0.004f);
    b.depth = DepthBias::slope_scaled;  // max(k·(1 − N·L), b_min)
    CHECK(shadow_bias(b, 1.0f) == 0.001f);
    CHECK(shadow_bias(b, 0.0f) == 0.01f);
    CHECK(shadow_bias(b, -0.5f) == 0.01f);  // N·L clamped to [0, 1]
    b.depth = DepthBias::grazing_scaled;    // b·(1 + s·(1 − N·L)): b facing the light, (1 + s)·b grazing
    CHECK(shadow_bias(b, 1.0f) == 0.004f);
    CHECK(shadow_bias(b, 0.0f) == 0.004f * 4.0f);
    CHECK(shadow_bias(b, 0.5f) == doctest::Approx(0.004 * 2.5).epsilon(1e-6));
    CHECK(shadow_bias(b, 2.0f) == 0.004f);  // clamped
}

TEST_CASE("acne: a plane under a grazing light shadows itself without bias, not with the course's 0.003") {
    // The course's light frustum (n = 10, f = 65, 45°) 8 units above a plane, its axis 30° below
    // the horizon: the rays inside it meet the plane between 37.5° and 82.5° from its normal.
    // Nothing casts a shadow, so every shadowed pixel of the plane is acne.
    const glm::vec3 pos(0.0f, 8.0f, 0.0f);
    const SpotLight light = course_like_light(pos, pos + glm::vec3(0.0f, -0.5f, -0.8660254f));
    const std::vector<Object> objects = {{make_box({-150, -1, -150}, {150, 0, 150}), 1.0f}};
    Camera camera;
    camera.eye = {0.0f, 70.0f, -34.0f};
    camera.target = {0.0f, 0.0f, -34.0f};
    camera.up = {0.0f, 0.0f, -1.0f};
    camera.fov_y_degrees = 60.0f;
    camera.near_plane = 1.0f;
    camera.far_plane = 200.0f;

    const auto acne_fraction = [&](const ShadowBias& bias) {
        const ShadowMap map = render_shadow_map(spot_light_matrices(light), objects, bias);
        const Image2D<glm::vec4> img = render_receivers(map, objects, bias, light, camera, 256);
        int inside = 0, shadowed = 0;
        for (const glm::vec4& c : img.texels) {
            if (c.g != 1.0f) continue;
            if (!map_coord(map, {c.b, 0.0, c.a}).inside) continue;
            ++inside;
            shadowed += c.r < 1.0f;
        }
        REQUIRE(inside > 10000);  // most of the 256² view is plane inside the light's frustum
        return double(shadowed) / inside;
    };

    const double none = acne_fraction(make_bias(DepthBias::none));
    const double course = acne_fraction(make_bias(DepthBias::constant, 0.003f));
    MESSAGE("acne without bias: " << 100.0 * none << " % of the plane; with bias 0.003: " << 100.0 * course << " %");
    CHECK(none > 0.25);
    CHECK(course < 0.001);

    // The other remedies, with the scene's parameters, remove it too.
    ShadowBias slope = make_bias(DepthBias::slope_scaled);
    slope.slope_scale = 0.01f;
    slope.slope_min = 0.0005f;
    ShadowBias offset = make_bias(DepthBias::none);
    offset.polygon_offset = PolygonOffset{true, 2.0f, 64.0f, 0.0f};
    ShadowBias normal = make_bias(DepthBias::none);
    normal.normal_offset_texels = 1.5f;
    const double f_slope = acne_fraction(slope), f_offset = acne_fraction(offset), f_normal = acne_fraction(normal);
    MESSAGE("slope-scaled: " << 100.0 * f_slope << " %, polygon offset: " << 100.0 * f_offset
                             << " %, normal offset: " << 100.0 * f_normal << " %");
    CHECK(f_slope < 0.001);
    CHECK(f_offset < 0.001);
    CHECK(f_normal < 0.001);
}

// ---- A box over a plane, against the analytic shadow -------------------------------------------------

namespace {

struct BoxShadowResult {
    int plane_pixels = 0, shadowed_analytic = 0;
    int leaks = 0;        // should be shadowed, but lit, farther than one texel from the boundary
    int false_shadow = 0; // should be lit, but shadowed, farther than one texel from the boundary
    int near_boundary = 0;
};

BoxShadowResult box_over_plane(const ShadowBias& bias) {
    const glm::dvec3 box_lo(-2, 2, -2), box_hi(2, 4, 2);  // hovering 2 units above the plane y = 0
    const SpotLight light = course_like_light({6.0f, 20.0f, 1.0f}, {-2.0f, 0.0f, 0.0f});
    const std::vector<Object> objects = {{make_box({-40, -1, -40}, {40, 0, 40}), 1.0f},
                                         {make_box(glm::vec3(box_lo), glm::vec3(box_hi)), 2.0f}};
    Camera camera;
    camera.eye = {-9.0f, 14.0f, 7.0f};
    camera.target = {-2.0f, 0.0f, 0.0f};
    camera.fov_y_degrees = 45.0f;
    camera.near_plane = 1.0f;
    camera.far_plane = 100.0f;
    const ShadowMap map = render_shadow_map(spot_light_matrices(light), objects, bias);
    const Image2D<glm::vec4> img = render_receivers(map, objects, bias, light, camera, 384);
    const glm::dvec3 lp(light.position);
    const auto shadowed = [&](const glm::dvec3& p) { return segment_hits_box(p, lp, box_lo, box_hi); };

    BoxShadowResult r;
    const double texel = 1.0 / map.depth.width;
    for (const glm::vec4& c : img.texels) {
        if (c.g != 1.0f) continue;
        const glm::dvec3 p(c.b, 0.0, c.a);
        const MapCoord mc = map_coord(map, p);
        if (!mc.inside) continue;
        ++r.plane_pixels;
        const bool analytic = shadowed(p);
        r.shadowed_analytic += analytic;
        const bool lit = c.r == 1.0f;
        if (lit != analytic) continue;  // agrees (lit == !shadowed)
        // Disagrees: allowed only within one texel of the analytic boundary, i.e. if a point
        // one texel away in the map (8 neighbours) is on the other side.
        bool boundary = false;
        for (int dj = -1; dj <= 1 && !boundary; ++dj)
            for (int di = -1; di <= 1 && !boundary; ++di) {
                const auto q = plane_point_at(map, lp, {mc.str.x + di * texel, mc.str.y + dj * texel}, 0.0);
                boundary = q && shadowed(*q) != analytic;
            }
        if (boundary) {
            ++r.near_boundary;
        } else if (analytic) {
            ++r.leaks;
        } else {
            ++r.false_shadow;
        }
    }
    return r;
}

}  // namespace

TEST_CASE("box over a plane: shadowed pixels agree with the analytic shadow beyond one texel of its edge") {
    const BoxShadowResult r = box_over_plane(make_bias(DepthBias::constant, 0.003f));
    MESSAGE("bias 0.003: " << r.plane_pixels << " plane pixels, " << r.shadowed_analytic
                           << " in the analytic shadow; disagreements: " << r.near_boundary
                           << " within one texel of the edge, " << r.leaks << " leaks, " << r.false_shadow
                           << " false shadows");
    CHECK(r.shadowed_analytic > 5000);
    CHECK(r.leaks == 0);
    CHECK(r.false_shadow == 0);

    // The check can fail: far too much bias lets the whole box shadow leak (peter-panning, the
    // box hovers 2 units above the plane, about 0.06 in window depth), and no bias shows acne.
    const BoxShadowResult panned = box_over_plane(make_bias(DepthBias::constant, 0.2f));
    const BoxShadowResult acne = box_over_plane(make_bias(DepthBias::none));
    MESSAGE("bias 0.2: " << panned.leaks << " leaks; no bias: " << acne.false_shadow << " false shadows");
    CHECK(panned.leaks > r.shadowed_analytic / 2);
    CHECK(acne.false_shadow > r.plane_pixels / 10);
}

// ---- Lights and matrices --------------------------------------------------------------------------

TEST_CASE("spot light: inverse-square falloff, cone from cos inner to cos outer, Lambert") {
    SpotLight l;
    l.position = {0, 10, 0};
    l.direction = {0, -1, 0};
    l.cos_inner = std::cos(glm::radians(10.0f));
    l.cos_outer = std::cos(glm::radians(20.0f));
    l.emission = 100.0f;
    const glm::vec3 up(0, 1, 0);
    // On the axis: E = I / d².
    CHECK(spot_illumination(l, {0, 0, 0}, up).irradiance == doctest::Approx(1.0f));
    CHECK(spot_illumination(l, {0, 5, 0}, up).irradiance == doctest::Approx(4.0f));
    // Tilted receiver: × N·L.
    const glm::vec3 tilted = glm::normalize(glm::vec3(1, 1, 0));
    CHECK(spot_illumination(l, {0, 0, 0}, tilted).irradiance == doctest::Approx(1.0f * tilted.y));
    // Facing away: 0.
    CHECK(spot_illumination(l, {0, 0, 0}, -up).irradiance == 0.0f);
    // The cone: 1 inside the inner angle, 0 outside the outer, in between by the profile.
    CHECK(spot_cone(l, std::cos(glm::radians(5.0f))) == 1.0f);
    CHECK(spot_cone(l, std::cos(glm::radians(25.0f))) == 0.0f);
    const float mid = 0.5f * (l.cos_inner + l.cos_outer);
    CHECK(spot_cone(l, mid) == doctest::Approx(0.5f));
    l.cone = ConeProfile::smoothstep;
    const float quarter = l.cos_outer + 0.25f * (l.cos_inner - l.cos_outer);
    CHECK(spot_cone(l, quarter) == doctest::Approx(0.25f * 0.25f * (3.0f - 0.5f)));
    CHECK(spot_cone(l, mid) == doctest::Approx(0.5f));
}

TEST_CASE("spot light matrices: perspective(fov, 1, n, f) · lookAt(pos, pos + dir, up)") {
    const ShadowSceneSetup s = shadow_scene_setup();
    const LightMatrices m = spot_light_matrices(s.light);
    const glm::mat4 vp = m.projection * m.view;
    // A point on the axis at distance z projects to the map's centre with z_ndc of depth z.
    for (float z : {10.0f, 30.0f, 65.0f}) {
        const glm::vec4 c = vp * glm::vec4(s.light.position + z * s.light.direction, 1.0f);
        CHECK(c.x / c.w == doctest::Approx(0.0f).epsilon(1e-4));
        CHECK(c.y / c.w == doctest::Approx(0.0f).epsilon(1e-4));
        CHECK(c.w == doctest::Approx(z));
    }
    // Near → −1, far → +1 (GL's clip volume); the outer cone's edge (22.5°) → the map's edge.
    CHECK(dehomogenize(vp * glm::vec4(s.light.position + 10.0f * s.light.direction, 1.0f)).z == doctest::Approx(-1.0f));
    CHECK(dehomogenize(vp * glm::vec4(s.light.position + 65.0f * s.light.direction, 1.0f)).z == doctest::Approx(1.0f));
    const glm::vec3 side = glm::normalize(glm::cross(s.light.direction, s.light.up));
    const glm::vec3 edge = s.light.direction * std::cos(glm::radians(22.5f)) + side * std::sin(glm::radians(22.5f));
    CHECK(std::abs(dehomogenize(vp * glm::vec4(s.light.position + 30.0f * edge, 1.0f)).x) == doctest::Approx(1.0f));
    // Linearised depth: (z_v − n)/(f − n), 0 at the near plane, 1 at the far plane.
    for (float z : {10.0f, 28.0f, 65.0f}) {
        const float zw = 0.5f * dehomogenize(vp * glm::vec4(s.light.position + z * s.light.direction, 1.0f)).z + 0.5f;
        CHECK(linear_light_depth(m, zw) == doctest::Approx((z - 10.0f) / 55.0f).epsilon(1e-4));
    }
}

TEST_CASE("directional light: the orthographic projection is fitted tightly to the scene's bounds") {
    const Bounds b{{-40.0f, -0.05f, -40.0f}, {40.0f, 6.0f, 40.0f}};
    for (glm::vec3 dir : {glm::vec3(-0.742f, -0.660f, 0.119f), glm::vec3(0, -1, 0), glm::vec3(0.3f, -0.2f, 0.9f)}) {
        CAPTURE(dir);
        const LightMatrices m = directional_light_matrices(dir, b);
        CHECK_FALSE(m.perspective);
        const glm::mat4 vp = m.projection * m.view;
        glm::vec3 lo(10.0f), hi(-10.0f);
        for (int i = 0; i < 8; ++i) {
            const glm::vec4 c = vp * glm::vec4((i & 1) ? b.hi.x : b.lo.x, (i & 2) ? b.hi.y : b.lo.y,
                                               (i & 4) ? b.hi.z : b.lo.z, 1.0f);
            CHECK(c.w == doctest::Approx(1.0f));
            lo = glm::min(lo, glm::vec3(c));
            hi = glm::max(hi, glm::vec3(c));
        }
        // Every corner inside the clip volume, and the box touches each side (x, y exactly; z with
        // the small margin that keeps it off the near and far planes).
        for (int a = 0; a < 2; ++a) {
            CHECK(lo[a] == doctest::Approx(-1.0f).epsilon(1e-4));
            CHECK(hi[a] == doctest::Approx(1.0f).epsilon(1e-4));
        }
        CHECK(lo.z > -1.0f);
        CHECK(hi.z < 1.0f);
        CHECK(lo.z < -0.99f);
        CHECK(hi.z > 0.99f);
        // Light rays run along −z of the light's view: the direction maps to (0, 0, +) in NDC.
        const glm::vec3 d = glm::vec3(vp * glm::vec4(glm::normalize(dir), 0.0f));
        CHECK(std::abs(d.x) < 1e-5f);
        CHECK(std::abs(d.y) < 1e-5f);
        CHECK(d.z > 0.0f);
        // A texel's world width is the fitted width / W.
        const ShadowMap map = make_shadow_map(512, m);
        CHECK(shadow_texel_world_size(map, glm::vec3(0.0f)) == doctest::Approx(2.0f / (m.projection[0][0] * 512.0f)));
    }
}

// ---- The scene -----------------------------------------------------------------------------------

namespace {

const Image2D<float>& aov(const RenderedFrame& f, const std::string& name) {
    for (const auto& [n, img] : f.aovs)
        if (n == name) return img;
    FAIL("no AOV " << name);
    throw std::runtime_error("unreachable");
}

}  // namespace

// Timings are the benchmark's business, not this test's.
TEST_CASE("shadow scene: every frame renders, with the EXR channels") {
    const auto scene = find_scene("shadow");
    REQUIRE(scene);
    for (const NamedItem& frame : scene->frames()) {
        CAPTURE(frame.name);
        FrameRequest req;
        req.frame = frame.name;
        const RenderedFrame f = scene->render(req);
        CHECK(f.color.width == 512);
        for (const char* name : {"light.depth", "shadow.mask", "light.ref", "lit.R", "lit.G", "lit.B"})
            CHECK(aov(f, name).width == 512);
        double sum = 0.0;
        for (const glm::vec4& c : f.color.texels) sum += c.r;
        CHECK(sum > 0.0);  // not black
        // The PCF frame names its four panels (drawn by `rasterkit figures`); the others have one panel.
        CHECK(f.labels.size() == (frame.name == "pcf" ? 4u : 0u));
    }
    FrameRequest unknown;
    unknown.frame = "nope";
    CHECK_THROWS_AS(scene->render(unknown), std::invalid_argument);
}

TEST_CASE("shadow scene vs OpenGL: same light pass, same lookup in GLSL, same shadow mask") {
    const ShadowSceneSetup setup = shadow_scene_setup();
    REQUIRE(setup.bias.depth == DepthBias::constant);
    REQUIRE(setup.bias.constant == 0.003f);  // the GLSL below subtracts 0.003
    const LightMatrices light = spot_light_matrices(setup.light);
    const glm::mat4 vp_light = light.projection * light.view;
    const int map_size = setup.shadow_map_size, width = 512, height = 512;

    // Pass 1 in both. rasterkit: the ShadowPass; GL: a depth-only draw (depth test LESS).
    ShadowMap map = make_shadow_map(map_size, light);
    {
        ShadowPass pass(map);
        for (const TriangleMesh& m : setup.objects)
            pass.draw(std::span<const MeshVertex>(m.vertices), std::span<const std::uint32_t>(m.indices));
        pass.finish();
    }
    GlDraw light_draw;
    light_draw.depth_test = true;
    for (const TriangleMesh& m : setup.objects)
        for (std::uint32_t i : m.indices) light_draw.vertices.push_back(vertex(vp_light * glm::vec4(m.vertices[i].position, 1.0f)));
    GlFrameSpec light_spec;
    light_spec.width = light_spec.height = map_size;
    const GlFrame gl_map = gl().render(light_spec, {light_draw});
    int texels_differ = 0, coverage_differs = 0, big = 0;
    std::size_t worst_at = 0;
    double worst = 0.0;
    for (std::size_t i = 0; i < gl_map.depth.size(); ++i) {
        const float a = map.depth.texels[i], b = gl_map.depth[i];
        if (a != b) ++texels_differ;
        if ((a == 1.0f) != (b == 1.0f)) ++coverage_differs;
        else if (std::abs(double(a) - double(b)) > worst) {
            worst = std::abs(double(a) - double(b));
            worst_at = i;
        }
        big += std::abs(double(a) - double(b)) > std::ldexp(1.0, -20);
    }
    MESSAGE("shadow maps: " << texels_differ << " of " << map_size * map_size << " texels differ, " << coverage_differs
                            << " in coverage; " << big << " by more than 2^-20, the most (" << worst << ") at texel ("
                            << worst_at % map_size << ", " << worst_at / map_size << ")");
    // Tolerances, each the observed value (Mesa 22.3 llvmpipe, Debian 12) plus a stated margin:
    // - coverage: observed 0 of 1,048,576 texels; margin 0. Coverage is exact integer arithmetic on
    //   vertices snapped to 1/256 px with llvmpipe's fill rule, so any difference is a bug.
    // - texels more than 2^-20 apart: observed 6; margin ×2 (12), for depth planes that llvmpipe
    //   and rasterkit evaluate in float with different operation orders.
    // - largest difference: observed 2.09e-6; bound 2^-18 = 3.81e-6 (margin ×1.8), far below the
    //   bias 0.003 that the comparison adds.
    CHECK(coverage_differs == 0);
    CHECK(big <= 12);
    CHECK(worst < std::ldexp(1.0, -18));

    // Pass 2 in GL: the camera pass with the shadow lookup in GLSL, on GL's own shadow map.
    auto texture = std::make_shared<oracle::GlTexture>();
    texture->format = oracle::TexelFormat::depth32f;
    texture->width = texture->height = map_size;
    texture->levels.resize(1);
    for (float d : gl_map.depth) texture->levels[0].push_back({d, 0, 0, 0});
    texture->min_filter = texture->mag_filter = 0x2600;           // GL_NEAREST
    texture->wrap_s = texture->wrap_t = 0x812D;                   // GL_CLAMP_TO_BORDER
    texture->border_color = glm::vec4(1.0f);                      // border depth 1: lit
    texture->compare = true;
    texture->compare_func = 0x0203;                               // GL_LEQUAL
    GlDraw camera_draw;
    camera_draw.depth_test = true;
    camera_draw.cull = true;  // GL_BACK, as the scene
    camera_draw.texture = texture;
    camera_draw.fragment_source = R"(#version 450 core
layout(binding = 0) uniform sampler2DShadow u_shadow_map;
layout(location = 0) out vec4 result;
void main() {
    // v_color0 = T(1/2)S(1/2) * VP_light * p, interpolated perspective-correctly: divide here.
    float lit = 1.0;
    if (v_color0.w > 0.0) {
        vec3 p = v_color0.xyz / v_color0.w;
        lit = texture(u_shadow_map, vec3(p.xy, p.z - 0.003));
    }
    result = vec4(lit, 0.0, 0.0, 1.0);
}
)";
    const glm::mat4 vp_camera = setup.camera.projection(float(width) / float(height)) * setup.camera.view();
    const glm::mat4 to_shadow = shadow_texture_space() * vp_light;
    for (const TriangleMesh& m : setup.objects)
        for (std::uint32_t i : m.indices) {
            const glm::vec4 p(m.vertices[i].position, 1.0f);
            camera_draw.vertices.push_back(vertex(vp_camera * p, to_shadow * p));
        }
    GlFrameSpec camera_spec;
    camera_spec.width = width;
    camera_spec.height = height;
    const GlFrame gl_frame = gl().render(camera_spec, {camera_draw});

    // rasterkit: the scene's own frame, its shadow.mask channel.
    FrameRequest req;
    req.frame = "shadows";
    req.width = width;
    req.height = height;
    const RenderedFrame f = find_scene("shadow")->render(req);
    const Image2D<float>& mask = aov(f, "shadow.mask");

    // A mismatch is allowed only where the pixel's shadow-map texel has a neighbour (3×3) whose
    // comparison differs — within one texel of a shadow edge — in either map.
    const glm::dmat4 inv_camera = glm::inverse(glm::dmat4(vp_camera));
    const auto near_edge = [&](int x, int y) {
        const double zw = gl_frame.depth_at(x, y);
        const glm::dvec4 h = inv_camera * glm::dvec4((x + 0.5) / width * 2 - 1, (y + 0.5) / height * 2 - 1, 2 * zw - 1, 1);
        const MapCoord mc = map_coord(map, glm::dvec3(h) / h.w);
        const int i0 = int(std::floor(mc.str.x * map_size)), j0 = int(std::floor(mc.str.y * map_size));
        const double ref = mc.str.z - 0.003;
        std::optional<bool> first;
        const std::span<const float> maps[2] = {map.depth.texels, gl_map.depth};
        for (const std::span<const float> depth : maps)
            for (int dj = -1; dj <= 1; ++dj)
                for (int di = -1; di <= 1; ++di) {
                    const int i = i0 + di, j = j0 + dj;
                    const bool in = i >= 0 && j >= 0 && i < map_size && j < map_size;
                    const bool pass = ref <= (in ? depth[std::size_t(j) * map_size + i] : 1.0f);
                    if (first && *first != pass) return true;
                    first = pass;
                }
        return false;
    };
    int surface = 0, mismatches = 0, at_edges = 0, elsewhere = 0, shadowed = 0;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            if (gl_frame.depth_at(x, y) == 1.0f) continue;  // background
            ++surface;
            const float a = mask.at(x, y), b = gl_frame.color_at(x, y).r;
            shadowed += b == 0.0f;
            if (a == b) continue;
            ++mismatches;
            if (near_edge(x, y)) {
                ++at_edges;
            } else {
                if (elsewhere < 5) MESSAGE("mask differs away from an edge at (" << x << ", " << y << "): rk " << a << " gl " << b);
                ++elsewhere;
            }
        }
    MESSAGE("shadow mask: " << surface << " surface pixels, " << shadowed << " shadowed in GL; " << mismatches
                            << " differ, " << at_edges << " of them within one texel of a shadow edge");
    // Observed (Mesa 22.3 llvmpipe): 5,331 shadowed, 0 of 202,737 surface pixels differ. Margin: 8
    // pixels, and only within one texel of a shadow edge, where a reference depth within float
    // rounding of a texel's depth can compare either way (the two maps differ by up to 2.1e-6).
    CHECK(shadowed > 5000);
    CHECK(elsewhere == 0);
    CHECK(mismatches <= 8);
}

// FrameRequest::aovs = false (a PNG without --aov) drops draw buffers 1 and 2 of the camera
// pass, which switches the fragment stage to its single-target path: the frame itself must not
// change, bit for bit, in every frame of the scene, at one and at two threads.
TEST_CASE("shadow scene: a frame without AOVs has the same colour, depth and counters") {
    const auto scene = find_scene("shadow");
    for (const NamedItem& frame : scene->frames())
        for (int threads : {1, 2}) {
            CAPTURE(frame.name);
            CAPTURE(threads);
            FrameRequest req;
            req.frame = frame.name;
            req.width = 96;
            req.height = 72;
            req.threads = threads;
            const RenderedFrame with = scene->render(req);
            req.aovs = false;
            const RenderedFrame without = scene->render(req);
            CHECK(!with.aovs.empty());
            CHECK(without.aovs.empty());
            CHECK(with.color.texels == without.color.texels);
            CHECK(with.depth.texels == without.depth.texels);
            REQUIRE(with.passes.size() == without.passes.size());
            for (std::size_t p = 0; p < with.passes.size(); ++p) {
                CHECK(with.passes[p].stats.fragments_shaded == without.passes[p].stats.fragments_shaded);
                CHECK(with.passes[p].stats.fragments_written == without.passes[p].stats.fragments_written);
            }
        }
}
