// Adversarial geometry: the inputs that break rasterizers — huge and non-finite coordinates,
// w = 0 and w < 0, NaN attributes, degenerate triangles, window coordinates at the limit of the
// integer edge functions, one-pixel and 16384-wide viewports, one triangle of 10^8 pixels.
// Each must not crash, must not write outside the framebuffer region the draw may touch (the
// guard region of tests/guarded_draw.h stays untouched), and must cover the pixels GL covers
// (Mesa llvmpipe as the oracle; coverage read from the depth buffer, which a depth test with
// GL_ALWAYS writes wherever a fragment lands, so that NaN colours cannot hide coverage).
#include "guarded_draw.h"
#include "mirror_draw.h"
#include "raster/setup.h"

#include <doctest/doctest.h>

#include <cmath>
#include <limits>

using namespace rk;
using namespace rk::test;

namespace {

constexpr float inf = std::numeric_limits<float>::infinity();
constexpr float nan_value = std::numeric_limits<float>::quiet_NaN();

struct Outcome {
    long long covered_rk = 0, covered_gl = 0, mismatches = 0;
    int first_mismatch_x = -1, first_mismatch_y = -1;
    GuardedResult guarded;
};

// Draws the triangles (clip positions and colours) with `viewport` into a w × h target, with
// both rasterkit and GL, and the same draw once more into a target with an 8-pixel guard ring.
Outcome draw_both(int w, int h, const std::vector<glm::vec4>& positions, const std::vector<glm::vec4>& colors,
                  std::array<int, 4> viewport = {0, 0, -1, -1}) {
    GlDraw d;
    for (std::size_t i = 0; i < positions.size(); ++i) d.vertices.push_back(vertex(positions[i], colors[i]));
    for (int k = 0; k < 4; ++k) d.viewport[k] = viewport[std::size_t(k)];
    d.depth_test = true;
    d.depth_func = 0x0207;  // GL_ALWAYS
    const GlFrameSpec spec{w, h};
    const GlFrame g = gl().render(spec, {d});
    const GlFrame r = render_rk(spec, {d});
    Outcome o;
    for (std::size_t i = 0; i < g.depth.size(); ++i) {
        const bool gc = g.depth[i] != 1.0f, rc = r.depth[i] != 1.0f;
        o.covered_gl += gc;
        o.covered_rk += rc;
        if (gc != rc && o.mismatches++ == 0) {
            o.first_mismatch_x = int(i % std::size_t(w));
            o.first_mismatch_y = int(i / std::size_t(w));
        }
    }
    // The guarded copy: the framebuffer grows by 8 pixels on each side, the viewport moves with it.
    constexpr int guard = 8;
    RenderState s = state_from_gl(d, w, h);
    s.raster.viewport.x += guard;
    s.raster.viewport.y += guard;
    std::vector<GuardedVertex> vs;
    for (std::size_t i = 0; i < positions.size(); ++i) vs.push_back(GuardedVertex{positions[i], colors[i]});
    o.guarded = guarded_draw(w + 2 * guard, h + 2 * guard, guard, PixelRect{0, 0, w + 2 * guard, h + 2 * guard}, s, vs);
    return o;
}

std::vector<glm::vec4> white(std::size_t n) { return std::vector<glm::vec4>(n, glm::vec4(1.0f)); }

}  // namespace

TEST_CASE("vertices at ±1e6: clipped exactly as GL clips; at ±2^32, ±1e30, ±1e38: no crash, nothing outside") {
    // At 1e6 the clipper's parameter t = d0 / (d0 − d1) still resolves 1 part in 10^6 (float
    // carries 24 bits), so both implementations cover the whole viewport — provided the cut is
    // computed from the end nearer the plane (raster/clip.cpp, cut_edge): from the far end, t ≈ ½
    // rounds in [½, 1), where a float's ulp is twice that in [¼, ½), and the cut lands up to 2
    // pixels inside x = −w (rasterkit's clipper did so, leaving the leftmost column, 48 pixels,
    // empty).
    const float mid = 1e6f;
    const Outcome defined = draw_both(64, 48, {{-mid, -mid, 0, 1}, {mid, -mid, 0, 1}, {0, mid, 0, 1}}, white(3));
    CHECK(defined.guarded.guard_violations == 0);
    CHECK(defined.covered_gl == 64 * 48);
    CHECK(defined.covered_rk == 64 * 48);
    CHECK(defined.mismatches == 0);
    MESSAGE("at 1e6: " << defined.mismatches << " pixels differ from llvmpipe, the first at (" << defined.first_mismatch_x
                       << ", " << defined.first_mismatch_y << ")");
    // Beyond, t rounds to 0 or 1 in float and the cut points collapse — in llvmpipe as in
    // rasterkit (observed: each covers 1152 of the 3072 pixels, different ones). GL requires
    // positions up to 2^32 to be representable, not clipped to 1 pixel (§2.3.4.1 asks 1 part in
    // 10^5), so GL defines no pixels here: the checks are no crash and no write outside.
    for (const float big : {4294967296.0f, 1e30f, 1e38f}) {
        const Outcome o = draw_both(64, 48, {{-big, -big, 0, 1}, {big, -big, 0, 1}, {0, big, 0, 1}}, white(3));
        CHECK(o.guarded.guard_violations == 0);
        CHECK(o.guarded.written == o.covered_rk);
        MESSAGE("at " << big << ": rasterkit covers " << o.covered_rk << ", llvmpipe " << o.covered_gl);
    }
}

TEST_CASE("w = 0 exactly on one vertex, and on all three") {
    // (0.2, 0.6, 0, 0) is a point at infinity: the triangle is a strip from its base towards it.
    // (A vertex (0, 0, 0, 0) would make every triangle degenerate: its points project onto the
    // segment between the other two.)
    const Outcome one = draw_both(64, 64, {{-0.5f, -0.5f, 0, 1}, {0.5f, -0.5f, 0, 1}, {0.2f, 0.6f, 0, 0}}, white(3));
    CHECK(one.guarded.guard_violations == 0);
    CHECK(one.covered_gl > 0);
    CHECK(one.mismatches == 0);
    const Outcome all = draw_both(64, 64, {{0, 0, 0, 0}, {1, 0, 0, 0}, {0, 1, 0, 0}}, white(3));
    CHECK(all.guarded.guard_violations == 0);
    CHECK(all.covered_gl == 0);
    CHECK(all.covered_rk == 0);
}

TEST_CASE("w < 0 on all three vertices: behind the eye, nothing is drawn") {
    // −w ≤ x ≤ w has no solution for w < 0, whatever x is (§13.5).
    const Outcome o = draw_both(64, 64, {{-0.5f, -0.5f, 0, -1}, {0.5f, -0.5f, 0, -1}, {0, 0.5f, 0, -1}}, white(3));
    CHECK(o.guarded.guard_violations == 0);
    CHECK(o.covered_gl == 0);
    CHECK(o.covered_rk == 0);
    // The same triangle with every coordinate negated is the same point set in front (w = 1).
    const Outcome front = draw_both(64, 64, {{0.5f, 0.5f, 0, 1}, {-0.5f, 0.5f, 0, 1}, {0, -0.5f, 0, 1}}, white(3));
    CHECK(front.covered_gl > 0);
    CHECK(front.mismatches == 0);
}

TEST_CASE("NaN in one attribute: coverage as GL's, nothing outside") {
    // GL leaves the colour undefined; where the triangle lands is not.
    std::vector<glm::vec4> colors = white(3);
    colors[1] = glm::vec4(nan_value, 0.5f, inf, 1.0f);
    const Outcome o = draw_both(64, 64, {{-0.9f, -0.8f, 0, 1}, {0.8f, -0.9f, 0.5f, 1}, {0.1f, 0.9f, -0.5f, 1}}, colors);
    CHECK(o.guarded.guard_violations == 0);
    CHECK(o.covered_gl > 1000);
    CHECK(o.mismatches == 0);
}

TEST_CASE("NaN and ±Inf positions drop the triangle (as llvmpipe does)") {
    for (const float bad : {nan_value, inf, -inf}) {
        const Outcome o = draw_both(32, 32, {{bad, 0, 0, 1}, {1, -1, 0, 1}, {1, 1, 0, 1}}, white(3));
        CHECK(o.guarded.guard_violations == 0);
        CHECK(o.covered_rk == 0);
        CHECK(o.mismatches == 0);
    }
}

TEST_CASE("three identical vertices, and denormal coordinates: zero area, nothing drawn") {
    const Outcome same = draw_both(32, 32, {{0.1f, 0.1f, 0, 1}, {0.1f, 0.1f, 0, 1}, {0.1f, 0.1f, 0, 1}}, white(3));
    CHECK(same.covered_rk == 0);
    CHECK(same.covered_gl == 0);
    const float tiny = 1e-45f;
    const Outcome denormal = draw_both(32, 32, {{tiny, tiny, 0, 1}, {-tiny, tiny, 0, 1}, {0, -tiny, tiny, 1}}, white(3));
    CHECK(denormal.guarded.guard_violations == 0);
    CHECK(denormal.mismatches == 0);
}

TEST_CASE("a one-pixel viewport draws at most its one pixel") {
    const Outcome o = draw_both(16, 16, {{-3, -3, 0, 1}, {3, -3, 0, 1}, {0, 3, 0, 1}}, white(3), {5, 7, 1, 1});
    CHECK(o.guarded.guard_violations == 0);
    CHECK(o.covered_gl == 1);
    CHECK(o.covered_rk == 1);
    CHECK(o.mismatches == 0);
}

TEST_CASE("a 16384-wide viewport (GL_MAX_VIEWPORT_DIMS) far beyond a small framebuffer") {
    // Window x reaches ±8192 + offsets: 2^21 sub-pixel units, well inside the 64-bit edge functions.
    for (const int x0 : {-8192 + 32, -16000, 0}) {
        const Outcome o = draw_both(64, 64, {{-1, -1, 0, 1}, {1, -1, 0, 1}, {-0.99f, 1, 0, 1}}, white(3), {x0, 0, 16384, 64});
        CHECK(o.guarded.guard_violations == 0);
        CHECK(o.mismatches == 0);
    }
}

TEST_CASE("window coordinates at the exact limit of the edge functions: accepted below, rejected at it") {
    // setup_triangle accepts |x|, |y| < 2^20 px: the snapped coordinates (2^28 units of 1/256 px)
    // and the products of two differences (2^58) stay exact in int64. At 2^20 the triangle is
    // rejected rather than overflowing; no GL viewport reaches it (x ∈ [−32768, 32767] plus a
    // width ≤ 16384, GL 4.5 §13.6.1), so this is the guard band of the integer arithmetic itself.
    const float limit = float(1 << 20);
    const float below = std::nextafter(limit, 0.0f);  // 2^20 − 1/16, the largest float below
    RasterState state;
    const PixelRect region{0, 0, 64, 64};
    TriangleSetup t;
    const WindowVertex inside[3] = {{0, 0, 0.5f, 1}, {below, 0, 0.5f, 1}, {0, below, 0.5f, 1}};
    CHECK(setup_triangle(inside, state, region, t));
    const WindowVertex at_limit[3] = {{0, 0, 0.5f, 1}, {limit, 0, 0.5f, 1}, {0, 32, 0.5f, 1}};
    CHECK_FALSE(setup_triangle(at_limit, state, region, t));
    const WindowVertex negative[3] = {{-limit, 0, 0.5f, 1}, {10, 0, 0.5f, 1}, {0, 32, 0.5f, 1}};
    CHECK_FALSE(setup_triangle(negative, state, region, t));
    // Just below the limit the triangle covers the region the way a small copy of it does: the
    // lower-left 64×64 pixels are all inside (x + y < 2^20 − 1 for every centre).
    RenderState s;
    s.raster.viewport = Viewport{0, 0, 1 << 14, 1 << 14};
    // Clip coordinates that land at window x = below: x_w = (x_d + 1)·8192.
    const float xd = below / 8192.0f - 1.0f;
    const std::vector<GuardedVertex> vs{{{-1, -1, 0, 1}, glm::vec4(1)}, {{xd, -1, 0, 1}, glm::vec4(1)},
                                        {{-1, xd, 0, 1}, glm::vec4(1)}};
    const GuardedResult r = guarded_draw(80, 80, 8, PixelRect{0, 0, 80, 80}, s, vs);
    CHECK(r.guard_violations == 0);
    CHECK(r.written == 64 * 64);
}

TEST_CASE("one triangle covering 10^8 pixels: exactly the pixels the fill rule gives") {
    // A right triangle with legs of W = 14143 px at the origin (window coordinates): pixel centres
    // (x + ½, y + ½) with x + y + 1 < W are inside; those with x + y + 1 = W lie on the
    // hypotenuse, whose interior is towards −x, so it is not a left edge and owns none of them
    // (docs: the fill rule). Count: Σ_{s=0}^{W−2} (s + 1) = W(W − 1)/2 = 100,005,153.
    constexpr int W = 14143;
    Image2D<float> depth(W, W, 1.0f);
    RenderPass pass(Framebuffer{nullptr, &depth}, 0);
    RenderState s;
    s.depth = DepthState{true, CompareFunc::always, true};
    const std::vector<GuardedVertex> vs{{{-1, -1, 0, 1}, glm::vec4(1)}, {{1, -1, 0, 1}, glm::vec4(1)},
                                        {{-1, 1, 0, 1}, glm::vec4(1)}};
    pass.draw(std::span<const GuardedVertex>(vs), {}, GuardedVS{}, GuardedFS{}, s);
    pass.finish();
    long long covered = 0;
    for (float z : depth.texels) covered += z != 1.0f;
    CHECK(covered == 100005153LL);
}
