// Lengyel's oblique near plane (pipeline/techniques/oblique_projection.h): its algebra on random
// cameras and planes, rendering with it against the standard projection plus a user clip plane,
// and rasterkit's oblique rendering against OpenGL's with the same matrix.
#include "analytic.h"
#include "mirror_draw.h"
#include "pipeline/techniques/oblique_projection.h"
#include "pipeline/techniques/planar_reflection.h"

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
        const glm::vec3 v(g(rng), g(rng), g(rng));
        if (glm::length(v) > 1e-3f) return glm::normalize(v);
    }
}

// A random camera (field of view, aspect, near, far, position, direction) and a random world plane
// that passes through the view frustum with the eye on its negative side.
Setup random_setup(std::mt19937& rng) {
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    Setup s;
    s.near_plane = 0.1f + u(rng);
    s.far_plane = s.near_plane * (20.0f + 200.0f * u(rng));
    s.projection = glm::perspective(glm::radians(30.0f + 60.0f * u(rng)), 0.6f + u(rng), s.near_plane, s.far_plane);
    s.eye = (glm::vec3(u(rng), u(rng), u(rng)) - 0.5f) * 200.0f;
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
    std::mt19937 rng(91);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f), pos(0.0f, 1.0f);
    double worst_on_plane = 0.0;
    int on_plane = 0, behind = 0, kept = 0;
    for (int c = 0; c < 200; ++c) {
        const Setup s = random_setup(rng);
        REQUIRE(s.view_plane.w < 0.0f);
        const glm::mat4 inv_p = glm::inverse(s.projection);
        for (int k = 0; k < 200; ++k) {
            // A view ray through a random point of the image and where it meets the plane.
            const glm::vec4 far_point = inv_p * glm::vec4(u(rng), u(rng), 1.0f, 1.0f);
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
    MESSAGE("points on the plane: " << on_plane << ", worst |z_ndc + 1| = " << worst_on_plane << "; " << behind
                                    << " behind (clipped), " << kept << " kept");
    CHECK(on_plane > 10000);
    CHECK(behind > 5000);
    CHECK(kept > 5000);
    // Observed 7.1e-7 over 200 cameras (a float matrix, far/near up to 220); margin ×4.
    CHECK(worst_on_plane < 3e-6);
}

TEST_CASE("oblique near plane: depth order along every view ray is preserved") {
    std::mt19937 rng(92);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    int rays = 0, steps = 0;
    for (int c = 0; c < 100; ++c) {
        const Setup s = random_setup(rng);
        const glm::mat4 inv_p = glm::inverse(s.projection);
        for (int k = 0; k < 50; ++k) {
            const glm::vec4 far_point = inv_p * glm::vec4(u(rng), u(rng), 1.0f, 1.0f);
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
