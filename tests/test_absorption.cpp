// Beer's-law absorption under water (pipeline/techniques/absorption.h): the formulas, the
// under-water lengths against hand-derived geometry, and the terrain shader's absorption rendered
// by the pipeline (multiplicative transmittance; no change above the water).
#include "pipeline/render_pass.h"
#include "pipeline/techniques/absorption.h"
#include "pipeline/world_position_shader.h"

#include <doctest/doctest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <limits>

using namespace rk;

TEST_CASE("transmittance: T(s) = e^(−σ_t·s), five units of water give (0.6, 0.8, 0.8)") {
    const glm::vec3 sigma = water_extinction();
    // −0.2·ln(0.6, 0.8, 0.8) ≈ (0.102, 0.045, 0.045) per unit.
    CHECK(sigma.r == doctest::Approx(0.1021651).epsilon(1e-6));
    CHECK(sigma.g == doctest::Approx(0.0446287).epsilon(1e-6));
    CHECK(sigma.b == sigma.g);
    const glm::vec3 t5 = transmittance(sigma, 5.0f);
    // Observed within 1 ulp (6e-8) of 0.6 and 0.8; margin ×4.
    CHECK(std::abs(t5.r - 0.6f) < 2.4e-7f);
    CHECK(std::abs(t5.g - 0.8f) < 2.4e-7f);
    CHECK(transmittance(sigma, 0.0f) == glm::vec3(1.0f));  // e^0 = 1 exactly
    for (float s : {0.5f, 3.0f, 40.0f, 300.0f})
        for (int i = 0; i < 3; ++i)
            CHECK(transmittance(sigma, s)[i] == doctest::Approx(std::exp(-double(sigma[i]) * s)).epsilon(1e-6));
    const float inf = std::numeric_limits<float>::infinity();
    CHECK(transmittance(sigma, inf) == glm::vec3(0.0f));
    CHECK(transmittance(glm::vec3(0.0f, 0.1f, 0.0f), inf) == glm::vec3(1.0f, 0.0f, 1.0f));
}

TEST_CASE("under-water lengths against hand-derived geometry") {
    const float h = 30.0f;
    // Camera 9 units above the water at (0, 39, 12), point 3 units under it at (0, 27, 0):
    // Δ = (0, 12, 12), L = 12√2, and the part below y = 30 is the fraction 3/12 of it: 3√2.
    CHECK(underwater_length_to_eye({0, 27, 0}, {0, 39, 12}, h) == doctest::Approx(3.0 * std::sqrt(2.0)).epsilon(1e-6));
    // A 3-4-5 triangle: point 4 deep, eye 4 above, 6 apart horizontally: L = 10, half below.
    CHECK(underwater_length_to_eye({0, 26, 0}, {6, 34, 0}, h) == doctest::Approx(5.0).epsilon(1e-6));
    // Both under water: the whole segment; both above (or on the surface): none.
    CHECK(underwater_length_to_eye({0, 20, 0}, {3, 24, 0}, h) == doctest::Approx(5.0).epsilon(1e-6));
    CHECK(underwater_length_to_eye({0, 31, 0}, {3, 94, 7}, h) == 0.0f);
    CHECK(underwater_length_to_eye({0, 30, 0}, {3, 94, 7}, h) == 0.0f);
    // An eye under water looking at a point above it: the piece at the eye's end, 2 of 8 units up.
    CHECK(underwater_length_to_eye({0, 36, 0}, {0, 28, 0}, h) == doctest::Approx(2.0).epsilon(1e-6));
    // Toward the sun: depth / sin(elevation). Straight up: the depth; 30° elevation: twice it;
    // the direction need not be unit.
    CHECK(underwater_length_to_sun({5, 26, 5}, {0, 3, 0}, h) == doctest::Approx(4.0).epsilon(1e-6));
    CHECK(underwater_length_to_sun({5, 26, 5}, {std::sqrt(3.0f), 1, 0}, h) == doctest::Approx(8.0).epsilon(1e-6));
    CHECK(underwater_length_to_sun({5, 31, 5}, {0, 1, 1}, h) == 0.0f);
    CHECK(std::isinf(underwater_length_to_sun({5, 26, 5}, {1, 0, 0}, h)));  // sun on the horizon
    // The course's sun, propagating along normalize(−0.5, −0.8, 0.9): toward it is the opposite,
    // elevation asin(0.8/√1.7); 10 units deep → 10·√1.7/0.8.
    const glm::vec3 toward_sun = -glm::normalize(glm::vec3(-0.5f, -0.8f, 0.9f));
    CHECK(underwater_length_to_sun({0, 20, 0}, toward_sun, h) ==
          doctest::Approx(10.0 * std::sqrt(1.7) / 0.8).epsilon(1e-6));
}

// ---- The terrain shader's absorption, rendered by the pipeline ---------------------------------

namespace {

enum class Paths { both, eye_only, sun_only, none, lengths };

// The course's terrain shader's last step: color *= T(d_eye + d_sun); `lengths` writes
// (d_eye, d_sun, 0, 1) instead, for checking the geometry.
struct AbsorptionFS {
    glm::vec3 albedo, eye, toward_sun, sigma_t;
    float water_height;
    Paths paths;
    void operator()(const WorldPositionVaryings& in, const FragmentIn&, FragmentOut& out) const {
        const float d_eye = underwater_length_to_eye(in.world, eye, water_height);
        const float d_sun = underwater_length_to_sun(in.world, toward_sun, water_height);
        float s = 0.0f;
        switch (paths) {
            case Paths::both:
                s = d_eye + d_sun;
                break;
            case Paths::eye_only:
                s = d_eye;
                break;
            case Paths::sun_only:
                s = d_sun;
                break;
            case Paths::none:
                break;
            case Paths::lengths:
                out.color0 = glm::vec4(d_eye, d_sun, 0.0f, 1.0f);
                return;
        }
        glm::vec3 color = albedo;
        if (paths != Paths::none) color *= transmittance(sigma_t, s);
        out.color0 = glm::vec4(color, 1.0f);
    }
};

constexpr int size = 96;
constexpr float water = 30.0f;
const glm::vec3 eye(0.0f, 40.0f, 20.0f);
const glm::vec3 toward_sun = -glm::normalize(glm::vec3(-0.5f, -0.8f, 0.9f));

// A slope from 12 under the water to 4 above it, or a flat bottom `depth` under the water.
RenderTarget render_terrain(Paths paths, bool flat_bottom, float depth = 6.0f) {
    std::vector<WorldPositionVertex> v;
    const float y_near = flat_bottom ? water - depth : water + 4.0f,
                y_far = flat_bottom ? water - depth : water - 12.0f;
    const glm::vec3 q[4] = {{-60, y_near, 10}, {60, y_near, 10}, {60, y_far, -80}, {-60, y_far, -80}};
    for (int i : {0, 1, 2, 0, 2, 3}) v.push_back({q[i]});
    const glm::mat4 vp = glm::perspective(glm::radians(60.0f), 1.0f, 0.5f, 300.0f) *
                         glm::lookAt(eye, glm::vec3(0, 25, -30), glm::vec3(0, 1, 0));
    RenderTarget rt(size, size);
    RenderPass pass(rt.fb());
    pass.clear(glm::vec4(0.0f), 1.0f);
    RenderState s;
    s.depth.test = true;
    pass.draw(std::span<const WorldPositionVertex>(v), {}, WorldPositionVertexShader{vp},
              AbsorptionFS{glm::vec3(0.75f, 0.625f, 0.5f), eye, toward_sun, water_extinction(), water, paths}, s);
    pass.finish();
    return rt;
}

}  // namespace

TEST_CASE("absorption in the shader: T(d_eye + d_sun) = T(d_eye)·T(d_sun), and none above the water") {
    const RenderTarget both = render_terrain(Paths::both, false), eye_only = render_terrain(Paths::eye_only, false);
    const RenderTarget sun_only = render_terrain(Paths::sun_only, false), none = render_terrain(Paths::none, false);
    const RenderTarget lengths = render_terrain(Paths::lengths, false);
    const glm::vec3 albedo(0.75f, 0.625f, 0.5f);
    int covered = 0, under = 0, above = 0, above_changed = 0;
    double worst = 0.0, darkest = 1.0;
    for (std::size_t i = 0; i < both.color.texels.size(); ++i) {
        if (none.color.texels[i].a == 0.0f) continue;
        ++covered;
        const glm::vec4 len = lengths.color.texels[i];
        if (len.r == 0.0f && len.g == 0.0f) {
            // Zero path length: the colour is the unabsorbed one, bit for bit.
            ++above;
            above_changed += both.color.texels[i] != none.color.texels[i];
            continue;
        }
        ++under;
        for (int c = 0; c < 3; ++c) {
            // T(s0 + s1) against T(s0)·T(s1), each with the albedo applied once.
            const double product = double(eye_only.color.texels[i][c]) * sun_only.color.texels[i][c] / albedo[c];
            worst = std::max(worst, std::abs(product - both.color.texels[i][c]) / both.color.texels[i][c]);
            darkest = std::min(darkest, double(both.color.texels[i][c]) / albedo[c]);
        }
    }
    MESSAGE(covered << " px: " << above << " above the water unchanged except " << above_changed << ", " << under
                    << " under it, transmittance down to " << darkest << "; worst relative |T(a)·T(b) − T(a + b)| "
                    << worst);
    CHECK(above > 1000);  // 1920 and 672 seen: both parts are well exercised
    CHECK(under > 500);
    CHECK(above_changed == 0);
    CHECK(darkest < 0.2);  // the deep end is strongly absorbed (red: e^(−0.102·(d_eye + d_sun)))
    CHECK(worst < 2e-6);   // observed 4.6e-7 (float exp and products); margin ×4
}

TEST_CASE("absorption in the shader: the under-water lengths over a flat bottom") {
    // A flat bottom D under the water, the camera H above it. Along a view ray with unit direction
    // u (u.y < 0) the bottom is reached after (H + D)/|u.y|, of which the under-water part is
    //     d_eye = D / |u.y|,
    // and the sun ray from every bottom point is d_sun = D / sin(elevation) = D / toward_sun.y.
    const float depth = 6.0f;
    const RenderTarget lengths = render_terrain(Paths::lengths, true, depth);
    const glm::mat4 vp = glm::perspective(glm::radians(60.0f), 1.0f, 0.5f, 300.0f) *
                         glm::lookAt(eye, glm::vec3(0, 25, -30), glm::vec3(0, 1, 0));
    const glm::dmat4 inv_vp = glm::inverse(glm::dmat4(vp));
    const double d_sun = depth / double(toward_sun.y);
    double worst_eye = 0.0, worst_sun = 0.0;
    int covered = 0;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const glm::vec4 len = lengths.color.at(x, y);
            if (len.a == 0.0f) continue;
            ++covered;
            const glm::dvec4 f = inv_vp * glm::dvec4((x + 0.5) / size * 2 - 1, (y + 0.5) / size * 2 - 1, 1.0, 1.0);
            const glm::dvec3 u = glm::normalize(glm::dvec3(f) / f.w - glm::dvec3(eye));
            const double d_eye = depth / std::abs(u.y);
            worst_eye = std::max(worst_eye, std::abs(len.r - d_eye) / d_eye);
            worst_sun = std::max(worst_sun, std::abs(len.g - d_sun) / d_sun);
        }
    MESSAGE(covered << " px of bottom; d_sun = " << d_sun << "; worst relative error of d_eye " << worst_eye
                    << ", of d_sun " << worst_sun);
    CHECK(covered > 3000);
    // Observed 5.4e-7 and 1.0e-6 (the interpolated world position, then the cancellation in
    // h − p.y); margin ×4.
    CHECK(worst_eye < 2.2e-6);
    CHECK(worst_sun < 4e-6);
}
