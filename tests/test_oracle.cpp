// Tests of the OpenGL oracle itself: every check compares what llvmpipe returns through the
// oracle with a closed form from the GL 4.5 spec, so a wrong state mapping, readback order or
// shader in tests/oracle shows up here before it misleads a rasterkit comparison.
#include <doctest/doctest.h>

#include "oracle/gl_oracle.h"

#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

using namespace rk::oracle;

namespace {

// GL enum values used below (the oracle's API takes raw GLenums; no GL header here on purpose).
constexpr unsigned GL_NEVER = 0x0200, GL_LESS = 0x0201, GL_LEQUAL = 0x0203, GL_GREATER = 0x0204,
                   GL_ALWAYS = 0x0207;
constexpr unsigned GL_ZERO = 0, GL_ONE = 1, GL_SRC_ALPHA = 0x0302, GL_ONE_MINUS_SRC_ALPHA = 0x0303,
                   GL_CONSTANT_COLOR = 0x8001;
constexpr unsigned GL_SRC1_COLOR = 0x88F9, GL_SRC1_ALPHA = 0x8589, GL_ONE_MINUS_SRC1_ALPHA = 0x88FB;
constexpr unsigned GL_FUNC_REVERSE_SUBTRACT = 0x800B, GL_MIN = 0x8007;
constexpr unsigned GL_FRONT = 0x0404, GL_BACK = 0x0405, GL_CW = 0x0900;
constexpr unsigned GL_NEAREST = 0x2600, GL_LINEAR = 0x2601, GL_NEAREST_MIPMAP_NEAREST = 0x2700,
                   GL_LINEAR_MIPMAP_LINEAR = 0x2703;
constexpr unsigned GL_CLAMP_TO_EDGE = 0x812F, GL_CLAMP_TO_BORDER = 0x812D, GL_MIRRORED_REPEAT = 0x8370;

// The oracle, or a failed test that says why GL is unavailable (never a silent skip).
GlOracle& oracle() {
    try {
        return GlOracle::instance();
    } catch (const std::exception& e) {
        FAIL("the GL oracle could not be created: " << std::string(e.what()));
        throw;  // unreachable: FAIL throws
    }
}

GlVertex vertex(glm::vec4 position, glm::vec4 color0 = {1, 1, 1, 1}, glm::vec4 color1 = {0, 0, 0, 0}) {
    GlVertex v;
    v.position = position;
    v.color0 = color0;
    v.color1 = color1;
    return v;
}

// Axis-aligned rectangle [x0,x1]x[y0,y1] in window coordinates of a width x height target
// (x_ndc = 2x/width - 1, GL 4.5 §13.6.1 inverted), at NDC depth z, two CCW triangles.
GlDraw rect(int width, int height, float x0, float y0, float x1, float y1, float z, glm::vec4 c0,
            glm::vec4 c1 = {0, 0, 0, 0}) {
    auto p = [&](float x, float y) {
        return vertex({2.0f * x / width - 1.0f, 2.0f * y / height - 1.0f, z, 1.0f}, c0, c1);
    };
    GlDraw d;
    d.vertices = {p(x0, y0), p(x1, y0), p(x1, y1), p(x0, y0), p(x1, y1), p(x0, y1)};
    return d;
}

GlDraw fullscreen(float z, glm::vec4 c0, glm::vec4 c1 = {0, 0, 0, 0}) { return rect(2, 2, 0, 0, 2, 2, z, c0, c1); }

int count_pixels(const GlFrame& f, const std::function<bool(int, int, glm::vec4)>& pred) {
    int n = 0;
    for (int y = 0; y < f.height; ++y)
        for (int x = 0; x < f.width; ++x) n += pred(x, y, f.color_at(x, y)) ? 1 : 0;
    return n;
}

std::string str(glm::vec4 v) {
    return "(" + std::to_string(v.r) + ", " + std::to_string(v.g) + ", " + std::to_string(v.b) + ", " +
           std::to_string(v.a) + ")";
}

void check_vec(glm::vec4 got, glm::vec4 want, float eps = 0.0f) {
    INFO("got " << str(got) << ", want " << str(want));
    for (int c = 0; c < 4; ++c) CHECK(std::abs(got[c] - want[c]) <= eps);
}

GlFrameSpec spec(int w, int h, glm::vec4 clear = {0, 0, 0, 0}) {
    GlFrameSpec s;
    s.width = w;
    s.height = h;
    s.clear_color = clear;
    return s;
}

float srgb_encode(float l) {  // GL 4.5 §17.3.9 (the sRGB OETF)
    return l <= 0.0031308f ? 12.92f * l : 1.055f * std::pow(l, 1.0f / 2.4f) - 0.055f;
}

}  // namespace

TEST_CASE("oracle: the context is llvmpipe, OpenGL through EGL surfaceless") {
    const std::string r = oracle().renderer();
    INFO("GL_RENDERER = " << r);
    CHECK(r.find("llvmpipe") != std::string::npos);
}

TEST_CASE("oracle: clear colour and depth fill the whole target, rows bottom first") {
    GlFrameSpec s = spec(7, 5, {0.125f, 0.25f, 0.5f, 0.75f});
    s.clear_depth = 0.375f;
    const GlFrame f = oracle().render(s, {});
    REQUIRE(f.width == 7);
    REQUIRE(f.height == 5);
    REQUIRE(f.color.size() == 35);
    REQUIRE(f.depth.size() == 35);
    CHECK(count_pixels(f, [](int, int, glm::vec4 c) { return c == glm::vec4(0.125f, 0.25f, 0.5f, 0.75f); }) == 35);
    for (float d : f.depth) CHECK(d == 0.375f);

    // A rectangle over the bottom row only lands in row 0 of the returned image.
    const GlFrame g = oracle().render(spec(7, 5), {rect(7, 5, 0, 0, 7, 1, 0, {1, 0, 0, 1})});
    CHECK(count_pixels(g, [](int, int y, glm::vec4 c) { return (y == 0) == (c.r == 1.0f); }) == 35);
}

TEST_CASE("oracle: a rectangle with edges on integer window coordinates covers exactly its pixels") {
    // Pixel centres are at half-integers (GL 4.5 §14.6.1), so no centre lies on an edge and the
    // fill rule does not matter: exactly [4,12) x [2,10) is covered.
    const glm::vec4 c{1.0f, 0.5f, 0.25f, 1.0f};
    const GlFrame f = oracle().render(spec(16, 16), {rect(16, 16, 4, 2, 12, 10, 0, c)});
    CHECK(count_pixels(f, [&](int, int, glm::vec4 p) { return p == c; }) == 64);
    CHECK(count_pixels(f, [&](int x, int y, glm::vec4 p) {
              const bool inside = x >= 4 && x < 12 && y >= 2 && y < 10;
              return inside ? p == c : p == glm::vec4(0.0f);
          }) == 256);
}

TEST_CASE("oracle: llvmpipe's fill rule includes left and bottom edges through pixel centres") {
    // Edges on pixel centres (x = 4.5, 8.5; y = 2.5, 6.5): GL leaves the tie to the
    // implementation (GL 4.5 §14.6.1); llvmpipe's top-left rule, with GL's lower-left origin,
    // keeps the left and bottom edges. rasterkit copies this (docs/conventions.md).
    const GlFrame f = oracle().render(spec(16, 16), {rect(16, 16, 4.5f, 2.5f, 8.5f, 6.5f, 0, {1, 1, 1, 1})});
    CHECK(count_pixels(f, [](int x, int y, glm::vec4 p) {
              const bool inside = x >= 4 && x < 8 && y >= 2 && y < 6;
              return inside == (p.r == 1.0f);
          }) == 256);
}

TEST_CASE("oracle: triangles sharing a diagonal through pixel centres hit every pixel once") {
    // Additive blending counts the hits: 0.25 = once, 0.5 = twice, 0 = missed.
    GlDraw d = fullscreen(0, {0.25f, 0.25f, 0.25f, 0.25f});
    d.blend = true;
    d.src_rgb = d.dst_rgb = d.src_alpha = d.dst_alpha = GL_ONE;
    const GlFrame f = oracle().render(spec(16, 16), {d});
    CHECK(count_pixels(f, [](int, int, glm::vec4 p) { return p.r == 0.25f; }) == 256);
}

TEST_CASE("oracle: depth is the window depth n + (f - n)(z_ndc + 1)/2") {
    GlDraw d = fullscreen(0.3f, {1, 1, 1, 1});
    d.depth_test = true;
    d.depth_func = GL_ALWAYS;  // depth is written only with the test enabled (GL 4.5 §17.3.5)
    GlFrame f = oracle().render(spec(8, 8), {d});
    for (float z : f.depth) CHECK(z == doctest::Approx(0.65f).epsilon(1e-6));

    d.depth_range[0] = 0.25f;
    d.depth_range[1] = 0.75f;
    f = oracle().render(spec(8, 8), {d});
    for (float z : f.depth) CHECK(z == doctest::Approx(0.25f + 0.5f * 0.65f).epsilon(1e-6));

    // Without the depth test the depth buffer keeps its clear value.
    GlDraw no_test = fullscreen(0.3f, {1, 1, 1, 1});
    f = oracle().render(spec(8, 8), {no_test});
    for (float z : f.depth) CHECK(z == 1.0f);
}

TEST_CASE("oracle: depth test LESS keeps the nearer of two overlapping rectangles in either order") {
    GlDraw far = rect(16, 16, 0, 0, 16, 16, 0.5f, {1, 0, 0, 1});
    GlDraw near = rect(16, 16, 0, 0, 8, 16, -0.2f, {0, 1, 0, 1});
    for (GlDraw* d : {&far, &near}) {
        d->depth_test = true;
        d->depth_func = GL_LESS;
    }
    for (bool near_first : {false, true}) {
        CAPTURE(near_first);
        const GlFrame f = oracle().render(spec(16, 16), near_first ? std::vector{near, far} : std::vector{far, near});
        CHECK(count_pixels(f, [](int x, int, glm::vec4 p) {
                  return x < 8 ? p == glm::vec4(0, 1, 0, 1) : p == glm::vec4(1, 0, 0, 1);
              }) == 256);
        CHECK(f.depth_at(3, 3) == doctest::Approx(0.4f).epsilon(1e-6));
        CHECK(f.depth_at(12, 3) == doctest::Approx(0.75f).epsilon(1e-6));
    }
    // depth_write = false: the test still passes, but the buffer keeps its clear value.
    far.depth_write = false;
    const GlFrame f = oracle().render(spec(16, 16), {far});
    CHECK(f.depth_at(12, 3) == 1.0f);
    CHECK(f.color_at(12, 3) == glm::vec4(1, 0, 0, 1));
}

TEST_CASE("oracle: blending closed forms (GL 4.5 §17.3.6)") {
    const glm::vec4 a{0.25f, 0.5f, 0.125f, 0.25f}, b{0.5f, 0.25f, 0.5f, 0.5f};
    SUBCASE("ONE, ONE adds") {
        GlDraw d1 = fullscreen(0, a), d2 = fullscreen(0, b);
        d2.blend = true;
        d2.src_rgb = d2.dst_rgb = d2.src_alpha = d2.dst_alpha = GL_ONE;
        const GlFrame f = oracle().render(spec(4, 4), {d1, d2});
        check_vec(f.color_at(1, 2), a + b);
    }
    SUBCASE("SRC_ALPHA, ONE_MINUS_SRC_ALPHA over the clear colour") {
        GlDraw d = fullscreen(0, b);
        d.blend = true;
        d.src_rgb = d.src_alpha = GL_SRC_ALPHA;
        d.dst_rgb = d.dst_alpha = GL_ONE_MINUS_SRC_ALPHA;
        const GlFrame f = oracle().render(spec(4, 4, a), {d});
        check_vec(f.color_at(0, 0), b * b.a + a * (1.0f - b.a));
    }
    SUBCASE("CONSTANT_COLOR with reverse subtract and MIN alpha") {
        GlDraw d = fullscreen(0, b);
        d.blend = true;
        d.equation_rgb = GL_FUNC_REVERSE_SUBTRACT;  // dst*d - src*s
        d.equation_alpha = GL_MIN;                  // min(src, dst), factors ignored
        d.src_rgb = GL_CONSTANT_COLOR;
        d.dst_rgb = GL_ONE;
        d.blend_color[0] = 0.5f, d.blend_color[1] = 0.25f, d.blend_color[2] = 1.0f, d.blend_color[3] = 0.0f;
        const GlFrame f = oracle().render(spec(4, 4, a), {d});
        check_vec(f.color_at(3, 3), {a.r - b.r * 0.5f, a.g - b.g * 0.25f, a.b - b.b * 1.0f, std::min(a.a, b.a)});
    }
}

TEST_CASE("oracle: dual-source blending uses color1 as Source Color 1 (GL 4.5 §17.3.6.2)") {
    // piglit's arb_blend_func_extended values.
    const glm::vec4 dst{0.75f, 0.25f, 0.25f, 0.5f}, src0{1.0f, 0.25f, 0.75f, 0.25f}, src1{0.5f, 0.5f, 0.5f, 0.5f};
    GlDraw d = fullscreen(0, src0, src1);
    d.blend = true;
    d.dual_source = true;
    d.src_rgb = GL_SRC1_COLOR;
    d.dst_rgb = GL_ONE_MINUS_SRC1_ALPHA;
    d.src_alpha = GL_SRC1_ALPHA;
    d.dst_alpha = GL_ONE_MINUS_SRC1_ALPHA;
    const GlFrame f = oracle().render(spec(4, 4, dst), {d});
    // rgb = src0*src1 + dst*(1 - src1.a), a = src0.a*src1.a + dst.a*(1 - src1.a)
    const glm::vec4 want{0.875f, 0.25f, 0.5f, 0.375f};
    check_vec(f.color_at(2, 1), want);
    CHECK(count_pixels(f, [&](int, int, glm::vec4 p) { return p == want; }) == 16);

    // A SRC1 factor without dual_source would blend with an undefined colour: refused.
    d.dual_source = false;
    CHECK_THROWS_AS(oracle().render(spec(4, 4, dst), {d}), std::invalid_argument);
}

TEST_CASE("oracle: colour mask, scissor, viewport") {
    SUBCASE("colour mask keeps masked channels of the clear colour") {
        GlDraw d = fullscreen(0, {1, 1, 1, 1});
        d.color_mask[0] = false;
        d.color_mask[3] = false;
        const GlFrame f = oracle().render(spec(4, 4, {0.5f, 0.5f, 0.5f, 0.5f}), {d});
        check_vec(f.color_at(0, 0), {0.5f, 1, 1, 0.5f});
    }
    SUBCASE("scissor box (2, 3, 4, 5) limits a full-screen draw to 20 pixels") {
        GlDraw d = fullscreen(0, {1, 1, 1, 1});
        d.scissor = true;
        d.scissor_box[0] = 2, d.scissor_box[1] = 3, d.scissor_box[2] = 4, d.scissor_box[3] = 5;
        const GlFrame f = oracle().render(spec(16, 16), {d});
        CHECK(count_pixels(f, [](int x, int y, glm::vec4 p) {
                  return (x >= 2 && x < 6 && y >= 3 && y < 8) == (p.r == 1.0f);
              }) == 256);
    }
    SUBCASE("viewport (4, 4, 8, 8) maps NDC [-1,1] onto 64 pixels") {
        GlDraw d = fullscreen(0, {1, 1, 1, 1});
        d.viewport[0] = 4, d.viewport[1] = 4, d.viewport[2] = 8, d.viewport[3] = 8;
        const GlFrame f = oracle().render(spec(16, 16), {d});
        CHECK(count_pixels(f, [](int x, int y, glm::vec4 p) {
                  return (x >= 4 && x < 12 && y >= 4 && y < 12) == (p.r == 1.0f);
              }) == 256);
    }
}

TEST_CASE("oracle: face culling and winding") {
    auto drawn = [](bool cull, unsigned cull_face, unsigned front_face) {
        GlDraw d = fullscreen(0, {1, 1, 1, 1});  // counter-clockwise triangles
        d.cull = cull;
        d.cull_face = cull_face;
        d.front_face = front_face;
        const GlFrame f = oracle().render(spec(8, 8), {d});
        return count_pixels(f, [](int, int, glm::vec4 p) { return p.r == 1.0f; });
    };
    CHECK(drawn(false, GL_BACK, 0x0901) == 64);
    CHECK(drawn(true, GL_BACK, 0x0901) == 64);  // CCW is front by default
    CHECK(drawn(true, GL_FRONT, 0x0901) == 0);
    CHECK(drawn(true, GL_BACK, GL_CW) == 0);  // now CCW is the back face
}

TEST_CASE("oracle: every draw starts from GlDraw's defaults") {
    GlDraw odd = fullscreen(-0.5f, {0.5f, 0.5f, 0.5f, 0.5f});
    odd.depth_test = true;
    odd.blend = true;
    odd.src_rgb = odd.dst_rgb = odd.src_alpha = odd.dst_alpha = GL_ONE;
    odd.color_mask[1] = false;
    odd.scissor = true;
    odd.cull = true;
    odd.cull_face = GL_FRONT;  // culls odd itself; its state must still not leak
    odd.viewport[2] = odd.viewport[3] = 2;
    const GlDraw plain = fullscreen(0.5f, {0.25f, 0.75f, 1.0f, 1.0f});
    const GlFrame f = oracle().render(spec(8, 8, {0.125f, 0.125f, 0.125f, 0.125f}), {odd, plain});
    CHECK(count_pixels(f, [](int, int, glm::vec4 p) { return p == glm::vec4(0.25f, 0.75f, 1.0f, 1.0f); }) == 64);
    // ... and the next render() starts clean as well.
    const GlFrame g = oracle().render(spec(8, 8), {plain});
    CHECK(count_pixels(g, [](int, int, glm::vec4 p) { return p == glm::vec4(0.25f, 0.75f, 1.0f, 1.0f); }) == 64);
}

TEST_CASE("oracle: clip distances clip where gl_ClipDistance[i] < 0 (GL 4.5 §13.5)") {
    // clip_distance[0] = x_ndc and [1] = y_ndc at the vertices; interpolated, they are the pixel's
    // NDC x and y, so distance 0 keeps x >= 0 and both keep the upper-right quadrant; [2..6] = 1
    // keep everything and [7] = 0.5 - x_ndc cuts at window x = 12.
    GlDraw d = fullscreen(0, {1, 1, 1, 1});
    for (GlVertex& v : d.vertices) {
        v.clip_distance[0] = v.position.x;
        v.clip_distance[1] = v.position.y;
        for (int i = 2; i < 7; ++i) v.clip_distance[i] = 1.0f;
        v.clip_distance[7] = 0.5f - v.position.x;  // the second vec4 attribute: keeps x_ndc <= 0.5
    }
    auto hits = [&](int n) {
        d.clip_distances = n;
        const GlFrame f = oracle().render(spec(16, 16), {d});
        return count_pixels(f, [&](int x, int y, glm::vec4 p) {
            const bool inside = (n < 1 || x >= 8) && (n < 2 || y >= 8) && (n < 8 || x < 12);
            return inside && p.r == 1.0f;
        });
    };
    CHECK(hits(0) == 256);  // written in the vertex data but not enabled: ignored
    CHECK(hits(1) == 128);
    CHECK(hits(2) == 64);
    CHECK(hits(7) == 64);
    CHECK(hits(8) == 32);
}

TEST_CASE("oracle: depth clamp keeps a rectangle beyond the far plane (GL 4.5 §13.7)") {
    GlDraw d = fullscreen(1.5f, {1, 1, 1, 1});
    d.depth_test = true;
    d.depth_func = GL_ALWAYS;
    GlFrameSpec s = spec(8, 8);
    s.clear_depth = 0.5f;
    GlFrame f = oracle().render(s, {d});
    CHECK(count_pixels(f, [](int, int, glm::vec4 p) { return p.r == 1.0f; }) == 0);  // clipped
    d.depth_clamp = true;
    f = oracle().render(s, {d});
    CHECK(count_pixels(f, [](int, int, glm::vec4 p) { return p.r == 1.0f; }) == 64);
    for (float z : f.depth) CHECK(z == 1.0f);
}

TEST_CASE("oracle: polygon offset on a float depth buffer, with and without clamp") {
    // GL 4.5 §14.6.5: offset = factor*m + r*units, r = 2^(e - 23) for a float depth buffer whose
    // largest |z| in the primitive has exponent e; z_w = 0.5 gives e = -1, r = 2^-24.
    GlDraw d = fullscreen(0, {1, 1, 1, 1});
    d.depth_test = true;
    d.depth_func = GL_ALWAYS;
    d.polygon_offset = true;
    d.offset_units = 1.0f;
    GlFrame f = oracle().render(spec(8, 8), {d});
    CHECK(f.depth_at(4, 4) == 0.5f + std::ldexp(1.0f, -24));
    d.offset_units = 100000.0f;
    f = oracle().render(spec(8, 8), {d});
    CHECK(f.depth_at(4, 4) == doctest::Approx(0.5 + 100000.0 * std::ldexp(1.0, -24)).epsilon(1e-6));
    d.offset_clamp = 0.001f;  // ARB_polygon_offset_clamp: min(offset, clamp) for clamp > 0
    f = oracle().render(spec(8, 8), {d});
    CHECK(f.depth_at(4, 4) == doctest::Approx(0.501f).epsilon(1e-6));
}

TEST_CASE("oracle: smooth, noperspective and flat interpolation") {
    // A triangle whose vertices have different w; screen-space barycentrics (a, b, c) at a pixel
    // centre give noperspective = sum a_i c_i and smooth = sum (a_i/w_i) c_i / sum a_i/w_i
    // (GL 4.5 §14.6.1, eq. 14.9 / 14.10).
    const glm::vec4 p[3] = {{-0.9f, -0.9f, 0, 1}, {1.8f, -0.9f, 0, 2}, {-0.45f, 0.45f, 0, 0.5f}};
    const glm::vec4 c[3] = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}};
    GlDraw d;
    for (int i = 0; i < 3; ++i) d.vertices.push_back(vertex(p[i], c[i]));
    const int size = 32;
    auto window = [&](int i) { return glm::vec2(p[i].x / p[i].w + 1.0f, p[i].y / p[i].w + 1.0f) * (size / 2.0f); };
    const glm::vec2 w0 = window(0), w1 = window(1), w2 = window(2);
    auto area = [](glm::vec2 a, glm::vec2 b, glm::vec2 q) { return (b.x - a.x) * (q.y - a.y) - (b.y - a.y) * (q.x - a.x); };
    const float total = area(w0, w1, w2);

    auto check_interpolation = [&](Interpolation mode) {
        d.interpolation = mode;
        const GlFrame f = oracle().render(spec(size, size), {d});
        int checked = 0;
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x) {
                const glm::vec2 q{x + 0.5f, y + 0.5f};
                const float b0 = area(w1, w2, q) / total, b1 = area(w2, w0, q) / total, b2 = area(w0, w1, q) / total;
                if (b0 < 0.01f || b1 < 0.01f || b2 < 0.01f) continue;  // clear of the edges
                glm::vec4 want;
                if (mode == Interpolation::noperspective) want = b0 * c[0] + b1 * c[1] + b2 * c[2];
                else {
                    const float s0 = b0 / p[0].w, s1 = b1 / p[1].w, s2 = b2 / p[2].w;
                    want = (s0 * c[0] + s1 * c[1] + s2 * c[2]) / (s0 + s1 + s2);
                }
                CAPTURE(x);
                CAPTURE(y);
                check_vec(f.color_at(x, y), want, 2e-5f);
                ++checked;
            }
        CHECK(checked > 100);
    };
    SUBCASE("smooth") { check_interpolation(Interpolation::smooth); }
    SUBCASE("noperspective") { check_interpolation(Interpolation::noperspective); }
    SUBCASE("flat takes the provoking vertex: last by default, first on request") {
        d.interpolation = Interpolation::flat;
        GlFrame f = oracle().render(spec(size, size), {d});
        CHECK(count_pixels(f, [&](int, int, glm::vec4 v) { return v == c[2]; }) > 100);
        CHECK(count_pixels(f, [&](int, int, glm::vec4 v) { return v != c[2] && v != glm::vec4(0.0f); }) == 0);
        d.provoking_first = true;
        f = oracle().render(spec(size, size), {d});
        CHECK(count_pixels(f, [&](int, int, glm::vec4 v) { return v == c[0]; }) > 100);
        CHECK(count_pixels(f, [&](int, int, glm::vec4 v) { return v != c[0] && v != glm::vec4(0.0f); }) == 0);
    }
}

TEST_CASE("oracle: a custom fragment shader sees gl_FragCoord, v_color0 and may discard or write depth") {
    GlDraw d = fullscreen(0, {0.25f, 0.5f, 0.75f, 1.0f});
    d.depth_test = true;
    d.depth_func = GL_ALWAYS;
    d.interpolation = Interpolation::flat;
    d.fragment_source = R"(#version 450 core
layout(location = 0) out vec4 c;
void main() {
    if (gl_FragCoord.x < 4.0) discard;
    c = vec4(gl_FragCoord.xy / 16.0, v_color0.b, 1.0);
    gl_FragDepth = 0.25;
}
)";
    const GlFrame f = oracle().render(spec(16, 16), {d});
    check_vec(f.color_at(2, 7), {0, 0, 0, 0});
    CHECK(f.depth_at(2, 7) == 1.0f);
    check_vec(f.color_at(5, 3), {5.5f / 16.0f, 3.5f / 16.0f, 0.75f, 1.0f});
    CHECK(f.depth_at(5, 3) == 0.25f);
    CHECK(count_pixels(f, [](int x, int, glm::vec4 p) { return (x >= 4) == (p.a == 1.0f); }) == 256);

    // Errors carry the compiler's log; line numbers are the caller's.
    d.fragment_source = "#version 450 core\nout vec4 c;\nvoid main() { c = undeclared_thing; }\n";
    CHECK_THROWS_WITH_AS(oracle().render(spec(4, 4), {d}), doctest::Contains("undeclared_thing"), std::runtime_error);
    d.fragment_source = "void main() {}";
    CHECK_THROWS_AS(oracle().render(spec(4, 4), {d}), std::invalid_argument);
}

TEST_CASE("oracle: RGBA8 and SRGB8_ALPHA8 targets read back as stored byte / 255") {
    const glm::vec4 c{0.33f, 0.71f, 0.123f, 1.5f};  // x255 = 84.15, 181.05, 31.365, clamped
    const glm::vec4 want{84.0f / 255.0f, 181.0f / 255.0f, 31.0f / 255.0f, 1.0f};
    GlFrameSpec s = spec(4, 4, c);
    s.unorm8 = true;
    GlFrame f = oracle().render(s, {});
    check_vec(f.color_at(0, 0), want);  // exact: the clear colour is quantised
    f = oracle().render(s, {rect(4, 4, 0, 0, 2, 4, 0, c)});
    check_vec(f.color_at(1, 1), want);  // and so is a drawn one
    // Blending on a unorm target works on the stored values: 84/255 + 84/255 -> 168/255.
    GlDraw add = fullscreen(0, c);
    add.blend = true;
    add.src_rgb = add.dst_rgb = add.src_alpha = add.dst_alpha = GL_ONE;
    f = oracle().render(s, {add});
    CHECK(f.color_at(3, 3).r == 168.0f / 255.0f);

    // sRGB: linear values are encoded on write (GL 4.5 §17.3.9); the readback is the encoding.
    GlFrameSpec t = spec(4, 4, {0.25f, 0.5f, 0.0f, 0.25f});
    t.srgb8 = true;
    f = oracle().render(t, {});
    check_vec(f.color_at(0, 0), {137.0f / 255.0f, 188.0f / 255.0f, 0.0f, 64.0f / 255.0f});  // alpha stays linear
    f = oracle().render(t, {fullscreen(0, {0.25f, 0.5f, 1.0f, 0.7f})});
    // llvmpipe's shader-side encoder is not correctly rounded (0.5 -> 187, exact 187.52), so
    // within one step of the exact encoding.
    check_vec(f.color_at(0, 0), {srgb_encode(0.25f), srgb_encode(0.5f), 1.0f, 0.7f}, 1.0f / 255.0f);
}

TEST_CASE("oracle: invalid input is refused before anything is drawn") {
    GlDraw d = fullscreen(0, {1, 1, 1, 1});
    d.vertices.pop_back();
    CHECK_THROWS_AS(oracle().render(spec(4, 4), {d}), std::invalid_argument);
    GlFrameSpec s = spec(4, 4);
    s.unorm8 = s.srgb8 = true;
    CHECK_THROWS_AS(oracle().render(s, {}), std::invalid_argument);
    CHECK_THROWS_AS(oracle().render(spec(0, 4), {}), std::invalid_argument);
}

TEST_CASE("oracle: usable from another thread (the context is released after each call)") {
    const GlDraw d = fullscreen(0, {0.5f, 0.25f, 1.0f, 1.0f});
    const GlFrame here = oracle().render(spec(4, 4), {d});
    GlFrame there;
    std::string error;
    std::thread worker([&] {
        try {
            there = GlOracle::instance().render(spec(4, 4), {d});
        } catch (const std::exception& e) {
            error = e.what();
        }
    });
    worker.join();
    REQUIRE_MESSAGE(error.empty(), error);
    CHECK(there.color == here.color);
    CHECK(oracle().render(spec(4, 4), {d}).color == here.color);  // and back on this thread
}

// ---------------------------------------------------------------- sample()

namespace {

// 4x4 RGBA texel (i, j) = (i/4, j/4, (i + 4j)/16, 1): all distinct and exact in float.
GlTexture grid_texture() {
    GlTexture t;
    t.width = t.height = 4;
    t.levels.resize(1);
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) t.levels[0].push_back({i / 4.0f, j / 4.0f, (i + 4 * j) / 16.0f, 1.0f});
    return t;
}

glm::vec4 grid_texel(int i, int j) { return {i / 4.0f, j / 4.0f, (i + 4 * j) / 16.0f, 1.0f}; }

GlSample at(glm::vec2 uv, float lod = 0.0f) {
    GlSample s;
    s.uv = uv;
    s.lod = lod;
    return s;
}

// Three levels of constant colour: red 4x4, green 2x2, blue 1x1.
GlTexture mip_texture(unsigned min_filter) {
    GlTexture t;
    t.width = t.height = 4;
    t.levels = {std::vector<glm::vec4>(16, {1, 0, 0, 1}), std::vector<glm::vec4>(4, {0, 1, 0, 1}),
                std::vector<glm::vec4>(1, {0, 0, 1, 1})};
    t.min_filter = min_filter;
    return t;
}

GlTexture depth_2x2(bool compare, unsigned filter) {
    GlTexture t;
    t.format = TexelFormat::depth32f;
    t.width = t.height = 2;
    t.levels = {{{0.2f, 0, 0, 0}, {0.4f, 0, 0, 0}, {0.6f, 0, 0, 0}, {0.8f, 0, 0, 0}}};
    t.compare = compare;
    t.min_filter = t.mag_filter = filter;
    t.wrap_s = t.wrap_t = GL_CLAMP_TO_EDGE;
    return t;
}

GlSample shadow_at(glm::vec2 uv, float ref) {
    GlSample s;
    s.kind = GlSample::Kind::shadow;
    s.uv = uv;
    s.ref = ref;
    return s;
}

}  // namespace

TEST_CASE("oracle sample: nearest at texel centres returns the texel exactly") {
    std::vector<GlSample> samples;
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) samples.push_back(at({(i + 0.5f) / 4.0f, (j + 0.5f) / 4.0f}));
    const auto r = oracle().sample(grid_texture(), samples);
    REQUIRE(r.size() == 16);
    for (int k = 0; k < 16; ++k) {
        CAPTURE(k);
        check_vec(r[k], grid_texel(k % 4, k / 4));
    }
}

TEST_CASE("oracle sample: linear halfway between two texel centres averages them") {
    GlTexture t = grid_texture();
    t.min_filter = t.mag_filter = GL_LINEAR;
    const auto r = oracle().sample(t, {at({2.0f / 4.0f, 1.5f / 4.0f}), at({1.5f / 4.0f, 1.0f / 4.0f}),
                                       at({0.5f / 4.0f, 2.5f / 4.0f})});
    check_vec(r[0], (grid_texel(1, 1) + grid_texel(2, 1)) * 0.5f, 1e-6f);
    check_vec(r[1], (grid_texel(1, 0) + grid_texel(1, 1)) * 0.5f, 1e-6f);
    check_vec(r[2], grid_texel(0, 2), 1e-6f);  // at a centre, linear is the texel
}

TEST_CASE("oracle sample: wrap modes and border colour (GL 4.5 §8.14.2)") {
    GlTexture t = grid_texture();
    SUBCASE("repeat") {
        const auto r = oracle().sample(t, {at({1.125f, 0.125f}), at({-0.875f, 2.375f})});
        check_vec(r[0], grid_texel(0, 0));
        check_vec(r[1], grid_texel(0, 1));
    }
    SUBCASE("mirrored repeat") {
        t.wrap_s = t.wrap_t = GL_MIRRORED_REPEAT;
        const auto r = oracle().sample(t, {at({1.125f, 0.125f})});
        check_vec(r[0], grid_texel(3, 0));
    }
    SUBCASE("clamp to edge and to border") {
        t.wrap_s = GL_CLAMP_TO_BORDER;
        t.wrap_t = GL_CLAMP_TO_EDGE;
        t.border_color = {0.5f, 0.25f, 0.125f, 0.75f};
        const auto r = oracle().sample(t, {at({-0.5f, 0.375f}), at({0.625f, 7.0f})});
        check_vec(r[0], t.border_color);
        check_vec(r[1], grid_texel(2, 3));
    }
}

TEST_CASE("oracle sample: mip levels through textureLod, textureGrad, textureProj") {
    SUBCASE("NEAREST_MIPMAP_NEAREST picks the level of the lod") {
        const auto r = oracle().sample(mip_texture(GL_NEAREST_MIPMAP_NEAREST),
                                       {at({0.3f, 0.6f}, 0.0f), at({0.3f, 0.6f}, 1.0f), at({0.3f, 0.6f}, 2.0f),
                                        at({0.3f, 0.6f}, 7.0f)});
        check_vec(r[0], {1, 0, 0, 1});
        check_vec(r[1], {0, 1, 0, 1});
        check_vec(r[2], {0, 0, 1, 1});
        check_vec(r[3], {0, 0, 1, 1});  // clamped to the last given level (MAX_LEVEL = 2)
    }
    SUBCASE("LINEAR_MIPMAP_LINEAR blends the two nearest levels") {
        const auto r = oracle().sample(mip_texture(GL_LINEAR_MIPMAP_LINEAR),
                                       {at({0.3f, 0.6f}, 0.5f), at({0.3f, 0.6f}, 1.25f)});
        // (1 - frac(lambda)) * level_floor + frac(lambda) * level_floor+1 (GL 4.5 §8.14.3.1)
        check_vec(r[0], {0.5f, 0.5f, 0, 1}, 1e-6f);
        check_vec(r[1], {0, 0.75f, 0.25f, 1}, 1e-6f);
    }
    SUBCASE("textureGrad: |dP/dx| of 2 texels is lod 1") {
        GlSample g;
        g.kind = GlSample::Kind::texture_grad;
        g.uv = {0.3f, 0.6f};
        g.dPdx = {0.5f, 0};  // 0.5 * 4 texels = 2 texels per pixel -> lambda = log2(2) = 1
        g.dPdy = {0, 0.5f};
        GlSample tiny = g;
        tiny.dPdx = {0.01f, 0};
        tiny.dPdy = {0, 0.01f};
        const auto r = oracle().sample(mip_texture(GL_NEAREST_MIPMAP_NEAREST), {g, tiny});
        check_vec(r[0], {0, 1, 0, 1});
        check_vec(r[1], {1, 0, 0, 1});  // magnified: level 0
    }
    SUBCASE("textureProj divides by q") {
        GlSample p;
        p.kind = GlSample::Kind::texture_proj;
        p.uv = {(2 + 0.5f) / 4.0f, (1 + 0.5f) / 4.0f};
        p.q = 2.0f;
        const auto r = oracle().sample(grid_texture(), {p});
        check_vec(r[0], grid_texel(2, 1));
    }
}

TEST_CASE("oracle sample: r32f and depth32f without compare return (r, 0, 0, 1)") {
    GlTexture r32;
    r32.format = TexelFormat::r32f;
    r32.width = 2;
    r32.height = 1;
    r32.levels = {{{0.25f, 9, 9, 9}, {-3.5f, 9, 9, 9}}};
    auto r = oracle().sample(r32, {at({0.25f, 0.5f}), at({0.75f, 0.5f})});
    check_vec(r[0], {0.25f, 0, 0, 1});
    check_vec(r[1], {-3.5f, 0, 0, 1});  // R32F is not clamped
    r = oracle().sample(depth_2x2(false, GL_NEAREST), {at({0.75f, 0.75f})});
    check_vec(r[0], {0.8f, 0, 0, 1});
}

TEST_CASE("oracle sample: shadow compare LEQUAL, nearest and 2x2 linear (PCF)") {
    // Texels 0.2 0.4 (bottom row), 0.6 0.8 (top row); LEQUAL passes where ref <= D_t (GL 4.5 §8.23.1).
    auto r = oracle().sample(depth_2x2(true, GL_NEAREST),
                             {shadow_at({0.25f, 0.25f}, 0.5f), shadow_at({0.75f, 0.25f}, 0.5f),
                              shadow_at({0.25f, 0.75f}, 0.5f), shadow_at({0.75f, 0.75f}, 0.5f),
                              shadow_at({0.25f, 0.25f}, 0.2f)});
    CHECK(r[0].r == 0.0f);
    CHECK(r[1].r == 0.0f);
    CHECK(r[2].r == 1.0f);
    CHECK(r[3].r == 1.0f);
    CHECK(r[4].r == 1.0f);  // equal passes LEQUAL

    // Linear at the centre weighs the four compares equally: (0 + 0 + 1 + 1) / 4.
    r = oracle().sample(depth_2x2(true, GL_LINEAR), {shadow_at({0.5f, 0.5f}, 0.5f), shadow_at({0.5f, 0.5f}, 0.1f)});
    CHECK(r[0].r == doctest::Approx(0.5f).epsilon(1e-6));
    CHECK(r[1].r == doctest::Approx(1.0f).epsilon(1e-6));

    GlTexture greater = depth_2x2(true, GL_NEAREST);
    greater.compare_func = GL_GREATER;
    r = oracle().sample(greater, {shadow_at({0.25f, 0.25f}, 0.5f), shadow_at({0.75f, 0.75f}, 0.5f)});
    CHECK(r[0].r == 1.0f);
    CHECK(r[1].r == 0.0f);
    GlTexture never = depth_2x2(true, GL_NEAREST);
    never.compare_func = GL_NEVER;
    r = oracle().sample(never, {shadow_at({0.25f, 0.25f}, 0.5f)});
    CHECK(r[0].r == 0.0f);
}

TEST_CASE("oracle sample: many lookups come back in order") {
    GlTexture t;
    t.width = t.height = 16;
    t.levels.resize(1);
    for (int k = 0; k < 256; ++k) t.levels[0].push_back({static_cast<float>(k), 0, 0, 1});
    std::vector<GlSample> samples;
    for (int n = 0; n < 1000; ++n) {
        const int k = (n * 37) % 256;
        samples.push_back(at({(k % 16 + 0.5f) / 16.0f, (k / 16 + 0.5f) / 16.0f}));
    }
    const auto r = oracle().sample(t, samples);
    REQUIRE(r.size() == samples.size());
    int wrong = 0;
    for (int n = 0; n < 1000; ++n) wrong += r[n].r == static_cast<float>((n * 37) % 256) ? 0 : 1;
    CHECK(wrong == 0);
}

TEST_CASE("oracle sample: misuse is refused") {
    CHECK_THROWS_AS(oracle().sample(grid_texture(), {shadow_at({0.5f, 0.5f}, 0.5f)}), std::invalid_argument);
    CHECK_THROWS_AS(oracle().sample(depth_2x2(true, GL_NEAREST), {at({0.5f, 0.5f})}), std::invalid_argument);
    GlTexture bad = grid_texture();
    bad.levels[0].pop_back();
    CHECK_THROWS_AS(oracle().sample(bad, {at({0.5f, 0.5f})}), std::invalid_argument);
    GlTexture rgba_compare = grid_texture();
    rgba_compare.compare = true;
    CHECK_THROWS_AS(oracle().sample(rgba_compare, {shadow_at({0.5f, 0.5f}, 0.5f)}), std::invalid_argument);
}
