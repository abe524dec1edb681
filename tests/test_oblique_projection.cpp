// Lengyel's oblique near plane (pipeline/techniques/oblique_projection.h): its algebra on random
// cameras and planes, rendering with it against the standard projection plus a user clip plane,
// and rasterkit's oblique rendering against OpenGL's with the same matrix.
#include "analytic.h"
#include "mirror_draw.h"
#include "pipeline/techniques/oblique_projection.h"
#include "pipeline/techniques/planar_reflection.h"
#include "random_draws.h"

#include <doctest/doctest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <random>

using namespace rk;
using namespace rk::test;

namespace {

struct Setup {
    glm::mat4 view, projection, oblique;
    glm::vec4 world_plane, view_plane;  // the kept side is + ; the eye is on the − side
    glm::vec3 eye;
    float near_plane, far_plane;
};

glm::vec3 random_unit(std::mt19937& rng) {
    std::normal_distribution<float> g(0.0f, 1.0f);
    for (;;) {
        const glm::vec3 v = random_vec<3>(g, rng);
        if (glm::length(v) > 1e-3f) return glm::normalize(v);
    }
}

// A random camera (field of view, aspect, near, far, position, direction) and a random world plane
// that passes through the view frustum with the eye on its negative side.
// With off_centre, an asymmetric glm::frustum whose window is shifted by up to half its size.
Setup random_setup(std::mt19937& rng, bool off_centre = false) {
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    Setup s;
    s.near_plane = 0.1f + u(rng);
    s.far_plane = s.near_plane * (20.0f + 200.0f * u(rng));
    const float fov = glm::radians(30.0f + 60.0f * u(rng)), aspect = 0.6f + u(rng);
    s.projection = glm::perspective(fov, aspect, s.near_plane, s.far_plane);
    if (off_centre) {
        const float ht = s.near_plane * std::tan(0.5f * fov), hw = ht * aspect;
        const float ox = u(rng) - 0.5f, oy = u(rng) - 0.5f;
        s.projection =
            glm::frustum(-hw + ox * hw, hw + ox * hw, -ht + oy * ht, ht + oy * ht, s.near_plane, s.far_plane);
    }
    s.eye = (random_vec<3>(u, rng) - 0.5f) * 200.0f;
    const glm::vec3 dir = random_unit(rng);
    s.view = glm::lookAt(s.eye, s.eye + dir, std::abs(dir.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0));
    // The plane through a point on the view axis between 5 % and 60 % of the way to the far plane,
    // facing away from the eye within 75° of the view direction, so it cuts the frustum.
    for (;;) {
        const glm::vec3 n = random_unit(rng);
        if (glm::dot(n, dir) < 0.26f) continue;
        const glm::vec3 through = s.eye + dir * (s.far_plane * (0.05f + 0.55f * u(rng)));
        s.world_plane = glm::vec4(n, -glm::dot(n, through));
        break;
    }
    s.view_plane = transform_plane(s.view, s.world_plane);
    s.oblique = oblique_near_plane(s.projection, s.view_plane);
    return s;
}

}  // namespace

TEST_CASE("oblique near plane: the plane maps to z_ndc = −1, behind it is clipped, x, y, w unchanged") {
    for (const bool off_centre : {false, true}) {
        CAPTURE(off_centre);
        std::mt19937 rng(off_centre ? 97 : 91);
        std::uniform_real_distribution<float> u(-1.0f, 1.0f), pos(0.0f, 1.0f);
        double worst_on_plane = 0.0;
        int on_plane = 0, behind = 0, kept = 0;
        for (int c = 0; c < 200; ++c) {
            const Setup s = random_setup(rng, off_centre);
            REQUIRE(s.view_plane.w < 0.0f);
            const glm::mat4 inv_p = glm::inverse(s.projection);
            for (int k = 0; k < 200; ++k) {
                // A view ray through a random point of the image and where it meets the plane.
                const glm::vec4 far_point = inv_p * glm::vec4(random_vec<2>(u, rng), 1.0f, 1.0f);
                const glm::vec3 ray = glm::vec3(far_point) / far_point.w;  // view space, on the far plane
                const float hit = -s.view_plane.w / glm::dot(glm::vec3(s.view_plane), ray);  // fraction of ray
                // x, y and w are the standard projection's, bit for bit (their rows are untouched).
                const glm::vec4 p(ray * (0.01f + 0.99f * pos(rng)), 1.0f);
                const glm::vec4 a = s.projection * p, b = s.oblique * p;
                CHECK(a.x == b.x);
                CHECK(a.y == b.y);
                CHECK(a.w == b.w);
                // The kept side: dot(C, p) ≥ 0 ⇔ z ≥ −w (the new near plane); the other side is clipped.
                const float side = glm::dot(s.view_plane, p);
                if (std::abs(side) > 1e-3f * std::abs(s.view_plane.w)) {
                    if (side < 0.0f) {
                        ++behind;
                        CHECK(b.z < -b.w);
                    } else {
                        ++kept;
                        CHECK(b.z >= -b.w);
                        CHECK(b.z <= b.w);  // nothing of the original frustum is lost at the far plane
                    }
                }
                // Points on the plane: z_ndc = −1 (in double, to see the matrix's error, not the point's).
                if (hit > 0.0f && hit < 1.0f) {
                    const glm::dvec4 q(glm::dvec3(ray) * double(hit), 1.0);
                    const glm::dvec4 cq = glm::dmat4(s.oblique) * q;
                    worst_on_plane = std::max(worst_on_plane, std::abs(cq.z / cq.w + 1.0));
                    ++on_plane;
                }
            }
        }
        MESSAGE(std::string(off_centre ? "off-centre frusta" : "symmetric frusta")
                << ": points on the plane: " << on_plane << ", worst |z_ndc + 1| = " << worst_on_plane << "; " << behind
                << " behind (clipped), " << kept << " kept");
        CHECK(on_plane > 10000);
        CHECK(behind > 5000);
        CHECK(kept > 5000);
        // Observed 5.6e-7 (symmetric) and 5.5e-7 (off-centre) over 200 cameras each (a float matrix,
        // far/near up to 220); margin ×5.
        CHECK(worst_on_plane < 3e-6);
    }
}

TEST_CASE("oblique near plane: depth order along every view ray is preserved") {
    std::mt19937 rng(92);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    int rays = 0, steps = 0;
    for (int c = 0; c < 100; ++c) {
        const Setup s = random_setup(rng);
        const glm::mat4 inv_p = glm::inverse(s.projection);
        for (int k = 0; k < 50; ++k) {
            const glm::vec4 far_point = inv_p * glm::vec4(random_vec<2>(u, rng), 1.0f, 1.0f);
            const glm::vec3 ray = glm::vec3(far_point) / far_point.w;
            // 64 points from the near plane to the far plane, in double so that the matrix is what
            // is tested: z_ndc must grow strictly with the distance, as the standard one does.
            double last_std = -2.0, last_obl = -1e300;
            bool increasing = true, increasing_std = true;
            for (int i = 0; i <= 64; ++i) {
                const double t = (s.near_plane + (s.far_plane - s.near_plane) * i / 64.0) / s.far_plane;
                const glm::dvec4 p(glm::dvec3(ray) * t, 1.0);
                const glm::dvec4 a = glm::dmat4(s.projection) * p, b = glm::dmat4(s.oblique) * p;
                increasing &= b.z / b.w > last_obl;
                increasing_std &= a.z / a.w > last_std;
                last_obl = b.z / b.w;
                last_std = a.z / a.w;
                ++steps;
            }
            CHECK(increasing);
            CHECK(increasing_std);
            ++rays;
        }
    }
    MESSAGE(rays << " rays, " << steps << " points");
}

TEST_CASE("oblique near plane: the original near plane gives back the projection; bad planes") {
    // C = (0, 0, −1, −n) keeps −z ≥ n: the standard near plane. The far corner Q is then at
    // distance f − n from it, and a·C − m4 must reproduce the third row.
    float worst = 0.0f;
    for (float n : {0.1f, 1.0f, 3.0f})
        for (float f : {10.0f, 100.0f, 2500.0f}) {
            const glm::mat4 p = glm::perspective(glm::radians(50.0f), 1.3f, n, f);
            const glm::mat4 o = oblique_near_plane(p, glm::vec4(0, 0, -1, -n));
            CAPTURE(n);
            CAPTURE(f);
            for (int c = 0; c < 4; ++c) {
                const float rel = std::abs(o[c][2] - p[c][2]) / std::max(1.0f, std::abs(p[c][2]));
                worst = std::max(worst, rel);
                // Observed worst relative difference 1.2e-7 (the inverse's rounding); margin ×8.
                CHECK(rel <= 1e-6f);
                for (int r : {0, 1, 3}) CHECK(o[c][r] == p[c][r]);
            }
        }
    MESSAGE("the standard near plane reproduces the third row within " << worst << " (relative)");
    const glm::mat4 p = glm::perspective(glm::radians(60.0f), 1.0f, 1.0f, 100.0f);
    // The eye on the plane or on its + side: the depth order would be lost or reversed.
    CHECK_THROWS_AS(oblique_near_plane(p, glm::vec4(0, 1, 0, 0)), std::invalid_argument);
    CHECK_THROWS_AS(oblique_near_plane(p, glm::vec4(0, 1, 0, 2)), std::invalid_argument);
    // A plane with the whole frustum behind it (looking along −z, keeping z ≥ 5 behind the eye):
    // nothing can be visible, and every point is clipped.
    const glm::mat4 none = oblique_near_plane(p, glm::vec4(0, 0, 1, -5));
    for (float z : {-1.5f, -10.0f, -99.0f}) {
        const glm::vec4 c = none * glm::vec4(0.3f, -0.2f, z, 1.0f);
        CHECK(c.z < -c.w);
    }
}

// ---- Rendering with the oblique matrix ----------------------------------------------------------

namespace {

struct Scene {
    Setup s;
    std::vector<glm::vec3> world;  // three per triangle
};

// Triangles straddling the plane inside the view frustum, between 2·near and half the far
// distance, each about a tenth of the image across.
Scene random_scene(std::mt19937& rng, int triangles) {
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    Scene sc;
    for (;;) {
        sc.s = random_setup(rng);
        sc.s.far_plane = std::min(sc.s.far_plane, 60.0f * sc.s.near_plane);
        sc.s.projection = glm::perspective(glm::radians(55.0f), 1.0f, sc.s.near_plane, sc.s.far_plane);
        sc.s.oblique = oblique_near_plane(sc.s.projection, sc.s.view_plane);
        const glm::mat4 inv_p = glm::inverse(sc.s.projection), inv_v = glm::inverse(sc.s.view);
        sc.world.clear();
        for (int tries = 0; tries < 20 * triangles && int(sc.world.size()) < 3 * triangles; ++tries) {
            const glm::vec4 f = inv_p * glm::vec4(0.8f * random_vec<2>(u, rng), 1.0f, 1.0f);
            const glm::vec3 ray = glm::vec3(f) / f.w;
            const float hit = -sc.s.view_plane.w / glm::dot(glm::vec3(sc.s.view_plane), ray);
            const float t = hit * (1.0f + 0.1f * u(rng));
            const float dist = t * sc.s.far_plane;
            if (!(dist > 2.0f * sc.s.near_plane && dist < 0.5f * sc.s.far_plane)) continue;
            const glm::vec3 centre = ray * t;
            for (int k = 0; k < 3; ++k) {
                const glm::vec3 off = random_vec<3>(u, rng);
                sc.world.push_back(glm::vec3(inv_v * glm::vec4(centre + off * (0.2f * dist), 1.0f)));
            }
        }
        if (int(sc.world.size()) == 3 * triangles) return sc;
    }
}

glm::vec4 tag(int triangle) { return {float(triangle + 1) / 256.0f, 0.5f, float(triangle % 7) / 8.0f, 1.0f}; }

// The scene through `matrix` (world → clip); with clip_plane, gl_ClipDistance[0] = dot(plane, x).
GlDraw scene_draw(const Scene& sc, const glm::mat4& matrix, bool clip_plane) {
    GlDraw d;
    d.depth_test = true;
    d.interpolation = oracle::Interpolation::flat;
    d.clip_distances = clip_plane ? 1 : 0;
    for (std::size_t i = 0; i < sc.world.size(); ++i) {
        GlVertex v = vertex(matrix * glm::vec4(sc.world[i], 1.0f), tag(int(i / 3)));
        if (clip_plane) v.clip_distance[0] = glm::dot(sc.s.world_plane, glm::vec4(sc.world[i], 1.0f));
        d.vertices.push_back(v);
    }
    return d;
}

// The distance in pixels from the centre of pixel (x, y) to the plane's image: the nearest of the
// segments along which the plane cuts a triangle, projected to window coordinates. Differences
// caused by where the cut is made must lie within one pixel of it.
double distance_to_plane_image(const Scene& sc, int x, int y, int w, int h) {
    const glm::dmat4 vp = glm::dmat4(sc.s.projection) * glm::dmat4(sc.s.view);
    const glm::dvec2 centre(x + 0.5, y + 0.5);
    double best = 1e300;
    for (std::size_t t = 0; t + 2 < sc.world.size(); t += 3) {
        glm::dvec2 ends[2];
        int found = 0;
        for (int k = 0; k < 3; ++k) {
            const glm::dvec3 a(sc.world[t + k]), b(sc.world[t + (k + 1) % 3]);
            const double sa = glm::dot(glm::dvec4(sc.s.world_plane), glm::dvec4(a, 1.0));
            const double sb = glm::dot(glm::dvec4(sc.s.world_plane), glm::dvec4(b, 1.0));
            if ((sa < 0.0) == (sb < 0.0) || found == 2) continue;
            const glm::dvec4 c = vp * glm::dvec4(a + (b - a) * (sa / (sa - sb)), 1.0);
            ends[found++] = glm::dvec2((c.x / c.w + 1.0) * 0.5 * w, (c.y / c.w + 1.0) * 0.5 * h);
        }
        if (found < 2) continue;
        const glm::dvec2 d = ends[1] - ends[0];
        const double s = std::clamp(glm::dot(centre - ends[0], d) / std::max(glm::dot(d, d), 1e-300), 0.0, 1.0);
        best = std::min(best, glm::length(centre - (ends[0] + s * d)));
    }
    return best;
}

// The distance in pixels from the centre of pixel (x, y) to the outline of what the plane leaves of
// the triangles it cuts: the cut itself and the remaining pieces of their edges. Clipping makes new
// vertices on those edges, rounded, so coverage right next to them may change; an uncut triangle
// keeps its vertices and its edges bit for bit.
double distance_to_cut_outline(const Scene& sc, int x, int y, int w, int h) {
    const glm::dmat4 vp = glm::dmat4(sc.s.projection) * glm::dmat4(sc.s.view);
    const glm::dvec2 centre(x + 0.5, y + 0.5);
    double best = 1e300;
    for (std::size_t t = 0; t + 2 < sc.world.size(); t += 3) {
        double side[3];
        for (int k = 0; k < 3; ++k)
            side[k] = glm::dot(glm::dvec4(sc.s.world_plane), glm::dvec4(glm::dvec3(sc.world[t + k]), 1.0));
        if ((side[0] < 0.0) == (side[1] < 0.0) && (side[1] < 0.0) == (side[2] < 0.0)) continue;  // not cut
        std::vector<glm::dvec2> poly;  // the kept polygon (Sutherland–Hodgman against the plane), in pixels
        const auto window = [&](const glm::dvec3& p) {
            const glm::dvec4 c = vp * glm::dvec4(p, 1.0);
            return glm::dvec2((c.x / c.w + 1.0) * 0.5 * w, (c.y / c.w + 1.0) * 0.5 * h);
        };
        for (int k = 0; k < 3; ++k) {
            const glm::dvec3 a(sc.world[t + k]), b(sc.world[t + (k + 1) % 3]);
            const double sa = side[k], sb = side[(k + 1) % 3];
            if (sa >= 0.0) poly.push_back(window(a));
            if ((sa < 0.0) != (sb < 0.0)) poly.push_back(window(a + (b - a) * (sa / (sa - sb))));
        }
        for (std::size_t i = 0; i < poly.size(); ++i) {
            const glm::dvec2 e0 = poly[i], d = poly[(i + 1) % poly.size()] - e0;
            const double s = std::clamp(glm::dot(centre - e0, d) / std::max(glm::dot(d, d), 1e-300), 0.0, 1.0);
            best = std::min(best, glm::length(centre - (e0 + s * d)));
        }
    }
    return best;
}

}  // namespace

TEST_CASE("oblique projection versus the standard one with gl_ClipDistance at the same plane") {
    // The same pixels must survive, in rasterkit and in GL: differences only where the plane cuts —
    // at the cut itself or along an edge of a cut triangle, which both clippers rebuild from new,
    // rounded vertices (distance_to_cut_outline).
    std::mt19937 rng(93);
    const int w = 128, h = 128;
    int total_covered = 0, along_cut = 0, diff_rk = 0, diff_gl = 0;
    double worst_rk = 0.0, worst_gl = 0.0;
    const auto off_cut = [&](const Scene& sc, int x, int y) {
        return std::min(distance_to_plane_image(sc, x, y, w, h), distance_to_cut_outline(sc, x, y, w, h));
    };
    for (int c = 0; c < 8; ++c) {
        const Scene sc = random_scene(rng, 150);
        const glm::mat4 vp = sc.s.projection * sc.s.view, vo = sc.s.oblique * sc.s.view;
        const GlDraw standard = scene_draw(sc, vp, true), oblique = scene_draw(sc, vo, false);
        const GlFrame a = render_rk({w, h}, {standard}), b = render_rk({w, h}, {oblique});
        const GlFrame ga = gl().render({w, h}, {standard}), gb = gl().render({w, h}, {oblique});
        int covered = 0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const bool cov = a.color_at(x, y).a != 0.0f;
                covered += cov;
                along_cut += cov && distance_to_plane_image(sc, x, y, w, h) <= 1.0;
                if (a.color_at(x, y) != b.color_at(x, y)) {
                    ++diff_rk;
                    worst_rk = std::max(worst_rk, off_cut(sc, x, y));
                }
                if (ga.color_at(x, y) != gb.color_at(x, y)) {
                    ++diff_gl;
                    worst_gl = std::max(worst_gl, off_cut(sc, x, y));
                }
            }
        CAPTURE(c);
        CHECK(covered > w * h / 10);
        total_covered += covered;
    }
    MESSAGE("8 cameras: " << total_covered << " covered pixels, " << along_cut << " of them within 1 px of a cut; "
                          << "oblique versus clip distance differ at " << diff_rk << " px in rasterkit (at most "
                          << worst_rk << " px from the cut's outline), at " << diff_gl << " px in GL (at most "
                          << worst_gl << " px)");
    CHECK(along_cut > 2000);  // the plane does cut what is visible
    // "Within one pixel of the plane's image" holds with room to spare: observed 6e-4 px. The new
    // vertices are snapped to 1/256 px (3.9e-3), so a flip can only happen that close to the ideal
    // outline; bound 1/64 px (4 snapping steps).
    CHECK(worst_rk <= 1.0 / 64.0);
    CHECK(worst_gl <= 1.0 / 64.0);
}

TEST_CASE("oblique projection: rasterkit against OpenGL with the same matrix") {
    std::mt19937 rng(94);
    const int w = 128, h = 128;
    const double tol = std::ldexp(1.0, -20);
    int colour_diff = 0, depth_off = 0, gl_off = 0, covered = 0;
    double worst_depth = 0.0, worst_distance = 0.0;
    for (int c = 0; c < 8; ++c) {
        const Scene sc = random_scene(rng, 150);
        const GlDraw d = scene_draw(sc, sc.s.oblique * sc.s.view, false);
        const GlFrame g = gl().render({w, h}, {d});
        const GlFrame r = render_rk({w, h}, {d});
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const glm::vec4 rc = r.color_at(x, y);
                covered += rc.a != 0.0f;
                if (rc != g.color_at(x, y)) {
                    ++colour_diff;
                    worst_distance = std::max(worst_distance, distance_to_plane_image(sc, x, y, w, h));
                    continue;
                }
                if (rc.a == 0.0f) continue;
                const double dz = std::abs(double(r.depth_at(x, y)) - double(g.depth_at(x, y)));
                if (dz > tol) {
                    // As in test_depth.cpp: accepted only if rasterkit is the closer to the exact depth.
                    const int t = static_cast<int>(std::lround(rc.r * 256.0f)) - 1;
                    const GlVertex* v = &d.vertices[static_cast<std::size_t>(3 * t)];
                    const glm::dvec2 n = ndc_of_pixel(x, y, w, h);
                    const auto l = clip_barycentrics(v[0].position, v[1].position, v[2].position, n.x, n.y);
                    REQUIRE(l.has_value());
                    double zc = 0.0, wc = 0.0;
                    for (int k = 0; k < 3; ++k) {
                        zc += (*l)[k] * v[k].position.z;
                        wc += (*l)[k] * v[k].position.w;
                    }
                    const double exact = 0.5 * zc / wc + 0.5;
                    if (std::abs(exact - r.depth_at(x, y)) <= std::abs(exact - g.depth_at(x, y))) {
                        ++gl_off;
                        continue;
                    }
                    ++depth_off;
                }
                worst_depth = std::max(worst_depth, dz);
            }
    }
    MESSAGE("8 cameras, " << covered << " covered pixels: " << colour_diff << " differ in colour (at most "
                          << worst_distance << " px from the plane's image), worst depth difference " << worst_depth
                          << ", " << gl_off << " pixels where llvmpipe is the farther from the exact depth");
    CHECK(covered > 8 * w * h / 10);
    CHECK(colour_diff == 0);
    CHECK(depth_off == 0);
    CHECK(worst_depth <= tol);
}

// ---- Fragment-shader discard versus the oblique near plane (slide "Clipping im Fragment Shader?") ----

namespace {

struct TaggedVertex {
    glm::vec3 world;
    glm::vec4 color;
};

struct WorldColorV {
    glm::vec3 world;
    glm::vec4 color;
    static constexpr std::array<Interpolation, 7> interpolation = {
        Interpolation::smooth, Interpolation::smooth, Interpolation::smooth, Interpolation::flat,
        Interpolation::flat,   Interpolation::flat,   Interpolation::flat};
};

struct ClipVS {
    using Varyings = WorldColorV;
    glm::mat4 view_projection;
    void operator()(const TaggedVertex& v, VertexOut<WorldColorV>& out) const {
        out.position = view_projection * glm::vec4(v.world, 1.0f);
        out.varyings.world = v.world;
        out.varyings.color = v.color;
    }
};

// The slide's shader: discard when dot(vec4(world_position, 1), water_plane) < 0.
struct DiscardFS {
    static constexpr bool may_discard = true;
    glm::vec4 plane;
    void operator()(const WorldColorV& in, const FragmentIn&, FragmentOut& out) const {
        if (glm::dot(glm::vec4(in.world, 1.0f), plane) < 0.0f) {
            out.discard();
            return;
        }
        out.color0 = in.color;
    }
};

struct PlainFS {
    void operator()(const WorldColorV& in, const FragmentIn&, FragmentOut& out) const { out.color0 = in.color; }
};

std::size_t triangle_of(const glm::vec4& tag_color) { return std::size_t(std::lround(tag_color.r * 256.0f) - 1); }

template <class FS>
RenderTarget render_scene(const Scene& sc, const glm::mat4& vp, const FS& fs, PassStats& stats, int w, int h) {
    std::vector<TaggedVertex> v;
    for (std::size_t i = 0; i < sc.world.size(); ++i) v.push_back({sc.world[i], tag(int(i / 3))});
    RenderTarget rt(w, h);
    RenderPass pass(rt.fb());
    pass.clear(glm::vec4(0.0f), 1.0f);
    RenderState s;
    s.depth.test = true;
    pass.draw(std::span<const TaggedVertex>(v), {}, ClipVS{vp}, fs, s);
    pass.finish();
    stats = pass.stats();
    return rt;
}

}  // namespace

TEST_CASE("discard in the fragment shader versus the oblique near plane: same image, fewer fragments") {
    std::mt19937 rng(95);
    const int w = 128, h = 128;
    std::uint64_t shaded_discard = 0, shaded_oblique = 0;
    int diff = 0, behind_visible = 0, at_cut = 0, at_edge = 0;
    double worst_distance = 0.0, worst_behind = 0.0;
    for (int c = 0; c < 8; ++c) {
        const Scene sc = random_scene(rng, 150);
        PassStats sd, so;
        const RenderTarget a = render_scene(sc, sc.s.projection * sc.s.view, DiscardFS{sc.s.world_plane}, sd, w, h);
        const RenderTarget b = render_scene(sc, sc.s.oblique * sc.s.view, PlainFS{}, so, w, h);
        CAPTURE(c);
        CHECK(so.fragments_shaded < sd.fragments_shaded);
        shaded_discard += sd.fragments_shaded;
        shaded_oblique += so.fragments_shaded;
        const glm::dmat4 vp = glm::dmat4(sc.s.projection) * glm::dmat4(sc.s.view);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const glm::vec4 cb = b.color.at(x, y);
                const glm::vec4 ca = a.color.at(x, y);
                if (ca != cb) {
                    // Where the two images differ, the plane must cut there: at the cut, or along an
                    // edge of a cut triangle that the clipper rebuilt from a new, rounded vertex.
                    ++diff;
                    const double cut = distance_to_plane_image(sc, x, y, w, h);
                    const double outline = distance_to_cut_outline(sc, x, y, w, h);
                    (cut <= 1.0 ? at_cut : at_edge)++;
                    worst_distance = std::max(worst_distance, std::min(cut, outline));
                }
                if (cb.a == 0.0f) continue;
                // The surface the oblique map shows here: on the kept side, or within a pixel of the cut.
                const std::size_t t = 3 * triangle_of(cb);
                glm::dvec4 cc[3];
                for (int k = 0; k < 3; ++k) cc[k] = vp * glm::dvec4(glm::dvec3(sc.world[t + k]), 1.0);
                const glm::dvec2 n = ndc_of_pixel(x, y, w, h);
                const auto l = clip_barycentrics(cc[0], cc[1], cc[2], n.x, n.y);
                REQUIRE(l.has_value());
                glm::dvec3 p(0.0);
                for (int k = 0; k < 3; ++k) p += (*l)[k] * glm::dvec3(sc.world[t + k]);
                if (glm::dot(glm::dvec4(sc.s.world_plane), glm::dvec4(p, 1.0)) < 0.0) {
                    ++behind_visible;
                    worst_behind = std::max(worst_behind, distance_to_plane_image(sc, x, y, w, h));
                }
            }
    }
    MESSAGE("8 cameras: fragments shaded with discard "
            << shaded_discard << ", with the oblique near plane " << shaded_oblique << "; " << diff << " px differ ("
            << at_cut << " within a pixel of the plane's image, " << at_edge
            << " next to a cut triangle's edge; at most " << worst_distance << " px from that outline); "
            << behind_visible << " px show a point behind the plane, at most " << worst_behind << " px from its image");
    // Observed 9.3e-4 px and 4.6e-5 px; bound 1/64 px as above (4 steps of the 1/256 px snapping).
    CHECK(worst_distance <= 1.0 / 64.0);
    CHECK(worst_behind <= 1.0 / 64.0);
}

TEST_CASE("oblique near plane: depth resolution as the header derives it") {
    // Along a view ray z_ndc = A + B/t (t the distance): the standard projection has
    // |B| = 2/(k·(1/n − 1/f)), the oblique one |B| = 2·D·f/(k·D_Q), with D the eye's distance from
    // the plane and D_Q the farthest far-rectangle corner's (k = −u_z of the unit ray u). B is
    // measured from the matrices (in double) at two distances and compared with both formulas.
    std::mt19937 rng(96);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    double worst_std = 0.0, worst_obl = 0.0, best_gain = 1e300, worst_gain = 0.0;
    for (int c = 0; c < 100; ++c) {
        const Setup s = random_setup(rng);
        const glm::dmat4 p(s.projection), o(s.oblique), inv_p = glm::inverse(glm::dmat4(s.projection));
        const glm::dvec4 cv = glm::dvec4(s.view_plane) / glm::length(glm::dvec3(s.view_plane));
        double d_q = -1e300;
        for (double sx : {-1.0, 1.0})
            for (double sy : {-1.0, 1.0}) {
                const glm::dvec4 corner = inv_p * glm::dvec4(sx, sy, 1.0, 1.0);
                d_q = std::max(d_q, glm::dot(cv, corner / corner.w));
            }
        const double d = -cv.w, n = s.near_plane, f = s.far_plane;
        const glm::dvec4 fp = inv_p * glm::dvec4(random_vec<2>(u, rng), 1.0, 1.0);
        const glm::dvec3 ray = glm::normalize(glm::dvec3(fp) / fp.w);
        const double k = -ray.z;
        const auto measured_b = [&](const glm::dmat4& m) {
            const double t1 = 2.0 * n, t2 = 0.5 * f;
            const glm::dvec4 a = m * glm::dvec4(ray * t1, 1.0), b = m * glm::dvec4(ray * t2, 1.0);
            return (a.z / a.w - b.z / b.w) / (1.0 / t1 - 1.0 / t2);
        };
        const double b_std = std::abs(measured_b(p)), b_obl = std::abs(measured_b(o));
        worst_std = std::max(worst_std, std::abs(b_std / (2.0 / (k * (1.0 / n - 1.0 / f))) - 1.0));
        worst_obl = std::max(worst_obl, std::abs(b_obl / (2.0 * d * f / (k * d_q)) - 1.0));
        best_gain = std::min(best_gain, b_obl / b_std);
        worst_gain = std::max(worst_gain, b_obl / b_std);
    }
    MESSAGE("measured B against the formulas: standard within " << worst_std << ", oblique within " << worst_obl
                                                                << "; |B_oblique|/|B_standard| from " << best_gain
                                                                << " to " << worst_gain);
    // Observed 1.2e-7 and 1.4e-5 (the float matrices; the oblique row is a difference); margin ×4.
    CHECK(worst_std < 5e-7);
    CHECK(worst_obl < 6e-5);
}
