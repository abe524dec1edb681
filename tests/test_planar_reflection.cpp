// Planar reflection (pipeline/techniques/planar_reflection.h, texture_space.h): the plane
// transform, the reflection matrices, the mirrored pass's facing (rendered with culling, against
// OpenGL) and the reflection map's lookup by point and by direction.
#include "mirror_draw.h"
#include "pipeline/techniques/clip_space.h"
#include "pipeline/techniques/oblique_projection.h"
#include "pipeline/techniques/planar_reflection.h"
#include "pipeline/techniques/texture_space.h"
#include "random_draws.h"

#include <doctest/doctest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <random>

using namespace rk;
using namespace rk::test;

namespace {

glm::mat4 random_affine(std::mt19937& rng) {
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    for (;;) {
        glm::mat4 m(1.0f);
        for (int c = 0; c < 3; ++c)
            for (int r = 0; r < 3; ++r) m[c][r] = 2.0f * u(rng);  // rotation, scale and shear
        for (int r = 0; r < 3; ++r) m[3][r] = 100.0f * u(rng);    // translation
        if (std::abs(glm::determinant(glm::mat3(m))) > 0.1f) return m;
    }
}

glm::vec4 random_plane(std::mt19937& rng) {
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    return {u(rng), u(rng), u(rng), 20.0f * u(rng)};  // n not normalised
}

}  // namespace

TEST_CASE("the inverse-transpose plane transform keeps dot(plane, point) under affine matrices") {
    std::mt19937 rng(71);
    std::uniform_real_distribution<float> u(-50.0f, 50.0f);
    double worst = 0.0;
    for (int i = 0; i < 2000; ++i) {
        const glm::mat4 m = random_affine(rng);
        const glm::vec4 p = random_plane(rng);
        const glm::vec4 q = transform_plane(m, p);
        for (int k = 0; k < 10; ++k) {
            const glm::vec4 x(random_vec<3>(u, rng), 1.0f);
            const double before = glm::dot(glm::dvec4(p), glm::dvec4(x));
            const double after = glm::dot(glm::dvec4(q), glm::dvec4(m * x));
            // Relative to the size of the terms, |n|·|x| + |w| (float rounding of the inverse).
            const double scale = glm::length(glm::dvec3(p)) * glm::length(glm::dvec3(x)) + std::abs(double(p.w));
            worst = std::max(worst, std::abs(after - before) / scale);
        }
    }
    MESSAGE("worst |dot(p', M·x) − dot(p, x)| / (|n||x| + |w|) = " << worst);
    CHECK(worst < 4e-5);  // observed 1.3e-5 (random matrices with |det| ≥ 0.1, some ill-conditioned); margin ×3
    // A point on the plane stays on the transformed plane; + side stays + side.
    const glm::mat4 m = glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(3, -2, 7)), 0.7f, glm::vec3(1, 2, 3));
    const glm::vec4 water(0, 1, 0, -30);
    const glm::vec4 moved = transform_plane(m, water);
    CHECK(std::abs(glm::dot(moved, m * glm::vec4(12, 30, -5, 1))) < 1e-4f);
    CHECK(glm::dot(moved, m * glm::vec4(12, 31, -5, 1)) > 0.99f);  // rigid: distances kept too
}

TEST_CASE("the reflection matrix mirrors points, is an involution and has determinant −1") {
    std::mt19937 rng(72);
    std::uniform_real_distribution<float> u(-50.0f, 50.0f);
    double worst_mid = 0.0, worst_par = 0.0, worst_inv = 0.0, worst_det = 0.0;
    for (int i = 0; i < 2000; ++i) {
        const glm::vec4 p = random_plane(rng);
        if (glm::length(glm::vec3(p)) < 0.2f) continue;
        const glm::mat4 r = reflection_matrix(p);
        const glm::vec3 x = random_vec<3>(u, rng);
        const glm::vec3 y(r * glm::vec4(x, 1.0f));
        const glm::vec3 n = glm::normalize(glm::vec3(p));
        const double size = 50.0 + std::abs(p.w) / glm::length(glm::vec3(p));
        // The midpoint lies on the plane, and x' − x is along n: x' is the mirror image.
        worst_mid = std::max(worst_mid, std::abs(double(glm::dot(glm::vec3(p), 0.5f * (x + y)) + p.w)) /
                                            glm::length(glm::vec3(p)) / size);
        worst_par = std::max(worst_par, double(glm::length(glm::cross(y - x, n))) / size);
        const glm::mat4 rr = r * r;
        for (int c = 0; c < 4; ++c)
            for (int k = 0; k < 4; ++k)
                worst_inv =
                    std::max(worst_inv, std::abs(double(rr[c][k]) - (c == k ? 1.0 : 0.0)) / (c == 3 ? size : 1.0));
        worst_det = std::max(worst_det, std::abs(double(glm::determinant(r)) + 1.0));
    }
    MESSAGE("mirror: midpoint off the plane " << worst_mid << ", x' − x off the normal " << worst_par << ", R·R − I "
                                              << worst_inv << ", |det + 1| " << worst_det
                                              << " (relative to the scene size)");
    // Observed 1.9e-7, 2.6e-7, 5.4e-7 and 3.6e-7; margin ×3 or more each.
    CHECK(worst_mid < 6e-7);
    CHECK(worst_par < 1e-6);
    CHECK(worst_inv < 2e-6);
    CHECK(worst_det < 1.5e-6);
    // The horizontal case is the general one with n = (0, 1, 0), w = −h, and the slide's
    // translate(0, 2h, 0)·scale(1, −1, 1) — bit for bit.
    for (float h : {0.0f, 30.0f, -7.25f, 1234.5f}) {
        const glm::mat4 slide =
            glm::scale(glm::translate(glm::mat4(1.0f), glm::vec3(0, 2 * h, 0)), glm::vec3(1, -1, 1));
        CHECK(reflection_about_height(h) == reflection_matrix(glm::vec4(0, 1, 0, -h)));
        CHECK(reflection_about_height(h) == slide);
        const glm::vec4 m = reflection_about_height(h) * glm::vec4(3, h + 5, -2, 1);
        CHECK(m == glm::vec4(3, h - 5, -2, 1));
    }
}

TEST_CASE("plane_facing puts the eye on the + side") {
    const glm::vec4 water(0, 1, 0, -30);
    CHECK(plane_facing(water, glm::vec3(0, 92.9f, 0)) == water);
    CHECK(plane_facing(water, glm::vec3(0, 12.0f, 0)) == -water);
    CHECK(plane_facing(water, glm::vec3(5, 30.0f, 5)) == water);  // on the plane: as given
    // The mirrored eye is then on the − side, as oblique_near_plane needs it, above and below the water.
    for (float eye_y : {92.9f, 12.0f}) {
        const glm::vec3 eye(432.1f, eye_y, 969.3f);
        const glm::vec4 kept = plane_facing(water, eye);
        const glm::mat4 v_reflected = glm::lookAt(eye, eye + glm::vec3(-0.327f, -0.03f, -0.945f), glm::vec3(0, 1, 0)) *
                                      reflection_about_height(30.0f);
        const glm::vec4 view_plane = transform_plane(v_reflected, kept);
        CAPTURE(eye_y);
        CHECK(view_plane.w < 0.0f);
        CHECK(std::abs(view_plane.w + std::abs(eye_y - 30.0f)) < 1e-4f * std::abs(eye_y - 30.0f));  // rigid: distance
    }
}

// ---- The mirrored pass keeps its facing -------------------------------------------------------

namespace {

// A cube, counter-clockwise seen from outside, each face its own colour.
void add_cube(std::vector<glm::vec3>& pos, std::vector<glm::vec4>& col, const glm::mat4& model, int id) {
    const glm::vec3 c[8] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                            {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
    const int faces[6][4] = {{4, 5, 6, 7}, {1, 0, 3, 2}, {5, 1, 2, 6}, {0, 4, 7, 3}, {7, 6, 2, 3}, {0, 1, 5, 4}};
    for (int f = 0; f < 6; ++f)
        for (int k : {0, 1, 2, 0, 2, 3}) {
            pos.push_back(glm::vec3(model * glm::vec4(c[faces[f][k]], 1.0f)));
            col.push_back(glm::vec4(float(id + 1) / 16.0f, float(f + 1) / 8.0f, 0.5f, 1.0f));
        }
}

GlDraw mirrored_draw(const std::vector<glm::vec3>& pos, const std::vector<glm::vec4>& col, const glm::mat4& clip) {
    GlDraw d;
    d.depth_test = true;
    d.interpolation = oracle::Interpolation::flat;
    for (std::size_t i = 0; i < pos.size(); ++i) d.vertices.push_back(vertex(clip * glm::vec4(pos[i], 1.0f), col[i]));
    return d;
}

}  // namespace

TEST_CASE("the mirrored pass keeps front faces front with the clockwise front face (against GL)") {
    // Rotated cubes above the water y = 30, seen in the mirror from a camera above it. Closed
    // surfaces: the faces turned to the camera are exactly the visible ones, so culling back faces
    // must not change the depth-tested image — provided "front" is right for the mirrored pass.
    std::mt19937 rng(73);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    std::vector<glm::vec3> pos;
    std::vector<glm::vec4> col;
    for (int i = 0; i < 6; ++i) {
        // The axis first, then the angle, then the position (random_draws.h).
        const glm::vec2 axis = random_vec<2>(u, rng);
        const float angle = 3.0f * u(rng);
        const glm::vec3 r = random_vec<3>(u, rng);
        const glm::mat4 model = glm::scale(
            glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(8 * r.x, 36 + 3 * r.y, -20 + 6 * r.z)), angle,
                        glm::vec3(axis, 1.0f)),
            glm::vec3(2.0f));
        add_cube(pos, col, model, i);
    }
    const glm::vec3 eye(0, 45, 10);
    const glm::mat4 clip = glm::perspective(glm::radians(60.0f), 1.0f, 1.0f, 200.0f) *
                           glm::lookAt(eye, glm::vec3(0, 20, -20), glm::vec3(0, 1, 0)) * reflection_about_height(30.0f);
    const GlFrameSpec spec{96, 96};
    const GlDraw all = mirrored_draw(pos, col, clip);
    GlDraw cw = all;
    cw.cull = true;          // GL_BACK
    cw.front_face = 0x0900;  // GL_CW
    GlDraw ccw = cw;
    ccw.front_face = 0x0901;  // GL_CCW: wrong for the mirrored pass
    PassStats stats_cw, stats_ccw;
    const GlFrame r_all = render_rk(spec, {all});
    const GlFrame r_cw = render_rk(spec, {cw}, 0, &stats_cw);
    const GlFrame r_ccw = render_rk(spec, {ccw}, 0, &stats_ccw);
    int covered = 0, ccw_wrong = 0;
    for (std::size_t i = 0; i < r_all.color.size(); ++i) {
        covered += r_all.color[i].a != 0.0f;
        ccw_wrong += r_ccw.color[i] != r_all.color[i];
    }
    MESSAGE(covered << " px covered; culling with CW culls " << stats_cw.triangles_culled << " of "
                    << stats_cw.triangles_submitted << " and changes " << count_color_mismatches(r_cw, r_all)
                    << " px; with CCW " << ccw_wrong << " px show the cubes' far sides");
    CHECK(covered > 500);
    CHECK(count_color_mismatches(r_cw, r_all) == 0);
    CHECK(ccw_wrong > covered / 2);  // the wrong winding shows the inside of every cube
    CHECK(stats_cw.triangles_culled + stats_ccw.triangles_culled == stats_cw.triangles_submitted);
    // And GL does the same with the same state.
    const GlFrame g_cw = gl().render(spec, {cw});
    CHECK(count_color_mismatches(r_cw, g_cw) == 0);
    const GlFrame g_ccw = gl().render(spec, {ccw});
    CHECK(count_color_mismatches(r_ccw, g_ccw) == 0);
}

// ---- The reflection map's lookup: the reflected point or the reflected direction ---------------

TEST_CASE("clip-space translation and scaling act in NDC whatever w; the texture-space matrix is both") {
    // Slide "Transformationen im Clip Space": with dyadic t, s and clip coordinates the division
    // is exact, so the NDC results must equal a + t and s·a bit for bit.
    const glm::vec2 t(0.25f, -0.75f), s(0.5f, 2.0f);
    for (float w : {0.5f, 1.0f, 4.0f, 64.0f})
        for (const glm::vec2 a : {glm::vec2(0.5f, -0.25f), glm::vec2(-1.0f, 0.75f)}) {
            const glm::vec4 p(a * w, 0.125f * w, w);
            const glm::vec4 pt = clip_space_translation(t) * p, ps = clip_space_scale(s) * p;
            CHECK(glm::vec2(pt) / pt.w == a + t);
            CHECK(glm::vec2(ps) / ps.w == s * a);
            CHECK(pt.z == p.z);
            CHECK(pt.w == p.w);
            CHECK(ps.z == p.z);
            CHECK(ps.w == p.w);
        }
    // Slide "Homogener Texturraum": the matrix with 0.5 on the diagonal and 0.5 in the last column.
    glm::mat4 slide(1.0f);
    slide[0][0] = slide[1][1] = slide[3][0] = slide[3][1] = 0.5f;
    CHECK(homogeneous_texture_space() == slide);
    CHECK(homogeneous_texture_space() == clip_space_translation(glm::vec2(0.5f)) * clip_space_scale(glm::vec2(0.5f)));
    const glm::mat4 p = glm::perspective(glm::radians(60.0f), 1.5f, 1.0f, 2500.0f), v = glm::mat4(1.0f);
    CHECK(reflection_texture_matrix(p, v) == slide * p);
}

TEST_CASE("RVP_to_tex: the water point and the reflection direction at infinity give the same texture coordinate") {
    // The course's camera and one grazing the water; flat water at h = 30. For the water point P
    // seen through the centre of pixel (x, y), both lookups must land where the camera itself sees P
    // (V_reflected = V·R fixes P, which is on the plane; texture_space.h derives it): near that
    // pixel's own position (x + ½, y + ½)/size, and exactly at the double-precision projection of
    // the float point P, which is what each variant is measured against. The difference
    // texture_space.h predicts: the point variant's error grows like ε·|E|/distance near the
    // camera, the direction variant's does not (P − E is exact in float for P near E).
    const float h = 30.0f;
    const glm::vec4 water(0, 1, 0, -h);
    const double eps = std::ldexp(1.0, -24);
    struct Cam {
        std::string name;
        glm::vec3 eye;
    };
    for (const Cam& cam : {Cam{"course", {432.1f, 92.9f, 969.3f}}, Cam{"grazing", {432.1f, 30.8f, 969.3f}}}) {
        const glm::vec3 dir = glm::normalize(glm::vec3(-0.327f, -0.030f, -0.945f));
        const glm::vec3 target = cam.eye + dir;  // rounded once, in float; both cameras use it
        const glm::mat4 view = glm::lookAt(cam.eye, target, glm::vec3(0, 1, 0));
        const glm::mat4 proj = glm::perspective(glm::radians(60.0f), 1.0f, 1.0f, 2500.0f);
        const glm::mat4 v_reflected = view * reflection_about_height(h);
        const glm::vec4 view_plane = transform_plane(v_reflected, plane_facing(water, cam.eye));
        const glm::mat4 p_oblique = oblique_near_plane(proj, view_plane);
        const glm::mat4 rvp = reflection_texture_matrix(p_oblique, v_reflected);
        const glm::dmat4 vp_exact = glm::perspective(glm::radians(60.0), 1.0, 1.0, 2500.0) *
                                    glm::lookAt(glm::dvec3(cam.eye), glm::dvec3(target), glm::dvec3(0, 1, 0));
        const glm::dmat4 inv_vp = glm::inverse(vp_exact);
        const int size = 512;
        double worst_point_far = 0.0, worst_dir = 0.0, worst_point_scaled = 0.0, worst_point_near = 0.0;
        double nearest = 1e300, worst_pixel = 0.0;
        int samples = 0;
        for (int y = 0; y < size; y += 3)
            for (int x = 0; x < size; x += 3) {
                const glm::dvec2 ndc((x + 0.5) / size * 2.0 - 1.0, (y + 0.5) / size * 2.0 - 1.0);
                const glm::dvec4 f = inv_vp * glm::dvec4(ndc, 1.0, 1.0);
                const glm::dvec3 ray = glm::dvec3(f) / f.w - glm::dvec3(cam.eye);
                if (ray.y >= 0.0) continue;
                const double t = (h - cam.eye.y) / ray.y;
                const glm::dvec3 hit = glm::dvec3(cam.eye) + t * ray;  // exact water point
                const double dist = t * glm::length(ray);
                if (dist > 2500.0) continue;
                const glm::vec3 p(hit);
                const glm::vec3 d = glm::normalize(p - cam.eye);
                const glm::vec3 r = glm::reflect(d, glm::vec3(0, 1, 0));
                const glm::vec3 tp = dehomogenize(rvp * glm::vec4(p, 1.0f));
                const glm::vec3 td = dehomogenize(rvp * glm::vec4(r, 0.0f));
                const glm::dvec4 c = vp_exact * glm::dvec4(glm::dvec3(p), 1.0);  // P as stored in float
                const glm::dvec2 expect = 0.5 * glm::dvec2(c.x, c.y) / c.w + 0.5;
                worst_pixel =
                    std::max(worst_pixel, glm::length(expect - glm::dvec2((x + 0.5) / size, (y + 0.5) / size)));
                const double ep = glm::length(glm::dvec2(tp.x, tp.y) - expect);
                const double ed = glm::length(glm::dvec2(td.x, td.y) - expect);
                worst_dir = std::max(worst_dir, ed);
                // The point variant's rounding: V·(P, 1) cancels |E| down to dist, so ≈ ε·|E|/dist.
                worst_point_scaled = std::max(worst_point_scaled, ep / (eps * glm::length(cam.eye) / dist));
                double& worst_point = dist > 500.0 ? worst_point_far : worst_point_near;
                worst_point = std::max(worst_point, ep);
                nearest = std::min(nearest, dist);
                ++samples;
            }
        MESSAGE(cam.name << ": " << samples << " water pixels from " << nearest << " units on; worst texture-coordinate"
                         << " error: direction " << worst_dir << ", point " << worst_point_near
                         << " (nearer than 500) / " << worst_point_far
                         << " (farther); point error / (ε·|E|/distance) ≤ " << worst_point_scaled
                         << "; P (float) off its pixel centre by " << worst_pixel);
        CAPTURE(cam.name);
        CHECK(samples > 5000);
        // Observed over both cameras: direction 1.8e-7 (margin ×2.8), point farther than 500 units
        // 2.2e-7 (×3), point error / (ε·|E|/distance) 4.95 (×2).
        CHECK(worst_dir < 5e-7);
        CHECK(worst_point_far < 7e-7);
        CHECK(worst_point_scaled < 10.0);
        // The grazing camera sees water 1.5 units away: there the point variant is off by ≈ 1.2e-4
        // (observed; 0.06 texel of a 512² map), ~700× the direction variant's error.
        if (nearest < 2.0) CHECK(worst_point_near > 100.0 * worst_dir);
    }
}
