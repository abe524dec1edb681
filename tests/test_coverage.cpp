// Coverage against OpenGL (Mesa llvmpipe): fill rule, snapping, watertightness, culling.
// Every case renders the same triangles through rasterkit and through GL and demands
// identical frames; additive blending turns each frame into a per-pixel hit count.
#include "tools/bench/workload_geometry.h"
#include "mirror_draw.h"
#include "random_draws.h"

#include <doctest/doctest.h>

#include <random>

using namespace rk;
using namespace rk::test;

namespace {

constexpr unsigned gl_src_alpha = 0x0302;

void add_triangle(GlDraw& d, int w, int h, glm::dvec2 a, glm::dvec2 b, glm::dvec2 c, glm::vec4 color) {
    for (glm::dvec2 p : {a, b, c}) d.vertices.push_back(vertex(clip_from_window(p.x, p.y, 0.0, w, h), color));
}

void require_same(const GlFrameSpec& spec, const std::vector<GlDraw>& draws) {
    const GlFrame g = gl().render(spec, draws);
    const GlFrame r = render_rk(spec, draws);
    const int mismatches = count_color_mismatches(r, g);
    INFO(describe_mismatches(r, g));
    CHECK(mismatches == 0);
}

// A value on the 1/256 sub-pixel grid in [lo, hi].
double grid(std::mt19937& rng, double lo, double hi) {
    std::uniform_int_distribution<int> d(int(lo * 256), int(hi * 256));
    return d(rng) / 256.0;
}

}  // namespace

TEST_CASE("rectangles with edges on integer coordinates and on pixel centres") {
    const GlFrameSpec spec{32, 32};
    for (double offset : {0.0, 0.5}) {
        CAPTURE(offset);
        GlDraw d = additive_draw();
        const double x0 = 4 + offset, y0 = 5 + offset, x1 = 13 + offset, y1 = 11 + offset;
        const glm::vec4 c(0.25f, 0.0f, 0.0f, 0.0f);
        add_triangle(d, 32, 32, {x0, y0}, {x1, y0}, {x1, y1}, c);
        add_triangle(d, 32, 32, {x0, y0}, {x1, y1}, {x0, y1}, c);
        const GlFrame r = render_rk(spec, {d});
        // Either way exactly the pixels 4..12 × 5..10 are covered, each once: a centre on the
        // left or bottom edge belongs to the rectangle, one on the right or top edge does not.
        for (int y = 0; y < 32; ++y)
            for (int x = 0; x < 32; ++x) {
                const bool inside = x >= 4 && x <= 12 && y >= 5 && y <= 10;
                CHECK_MESSAGE(r.color_at(x, y).r == (inside ? 0.25f : 0.0f), "pixel " << x << "," << y);
            }
        require_same(spec, {d});
    }
}

TEST_CASE("fill-rule probe: eight sub-pixel triangles around one pixel centre") {
    // A pinwheel of 8 triangles meeting at the centre (8.5, 8.5) of pixel (8, 8): the centre
    // lies on two edges and the shared vertex of every triangle. Exactly one must cover it.
    const GlFrameSpec spec{16, 16};
    const glm::dvec2 dirs[8] = {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}};
    for (glm::dvec2 centre : {glm::dvec2(8.5, 8.5), glm::dvec2(8.5 + 1 / 256.0, 8.5), glm::dvec2(8.5, 8.5 - 1 / 256.0)})
        for (bool clockwise : {false, true}) {
            CAPTURE(centre.x);
            CAPTURE(centre.y);
            CAPTURE(clockwise);
            GlDraw d = additive_draw();
            for (int k = 0; k < 8; ++k) {
                const glm::dvec2 a = centre + 0.375 * dirs[k], b = centre + 0.375 * dirs[(k + 1) % 8];
                const glm::vec4 c(1.0f, float(k + 1), 0.0f, 0.0f);  // r counts hits, g names the triangle
                if (clockwise)
                    add_triangle(d, 16, 16, centre, b, a, c);
                else
                    add_triangle(d, 16, 16, centre, a, b, c);
            }
            const GlFrame r = render_rk(spec, {d});
            const GlFrame g = gl().render(spec, {d});
            if (centre == glm::dvec2(8.5, 8.5)) CHECK(r.color_at(8, 8).r == 1.0f);  // exactly one fires
            CHECK(r.color_at(8, 8).g == g.color_at(8, 8).g);                      // and it is GL's one
            CHECK(count_color_mismatches(r, g) == 0);
        }
}

TEST_CASE("1000 random triangles on the 1/256 grid match GL exactly") {
    std::mt19937 rng(20261213);
    const GlFrameSpec spec{64, 64};
    int exact_frames = 0;
    for (int frame = 0; frame < 10; ++frame) {
        GlDraw d = additive_draw();
        for (int t = 0; t < 100; ++t) {
            // g sums distinct dyadic ids: exact in float, so any wrong pixel shows.
            const glm::vec4 c(1.0f, float(t + 1) / 1024.0f, 0.0f, 0.0f);
            const double size = t % 3 == 0 ? 40.0 : t % 3 == 1 ? 8.0 : 2.0;
            const glm::dvec2 o = random_vec<2>([&] { return grid(rng, 0, 64 - size); });
            // The last vertex drawn first (random_draws.h).
            const auto corner = [&] { return random_vec<2>([&] { return grid(rng, 0, size); }); };
            const glm::dvec2 c2 = corner(), c1 = corner(), c0 = corner();
            add_triangle(d, 64, 64, o + c0, o + c1, o + c2, c);
        }
        const GlFrame g = gl().render(spec, {d});
        const GlFrame r = render_rk(spec, {d});
        const int mismatches = count_color_mismatches(r, g);
        INFO("frame " << frame << "\n" << describe_mismatches(r, g));
        CHECK(mismatches == 0);
        exact_frames += mismatches == 0;
    }
    MESSAGE("random-triangle frames matching GL exactly: " << exact_frames << " of 10");
}

TEST_CASE("triangle fans around random points cover every pixel exactly once") {
    std::mt19937 rng(7);
    const GlFrameSpec spec{64, 64};
    for (int fan = 0; fan < 20; ++fan) {
        GlDraw d = additive_draw();
        const glm::dvec2 centre = random_vec<2>([&] { return grid(rng, 1, 63); });
        // Rim points on a circle around the centre; radius 120 px reaches past the viewport, so
        // the fans are clipped too; the angles are random but increasing (counter-clockwise).
        std::vector<double> angles;
        for (int k = 0; k < 11; ++k) angles.push_back(std::uniform_real_distribution<double>(0, 2 * M_PI)(rng));
        std::sort(angles.begin(), angles.end());
        // Make sure no gap exceeds 180° so the fan covers the plane around the centre.
        angles.insert(angles.end(), {0.0, M_PI * 0.5, M_PI, M_PI * 1.5});
        std::sort(angles.begin(), angles.end());
        const double radius = fan % 2 ? 120.0 : 60.0;
        std::vector<glm::dvec2> rim;
        for (double a : angles)
            rim.push_back({std::round((centre.x + radius * std::cos(a)) * 256) / 256,
                           std::round((centre.y + radius * std::sin(a)) * 256) / 256});
        for (std::size_t k = 0; k < rim.size(); ++k)
            add_triangle(d, 64, 64, centre, rim[k], rim[(k + 1) % rim.size()], glm::vec4(0.5f, 0, 0, 0.5f));
        const GlFrame r = render_rk(spec, {d});
        // Radius 120 covers the whole viewport (its diagonal is 90.5 px from any centre): every
        // pixel exactly once. Radius 60 covers at least the disc of radius 60·cos 45° inscribed
        // in the polygon (no gap between rim points exceeds 90°): no pixel twice, none inside
        // the disc missed.
        int wrong = 0;
        for (int y = 0; y < 64; ++y)
            for (int x = 0; x < 64; ++x) {
                const float v = r.color_at(x, y).r;
                const bool in_disc = glm::length(glm::dvec2(x + 0.5, y + 0.5) - centre) < 42.0;
                if (radius > 100 || in_disc)
                    wrong += v != 0.5f;
                else
                    wrong += v != 0.5f && v != 0.0f;
            }
        CAPTURE(fan);
        CHECK_MESSAGE(wrong == 0, "pixels not covered exactly once: " << wrong);
        require_same(spec, {d});
    }
}

TEST_CASE("degenerate and sliver triangles") {
    const GlFrameSpec spec{32, 32};
    GlDraw d = additive_draw();
    const glm::vec4 c(1, 0, 0, 0);
    add_triangle(d, 32, 32, {2, 2}, {20, 20}, {11, 11}, c);          // collinear: zero area
    add_triangle(d, 32, 32, {5, 5}, {5, 5}, {9, 3}, c);              // two equal vertices
    add_triangle(d, 32, 32, {3, 3}, {3, 3}, {3, 3}, c);              // a point
    add_triangle(d, 32, 32, {1, 8.5}, {30, 8.5 + 1 / 256.0}, {1, 8.5 + 1 / 256.0}, c);  // 1/256 px thin
    add_triangle(d, 32, 32, {2.5, 1}, {2.5 + 1 / 256.0, 30}, {2.5, 30}, c);             // vertical sliver
    add_triangle(d, 32, 32, {0, 20}, {31.9, 20.3}, {0, 20.1}, c);                      // long thin sliver
    add_triangle(d, 32, 32, {10.1, 25.1}, {10.2, 25.15}, {10.15, 25.3}, c);             // tiny, misses centres
    const GlFrame r = render_rk(spec, {d});
    int hits_first_three = 0;
    for (int y = 0; y < 21; ++y)
        for (int x = 0; x < 21; ++x)
            if (!(y == 8 || x == 2)) hits_first_three += r.color_at(x, y).r != 0.0f;
    CHECK(hits_first_three == 0);
    require_same(spec, {d});
}

TEST_CASE("face culling of both windings, with either front face") {
    const GlFrameSpec spec{32, 32};
    for (unsigned cull_face : {0x0404u, 0x0405u, 0x0408u})
        for (unsigned front : {0x0900u, 0x0901u}) {
            GlDraw d = additive_draw();
            d.cull = true;
            d.cull_face = cull_face;
            d.front_face = front;
            add_triangle(d, 32, 32, {2, 2}, {14, 2}, {2, 14}, glm::vec4(1, 0, 0, 0));     // CCW
            add_triangle(d, 32, 32, {18, 18}, {18, 30}, {30, 18}, glm::vec4(0, 1, 0, 0));  // CW
            const GlFrame r = render_rk(spec, {d});
            const bool ccw_front = front == 0x0901;
            const bool draw_ccw = cull_face == 0x0404 ? !ccw_front : cull_face == 0x0405 ? ccw_front : false;
            const bool draw_cw = cull_face == 0x0404 ? ccw_front : cull_face == 0x0405 ? !ccw_front : false;
            CHECK((r.color_at(4, 4).r == 1.0f) == draw_ccw);
            CHECK((r.color_at(20, 20).g == 1.0f) == draw_cw);
            require_same(spec, {d});
        }
}

TEST_CASE("threads do not change the frame") {
    std::mt19937 rng(99);
    const GlFrameSpec spec{200, 150};
    GlDraw d;
    d.blend = true;
    d.src_rgb = d.src_alpha = gl_src_alpha;
    d.dst_rgb = d.dst_alpha = 0x0303;  // ONE_MINUS_SRC_ALPHA: order-dependent
    for (int t = 0; t < 500; ++t) {
        const glm::vec4 c(float(t % 7) / 7, float(t % 5) / 5, float(t % 3) / 3, 0.5f);
        add_triangle(d, 200, 150, {grid(rng, -10, 210), grid(rng, -10, 160)}, {grid(rng, -10, 210), grid(rng, -10, 160)},
                     {grid(rng, -10, 210), grid(rng, -10, 160)}, c);
    }
    const GlFrame one = render_rk(spec, {d}, 1);
    const GlFrame two = render_rk(spec, {d}, 2);
    const GlFrame five = render_rk(spec, {d}, 5);
    CHECK(count_color_mismatches(one, two) == 0);
    CHECK(count_color_mismatches(one, five) == 0);
}

// The viewport transform x_w = (p_x/2)·x_d + o_x is one fused multiply-add in llvmpipe
// (lp_build_fmuladd): rounding the product first moves a few vertices by one 1/256 step after
// snapping. On the 100,000 triangles of the benchmark's W3 (about 2 million fragments, many
// centres within rounding of an edge) that showed as 1,996,650 fragments against GL's
// 1,996,648 before raster/setup.cpp used std::fma; now every pixel's hit count must agree.
TEST_CASE("the benchmark's W3 triangles cover exactly GL's pixels (fused viewport transform)") {
    const GlFrameSpec spec{bench::frame_width, bench::frame_height};
    GlDraw d = additive_draw();
    for (const bench::ColorVertex& v : bench::w3_triangles())
        d.vertices.push_back(vertex(glm::vec4(v.position, 1.0f), glm::vec4(1.0f, 0.0f, 0.0f, 0.0f)));
    const GlFrame g = gl().render(spec, {d});
    const GlFrame r = render_rk(spec, {d});
    double gl_fragments = 0, rk_fragments = 0;
    for (std::size_t i = 0; i < g.color.size(); ++i) gl_fragments += g.color[i].r, rk_fragments += r.color[i].r;
    MESSAGE("W3 fragments: GL " << std::uint64_t(gl_fragments) << ", rasterkit " << std::uint64_t(rk_fragments));
    CHECK(gl_fragments == 1996648.0);  // the count glbench's GL_SAMPLES_PASSED query reports
    INFO(describe_mismatches(r, g));
    CHECK(count_color_mismatches(r, g) == 0);
}
