// Depth against OpenGL (llvmpipe): compare functions, EQUAL redraws, polygon offset, depth
// range, and the depth values themselves (within 2^-20 of GL's).
#include "analytic.h"
#include "mirror_draw.h"
#include "random_draws.h"

#include <doctest/doctest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <optional>
#include <random>

using namespace rk;
using namespace rk::test;

namespace {

constexpr unsigned gl_never = 0x0200, gl_less = 0x0201, gl_equal = 0x0202, gl_always = 0x0207;

void add_quad(GlDraw& d, float z_ndc, glm::vec4 color, float x0 = -0.75f, float y0 = -0.75f, float x1 = 0.75f,
              float y1 = 0.75f) {
    const glm::vec4 p[4] = {{x0, y0, z_ndc, 1}, {x1, y0, z_ndc, 1}, {x1, y1, z_ndc, 1}, {x0, y1, z_ndc, 1}};
    for (int i : {0, 1, 2, 0, 2, 3}) d.vertices.push_back(vertex(p[i], color));
}

// Random perspective triangles: a cloud seen through glm::perspective.
std::vector<GlVertex> perspective_cloud(std::mt19937& rng, int count) {
    const glm::mat4 vp = glm::perspective(glm::radians(50.0f), 1.0f, 0.5f, 50.0f) *
                         glm::lookAt(glm::vec3(0, 0, 6), glm::vec3(0), glm::vec3(0, 1, 0));
    std::uniform_real_distribution<float> u(-3.0f, 3.0f), s(-1.0f, 1.0f), c(0.0f, 1.0f);
    std::vector<GlVertex> v;
    for (int t = 0; t < count; ++t) {
        const glm::vec3 centre = random_vec<3>(u, rng) * glm::vec3(1.0f, 1.0f, 2.0f);
        const glm::vec4 color(random_vec<3>(c, rng), 1.0f);
        for (int k = 0; k < 3; ++k)
            v.push_back(vertex(vp * glm::vec4(centre + random_vec<3>(s, rng) * 1.5f, 1.0f), color));
    }
    return v;
}

struct DepthDiff {
    int surface_mismatches = 0;  // pixels where a different surface won the depth test
    int color_mismatches = 0;    // pixels whose colours differ by more than 1e-5
    double worst_depth = 0.0;    // over pixels where the same surface is visible in both,
                                 // except those where GL is the one that is wrong (below)
    int gl_off = 0;              // pixels > 2^-20 apart where llvmpipe is further from the analytic depth
    double worst_rk_analytic = 0.0, worst_gl_analytic = 0.0;  // at those pixels
};

// The analytic window depth of the triangle with colour `c` at the centre of pixel (x, y).
std::optional<double> analytic_depth(const GlDraw& d, glm::vec4 c, int x, int y, int w, int h) {
    for (std::size_t t = 0; t + 2 < d.vertices.size(); t += 3) {
        if (glm::length(d.vertices[t].color0 - c) > 1e-5f) continue;
        const glm::dvec2 n = ndc_of_pixel(x, y, w, h);
        const glm::dvec4 p[3] = {d.vertices[t].position, d.vertices[t + 1].position, d.vertices[t + 2].position};
        const auto l = clip_barycentrics(p[0], p[1], p[2], n.x, n.y);
        if (!l) return std::nullopt;
        const double z = (*l)[0] * p[0].z + (*l)[1] * p[1].z + (*l)[2] * p[2].z;
        const double wc = (*l)[0] * p[0].w + (*l)[1] * p[1].w + (*l)[2] * p[2].w;
        const double nr = d.depth_range[0], fr = d.depth_range[1];
        return (fr - nr) * 0.5 * (z / wc) + (nr + fr) * 0.5;
    }
    return std::nullopt;
}

// Colours are per-triangle constants here, so equal colours (±1e-5) mean the same triangle won.
// Where the depths differ by more than 2^-20, the analytic depth says who is right: such a
// pixel counts against rasterkit unless rasterkit is at least as close to it as llvmpipe.
DepthDiff compare(const GlFrameSpec& spec, const std::vector<GlDraw>& draws) {
    const GlFrame g = gl().render(spec, draws);
    const GlFrame r = render_rk(spec, draws);
    const double tol = std::ldexp(1.0, -20);
    DepthDiff d;
    for (std::size_t i = 0; i < g.color.size(); ++i) {
        const float diff = glm::length(g.color[i] - r.color[i]);
        if (diff > 1e-5f) {
            ++d.color_mismatches;
            ++d.surface_mismatches;
            continue;
        }
        const double dz = std::abs(double(g.depth[i]) - double(r.depth[i]));
        if (dz > tol && draws.size() == 1) {
            const int x = int(i) % spec.width, y = int(i) / spec.width;
            if (const auto a = analytic_depth(draws[0], r.color[i], x, y, spec.width, spec.height)) {
                const double e_gl = std::abs(*a - g.depth[i]), e_rk = std::abs(*a - r.depth[i]);
                if (e_rk <= e_gl) {  // rasterkit is the closer one to the exact depth
                    ++d.gl_off;
                    d.worst_rk_analytic = std::max(d.worst_rk_analytic, e_rk);
                    d.worst_gl_analytic = std::max(d.worst_gl_analytic, e_gl);
                    continue;
                }
            }
        }
        d.worst_depth = std::max(d.worst_depth, dz);
    }
    return d;
}

}  // namespace

TEST_CASE("every depth compare function, against a stored 0.625") {
    const GlFrameSpec spec{32, 32};
    for (unsigned func = gl_never; func <= gl_always; ++func)
        for (float z_ndc : {0.0f, 0.25f, 0.5f}) {  // window 0.5, 0.625, 0.75
            GlDraw first;
            first.depth_test = true;
            first.depth_func = gl_always;
            add_quad(first, 0.25f, glm::vec4(1, 0, 0, 1));
            GlDraw second;
            second.depth_test = true;
            second.depth_func = func;
            add_quad(second, z_ndc, glm::vec4(0, 1, 0, 1), -0.5f, -0.5f, 1.0f, 1.0f);
            const DepthDiff d = compare(spec, {first, second});
            CAPTURE(func);
            CAPTURE(z_ndc);
            CHECK(d.color_mismatches == 0);
            CHECK(d.worst_depth == 0.0);
            // And the rule itself, at a pixel inside both quads.
            const GlFrame r = render_rk(spec, {first, second});
            const float incoming = 0.5f * z_ndc + 0.5f, stored = 0.625f;
            const bool pass = depth_compare(compare_from_gl(func), incoming, stored);
            CHECK(r.color_at(20, 20).g == (pass ? 1.0f : 0.0f));
            CHECK(r.depth_at(20, 20) == (pass ? incoming : stored));
        }
}

TEST_CASE("identical geometry redrawn with EQUAL passes everywhere") {
    std::mt19937 rng(3);
    GlDraw first;
    first.depth_test = true;
    first.interpolation = oracle::Interpolation::flat;  // exact colours
    first.vertices = perspective_cloud(rng, 300);
    GlDraw again = first;
    again.depth_func = gl_equal;
    for (GlVertex& v : again.vertices) v.color0 = glm::vec4(1, 1, 1, 1);
    const GlFrameSpec spec{128, 128};
    const GlFrame r = render_rk(spec, {first, again});
    int covered = 0, not_redrawn = 0;
    for (std::size_t i = 0; i < r.color.size(); ++i)
        if (r.depth[i] < 1.0f) {
            ++covered;
            not_redrawn += r.color[i] != glm::vec4(1, 1, 1, 1);
        }
    CHECK(covered > 5000);
    CHECK(not_redrawn == 0);
    const DepthDiff d = compare(spec, {first, again});
    CHECK(d.color_mismatches == 0);
}

TEST_CASE("polygon offset: units ±1 then EQUAL lets no fragment pass") {
    std::mt19937 rng(4);
    GlDraw first;
    first.depth_test = true;
    first.interpolation = oracle::Interpolation::flat;  // exact colours
    first.vertices = perspective_cloud(rng, 200);
    for (float units : {1.0f, -1.0f}) {
        GlDraw offset = first;
        offset.polygon_offset = true;
        offset.offset_units = units;
        offset.depth_func = gl_equal;
        for (GlVertex& v : offset.vertices) v.color0 = glm::vec4(1, 1, 1, 1);
        const GlFrameSpec spec{128, 128};
        PassStats stats;
        const GlFrame r = render_rk(spec, {first, offset}, 0, &stats);
        int passed = 0;
        for (const glm::vec4& c : r.color) passed += c == glm::vec4(1, 1, 1, 1);
        CAPTURE(units);
        CHECK(passed == 0);
        CHECK(stats.fragments_depth_rejected > 5000);
        const DepthDiff d = compare(spec, {first, offset});
        CHECK(d.color_mismatches == 0);
        // And GL agrees: nothing passes there either.
        const GlFrame g = gl().render(spec, {first, offset});
        int gl_passed = 0;
        for (const glm::vec4& c : g.color) gl_passed += c == glm::vec4(1, 1, 1, 1);
        CHECK(gl_passed == 0);
    }
}

TEST_CASE("polygon offset with slope factor and clamp matches GL within 2^-20") {
    std::mt19937 rng(5);
    for (const auto& offset : {std::tuple{2.0f, 1.0f, 0.0f}, std::tuple{-1.5f, -4.0f, 0.0f},
                               std::tuple{8.0f, 0.0f, 0.0005f}, std::tuple{-8.0f, -2.0f, -0.0002f}}) {
        // Plain variables, not a structured binding: CAPTURE's lambda cannot name a binding in
        // clang 14 (the sanitizer and fuzz builds use clang).
        const float factor = std::get<0>(offset), units = std::get<1>(offset), clamp = std::get<2>(offset);
        GlDraw d;
        d.depth_test = true;
        d.polygon_offset = true;
        d.offset_factor = factor;
        d.offset_units = units;
        d.offset_clamp = clamp;
        d.vertices = perspective_cloud(rng, 100);
        const DepthDiff diff = compare(GlFrameSpec{96, 96}, {d});
        CAPTURE(factor);
        CAPTURE(units);
        CAPTURE(clamp);
        CHECK(diff.worst_depth <= std::ldexp(1.0, -20));
        CHECK(diff.surface_mismatches <= 96 * 96 / 1000);
        MESSAGE("offset (" << factor << ", " << units << ", clamp " << clamp << "): worst depth difference "
                           << diff.worst_depth << ", other surface visible at " << diff.surface_mismatches << " px");
    }
}

TEST_CASE("depth values within 2^-20 of llvmpipe's, for several depth ranges") {
    std::mt19937 rng(6);
    for (const auto& range : {std::pair{0.0f, 1.0f}, std::pair{0.25f, 0.75f}, std::pair{1.0f, 0.0f}}) {
        const float n = range.first, f = range.second;  // not a binding: CAPTURE (see above)
        GlDraw d;
        d.depth_test = true;
        d.depth_func = n < f ? gl_less : 0x0204;  // GL_GREATER for the reversed range
        d.depth_range[0] = n;
        d.depth_range[1] = f;
        d.vertices = perspective_cloud(rng, 400);
        GlFrameSpec spec{128, 128};
        spec.clear_depth = n < f ? 1.0f : 0.0f;
        const DepthDiff diff = compare(spec, {d});
        CAPTURE(n);
        CAPTURE(f);
        CHECK(diff.worst_depth <= std::ldexp(1.0, -20));
        CHECK(diff.surface_mismatches <= 128 * 128 / 1000);
        MESSAGE("depth range (" << n << ", " << f << "): worst depth difference " << diff.worst_depth
                                << " (2^-20 = " << std::ldexp(1.0, -20) << "), other surface visible at "
                                << diff.surface_mismatches << " px; > 2^-20 apart with llvmpipe further from the analytic depth at "
                                << diff.gl_off << " px (by up to " << diff.worst_gl_analytic
                                << ", rasterkit there by up to " << diff.worst_rk_analytic << ")");
    }
}

TEST_CASE("depth write mask and depth test off") {
    GlDraw first;
    first.depth_test = true;
    first.depth_write = false;  // test but do not write
    add_quad(first, 0.0f, glm::vec4(1, 0, 0, 1));
    GlDraw second;  // depth test off: passes, never writes
    add_quad(second, 0.5f, glm::vec4(0, 1, 0, 1), -0.25f, -0.25f, 0.25f, 0.25f);
    const GlFrame r = render_rk(GlFrameSpec{32, 32}, {first, second});
    CHECK(r.depth_at(8, 8) == 1.0f);
    CHECK(r.depth_at(16, 16) == 1.0f);
    CHECK(r.color_at(16, 16).g == 1.0f);
    const DepthDiff d = compare(GlFrameSpec{32, 32}, {first, second});
    CHECK(d.color_mismatches == 0);
    CHECK(d.worst_depth == 0.0);
}
