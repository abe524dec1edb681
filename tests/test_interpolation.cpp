// Attribute interpolation: perspective-correct (smooth), noperspective and flat, against the
// closed-form values and against OpenGL (llvmpipe).
#include "analytic.h"
#include "mirror_draw.h"
#include "random_draws.h"

#include <doctest/doctest.h>

#include <random>

using namespace rk;
using namespace rk::test;

namespace {

// A quad whose w runs from 1 (left) to 4 (right): strong perspective.
GlDraw perspective_quad(oracle::Interpolation interp) {
    GlDraw d;
    d.interpolation = interp;
    const float w_left = 1.0f, w_right = 4.0f;
    const glm::vec4 p[4] = {{-0.9f * w_left, -0.9f * w_left, 0.0f, w_left},
                            {0.9f * w_right, -0.9f * w_right, 0.5f * w_right, w_right},
                            {0.9f * w_right, 0.9f * w_right, 0.5f * w_right, w_right},
                            {-0.9f * w_left, 0.9f * w_left, 0.0f, w_left}};
    const glm::vec4 c[4] = {{0, 0, 0, 1}, {1, 0, 0.25f, 1}, {1, 1, 0.5f, 1}, {0, 1, 0.75f, 1}};
    for (int i : {0, 1, 2, 0, 2, 3}) d.vertices.push_back(vertex(p[i], c[i]));
    return d;
}

}  // namespace

TEST_CASE("perspective-correct interpolation on a quad with w from 1 to 4") {
    const int n = 64;
    const GlDraw d = perspective_quad(oracle::Interpolation::smooth);
    const GlFrame r = render_rk(GlFrameSpec{n, n}, {d});
    const GlFrame g = gl().render(GlFrameSpec{n, n}, {d});
    double worst = 0.0, worst_gl = 0.0;
    int covered = 0;
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            if (r.color_at(x, y).a == 0.0f) continue;
            ++covered;
            const glm::dvec2 p = ndc_of_pixel(x, y, n, n);
            // Which of the two triangles holds the pixel: the one with all λ ≥ 0.
            for (int t = 0; t < 2; ++t) {
                const GlVertex* v = &d.vertices[static_cast<std::size_t>(3 * t)];
                const auto l = clip_barycentrics(v[0].position, v[1].position, v[2].position, p.x, p.y);
                if (!l || (*l)[0] < -1e-9 || (*l)[1] < -1e-9 || (*l)[2] < -1e-9) continue;
                for (int k = 0; k < 3; ++k) {
                    const double e = (*l)[0] * v[0].color0[k] + (*l)[1] * v[1].color0[k] + (*l)[2] * v[2].color0[k];
                    worst = std::max(worst, std::abs(e - double(r.color_at(x, y)[k])));
                    worst_gl = std::max(worst_gl, std::abs(e - double(g.color_at(x, y)[k])));
                }
                break;
            }
        }
    CHECK(covered > 3000);
    CHECK(worst < 1e-5);
    MESSAGE("perspective quad: worst error " << worst << " (llvmpipe's: " << worst_gl << ")");
}

TEST_CASE("noperspective interpolation is linear in window space") {
    const int n = 64;
    const GlDraw d = perspective_quad(oracle::Interpolation::noperspective);
    const GlFrame r = render_rk(GlFrameSpec{n, n}, {d});
    const GlFrame g = gl().render(GlFrameSpec{n, n}, {d});
    double worst = 0.0, worst_vs_gl = 0.0;
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            if (r.color_at(x, y).a == 0.0f) continue;
            // Window-space barycentrics: clip_barycentrics of the divided positions (w = 1).
            const glm::dvec2 p = ndc_of_pixel(x, y, n, n);
            for (int t = 0; t < 2; ++t) {
                const GlVertex* v = &d.vertices[static_cast<std::size_t>(3 * t)];
                glm::dvec4 q[3];
                for (int k = 0; k < 3; ++k) q[k] = glm::dvec4(glm::dvec3(v[k].position) / double(v[k].position.w), 1.0);
                const auto l = clip_barycentrics(q[0], q[1], q[2], p.x, p.y);
                if (!l || (*l)[0] < -1e-9 || (*l)[1] < -1e-9 || (*l)[2] < -1e-9) continue;
                for (int k = 0; k < 3; ++k) {
                    const double e = (*l)[0] * v[0].color0[k] + (*l)[1] * v[1].color0[k] + (*l)[2] * v[2].color0[k];
                    worst = std::max(worst, std::abs(e - double(r.color_at(x, y)[k])));
                    worst_vs_gl = std::max(worst_vs_gl, std::abs(double(g.color_at(x, y)[k]) - r.color_at(x, y)[k]));
                }
                break;
            }
        }
    CHECK(worst < 1e-5);
    CHECK(worst_vs_gl < 1e-5);
}

TEST_CASE("flat interpolation takes the provoking vertex, also after clipping") {
    for (bool first : {false, true})
        for (float cut : {0.5f, 3.0f}) {  // 3.0: the triangle crosses the right clip plane
            GlDraw d;
            d.interpolation = oracle::Interpolation::flat;
            d.provoking_first = first;
            d.vertices.push_back(vertex({-0.8f, -0.8f, 0, 1}, {1, 0, 0, 1}));
            d.vertices.push_back(vertex({cut, -0.8f, 0, 1}, {0, 1, 0, 1}));
            d.vertices.push_back(vertex({-0.8f, 0.8f, 0, 1}, {0, 0, 1, 1}));
            const GlFrame r = render_rk(GlFrameSpec{32, 32}, {d});
            const GlFrame g = gl().render(GlFrameSpec{32, 32}, {d});
            const glm::vec4 expect = first ? glm::vec4(1, 0, 0, 1) : glm::vec4(0, 0, 1, 1);
            int covered = 0, wrong = 0;
            for (const glm::vec4& c : r.color)
                if (c.a != 0.0f) {
                    ++covered;
                    wrong += c != expect;
                }
            CAPTURE(first);
            CAPTURE(cut);
            CHECK(covered > 100);
            CHECK(wrong == 0);
            CHECK(count_color_mismatches(r, g) == 0);
        }
}

TEST_CASE("smooth colours of random triangles agree with GL within 1e-5") {
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(-1.2f, 1.2f), c(0.0f, 1.0f), wd(0.5f, 4.0f);
    GlDraw d;
    for (int t = 0; t < 60; ++t)
        for (int k = 0; k < 3; ++k) {
            const float w = wd(rng);
            const glm::vec4 color{c(rng), c(rng), c(rng), 1};  // drawn before the position (random_draws.h)
            d.vertices.push_back(vertex({u(rng) * w, u(rng) * w, 0.0f, w}, color));
        }
    const GlFrame r = render_rk(GlFrameSpec{96, 96}, {d});
    const GlFrame g = gl().render(GlFrameSpec{96, 96}, {d});
    double worst = 0.0;
    int coverage_mismatches = 0;
    for (std::size_t i = 0; i < r.color.size(); ++i) {
        coverage_mismatches += (r.color[i].a != 0) != (g.color[i].a != 0);
        for (int k = 0; k < 3; ++k) worst = std::max(worst, double(std::abs(r.color[i][k] - g.color[i][k])));
    }
    CHECK(coverage_mismatches == 0);
    CHECK(worst < 1e-5);
    MESSAGE("random smooth triangles: worst colour difference to GL " << worst);
}
