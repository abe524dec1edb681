// RenderPass's deferred clear: a clear is applied tile by tile in finish(), just before the
// tile's draws (pipeline/render_pass.h). These tests compare it with attachments filled
// beforehand with the clear values, texel for texel, so a tile left uncleared (one without
// triangles, a partial tile on the edge), a clear applied after a draw it should precede, or a
// wrong conversion for an 8-bit target would fail them.
#include "pipeline/render_pass.h"

#include "color_triangles.h"

#include <doctest/doctest.h>

#include <cstring>
#include <random>

using namespace rk;
using namespace rk::test;

namespace {

// Triangles in the left part of the frame only: the tiles on the right have none.
std::vector<Vtx> left_triangles(int triangles, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> x(-1.0f, -0.2f), y(-1.0f, 1.0f), z(-1.0f, 1.0f), c(0.0f, 1.0f);
    std::vector<Vtx> v;
    for (int t = 0; t < triangles; ++t) {
        const glm::vec4 col(c(rng), c(rng), c(rng), c(rng));
        for (int k = 0; k < 3; ++k) v.push_back({{x(rng), y(rng), z(rng), 1.0f}, col});
    }
    return v;
}

RenderState depth_tested() {
    RenderState s;
    s.depth.test = true;
    return s;
}

template <class T>
bool same_bits(const Image2D<T>& a, const Image2D<T>& b) {
    return a.width == b.width && a.height == b.height &&
           std::memcmp(a.texels.data(), b.texels.data(), a.texels.size() * sizeof(T)) == 0;
}

// 200×150: four tile columns, the last 8 pixels wide; three tile rows, the last 22 high.
constexpr int width = 200, height = 150;
const glm::vec4 garbage(7.0f, -3.0f, 0.25f, 9.0f);  // what the attachments hold before the clear
const glm::vec4 clear_value(0.2f, 0.4f, 0.6f, 0.8f);
constexpr float clear_depth = 0.75f;

}  // namespace

TEST_CASE("a clear applied per tile gives the texels of a clear of the whole attachment") {
    const std::vector<Vtx> v = left_triangles(40, 1);
    for (int threads : {1, 3}) {
        CAPTURE(threads);
        // Float colour and depth.
        Image2D<glm::vec4> color(width, height, garbage), want_color(width, height, clear_value);
        Image2D<float> depth(width, height, 0.1f), want_depth(width, height, clear_depth);
        {
            RenderPass pass(Framebuffer{&color, &depth}, threads);
            pass.clear(clear_value, clear_depth);
            pass.draw(std::span<const Vtx>(v), {}, PassVS{}, OpaqueFS{}, depth_tested());
            pass.finish();
            RenderPass reference(Framebuffer{&want_color, &want_depth}, threads);
            reference.draw(std::span<const Vtx>(v), {}, PassVS{}, OpaqueFS{}, depth_tested());
            reference.finish();
        }
        CHECK(same_bits(color, want_color));
        CHECK(same_bits(depth, want_depth));
        CHECK(color.at(width - 1, height - 1) == clear_value);  // a tile without triangles
        CHECK(depth.at(width - 1, 0) == clear_depth);

        // RGBA8 and sRGB8: the clear value converted as the blend unit stores it.
        for (bool srgb : {false, true}) {
            CAPTURE(srgb);
            Image2D<Rgba8> c8(width, height, Rgba8{1, 2, 3, 4});
            const Rgba8 stored = srgb ? linear_to_srgb8_alpha8(clear_value) : vec4_to_rgba8(clear_value);
            Image2D<Rgba8> want8(width, height, stored);
            Framebuffer fb{nullptr, nullptr};
            fb.color8 = &c8;
            fb.srgb8 = srgb;
            Framebuffer want_fb = fb;
            want_fb.color8 = &want8;
            {
                RenderPass pass(fb, threads);
                pass.clear_color(clear_value);
                pass.draw(std::span<const Vtx>(v), {}, PassVS{}, OpaqueFS{}, RenderState{});
                pass.finish();
                RenderPass reference(want_fb, threads);
                reference.draw(std::span<const Vtx>(v), {}, PassVS{}, OpaqueFS{}, RenderState{});
                reference.finish();
            }
            CHECK(same_bits(c8, want8));
        }
    }
}

TEST_CASE("clears keep their order with the draws around them") {
    const std::vector<Vtx> first = left_triangles(30, 2), second = left_triangles(30, 3);
    Image2D<glm::vec4> color(width, height, garbage), want_color(width, height, clear_value);
    Image2D<float> depth(width, height, 0.1f), want_depth(width, height, clear_depth);
    {
        RenderPass pass(Framebuffer{&color, &depth}, 2);
        pass.clear(glm::vec4(1.0f), 0.0f);
        pass.draw(std::span<const Vtx>(first), {}, PassVS{}, OpaqueFS{}, depth_tested());
        // This clear must come after `first` (which it hides) and before `second`.
        pass.clear_depth(0.5f);
        pass.clear_depth(clear_depth);  // a second pending clear replaces the first
        pass.clear_color(clear_value);
        pass.draw(std::span<const Vtx>(second), {}, PassVS{}, OpaqueFS{}, depth_tested());
        pass.finish();
        RenderPass reference(Framebuffer{&want_color, &want_depth}, 2);
        reference.draw(std::span<const Vtx>(second), {}, PassVS{}, OpaqueFS{}, depth_tested());
        reference.finish();
    }
    CHECK(same_bits(color, want_color));
    CHECK(same_bits(depth, want_depth));
}

TEST_CASE("a clear with no draw after it is applied by finish()") {
    Image2D<glm::vec4> color(width, height, garbage);
    Image2D<float> depth(width, height, 0.1f);
    RenderPass pass(Framebuffer{&color, &depth}, 2);
    pass.clear_color(clear_value);
    pass.clear_depth(2.0f);  // clamped to [0, 1] (§13.8.1)
    CHECK(color.at(0, 0) == garbage);  // not yet: a clear takes effect in finish()
    pass.finish();
    CHECK(same_bits(color, Image2D<glm::vec4>(width, height, clear_value)));
    CHECK(same_bits(depth, Image2D<float>(width, height, 1.0f)));
    // Applied once: drawing into the attachments afterwards and finishing again keeps the draw.
    const std::vector<Vtx> v = left_triangles(10, 4);
    pass.draw(std::span<const Vtx>(v), {}, PassVS{}, OpaqueFS{}, depth_tested());
    pass.finish();
    Image2D<glm::vec4> want_color(width, height, clear_value);
    Image2D<float> want_depth(width, height, 1.0f);
    RenderPass reference(Framebuffer{&want_color, &want_depth}, 1);
    reference.draw(std::span<const Vtx>(v), {}, PassVS{}, OpaqueFS{}, depth_tested());
    reference.finish();
    CHECK(same_bits(color, want_color));
    CHECK(same_bits(depth, want_depth));
}
