// Triangle setup in isolation: snapping, the fill rule's tie-breaks, facing, bounds, and the
// polygon-offset formula.
#include "raster/coverage.h"
#include "raster/setup.h"

#include <doctest/doctest.h>

#include <bit>
#include <cmath>
#include <cstdint>

using namespace rk;

namespace {

const PixelRect everything{0, 0, 64, 64};

bool covers(const TriangleSetup& t, int px, int py) {
    return t.edge[0].at(px, py) >= 0 && t.edge[1].at(px, py) >= 0 && t.edge[2].at(px, py) >= 0;
}

WindowVertex wv(float x, float y, float z = 0.5f) { return WindowVertex{x, y, z, 1.0f}; }

}  // namespace

TEST_CASE("snapping rounds to 1/256 px, half to even") {
    // A right edge at x = 8.5 + 1/512 snaps to 8.5 (2176.5 → 2176, even): the centre of pixel 8
    // is then exactly on the right edge, which does not own it.
    RasterState rs;
    TriangleSetup t;
    const WindowVertex a[3] = {wv(2.0f, 2.0f), wv(8.5f + 1.0f / 512, 2.0f), wv(8.5f + 1.0f / 512, 20.0f)};
    REQUIRE(setup_triangle(a, rs, everything, t));
    CHECK_FALSE(covers(t, 8, 10));
    // 8.5 + 3/512 (2177.5) rounds up to 2178: now the centre is strictly inside.
    const WindowVertex b[3] = {wv(2.0f, 2.0f), wv(8.5f + 3.0f / 512, 2.0f), wv(8.5f + 3.0f / 512, 20.0f)};
    REQUIRE(setup_triangle(b, rs, everything, t));
    CHECK(covers(t, 8, 10));
}

TEST_CASE("fill rule: left and bottom edges own their pixel centres, right and top do not") {
    RasterState rs;
    TriangleSetup t;
    // Axis-aligned right triangle with legs through pixel centres: left edge x = 4.5, bottom
    // edge y = 4.5, hypotenuse from (10.5, 4.5) to (4.5, 10.5).
    const WindowVertex v[3] = {wv(4.5f, 4.5f), wv(10.5f, 4.5f), wv(4.5f, 10.5f)};
    REQUIRE(setup_triangle(v, rs, everything, t));
    CHECK(covers(t, 4, 7));   // on the left edge
    CHECK(covers(t, 7, 4));   // on the bottom edge
    CHECK(covers(t, 4, 4));   // the corner of both
    // The hypotenuse x + y = 15 faces up and right: a top-right edge, so centres on it are out.
    CHECK_FALSE(covers(t, 7, 7));  // (7.5, 7.5) lies on x + y = 15
    CHECK(covers(t, 6, 7));
    // The same triangle clockwise: the same pixels (the rule is about geometry, not winding).
    const WindowVertex cw[3] = {v[0], v[2], v[1]};
    TriangleSetup u;
    REQUIRE(setup_triangle(cw, rs, everything, u));
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) CHECK(covers(t, x, y) == covers(u, x, y));
    CHECK(t.front_facing);
    CHECK_FALSE(u.front_facing);
}

TEST_CASE("zero snapped area and culling produce nothing") {
    RasterState rs;
    TriangleSetup t;
    const WindowVertex thin[3] = {wv(1, 1), wv(30, 1 + 1.0f / 1024), wv(60, 1)};  // snaps collinear
    CHECK_FALSE(setup_triangle(thin, rs, everything, t));
    rs.cull = CullFace::back;
    const WindowVertex cw[3] = {wv(1, 1), wv(1, 10), wv(10, 1)};
    bool culled = false;
    CHECK_FALSE(setup_triangle(cw, rs, everything, t, &culled));
    CHECK(culled);
    rs.front_face = FrontFace::cw;
    CHECK(setup_triangle(cw, rs, everything, t, &culled));
    CHECK(t.front_facing);
}

TEST_CASE("bounds are clipped to the draw region; no centre inside → nothing") {
    RasterState rs;
    TriangleSetup t;
    const WindowVertex v[3] = {wv(-10, -10), wv(100, -10), wv(-10, 100)};
    REQUIRE(setup_triangle(v, rs, PixelRect{3, 5, 20, 21}, t));
    CHECK(t.bounds.x0 == 3);
    CHECK(t.bounds.y0 == 5);
    CHECK(t.bounds.x1 == 20);
    CHECK(t.bounds.y1 == 21);
    const WindowVertex tiny[3] = {wv(10.1f, 10.1f), wv(10.3f, 10.1f), wv(10.1f, 10.3f)};
    CHECK_FALSE(setup_triangle(tiny, rs, everything, t));
}

TEST_CASE("polygon offset: r = 2^(e-23) from the largest |z|, m from the depth slopes, clamp") {
    PolygonOffset po{true, 0.0f, 1.0f, 0.0f};
    CHECK(polygon_offset(po, 0.0f, 0.0f, 0.75f) == std::ldexp(1.0f, -24));  // e = -1
    CHECK(polygon_offset(po, 0.0f, 0.0f, 0.3f) == std::ldexp(1.0f, -25));   // e = -2
    CHECK(polygon_offset(po, 0.0f, 0.0f, 1.0f) == std::ldexp(1.0f, -23));   // e = 0
    po = PolygonOffset{true, 2.0f, 0.0f, 0.0f};
    CHECK(polygon_offset(po, -0.25f, 0.125f, 0.5f) == 0.5f);  // m = max(|dz/dx|, |dz/dy|)
    po.clamp = 0.1f;
    CHECK(polygon_offset(po, -0.25f, 0.125f, 0.5f) == 0.1f);
    po = PolygonOffset{true, -2.0f, 0.0f, -0.1f};
    CHECK(polygon_offset(po, -0.25f, 0.125f, 0.5f) == -0.1f);
    po.enabled = false;
    CHECK(polygon_offset(po, 1.0f, 1.0f, 0.5f) == 0.0f);
}

TEST_CASE("coverage blocks: hierarchical traversal reports exactly the covered pixels") {
    RasterState rs;
    TriangleSetup t;
    const WindowVertex v[3] = {wv(0.3f, 0.7f), wv(63.1f, 20.2f), wv(17.9f, 60.6f)};
    REQUIRE(setup_triangle(v, rs, everything, t));
    int reported[64][64] = {};
    rasterize_area(t, PixelRect{0, 0, 64, 64}, [&](int bx, int by, std::uint16_t mask) {
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < 4; ++i)
                if (mask & (1u << (4 * j + i))) ++reported[by + j][bx + i];
    });
    int covered = 0;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            CHECK(reported[y][x] == (covers(t, x, y) ? 1 : 0));
            covered += covers(t, x, y);
        }
    CHECK(covered > 1000);
}

TEST_CASE("16-lane 32-bit block coverage equals the 64-bit reference, up to the range bound") {
    // Random triangles from a few pixels to thousands of pixels across (vertices far outside the
    // 64×64 area too), each block of the area compared. The largest ones exceed the 32-bit bound
    // and must say so (exact32 false), so both sides of BlockEdgeLanes::max_span are exercised.
    std::uint32_t seed = 12345;
    const auto rnd = [&seed](float lo, float hi) {
        seed = seed * 1664525u + 1013904223u;
        return lo + (hi - lo) * float(seed >> 8) / float(1u << 24);
    };
    RasterState rs;
    int compared = 0, exact = 0, too_large = 0, partial_blocks = 0;
    for (int n = 0; n < 3000; ++n) {
        const float scale = n % 3 == 0 ? 8.0f : n % 3 == 1 ? 200.0f : 9000.0f;
        const float cx = rnd(0.0f, 64.0f), cy = rnd(0.0f, 64.0f);
        const WindowVertex v[3] = {wv(cx + rnd(-scale, scale), cy + rnd(-scale, scale)),
                                   wv(cx + rnd(-scale, scale), cy + rnd(-scale, scale)),
                                   wv(cx + rnd(-scale, scale), cy + rnd(-scale, scale))};
        TriangleSetup t;
        if (!setup_triangle(v, rs, everything, t)) continue;
        const BlockEdgeLanes lanes(t);
        if (!lanes.exact32) {
            ++too_large;
            continue;
        }
        ++exact;
        for (int by = 0; by < 64; by += 4)
            for (int bx = 0; bx < 64; bx += 4) {
                const std::uint16_t ref = block_coverage(t, bx, by);
                CHECK(lanes.coverage(t, bx, by) == ref);
                partial_blocks += ref != 0 && ref != full_block_mask;
                ++compared;
            }
    }
    CHECK(exact > 1500);
    CHECK(too_large > 100);
    CHECK(partial_blocks > 5000);
    CHECK(compared == exact * 256);
}

TEST_CASE("32-bit block coverage at the edge of its range") {
    // Edges with |dx| + |dy| just below max_span: the clamped sums reach ±(2S + 1) < 2³¹.
    RasterState rs;
    TriangleSetup t;
    // dx, dy are 256 × the snapped differences in 1/256 px: 65536 per pixel of extent.
    const float span = float(BlockEdgeLanes::max_span) / float(subpixel_one * subpixel_one) - 2.0f;  // ≈ 5459 px
    const WindowVertex v[3] = {wv(-span / 2, 1.3f), wv(span / 2, 0.2f), wv(3.7f, 60.1f)};
    REQUIRE(setup_triangle(v, rs, everything, t));
    const BlockEdgeLanes lanes(t);
    REQUIRE(lanes.exact32);
    int covered = 0;
    for (int by = 0; by < 64; by += 4)
        for (int bx = 0; bx < 64; bx += 4) {
            CHECK(lanes.coverage(t, bx, by) == block_coverage(t, bx, by));
            covered += std::popcount(unsigned(block_coverage(t, bx, by)));
        }
    CHECK(covered > 100);
    CHECK(covered < 64 * 64);
}
