// Multisample rasterization (GL 4.5 §14.3.1): the sample pattern, per-sample coverage with the
// fill rule, per-sample depth, blending and the box resolve — against Mesa llvmpipe (a
// GL_TEXTURE_2D_MULTISAMPLE target, every sample read back with texelFetch, the resolve with
// glBlitFramebuffer) for every count it supports, and analytically for the others.
#include "mirror_draw.h"
#include "pipeline/multisample_stage.h"
#include "raster/fill_rule.h"
#include "raster/multisample_coverage.h"
#include "raster/multisample_resolve.h"

#include <doctest/doctest.h>

#include <cmath>
#include <random>

using namespace rk;
using namespace rk::test;

namespace {

constexpr unsigned gl_less = 0x0201;

void add_triangle(GlDraw& d, int w, int h, glm::dvec3 a, glm::dvec3 b, glm::dvec3 c, glm::vec4 color) {
    for (glm::dvec3 p : {a, b, c}) d.vertices.push_back(vertex(clip_from_window(p.x, p.y, p.z, w, h), color));
}

// A value on the 1/256 sub-pixel grid in [lo, hi].
double grid(std::mt19937& rng, double lo, double hi) {
    std::uniform_int_distribution<int> d(int(lo * 256), int(hi * 256));
    return d(rng) / 256.0;
}

// The sample counts to compare with GL: those GL supports that rasterkit has a pattern for.
std::vector<int> gl_counts(const GlFrameSpec& spec) {
    std::vector<int> counts;
    for (int n : gl().sample_counts(spec))
        if (n > 1 && samples_supported(n)) counts.push_back(n);
    return counts;
}

// Samples whose colour differs exactly between the two frames.
int sample_mismatches(const oracle::GlMultisampleFrame& a, const oracle::GlMultisampleFrame& b, std::string& first) {
    int n = 0;
    for (std::size_t i = 0; i < a.sample_color.size(); ++i) {
        if (a.sample_color[i] == b.sample_color[i]) continue;
        if (n++ < 6) {
            const std::size_t px = i / std::size_t(a.samples);
            const glm::vec4 x = a.sample_color[i], y = b.sample_color[i];
            first += "pixel (" + std::to_string(px % std::size_t(a.width)) + "," +
                     std::to_string(px / std::size_t(a.width)) + ") sample " + std::to_string(i % std::size_t(a.samples)) +
                     ": rk " + std::to_string(x.r) + "," + std::to_string(x.g) + " gl " + std::to_string(y.r) + "," +
                     std::to_string(y.g) + "\n";
        }
    }
    return n;
}

// The largest difference of any channel of the resolved colour, in units of `unit`.
float max_resolve_difference(const oracle::GlMultisampleFrame& a, const oracle::GlMultisampleFrame& b, float unit) {
    float d = 0.0f;
    for (std::size_t i = 0; i < a.resolved.color.size(); ++i)
        for (int c = 0; c < 4; ++c) d = std::max(d, std::fabs(a.resolved.color[i][c] - b.resolved.color[i][c]) / unit);
    return d;
}

// Covered samples of a frame rendered with additive alpha 1 per triangle: alpha counts hits.
struct CompareResult {
    int samples_compared = 0, mismatches = 0;
    float resolve_diff = 0.0f;
};
CompareResult compare_with_gl(const GlFrameSpec& spec, int samples, const std::vector<GlDraw>& draws) {
    const auto g = gl().render_multisample(spec, samples, draws);
    const auto r = render_rk_multisample(spec, samples, draws);
    std::string first;
    CompareResult c;
    c.samples_compared = int(r.sample_color.size());
    c.mismatches = sample_mismatches(r, g, first);
    c.resolve_diff = max_resolve_difference(r, g, spec.unorm8 ? 1.0f / 255.0f : 1.0f);
    INFO(first);
    CHECK(c.mismatches == 0);
    return c;
}

}  // namespace

TEST_CASE("the sample pattern is GL's: glGetMultisamplefv reports the same positions") {
    const GlFrameSpec spec{8, 8};
    const std::vector<int> counts = gl_counts(spec);
    MESSAGE("llvmpipe's GL_TEXTURE_2D_MULTISAMPLE sample counts (RGBA32F) compared: " << counts.size());
    REQUIRE(!counts.empty());
    for (int n : counts) {
        const auto g = gl().render_multisample(spec, n, {});
        const SamplePattern p = sample_pattern(n);
        REQUIRE(int(g.positions.size()) == n);
        for (int s = 0; s < n; ++s) {
            CAPTURE(n);
            CAPTURE(s);
            CHECK(g.positions[std::size_t(s)].x == p.at[std::size_t(s)].sx / 16.0f);
            CHECK(g.positions[std::size_t(s)].y == p.at[std::size_t(s)].sy / 16.0f);
        }
    }
}

TEST_CASE("the standard patterns: distinct positions strictly inside the pixel, centred on average") {
    for (int n : {2, 4, 8}) {
        const SamplePattern p = sample_pattern(n);
        CHECK(p.count == n);
        int sum_x = 0, sum_y = 0;
        for (int s = 0; s < n; ++s) {
            const SamplePosition a = p.at[std::size_t(s)];
            CHECK(a.sx > 0);
            CHECK(a.sx < 16);
            CHECK(a.sy > 0);
            CHECK(a.sy < 16);
            sum_x += a.sx - 8;
            sum_y += a.sy - 8;
            // One sample per column and per row of the n×n sub-grid (the patterns are rotated grids /
            // N-rooks, the property that makes them good at near-vertical and near-horizontal edges).
            for (int u = 0; u < s; ++u) {
                CHECK(p.at[std::size_t(u)].sx != a.sx);
                CHECK(p.at[std::size_t(u)].sy != a.sy);
            }
            CHECK(a.fixed_x() == 16 * a.sx - 128);
            CHECK(a.offset_x() * 256.0f == float(a.fixed_x()));
        }
        CHECK(sum_x == 0);
        CHECK(sum_y == 0);
    }
    CHECK(!samples_supported(3));
    CHECK(!samples_supported(16));
}

TEST_CASE("per-sample coverage is the top-left rule at each sample position (2, 4, 8 samples, analytic)") {
    std::mt19937 rng(1217);
    const int w = 24, h = 24;
    long checked = 0, covered = 0;
    for (int n : {2, 4, 8}) {
        const SamplePattern pattern = sample_pattern(n);
        for (int k = 0; k < 300; ++k) {
            // Vertices on the 1/256 grid; every third triangle has a vertex or an edge through a
            // sample position (multiples of 1/16), so ties occur.
            WindowVertex v[3];
            for (WindowVertex& p : v) {
                const bool on16 = k % 3 == 0;
                p.x = float(on16 ? std::round(grid(rng, -4, w + 4) * 16) / 16 : grid(rng, -4, w + 4));
                p.y = float(on16 ? std::round(grid(rng, -4, h + 4) * 16) / 16 : grid(rng, -4, h + 4));
                p.z = 0.5f;
                p.inv_w = 1.0f;
            }
            RasterState rs;
            rs.viewport = Viewport{0, 0, w, h};
            rs.samples = n;
            TriangleSetup t;
            std::vector<unsigned> got(std::size_t(w * h), 0);
            if (setup_triangle(v, rs, PixelRect{0, 0, w, h}, t))
                rasterize_area_samples(t, pattern, PixelRect{0, 0, 32, 32}, [&](int bx, int by, const BlockSamples& b) {
                    for (int p = 0; p < 16; ++p) {
                        const int x = bx + (p & 3), y = by + (p >> 2);
                        CHECK(bool(b.pixels & (1u << p)) == (b.samples[p] != 0));
                        if (b.samples[p]) {
                            REQUIRE(x < w);
                            REQUIRE(y < h);
                            got[std::size_t(y * w + x)] = b.samples[p];
                        }
                    }
                });
            // The analytic answer from the snapped vertices alone: counter-clockwise order, inward
            // normals (A, B) = (y_j − y_k, x_k − x_j), a sample inside when E > 0 for every edge
            // or E = 0 on an edge that owns its ties (raster/fill_rule.h).
            std::int64_t X[3], Y[3];
            for (int i = 0; i < 3; ++i) X[i] = std::llrint(double(v[i].x) * 256), Y[i] = std::llrint(double(v[i].y) * 256);
            const std::int64_t area = (X[1] - X[0]) * (Y[2] - Y[0]) - (X[2] - X[0]) * (Y[1] - Y[0]);
            if (area < 0) std::swap(X[1], X[2]), std::swap(Y[1], Y[2]);
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x) {
                    unsigned expect = 0;
                    for (int s = 0; s < n && area != 0; ++s) {
                        const std::int64_t px = 256 * x + 16 * pattern.at[std::size_t(s)].sx;
                        const std::int64_t py = 256 * y + 16 * pattern.at[std::size_t(s)].sy;
                        bool in = true;
                        for (int e = 0; e < 3; ++e) {
                            const int j = (e + 1) % 3, kk = (e + 2) % 3;
                            const std::int64_t a = Y[j] - Y[kk], b = X[kk] - X[j];
                            const std::int64_t E = a * (px - X[j]) + b * (py - Y[j]);
                            in = in && (E > 0 || (E == 0 && edge_owns_ties(a, b)));
                        }
                        expect |= unsigned(in) << s;
                    }
                    ++checked;
                    covered += std::popcount(expect);
                    if (got[std::size_t(y * w + x)] != expect) {
                        CAPTURE(n);
                        CAPTURE(k);
                        CAPTURE(x);
                        CAPTURE(y);
                        CHECK(got[std::size_t(y * w + x)] == expect);
                    }
                }
        }
    }
    MESSAGE("pixels checked analytically: " << checked << ", covered samples: " << covered);
    CHECK(covered > 0);
}

TEST_CASE("random triangles: every sample's coverage is GL's, and the resolve is exact in float") {
    std::mt19937 rng(20261217);
    const GlFrameSpec spec{64, 64};
    const std::vector<int> counts = gl_counts(spec);
    REQUIRE(!counts.empty());
    for (int n : counts) {
        long compared = 0;
        float worst = 0.0f;
        for (int frame = 0; frame < 6; ++frame) {
            GlDraw d = additive_draw();
            for (int t = 0; t < 100; ++t) {
                // g sums distinct dyadic ids: exact in float, so any wrong sample shows; the
                // resolve of dyadic values with 1/n is exact too.
                const glm::vec4 c(1.0f, float(t + 1) / 1024.0f, 0.0f, 0.0f);
                const double size = t % 4 == 0 ? 40.0 : t % 4 == 1 ? 8.0 : t % 4 == 2 ? 2.0 : 0.5;
                const glm::dvec2 o(grid(rng, 0, 64 - size), grid(rng, 0, 64 - size));
                const auto p = [&] { return glm::dvec3(o + glm::dvec2(grid(rng, 0, size), grid(rng, 0, size)), 0.0); };
                add_triangle(d, 64, 64, p(), p(), p(), c);
            }
            const CompareResult c = compare_with_gl(spec, n, {d});
            compared += c.samples_compared;
            worst = std::max(worst, c.resolve_diff);
        }
        MESSAGE(n << " samples: " << compared << " samples compared with GL; largest resolve difference " << worst);
        CHECK(worst == 0.0f);
    }
}

TEST_CASE("slivers and shared edges: watertight per sample, and GL's coverage") {
    std::mt19937 rng(71);
    const GlFrameSpec spec{64, 64};
    for (int n : gl_counts(spec)) {
        long compared = 0;
        for (int fan = 0; fan < 8; ++fan) {
            GlDraw d = additive_draw();
            const glm::dvec2 centre(grid(rng, 1, 63), grid(rng, 1, 63));
            // A fan of 40 thin triangles around a centre, radius 120: covers the viewport, every
            // sample exactly once; slivers of a few degrees share all their edges.
            std::vector<double> angles;
            for (int k = 0; k < 36; ++k) angles.push_back(std::uniform_real_distribution<double>(0, 2 * M_PI)(rng));
            angles.insert(angles.end(), {0.0, M_PI * 0.5, M_PI, M_PI * 1.5});
            std::sort(angles.begin(), angles.end());
            std::vector<glm::dvec2> rim;
            for (double a : angles)
                rim.push_back({std::round((centre.x + 120 * std::cos(a)) * 256) / 256,
                               std::round((centre.y + 120 * std::sin(a)) * 256) / 256});
            for (std::size_t k = 0; k < rim.size(); ++k)
                add_triangle(d, 64, 64, glm::dvec3(centre, 0), glm::dvec3(rim[k], 0),
                             glm::dvec3(rim[(k + 1) % rim.size()], 0), glm::vec4(0.5f, 0, 0, 0.5f));
            const auto r = render_rk_multisample(spec, n, {d});
            int wrong = 0;
            for (const glm::vec4& c : r.sample_color) wrong += c.r != 0.5f;
            CAPTURE(fan);
            CHECK_MESSAGE(wrong == 0, "samples not covered exactly once: " << wrong);
            compared += compare_with_gl(spec, n, {d}).samples_compared;
        }
        MESSAGE(n << " samples: fans, " << compared << " samples compared with GL");
    }
}

TEST_CASE("depth-tested overlaps: the same triangle wins every sample as in GL") {
    std::mt19937 rng(5150);
    const GlFrameSpec spec{64, 64};
    for (int n : gl_counts(spec)) {
        long compared = 0;
        double worst_depth = 0.0;
        for (int frame = 0; frame < 6; ++frame) {
            GlDraw d;
            d.depth_test = true;
            d.depth_func = gl_less;
            for (int t = 0; t < 60; ++t) {
                // Sloped triangles at random depths: overlaps are decided per sample. Depths are
                // kept apart by ≥ 1/64 in NDC at every vertex, so no decision is within float error.
                const glm::vec4 c(float(t + 1) / 64.0f, 0.25f, 0.0f, 1.0f);
                const double size = t % 2 ? 30.0 : 10.0;
                const glm::dvec2 o(grid(rng, 0, 64 - size), grid(rng, 0, 64 - size));
                const double z = std::uniform_int_distribution<int>(-60, 60)(rng) / 64.0;
                const auto p = [&](double dz) {
                    return glm::dvec3(o + glm::dvec2(grid(rng, 0, size), grid(rng, 0, size)), z + dz);
                };
                add_triangle(d, 64, 64, p(0.0), p(1.0 / 256), p(-1.0 / 256), c);
            }
            const auto g = gl().render_multisample(spec, n, {d});
            const auto r = render_rk_multisample(spec, n, {d});
            std::string first;
            const int mismatches = sample_mismatches(r, g, first);
            INFO(first);
            CHECK(mismatches == 0);
            for (std::size_t i = 0; i < r.sample_depth.size(); ++i)
                worst_depth = std::max(worst_depth, double(std::fabs(r.sample_depth[i] - g.sample_depth[i])));
            compared += long(r.sample_color.size());
            CHECK(max_resolve_difference(r, g, 1.0f) == 0.0f);
        }
        MESSAGE(n << " samples: depth-tested frames, " << compared
                  << " samples compared; largest per-sample depth difference " << worst_depth);
        // Observed 0 … see the MESSAGE; the margin allows float error of the depth plane at a sample
        // (2^-20, the bound the single-sample depth tests use, tests/test_depth.cpp).
        CHECK(worst_depth <= 0x1p-20);
    }
}

TEST_CASE("RGBA8: the resolve is within 1 LSB of glBlitFramebuffer's") {
    std::mt19937 rng(88);
    GlFrameSpec spec{64, 64};
    spec.unorm8 = true;
    for (int n : gl_counts(spec)) {
        float worst = 0.0f;
        long compared = 0;
        for (int frame = 0; frame < 4; ++frame) {
            GlDraw d;  // replace: each sample holds one triangle's colour
            for (int t = 0; t < 80; ++t) {
                const glm::vec4 c(float(std::uniform_int_distribution<int>(0, 255)(rng)) / 255.0f,
                                  float(std::uniform_int_distribution<int>(0, 255)(rng)) / 255.0f,
                                  float(std::uniform_int_distribution<int>(0, 255)(rng)) / 255.0f, 1.0f);
                const double size = t % 2 ? 20.0 : 5.0;
                const glm::dvec2 o(grid(rng, 0, 64 - size), grid(rng, 0, 64 - size));
                const auto p = [&] { return glm::dvec3(o + glm::dvec2(grid(rng, 0, size), grid(rng, 0, size)), 0.0); };
                add_triangle(d, 64, 64, p(), p(), p(), c);
            }
            const CompareResult c = compare_with_gl(spec, n, {d});
            worst = std::max(worst, c.resolve_diff);
            compared += c.samples_compared;
        }
        MESSAGE(n << " samples, RGBA8: " << compared << " samples compared; largest resolve difference " << worst
                  << " LSB");
        CHECK(worst <= 1.0f);
    }
}

TEST_CASE("alpha to coverage: GL's end points, and a count proportional to alpha") {
    for (int n : {2, 4, 8}) {
        CHECK(alpha_coverage_mask(0.0f, n) == 0u);
        CHECK(alpha_coverage_mask(1.0f, n) == (1u << n) - 1u);
        CHECK(alpha_coverage_mask(2.0f, n) == (1u << n) - 1u);
        CHECK(alpha_coverage_mask(-1.0f, n) == 0u);
        CHECK(alpha_coverage_mask(std::nanf(""), n) == 0u);
        CHECK(std::popcount(alpha_coverage_mask(0.5f, n)) == n / 2);
        for (int k = 0; k <= 64; ++k) {
            const float a = float(k) / 64.0f;
            CHECK(std::abs(std::popcount(alpha_coverage_mask(a, n)) - a * float(n)) <= 0.5f);
        }
    }
}

TEST_CASE("the resolve is independent of the thread count") {
    std::mt19937 rng(3);
    const GlFrameSpec spec{96, 80};
    GlDraw d = additive_draw();
    for (int t = 0; t < 200; ++t) {
        const glm::dvec2 o(grid(rng, 0, 70), grid(rng, 0, 60));
        const auto p = [&] { return glm::dvec3(o + glm::dvec2(grid(rng, 0, 20), grid(rng, 0, 20)), 0.0); };
        add_triangle(d, spec.width, spec.height, p(), p(), p(), glm::vec4(0.1f, 0.2f, 0.3f, 0.25f));
    }
    const auto one = render_rk_multisample(spec, 4, {d}, 1);
    const auto many = render_rk_multisample(spec, 4, {d}, 4);
    CHECK(one.sample_color == many.sample_color);
    CHECK(one.resolved.color == many.resolved.color);
}

namespace {
// A shader that does not declare `multisample`: no multisample fragment stage is compiled for it.
struct SingleSampleFS {
    void operator()(const NoVaryings&, const FragmentIn&, FragmentOut& out) const { out.color0 = glm::vec4(1.0f); }
};
struct ClipPositionVS {
    using Varyings = NoVaryings;
    void operator()(const glm::vec4& p, VertexOut<NoVaryings>& out) const { out.position = p; }
};
}  // namespace

TEST_CASE("a shader that does not declare multisample cannot draw into a multisample framebuffer") {
    Image2D<glm::vec4> color = multisample_image(8, 8, 4, glm::vec4(0.0f));
    Framebuffer fb{&color, nullptr};
    fb.samples = 4;
    RenderPass pass(fb, 1);
    const std::vector<glm::vec4> triangle = {{-1, -1, 0, 1}, {3, -1, 0, 1}, {-1, 3, 0, 1}};
    CHECK_THROWS_AS(pass.draw(std::span<const glm::vec4>(triangle), {}, ClipPositionVS{}, SingleSampleFS{}, RenderState{}),
                    std::logic_error);
    // The same draw into a single-sample framebuffer is fine.
    Image2D<glm::vec4> single(8, 8, glm::vec4(0.0f));
    RenderPass single_pass(Framebuffer{&single, nullptr}, 1);
    single_pass.draw(std::span<const glm::vec4>(triangle), {}, ClipPositionVS{}, SingleSampleFS{}, RenderState{});
    single_pass.finish();
    CHECK(single.at(3, 5) == glm::vec4(1.0f));
}
