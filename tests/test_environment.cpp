// Image-based lighting (pipeline/techniques/pbr/environment.h): irradiance of constant and linear
// environments against closed forms, the split-sum table against an independent quadrature, the
// roughness-0 level equal to the environment, and deterministic prefiltering.
#include "pipeline/techniques/pbr/environment.h"

#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <stdexcept>

using namespace rk;
using namespace rk::pbr;

namespace {

constexpr double dpi = 3.14159265358979323846;

Image2D<glm::vec4> environment_from(int w, int h, glm::vec3 (*radiance)(glm::vec3)) {
    Image2D<glm::vec4> img(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            img.at(x, y) = glm::vec4(radiance(equirect_direction({(x + 0.5f) / w, (y + 0.5f) / h})), 1.0f);
    return img;
}

}  // namespace

TEST_CASE("equirectangular mapping: −Z at the centre, +Y at the top, round trip") {
    const glm::vec2 c = equirect_st({0, 0, -1});
    CHECK(c.x == doctest::Approx(0.5f));
    CHECK(c.y == doctest::Approx(0.5f));
    CHECK(equirect_st({0, 1, 0}).y == doctest::Approx(1.0f));
    CHECK(equirect_st({1, 0, 0}).x == doctest::Approx(0.75f));
    for (glm::vec3 d : {glm::vec3(0.3f, 0.4f, -0.5f), glm::vec3(-0.7f, -0.2f, 0.1f), glm::vec3(0.1f, 0.9f, 0.6f)}) {
        d = glm::normalize(d);
        const glm::vec3 e = equirect_direction(equirect_st(d));
        CHECK(glm::length(e - d) < 1e-6f);  // observed ≤ 2e-7
    }
}

TEST_CASE("a constant environment L gives irradiance π·L, so white Lambert reflects L") {
    const Image2D<glm::vec4> env = environment_from(64, 32, [](glm::vec3) { return glm::vec3(0.5f, 1.0f, 2.0f); });
    const auto sh = project_sh(env);
    for (glm::vec3 n : {glm::vec3(0, 1, 0), glm::vec3(0, -1, 0), glm::normalize(glm::vec3(1, 2, -3))}) {
        const glm::vec3 e = sh_irradiance(sh, n);
        // Observed 3.2e-5 relative at n = ±y (l = 2 leakage of the cell-centre quadrature, 64×32 texels
        // × 4×4 cells); margin ×3.
        CHECK(e.r / pi == doctest::Approx(0.5f).epsilon(1e-4));
        CHECK(e.g / pi == doctest::Approx(1.0f).epsilon(1e-4));
        CHECK(e.b / pi == doctest::Approx(2.0f).epsilon(1e-4));
    }
}

TEST_CASE("a linear environment L = 1 + l_y: E(n) = π + (2π/3) n_y, exact in order-2 harmonics") {
    const Image2D<glm::vec4> env = environment_from(128, 64, [](glm::vec3 d) { return glm::vec3(1.0f + d.y); });
    const auto sh = project_sh(env);
    for (glm::vec3 n :
         {glm::vec3(0, 1, 0), glm::vec3(0, -1, 0), glm::vec3(1, 0, 0), glm::normalize(glm::vec3(1, 2, -3))}) {
        const double expected = dpi + 2.0 * dpi / 3.0 * n.y;
        CAPTURE(n.y);
        // The texel-centre directions sample l_y per row; observed relative error ≤ 4e-5 at 128×64; margin ×5.
        CHECK(sh_irradiance(sh, n).r == doctest::Approx(expected).epsilon(2e-4));
    }
}

TEST_CASE("split-sum table against an independent quadrature of ∫ F D V (n·l) dω") {
    const Image2D<glm::vec2> lut = compute_brdf_lut();
    // Midpoint quadrature over l in (cos²θ_h-GGX, φ) cells is what the table samples; this check
    // instead integrates f·(n·l) with F0 = 1 (A + B) and F0 = 0 (B) over l directly: the brdf.h
    // BRDF at metallic 1 with base colour 1 or 0 is exactly F D V.
    double worst = 0, worst_b = 0;
    for (int yi : {8, 14, 20, 31})
        for (int xi : {3, 12, 24, 31}) {
            const float nv = (xi + 0.5f) / 32, roughness = (yi + 0.5f) / 32;
            const glm::vec3 n(0, 0, 1), v(std::sqrt(1 - nv * nv), 0, nv);
            double white = 0, black = 0;
            const int N = 800;  // θ_l × φ_l midpoint cells in (cos θ, φ): dω = d(cos θ) dφ
            for (int i = 0; i < N; ++i)
                for (int j = 0; j < N; ++j) {
                    const double c = (i + 0.5) / N, phi = 2 * dpi * (j + 0.5) / N, s = std::sqrt(1 - c * c);
                    const glm::vec3 l(float(s * std::cos(phi)), float(s * std::sin(phi)), float(c));
                    white += gltf_brdf({glm::vec3(1.0f), 1.0f, roughness}, n, v, l).x * c;
                    black += gltf_brdf({glm::vec3(0.0f), 1.0f, roughness}, n, v, l).x * c;
                }
            white *= 2 * dpi / (double(N) * N);
            black *= 2 * dpi / (double(N) * N);
            const glm::vec2 ab = lut.at(xi, yi);
            CAPTURE(nv);
            CAPTURE(roughness);
            // Observed worst 1.41 % (512 Hammersley samples per cell against an 800² grid); margin to 2 %.
            CHECK(ab.x + ab.y == doctest::Approx(white).epsilon(0.02));
            // B against 0.01 + B: observed 0.69 %; margin to 2 %.
            CHECK(std::abs(ab.y - black) < 0.02 * (0.01 + black));
            worst = std::max(worst, std::abs(ab.x + ab.y - white) / white);
            worst_b = std::max(worst_b, std::abs(ab.y - black) / (0.01 + black));
        }
    MESSAGE("worst relative difference of A + B: " << worst << ", of B (to 0.01 + B): " << worst_b);
    // Deterministic: computing it again gives the same bits.
    const Image2D<glm::vec2> again = compute_brdf_lut();
    CHECK(std::memcmp(lut.texels.data(), again.texels.data(), lut.texels.size() * sizeof(glm::vec2)) == 0);
}

TEST_CASE("prefiltering: level 0 is the environment, a constant stays constant, deterministic output") {
    const Image2D<glm::vec4> studio = studio_environment(64, 32);
    const PrefilteredEnvironment a = prefilter_environment(studio, 5, 64);
    REQUIRE(a.specular.level_count() == 5);
    CHECK(a.specular.levels[0].texels == studio.texels);
    CHECK(a.specular.levels[4].width == 4);
    const PrefilteredEnvironment b = prefilter_environment(studio, 5, 64);
    for (int i = 0; i < 5; ++i)
        CHECK(std::memcmp(a.specular.levels[std::size_t(i)].texels.data(),
                          b.specular.levels[std::size_t(i)].texels.data(),
                          a.specular.levels[std::size_t(i)].texels.size() * sizeof(glm::vec4)) == 0);
    // Rougher levels are blurrier: the key light's peak is below the environment's.
    float peaks[5] = {};
    for (int i = 0; i < 5; ++i)
        for (const glm::vec4& t : a.specular.levels[std::size_t(i)].texels) peaks[i] = std::max(peaks[i], t.r);
    MESSAGE("peaks per level " << peaks[0] << " " << peaks[1] << " " << peaks[2] << " " << peaks[3] << " " << peaks[4]);
    for (int i = 1; i < 5; ++i) CHECK(peaks[i] < peaks[0]);
    CHECK(peaks[4] < 0.5f * peaks[0]);
    const Image2D<glm::vec4> flat = environment_from(32, 16, [](glm::vec3) { return glm::vec3(0.75f); });
    const PrefilteredEnvironment c = prefilter_environment(flat, 4, 32);
    for (const Image2D<glm::vec4>& level : c.specular.levels)
        for (const glm::vec4& t : level.texels) CHECK(t.r == doctest::Approx(0.75f).epsilon(1e-5));
    CHECK_THROWS_AS(prefilter_environment(Image2D<glm::vec4>(), 4, 32), std::invalid_argument);
}

TEST_CASE("studio environment: brighter sky than ground; IBL of a white dielectric under it is positive and finite") {
    const Image2D<glm::vec4> studio = studio_environment(64, 32);
    CHECK(studio.at(0, 31).r > studio.at(0, 0).r);
    const PrefilteredEnvironment env = prefilter_environment(studio, 5, 64);
    const glm::vec3 up = ibl_radiance(env, {glm::vec3(1.0f), 0.0f, 0.5f}, {0, 1, 0}, {0, 0, 1});
    const glm::vec3 down = ibl_radiance(env, {glm::vec3(1.0f), 0.0f, 0.5f}, {0, -1, 0}, {0, 0, 1});
    CHECK(up.r > down.r);
    CHECK(std::isfinite(up.r));
    // Constant environment L: a white metal of roughness 0 seen head-on reflects L·(A + B) ≈ L.
    const Image2D<glm::vec4> flat = environment_from(32, 16, [](glm::vec3) { return glm::vec3(1.0f); });
    const PrefilteredEnvironment c = prefilter_environment(flat, 4, 32);
    const glm::vec3 mirror = ibl_radiance(c, {glm::vec3(1.0f), 1.0f, 0.0f}, {0, 0, 1}, {0, 0, 1});
    CHECK(mirror.r == doctest::Approx(1.0f).epsilon(0.02));
}

TEST_CASE("the zenith at roughness 1: no fan of wedges meeting at the pole, and the s seam joins") {
    // The studio's key light is up and to the left: its coarsest level (16×8, roughness 1) varies
    // around the top row, which GL's clamp would hold up to the pole, each texel a wedge.
    const PrefilteredEnvironment& env = default_studio_environment();
    const float lod = float(env.specular.level_count() - 1);
    const auto spread_on_circle = [&](float polar_degrees) {
        const float theta = polar_degrees * float(dpi) / 180.0f;
        float lo = 1e30f, hi = 0.0f;
        for (int k = 0; k < 64; ++k) {
            const float phi = 2.0f * float(dpi) * (float(k) + 0.5f) / 64.0f;
            const glm::vec3 d(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
            const float v = prefiltered_radiance(env, d, lod).g;
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
        return (hi - lo) / hi;
    };
    // Around the pole the value must converge to one (the ring's mean): on a circle 0.5° from the
    // zenith within 1 % (a texel row of the 16×8 level is 22.5°, its half 11.25°).
    const float near = spread_on_circle(0.5f), mid = spread_on_circle(5.0f);
    MESSAGE("relative spread at 0.5°: " << near << ", at 5°: " << mid);
    CHECK(near < 0.01f);
    // And shrink towards it: the closer the circle, the smaller the spread.
    CHECK(near < mid);
    // The straight-up direction itself, reached from different sides, is one value.
    const glm::vec3 up = prefiltered_radiance(env, {0.0f, 1.0f, 0.0f}, lod);
    const glm::vec3 up_tilted = prefiltered_radiance(env, glm::normalize(glm::vec3(1e-4f, 1.0f, 0.0f)), lod);
    CHECK(up.g == doctest::Approx(up_tilted.g).epsilon(1e-3));
    // The s seam (+Z, s = 0 = 1) at mid latitude: the two sides agree as neighbours do elsewhere.
    const glm::vec3 a = prefiltered_radiance(env, glm::normalize(glm::vec3(-1e-3f, 0.3f, 1.0f)), 2.5f);
    const glm::vec3 b = prefiltered_radiance(env, glm::normalize(glm::vec3(1e-3f, 0.3f, 1.0f)), 2.5f);
    CHECK(a.g == doctest::Approx(b.g).epsilon(1e-3));
}
