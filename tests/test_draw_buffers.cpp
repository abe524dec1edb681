// Multiple render targets with a colour write mask per draw buffer (GL 4.5 §17.4.2
// glColorMaski), against OpenGL: the same two overlapping draws into four draw buffers, each
// draw with other masks on each buffer, must leave every channel of every buffer as GL leaves it.
#include "mirror_draw.h"  // the oracle, gl() and the GL state mapping

#include <doctest/doctest.h>

#include <array>
#include <vector>

using namespace rk;
using namespace rk::test;

namespace {

constexpr int size = 24;

// Location 0 its colour; location i its colour + i (flat, so the values are exact in both).
const char* const mrt_source = R"(#version 450 core
layout(location = 0) out vec4 c0;
layout(location = 1) out vec4 c1;
layout(location = 2) out vec4 c2;
layout(location = 3) out vec4 c3;
void main() {
    c0 = v_color0;
    c1 = v_color0 + 1.0;
    c2 = v_color0 + 2.0;
    c3 = v_color0 + 3.0;
}
)";

struct MrtFS {
    void operator()(const ColorPair<Interpolation::flat>& in, const FragmentIn&, FragmentOut& out) const {
        out.color0 = in.color0;
        for (int i = 0; i < 3; ++i) out.extra_color[i] = in.color0 + float(i + 1);
    }
};

GlDraw triangle(glm::vec2 a, glm::vec2 b, glm::vec2 c, glm::vec4 color) {
    GlDraw d;
    for (const glm::vec2& p : {a, b, c}) d.vertices.push_back(vertex(clip_from_window(p.x, p.y, 0.0, size, size), color));
    d.interpolation = oracle::Interpolation::flat;
    d.fragment_source = mrt_source;
    return d;
}

void set_masks(GlDraw& d, std::array<std::array<bool, 4>, 4> masks) {
    for (int c = 0; c < 4; ++c) d.color_mask[c] = masks[0][std::size_t(c)];
    for (int i = 0; i < 3; ++i)
        for (int c = 0; c < 4; ++c) d.extra_color_mask[i][c] = masks[std::size_t(i) + 1][std::size_t(c)];
}

}  // namespace

TEST_CASE("glColorMaski: a write mask per draw buffer, as OpenGL applies it") {
    GlFrameSpec spec;
    spec.width = spec.height = size;
    spec.clear_color = glm::vec4(0.1f, 0.2f, 0.3f, 0.4f);
    spec.extra_draw_buffers = 3;
    spec.extra_clear_color[0] = glm::vec4(-1, -2, -3, -4);
    spec.extra_clear_color[1] = glm::vec4(-5, -6, -7, -8);
    spec.extra_clear_color[2] = glm::vec4(-9, -10, -11, -12);

    // A large triangle and a smaller one across it: pixels of each alone, of both, of neither.
    GlDraw first = triangle({1, 1}, {23, 2}, {2, 22}, glm::vec4(0.5f, 0.25f, 0.75f, 1.0f));
    set_masks(first, {{{true, true, true, true}, {true, false, false, true}, {false, false, false, false},
                       {false, true, true, false}}});
    GlDraw second = triangle({6, 20}, {22, 8}, {21, 23}, glm::vec4(0.125f, 0.625f, 0.375f, 0.5f));
    set_masks(second, {{{true, false, false, false}, {true, true, true, true}, {false, false, true, false},
                        {false, false, false, false}}});
    const std::vector<GlDraw> draws = {first, second};
    const GlFrame want = gl().render(spec, draws);

    Image2D<glm::vec4> color(size, size, spec.clear_color);
    std::array<Image2D<glm::vec4>, 3> extra;
    for (int i = 0; i < 3; ++i) extra[std::size_t(i)] = Image2D<glm::vec4>(size, size, spec.extra_clear_color[i]);
    Framebuffer fb;
    fb.color = &color;
    fb.extra_color = {&extra[0], &extra[1], &extra[2]};
    RenderPass pass(fb);
    for (const GlDraw& d : draws)
        pass.draw(std::span<const GlVertex>(d.vertices), {}, PassThroughVS<Interpolation::flat>{}, MrtFS{},
                  state_from_gl(d, size, size));
    pass.finish();

    // Every pixel of every buffer exactly as GL left it (observed: 0 differences; margin 0).
    int differing[4] = {0, 0, 0, 0};
    int changed[4] = {0, 0, 0, 0};  // pixels that differ from the clear value: the draws reached them
    for (std::size_t p = 0; p < color.texels.size(); ++p) {
        differing[0] += color.texels[p] != want.color[p];
        changed[0] += want.color[p] != spec.clear_color;
        for (int i = 0; i < 3; ++i) {
            differing[i + 1] += extra[std::size_t(i)].texels[p] != want.extra_color[i][p];
            changed[i + 1] += want.extra_color[i][p] != spec.extra_clear_color[i];
        }
    }
    for (int b = 0; b < 4; ++b) {
        CAPTURE(b);
        CHECK(differing[b] == 0);
        CHECK(changed[b] > 0);  // each buffer was written by some draw, so a wrong mask would show
    }
    // Draw buffer 2 (extra_color[1]) is written only by the second draw's blue channel.
    int blue_only = 0;
    for (std::size_t p = 0; p < color.texels.size(); ++p) {
        const glm::vec4 v = extra[1].texels[p], clear = spec.extra_clear_color[1];
        if (v != clear) blue_only += v.r == clear.r && v.g == clear.g && v.a == clear.a && v.b == 0.375f + 2.0f;
        else ++blue_only;
    }
    CHECK(blue_only == size * size);
}
