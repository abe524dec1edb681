// The fragment stage: 2×2 quads and helper lanes, derivatives, discard, depth writes, and the
// invariant that early depth testing is invisible.
#include "pipeline/render_pass.h"

#include "color_triangles.h"

#include <doctest/doctest.h>

#include <random>

using namespace rk;
using namespace rk::test;

namespace {

// The same shader, declared as one that may discard: forces the late depth test.
struct LateFS {
    static constexpr bool may_discard = true;
    void operator()(const ColorV& in, const FragmentIn&, FragmentOut& out) const { out.color0 = in.color; }
};

std::vector<Vtx> random_scene(int triangles, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f), c(0.0f, 1.0f);
    std::vector<Vtx> v;
    for (int t = 0; t < triangles; ++t) {
        const glm::vec4 col(c(rng), c(rng), c(rng), 1.0f);
        for (int k = 0; k < 3; ++k) v.push_back({{u(rng), u(rng), u(rng), 1.0f}, col});
    }
    return v;
}

template <class FS>
RenderTarget render(const std::vector<Vtx>& v, const FS& fs, PassStats* stats = nullptr) {
    RenderTarget rt(96, 96);
    RenderPass pass(rt.fb());
    pass.clear(glm::vec4(0), 1.0f);
    RenderState s;
    s.depth.test = true;
    pass.draw(std::span<const Vtx>(v), {}, PassVS{}, fs, s);
    pass.finish();
    if (stats) *stats = pass.stats();
    return rt;
}

}  // namespace

TEST_CASE("early and late depth testing give the same frame") {
    const auto scene = random_scene(400, 1);
    PassStats early_stats, late_stats;
    const RenderTarget early = render(scene, OpaqueFS{}, &early_stats);
    const RenderTarget late = render(scene, LateFS{}, &late_stats);
    CHECK(early.color.texels == late.color.texels);
    int depth_diffs = 0;
    for (std::size_t i = 0; i < early.depth.texels.size(); ++i)
        if (early.depth.texels[i] != late.depth.texels[i]) {
            if (depth_diffs++ < 3)
                MESSAGE("pixel " << i % 96 << "," << i / 96 << ": early " << early.depth.texels[i] << " late "
                                 << late.depth.texels[i]);
        }
    CHECK(depth_diffs == 0);
    // And the early path really skipped shading of hidden fragments.
    CHECK(early_stats.fragments_shaded < late_stats.fragments_shaded);
    CHECK(early_stats.fragments_shaded + early_stats.fragments_depth_rejected ==
          late_stats.fragments_shaded);
}

namespace {

struct WindowV {
    float x, y;
    static constexpr std::array<Interpolation, 2> interpolation = {Interpolation::noperspective,
                                                                   Interpolation::noperspective};
};

struct WindowVS {
    using Varyings = WindowV;
    int width, height;
    void operator()(const Vtx& v, VertexOut<WindowV>& out) const {
        out.position = v.position;
        out.varyings.x = (v.position.x / v.position.w * 0.5f + 0.5f) * width;
        out.varyings.y = (v.position.y / v.position.w * 0.5f + 0.5f) * height;
    }
};

// Writes (dFdx(x), dFdy(y), dFdx(y), 1) into every lane — helpers included, which must not land.
struct DerivativeFS {
    void operator()(const FragmentQuad<WindowV>& q, FragmentQuadOut& out) const {
        float x[4], y[4];
        for (int i = 0; i < 4; ++i) x[i] = q.in[i].x, y[i] = q.in[i].y;
        for (int i = 0; i < 4; ++i) out.lane[i].color0 = glm::vec4(dFdx(x), dFdy(y), dFdx(y), 1.0f);
    }
};

}  // namespace

TEST_CASE("quad shaders see derivatives; helper lanes never write") {
    // A triangle that covers only the centre of pixel (5, 5): its quad has three helpers.
    const int w = 16, h = 16;
    auto clip = [&](float x, float y) { return glm::vec4(x / w * 2 - 1, y / h * 2 - 1, 0, 1); };
    std::vector<Vtx> tri = {{clip(5.3f, 5.3f), {}}, {clip(5.9f, 5.3f), {}}, {clip(5.3f, 5.9f), {}}};
    // And a big one for derivatives across many quads.
    std::vector<Vtx> big = {{clip(8, 0), {}}, {clip(16, 0), {}}, {clip(16, 16), {}}};
    for (const auto* v : {&tri, &big}) {
        RenderTarget rt(w, h);
        RenderPass pass(rt.fb());
        pass.clear(glm::vec4(0), 1.0f);
        pass.draw(std::span<const Vtx>(*v), {}, WindowVS{w, h}, DerivativeFS{}, RenderState{});
        pass.finish();
        int written = 0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const glm::vec4 c = rt.color.at(x, y);
                if (c.a == 0) continue;
                ++written;
                CHECK(c.r == doctest::Approx(1.0f).epsilon(1e-5));
                CHECK(c.g == doctest::Approx(1.0f).epsilon(1e-5));
                CHECK(std::abs(c.b) < 1e-5f);
            }
        if (v == &tri) {
            CHECK(written == 1);
            CHECK(rt.color.at(5, 5).a == 1.0f);
        } else {
            CHECK(written > 40);
        }
    }
}

namespace {

struct CheckerDiscardFS {
    static constexpr bool may_discard = true;
    void operator()(const ColorV& in, const FragmentIn& f, FragmentOut& out) const {
        if ((int(f.frag_coord.x) + int(f.frag_coord.y)) % 2) out.discard();
        out.color0 = in.color;
    }
};

struct ConstantDepthFS {
    static constexpr bool writes_depth = true;
    float depth;
    void operator()(const ColorV& in, const FragmentIn&, FragmentOut& out) const {
        out.color0 = in.color;
        out.depth = depth;
    }
};

std::vector<Vtx> full_quad(float z, glm::vec4 c) {
    return {{{-1, -1, z, 1}, c}, {{1, -1, z, 1}, c}, {{1, 1, z, 1}, c},
            {{-1, -1, z, 1}, c}, {{1, 1, z, 1}, c}, {{-1, 1, z, 1}, c}};
}

}  // namespace

TEST_CASE("discarded fragments write neither colour nor depth") {
    const RenderTarget rt = render(full_quad(0.0f, glm::vec4(1)), CheckerDiscardFS{});
    for (int y = 0; y < 96; ++y)
        for (int x = 0; x < 96; ++x) {
            const bool kept = (x + y) % 2 == 0;
            CHECK(rt.depth.at(x, y) == (kept ? 0.5f : 1.0f));
            CHECK(rt.color.at(x, y).a == (kept ? 1.0f : 0.0f));
        }
}

TEST_CASE("a shader-written depth is tested and stored, clamped to the depth range") {
    for (float d : {0.25f, 0.75f, 1.5f, -2.0f}) {
        const RenderTarget rt = render(full_quad(0.0f, glm::vec4(1)), ConstantDepthFS{d});
        CHECK(rt.depth.at(10, 10) == std::clamp(d, 0.0f, 1.0f));
    }
}

namespace {

// Writes three draw buffers: location 0 its colour (blended), location 1 its colour again and
// location 3 gl_FragCoord (both replaced).
struct MrtFS {
    void operator()(const ColorV& in, const FragmentIn& f, FragmentOut& out) const {
        out.color0 = in.color;
        out.extra_color[0] = in.color;
        out.extra_color[2] = f.frag_coord;
    }
};

// Location 0 its colour, location i its colour + i.
struct MrtAllFS {
    void operator()(const ColorV& in, const FragmentIn&, FragmentOut& out) const {
        out.color0 = in.color;
        for (int i = 0; i < 3; ++i) out.extra_color[i] = in.color + float(i + 1);
    }
};

}  // namespace

TEST_CASE("multiple render targets: attachment 0 blends, extra draw buffers are replaced") {
    constexpr int size = 32;
    const glm::vec4 red(1, 0, 0, 1), green(0, 1, 0, 1), sentinel(-7.0f);
    // Two overlapping triangles, red first, then green; the border stays uncovered.
    const std::vector<Vtx> v = {{{-0.9f, -0.9f, 0, 1}, red},  {{0.9f, -0.9f, 0, 1}, red},  {{-0.9f, 0.9f, 0, 1}, red},
                                {{0.9f, 0.9f, 0, 1}, green}, {{-0.9f, 0.2f, 0, 1}, green}, {{0.2f, -0.9f, 0, 1}, green}};
    Image2D<glm::vec4> color(size, size, glm::vec4(0.0f)), extra1(size, size, sentinel), extra3(size, size, sentinel);
    Framebuffer fb;
    fb.color = &color;
    fb.extra_color = {&extra1, nullptr, &extra3};
    RenderPass pass(fb);
    RenderState s;
    s.blend.enabled = true;  // (ONE, ONE): attachment 0 adds up what covers it
    s.blend.src_factor_rgb = s.blend.src_factor_alpha = BlendFactor::one;
    s.blend.dst_factor_rgb = s.blend.dst_factor_alpha = BlendFactor::one;
    pass.draw(std::span<const Vtx>(v), {}, PassVS{}, MrtFS{}, s);
    pass.finish();

    int red_only = 0, green_only = 0, both = 0, none = 0, wrong = 0;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const glm::vec4 c = color.at(x, y);
            const bool r = c.r == 1.0f, g = c.g == 1.0f;
            // The last triangle written wins in the extra attachments; uncovered pixels keep theirs.
            const glm::vec4 want1 = g ? green : r ? red : sentinel;
            const glm::vec4 want3 = (r || g) ? glm::vec4(x + 0.5f, y + 0.5f, 0.5f, 1.0f) : sentinel;
            if (extra1.at(x, y) != want1 || extra3.at(x, y) != want3) ++wrong;
            red_only += r && !g, green_only += g && !r, both += r && g, none += !r && !g;
        }
    CHECK(wrong == 0);
    // The test can only fail if every case occurs: overlap, each alone, and uncovered pixels.
    CHECK(red_only > 0);
    CHECK(green_only > 0);
    CHECK(both > 0);
    CHECK(none > 0);
    CHECK(pass.stats().fragments_written == std::uint64_t(red_only + green_only + 2 * both));
}

TEST_CASE("glColorMaski: each draw buffer has its own write mask") {
    // GL 4.5 §17.4.2: glColorMaski(buf, ...) masks the channels of draw buffer `buf` only. Draw
    // buffer 0 fully masked, 1 writing red and alpha, 2 (extra_color[1]) writing green only, 3
    // fully masked; a masked channel keeps what the attachment held before the draw.
    constexpr int size = 16;
    const glm::vec4 old0(0.1f, 0.2f, 0.3f, 0.4f), old1(-1, -2, -3, -4), old2(-5, -6, -7, -8), old3(-9);
    Image2D<glm::vec4> color(size, size, old0), extra1(size, size, old1), extra2(size, size, old2),
        extra3(size, size, old3);
    Framebuffer fb;
    fb.color = &color;
    fb.extra_color = {&extra1, &extra2, &extra3};
    RenderPass pass(fb);
    RenderState s;
    s.blend.write_mask = glm::bvec4(false);
    s.blend.extra_write_mask = {glm::bvec4(true, false, false, true), glm::bvec4(false, true, false, false),
                                glm::bvec4(false)};
    const glm::vec4 c(0.5f, 0.625f, 0.75f, 0.875f);
    const std::vector<Vtx> quad = full_quad(0.0f, c);
    pass.draw(std::span<const Vtx>(quad), {}, PassVS{}, MrtAllFS{}, s);
    pass.finish();
    // MrtAllFS writes c to location 0 and c + i to location i.
    const glm::vec4 want1(c.r + 1, old1.g, old1.b, c.a + 1), want2(old2.r, c.g + 2, old2.b, old2.a);
    int wrong = 0;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x)
            wrong += color.at(x, y) != old0 || extra1.at(x, y) != want1 || extra2.at(x, y) != want2 ||
                     extra3.at(x, y) != old3;
    CHECK(wrong == 0);
    // Draw buffer 0 masked off does not stop the others: the fragments were written.
    CHECK(pass.stats().fragments_written == std::uint64_t(size * size));

    // set_color_mask is glColorMask: every draw buffer at once.
    RenderState all;
    all.blend.set_color_mask(glm::bvec4(false, false, true, false));
    CHECK(all.blend.write_mask == glm::bvec4(false, false, true, false));
    for (const glm::bvec4& m : all.blend.extra_write_mask) CHECK(m == glm::bvec4(false, false, true, false));
}

TEST_CASE("a framebuffer rejects an extra colour attachment of another size") {
    Image2D<glm::vec4> color(8, 8), extra(8, 9);
    Framebuffer fb;
    fb.color = &color;
    fb.extra_color[1] = &extra;
    CHECK_THROWS_AS(fb.validate(), std::invalid_argument);
    Image2D<glm::vec4> same(8, 8);
    fb.extra_color[1] = &same;
    CHECK_NOTHROW(fb.validate());
    CHECK(fb.extra_color_count() == 2);
}
