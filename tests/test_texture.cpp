// Tests of the 2D texture samplers (raster/texture.*) against values computed by hand from
// OpenGL 4.5 §8.14 (LOD, wrapping, texel selection, mipmapping) and §8.15 (magnification).
//
// The last tests compare with Mesa llvmpipe through the GL oracle (tests/oracle) on random
// coordinates, for every wrap mode and filter.
//
// Most tests use a 4×4 single-channel "ramp" texture whose texel (i, j) holds i + 4j. Inside the
// texture, bilinear filtering of a linear function reproduces it, so LINEAR at (s, t) is
// (u − ½) + 4(v − ½) with u = 4s, v = 4t — easy to compute by hand — while NEAREST is
// ⌊u⌋ + 4⌊v⌋. Coordinates and values are dyadic, so the expected values are exact in float.
#include "raster/texture.h"
#include "raster/color.h"

#include <doctest/doctest.h>

#include "mirror_draw.h"  // the oracle, gl() and the GL enum mappings
#include "random_draws.h"

#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

using namespace rk;
using namespace rk::test;

namespace {

Image2D<float> ramp4x4() {
    Image2D<float> img(4, 4);
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) img.at(i, j) = static_cast<float>(i + 4 * j);
    return img;
}

// Level 0: the ramp. Level 1 (2×2): 100 + i + 2j. Level 2 (1×1): 200. Hand-made, not generated,
// so every level's values are known.
Texture2D<float> ramp_mipmapped() {
    Texture2D<float> tex;
    tex.levels.push_back(ramp4x4());
    Image2D<float> l1(2, 2);
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i) l1.at(i, j) = static_cast<float>(100 + i + 2 * j);
    tex.levels.push_back(l1);
    tex.levels.push_back(Image2D<float>(1, 1, 200.0f));
    return tex;
}

Sampler make_sampler(Filter min, Filter mag, Wrap wrap = Wrap::clamp_to_edge) {
    Sampler s;
    s.min_filter = min;
    s.mag_filter = mag;
    s.wrap_s = s.wrap_t = wrap;
    return s;
}

// The red channel of a lookup on a single-channel texture, checking GL's (R, 0, 0, 1) expansion.
float red(const glm::vec4& v) {
    CHECK(v.g == 0.0f);
    CHECK(v.b == 0.0f);
    CHECK(v.a == 1.0f);
    return v.r;
}

// A 4×1 row 10, 20, 30, 40 for the wrap tests (t = 0.5 throughout).
Texture2D<float> row4() {
    Texture2D<float> tex;
    Image2D<float> img(4, 1);
    for (int i = 0; i < 4; ++i) img.at(i, 0) = 10.0f * static_cast<float>(i + 1);
    tex.levels.push_back(img);
    return tex;
}

}  // namespace

// ---- Texel selection and filtering within a level ---------------------------------------------

TEST_CASE("NEAREST picks texel (floor(u), floor(v))") {
    Texture2D<float> tex;
    tex.levels.push_back(ramp4x4());
    const Sampler s = make_sampler(Filter::nearest, Filter::nearest);
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) {
            INFO("texel " << i << ", " << j);
            const glm::vec2 centre((i + 0.5f) / 4.0f, (j + 0.5f) / 4.0f);
            CHECK(red(texture_lod(tex, s, centre, 0.0f)) == static_cast<float>(i + 4 * j));
        }
    // A texel boundary belongs to the texel above it (floor): u = 1, v = 2 → texel (1, 2) = 9.
    CHECK(red(texture_lod(tex, s, {0.25f, 0.5f}, 0.0f)) == 9.0f);
    CHECK(red(texture_lod(tex, s, {0.2499f, 0.4999f}, 0.0f)) == 4.0f);  // (0, 1)
    // Row 0 is t = 0, the bottom.
    CHECK(red(texture_lod(tex, s, {0.0f, 0.0f}, 0.0f)) == 0.0f);
    CHECK(red(texture_lod(tex, s, {0.0f, 0.99f}, 0.0f)) == 12.0f);
}

TEST_CASE("LINEAR weights the four texels around (u - 1/2, v - 1/2)") {
    Texture2D<float> tex;
    tex.levels.push_back(ramp4x4());
    const Sampler s = make_sampler(Filter::linear, Filter::linear);
    struct Case {
        glm::vec2 st;
        float want;
    };
    const Case cases[] = {
        {{0.3125f, 0.125f}, 0.75f},    // u − ½ = 0.75: 0.25·τ00 + 0.75·τ10
        {{0.5f, 0.5f}, 7.5f},          // the mean of 5, 6, 9, 10
        {{0.4375f, 0.6875f}, 10.25f},  // (1.25, 2.25): 0.5625·9 + 0.1875·10 + 0.1875·13 + 0.0625·14
        {{0.625f, 0.375f}, 6.0f},      // a texel centre: (2, 1) alone
    };
    for (const Case& c : cases) {
        INFO("st = " << c.st.x << ", " << c.st.y);
        CHECK(red(texture_lod(tex, s, c.st, 0.0f)) == c.want);
    }
    // The footprint itself: texels and weights in GL's order.
    const BilinearFootprint f = bilinear_footprint({4, 4}, Wrap::repeat, Wrap::repeat, {0.4375f, 0.6875f});
    CHECK(f.texel[0] == glm::ivec2(1, 2));
    CHECK(f.texel[1] == glm::ivec2(2, 2));
    CHECK(f.texel[2] == glm::ivec2(1, 3));
    CHECK(f.texel[3] == glm::ivec2(2, 3));
    CHECK(f.weight[0] == 0.5625f);  // (1 − α)(1 − β), α = β = 0.25
    CHECK(f.weight[1] == 0.1875f);
    CHECK(f.weight[2] == 0.1875f);
    CHECK(f.weight[3] == 0.0625f);
}

TEST_CASE("RGBA textures filter all four channels; single-channel ones return (r, 0, 0, 1)") {
    Texture2D<glm::vec4> tex;
    Image2D<glm::vec4> img(2, 2);
    img.at(0, 0) = {1.0f, 0.0f, 0.0f, 1.0f};
    img.at(1, 0) = {0.0f, 1.0f, 0.0f, 0.5f};
    img.at(0, 1) = {0.0f, 0.0f, 1.0f, 0.25f};
    img.at(1, 1) = {1.0f, 1.0f, 1.0f, 0.0f};
    tex.levels.push_back(img);
    const Sampler s = make_sampler(Filter::linear, Filter::linear);
    const glm::vec4 centre = texture_lod(tex, s, {0.5f, 0.5f}, 0.0f);
    CHECK(centre.r == 0.5f);
    CHECK(centre.g == 0.5f);
    CHECK(centre.b == 0.5f);
    CHECK(centre.a == 0.4375f);
    // (s, t) = (0.5, 0.25): v − ½ = 0, so only row 0: the mean of the two bottom texels.
    const glm::vec4 bottom = texture_lod(tex, s, {0.5f, 0.25f}, 0.0f);
    CHECK(bottom.r == 0.5f);
    CHECK(bottom.g == 0.5f);
    CHECK(bottom.b == 0.0f);
    CHECK(bottom.a == 0.75f);

    Texture2D<float> r;
    r.levels.push_back(Image2D<float>(1, 1, 0.25f));
    const glm::vec4 v = texture_lod(r, s, {0.5f, 0.5f}, 0.0f);
    CHECK(v == glm::vec4(0.25f, 0.0f, 0.0f, 1.0f));
}

// ---- Wrap modes ---------------------------------------------------------------------------------

TEST_CASE("wrap modes with NEAREST, at and beyond the edges") {
    const Texture2D<float> tex = row4();  // 10 20 30 40
    struct Case {
        Wrap wrap;
        float s;
        float want;
    };
    constexpr float border = 7.0f;
    const Case cases[] = {
        // REPEAT: i mod 4.
        {Wrap::repeat, 0.0f, 10}, {Wrap::repeat, 1.0f, 10},      // u = 4 → 0
        {Wrap::repeat, 1.125f, 10},                              // u = 4.5 → 4 → 0
        {Wrap::repeat, 2.375f, 20},                              // u = 9.5 → 9 → 1
        {Wrap::repeat, -0.125f, 40},                             // u = −0.5 → −1 → 3
        {Wrap::repeat, -0.875f, 10},                             // u = −3.5 → −4 → 0
        {Wrap::repeat, -1.125f, 40},                             // u = −4.5 → −5 → 3
        // MIRRORED_REPEAT: u in [0,4) → 0 1 2 3, [4,8) → 3 2 1 0, [8,12) → 0 1 2 3, [−4,0) → 3 2 1 0, [−8,−4) → 0 1 2 3.
        {Wrap::mirrored_repeat, 0.875f, 40},                     // u = 3.5
        {Wrap::mirrored_repeat, 1.125f, 40},                     // u = 4.5 → 3
        {Wrap::mirrored_repeat, 1.375f, 30},                     // u = 5.5 → 2
        {Wrap::mirrored_repeat, 1.875f, 10},                     // u = 7.5 → 0
        {Wrap::mirrored_repeat, 2.125f, 10},                     // u = 8.5 → 0
        {Wrap::mirrored_repeat, -0.125f, 10},                    // u = −0.5 → 0
        {Wrap::mirrored_repeat, -0.375f, 20},                    // u = −1.5 → 1
        {Wrap::mirrored_repeat, -0.875f, 40},                    // u = −3.5 → 3
        {Wrap::mirrored_repeat, -1.125f, 40},                    // u = −4.5 → 3
        {Wrap::mirrored_repeat, -1.375f, 30},                    // u = −5.5 → 2
        // CLAMP_TO_EDGE.
        {Wrap::clamp_to_edge, -5.0f, 10}, {Wrap::clamp_to_edge, -0.125f, 10},
        {Wrap::clamp_to_edge, 1.0f, 40}, {Wrap::clamp_to_edge, 7.0f, 40},
        // CLAMP_TO_BORDER: i = −1 or 4 is a border texel.
        {Wrap::clamp_to_border, 0.0f, 10}, {Wrap::clamp_to_border, 0.999f, 40},
        {Wrap::clamp_to_border, -0.125f, border}, {Wrap::clamp_to_border, -3.0f, border},
        {Wrap::clamp_to_border, 1.0f, border}, {Wrap::clamp_to_border, 5.0f, border},
    };
    for (const Case& c : cases) {
        INFO("wrap " << static_cast<int>(c.wrap) << ", s = " << c.s);
        Sampler s = make_sampler(Filter::nearest, Filter::nearest);
        s.wrap_s = c.wrap;
        s.wrap_t = Wrap::clamp_to_edge;
        s.border_color = glm::vec4(border, 8.0f, 9.0f, 10.0f);
        CHECK(red(texture_lod(tex, s, {c.s, 0.5f}, 0.0f)) == c.want);
    }
}

TEST_CASE("wrap modes with LINEAR: i1 = wrap(floor(u - 1/2) + 1)") {
    const Texture2D<float> tex = row4();  // 10 20 30 40
    struct Case {
        Wrap wrap;
        float s;
        float want;
    };
    constexpr float border = 7.0f;
    const Case cases[] = {
        {Wrap::repeat, 0.0f, 25.0f},      // i0 = 3, i1 = 0, α = ½
        {Wrap::repeat, 1.0f, 25.0f},      // i0 = 3, i1 = wrap(4) = 0
        {Wrap::repeat, -0.0625f, 32.5f},  // u − ½ = −0.75: i0 = 3, i1 = 0, α = ¼
        // Mirrored: at s = 0, i0 = wrap(−1) = 0 and i1 = wrap(0) = 0 — the edge texel alone
        // (wrapping i0 + 1 instead would give 15).
        {Wrap::mirrored_repeat, 0.0f, 10.0f},
        {Wrap::mirrored_repeat, 1.0f, 40.0f},       // i0 = 3, i1 = wrap(4) = 3
        {Wrap::mirrored_repeat, 1.1875f, 37.5f},    // u − ½ = 4.25: i0 = 3, i1 = 2, α = ¼
        {Wrap::mirrored_repeat, -0.1875f, 12.5f},   // u − ½ = −1.25: i0 = wrap(−2) = 1, i1 = 0, α = ¾
        {Wrap::clamp_to_edge, 0.0f, 10.0f},
        {Wrap::clamp_to_edge, 0.0625f, 10.0f},      // u − ½ = −0.25: i0 = i1 = 0
        {Wrap::clamp_to_edge, 1.0f, 40.0f},
        {Wrap::clamp_to_edge, -1.0f, 10.0f},
        {Wrap::clamp_to_edge, 0.25f, 15.0f},
        {Wrap::clamp_to_border, 0.0f, 8.5f},        // ½·border + ½·τ0
        {Wrap::clamp_to_border, 1.0f, 23.5f},       // ½·τ3 + ½·border
        {Wrap::clamp_to_border, 0.125f, 10.0f},     // the centre of texel 0
        {Wrap::clamp_to_border, -0.5f, border},     // both texels are border
        {Wrap::clamp_to_border, 0.03125f, 8.875f},  // u − ½ = −0.375: i0 = −1, α = ⅝: ⅜·border + ⅝·τ0
    };
    for (const Case& c : cases) {
        INFO("wrap " << static_cast<int>(c.wrap) << ", s = " << c.s);
        Sampler s = make_sampler(Filter::linear, Filter::linear);
        s.wrap_s = c.wrap;
        s.wrap_t = Wrap::clamp_to_edge;
        s.border_color = glm::vec4(border, 8.0f, 9.0f, 10.0f);
        CHECK(red(texture_lod(tex, s, {c.s, 0.5f}, 0.0f)) == c.want);
    }
    // wrap_texel itself, the table of §8.14.2, for a size-4 level.
    CHECK(wrap_texel(Wrap::repeat, -1, 4) == 3);
    CHECK(wrap_texel(Wrap::repeat, -9, 4) == 3);
    CHECK(wrap_texel(Wrap::mirrored_repeat, -1, 4) == 0);
    CHECK(wrap_texel(Wrap::mirrored_repeat, 4, 4) == 3);
    CHECK(wrap_texel(Wrap::mirrored_repeat, 8, 4) == 0);
    CHECK(wrap_texel(Wrap::mirrored_repeat, -5, 4) == 3);
    CHECK(wrap_texel(Wrap::clamp_to_border, -7, 4) == -1);
    CHECK(wrap_texel(Wrap::clamp_to_border, 9, 4) == 4);
    CHECK(wrap_texel(Wrap::clamp_to_edge, 9, 4) == 3);
}

TEST_CASE("border colour in 2D: RGBA uses all four components, RED the first") {
    Texture2D<glm::vec4> tex;
    Image2D<glm::vec4> img(2, 2, glm::vec4(0.0f));
    img.at(0, 0) = {0.25f, 0.5f, 0.75f, 1.0f};
    tex.levels.push_back(img);
    Sampler s = make_sampler(Filter::linear, Filter::linear, Wrap::clamp_to_border);
    s.border_color = {1.0f, 0.0f, 1.0f, 0.5f};
    // At the corner (0, 0): u − ½ = v − ½ = −½, weights ¼ each; texel (0, 0) and three border texels.
    const glm::vec4 corner = texture_lod(tex, s, {0.0f, 0.0f}, 0.0f);
    CHECK(corner.r == 0.8125f);
    CHECK(corner.g == 0.125f);
    CHECK(corner.b == 0.9375f);
    CHECK(corner.a == 0.625f);
    // Far outside: border only.
    CHECK(texture_lod(tex, s, {-3.0f, 2.0f}, 0.0f) == s.border_color);
    s.min_filter = s.mag_filter = Filter::nearest;
    CHECK(texture_lod(tex, s, {0.5f, 1.0f}, 0.0f) == s.border_color);

    Texture2D<float> r;
    r.levels.push_back(Image2D<float>(2, 2, 3.0f));
    s.border_color = {7.0f, 8.0f, 9.0f, 10.0f};
    CHECK(texture_lod(r, s, {1.5f, 0.5f}, 0.0f) == glm::vec4(7.0f, 0.0f, 0.0f, 1.0f));
}

// ---- Level of detail ---------------------------------------------------------------------------

TEST_CASE("lod_from_derivatives: rho = max of the two derivative lengths in texels") {
    CHECK(lod_from_derivatives({8, 8}, {0.125f, 0.0f}, {0.0f, 0.125f}) == 0.0f);
    CHECK(lod_from_derivatives({8, 8}, {0.25f, 0.0f}, {0.0f, 0.25f}) == 1.0f);
    CHECK(lod_from_derivatives({8, 8}, {0.5f, 0.0f}, {0.0f, 0.125f}) == 2.0f);   // the larger one
    CHECK(lod_from_derivatives({8, 8}, {0.0f, 0.125f}, {0.0f, 1.0f}) == 3.0f);   // dv/dy = 8
    CHECK(lod_from_derivatives({8, 8}, {0.0625f, 0.0f}, {0.0f, 0.0625f}) == -1.0f);
    // du/dx = 3, dv/dx = 4 → 5 (Euclidean, not max(|du|, |dv|) = 4 nor |du| + |dv| = 7).
    CHECK(lod_from_derivatives({8, 8}, {0.375f, 0.5f}, {0.0f, 0.125f}) == doctest::Approx(std::log2(5.0)));
    // u = s·W and v = t·H with the base level's own width and height.
    CHECK(lod_from_derivatives({16, 4}, {0.0625f, 0.0f}, {0.0f, 0.25f}) == 0.0f);
    CHECK(lod_from_derivatives({16, 4}, {0.0f, 0.0f}, {0.0f, 0.5f}) == 1.0f);
    CHECK(lod_from_derivatives({16, 4}, {0.125f, 0.0f}, {0.0f, 0.25f}) == 1.0f);
    // No change across the quad: −∞, which the λ clamp turns into min_lod.
    const float none = lod_from_derivatives({8, 8}, {0.0f, 0.0f}, {0.0f, 0.0f});
    CHECK(std::isinf(none));
    CHECK(none < 0.0f);
    CHECK(texture_lambda(Sampler{}, none) == -1000.0f);
}

TEST_CASE("texture_lambda: bias, MAX_TEXTURE_LOD_BIAS, min_lod and max_lod") {
    Sampler s;
    CHECK(texture_lambda(s, 1.5f) == 1.5f);
    s.lod_bias = 1.0f;
    CHECK(texture_lambda(s, 1.5f) == 2.5f);
    CHECK(texture_lambda(s, 1.5f, -0.5f) == 2.0f);  // sampler + shader bias
    s.lod_bias = 100.0f;
    CHECK(texture_lambda(s, 0.0f) == 16.0f);  // the bias sum is clamped to ±16
    s.lod_bias = -100.0f;
    CHECK(texture_lambda(s, 0.0f) == -16.0f);
    s.lod_bias = 0.0f;
    s.min_lod = 0.5f;
    s.max_lod = 2.0f;
    CHECK(texture_lambda(s, -3.0f) == 0.5f);
    CHECK(texture_lambda(s, 1.0f) == 1.0f);
    CHECK(texture_lambda(s, 7.0f) == 2.0f);
    CHECK(texture_lambda(s, std::nanf("")) == 0.5f);
}

TEST_CASE("mip level selection from derivatives: exact power-of-two minification") {
    // 8×8 with constant levels 1, 2, 4, 8 (4×4, 2×2, 1×1): the value names the level read.
    Texture2D<float> tex;
    for (int d = 0; d < 4; ++d) tex.levels.push_back(Image2D<float>(8 >> d, 8 >> d, static_cast<float>(1 << d)));
    for (const Filter min : {Filter::nearest_mipmap_nearest, Filter::linear_mipmap_nearest,
                             Filter::nearest_mipmap_linear, Filter::linear_mipmap_linear}) {
        INFO("min filter " << static_cast<int>(min));
        const Sampler s = make_sampler(min, Filter::nearest, Wrap::repeat);
        for (int k = 0; k <= 5; ++k) {
            INFO("screen step = 2^" << k << " texels");
            const float d = static_cast<float>(1 << k) / 8.0f;  // ds/dx: 2^k texels per pixel → λ = k
            const float want = static_cast<float>(1 << std::min(k, 3));
            CHECK(red(texture_grad(tex, s, {0.3f, 0.6f}, {d, 0.0f}, {0.0f, d})) == want);
            CHECK(red(texture_grad(tex, s, {0.3f, 0.6f}, {0.0f, d}, {d * 0.5f, 0.0f})) == want);  // either axis
        }
        // Magnification (λ = −1) reads level 0 with the magnification filter.
        CHECK(red(texture_grad(tex, s, {0.3f, 0.6f}, {0.0625f, 0.0f}, {0.0f, 0.0625f})) == 1.0f);
    }
    // Non-mipmapped minification filters read level 0 at any λ.
    for (const Filter min : {Filter::nearest, Filter::linear})
        CHECK(red(texture_lod(tex, make_sampler(min, Filter::nearest), {0.3f, 0.6f}, 3.0f)) == 1.0f);
}

TEST_CASE("*_MIPMAP_NEAREST: d = ceil(lambda + 1/2) - 1, clamped to [0, q]") {
    CHECK(mip_level_nearest(-2.0f, 3) == 0);
    CHECK(mip_level_nearest(0.5f, 3) == 0);
    CHECK(mip_level_nearest(0.5001f, 3) == 1);
    CHECK(mip_level_nearest(1.0f, 3) == 1);
    CHECK(mip_level_nearest(1.5f, 3) == 1);  // halves round down
    CHECK(mip_level_nearest(1.5001f, 3) == 2);
    CHECK(mip_level_nearest(3.5f, 3) == 3);
    CHECK(mip_level_nearest(3.5001f, 3) == 3);
    CHECK(mip_level_nearest(900.0f, 3) == 3);

    const Texture2D<float> tex = ramp_mipmapped();
    const glm::vec2 st(0.4375f, 0.6875f);
    // LINEAR within the chosen level: level 0 → 10.25; level 1 (u − ½ = 0.375, v − ½ = 0.875)
    // → 100 + 0.375 + 2·0.875 = 102.125; level 2 → 200.
    const Sampler lmn = make_sampler(Filter::linear_mipmap_nearest, Filter::linear);
    CHECK(red(texture_lod(tex, lmn, st, 0.5f)) == 10.25f);
    CHECK(red(texture_lod(tex, lmn, st, 0.75f)) == 102.125f);
    CHECK(red(texture_lod(tex, lmn, st, 1.5f)) == 102.125f);
    CHECK(red(texture_lod(tex, lmn, st, 1.625f)) == 200.0f);
    CHECK(red(texture_lod(tex, lmn, st, 1000.0f)) == 200.0f);
    // NEAREST within the level: level 1 texel (⌊0.875⌋, ⌊1.375⌋) = (0, 1) → 102.
    const Sampler nmn = make_sampler(Filter::nearest_mipmap_nearest, Filter::nearest);
    CHECK(red(texture_lod(tex, nmn, st, 0.25f)) == 9.0f);
    CHECK(red(texture_lod(tex, nmn, st, 1.0f)) == 102.0f);
}

TEST_CASE("*_MIPMAP_LINEAR (trilinear): levels floor(lambda) and floor(lambda) + 1, weight frac(lambda)") {
    const Texture2D<float> tex = ramp_mipmapped();
    const glm::vec2 st(0.4375f, 0.6875f);
    const Sampler lml = make_sampler(Filter::linear_mipmap_linear, Filter::nearest);
    CHECK(red(texture_lod(tex, lml, st, 0.5f)) == 56.1875f);    // ½·10.25 + ½·102.125
    CHECK(red(texture_lod(tex, lml, st, 0.25f)) == 33.21875f);  // ¾·10.25 + ¼·102.125
    CHECK(red(texture_lod(tex, lml, st, 1.0f)) == 102.125f);
    CHECK(red(texture_lod(tex, lml, st, 1.5f)) == 151.0625f);  // ½·102.125 + ½·200
    CHECK(red(texture_lod(tex, lml, st, 2.0f)) == 200.0f);     // λ ≥ q: level q alone
    CHECK(red(texture_lod(tex, lml, st, 50.0f)) == 200.0f);
    // NEAREST_MIPMAP_LINEAR: texel 9 on level 0, 102 on level 1.
    const Sampler nml = make_sampler(Filter::nearest_mipmap_linear, Filter::nearest);
    CHECK(red(texture_lod(tex, nml, st, 0.25f)) == 32.25f);  // ¾·9 + ¼·102
    // From derivatives: ds/dx = 2^0.5 / 4 per pixel → λ = ½ (up to rounding of the log).
    const float d = std::sqrt(2.0f) / 4.0f;
    CHECK(red(texture_grad(tex, lml, st, {d, 0.0f}, {0.0f, d})) == doctest::Approx(56.1875f).epsilon(1e-5));
}

TEST_CASE("magnification when lambda <= c, and the c = 0.5 rule of section 8.15") {
    const Texture2D<float> tex = ramp_mipmapped();
    const glm::vec2 st(0.4375f, 0.6875f);  // NEAREST on level 0 → 9, LINEAR → 10.25
    // c = 0: λ ≤ 0 is magnification (the magnification filter on level 0), λ > 0 minification.
    const Sampler s = make_sampler(Filter::linear, Filter::nearest);
    CHECK(red(texture_lod(tex, s, st, -1.0f)) == 9.0f);
    CHECK(red(texture_lod(tex, s, st, 0.0f)) == 9.0f);
    CHECK(red(texture_lod(tex, s, st, 0.01f)) == 10.25f);
    CHECK(magnification_switch_point(s) == 0.0f);

    // rasterkit's default is c = 0 always, as llvmpipe does.
    CHECK(magnification_switch_point(make_sampler(Filter::nearest_mipmap_nearest, Filter::linear)) == 0.0f);

    // With the rule on: c = 0.5 when mag = LINEAR and min = NEAREST_MIPMAP_NEAREST or
    // NEAREST_MIPMAP_LINEAR.
    const auto with_rule = [](Sampler s) {
        s.half_switch_over = true;
        return s;
    };
    Sampler nmn = with_rule(make_sampler(Filter::nearest_mipmap_nearest, Filter::linear));
    CHECK(magnification_switch_point(nmn) == 0.5f);
    CHECK(red(texture_lod(tex, nmn, st, 0.25f)) == 10.25f);    // magnified: LINEAR on level 0
    CHECK(red(texture_lod(tex, nmn, st, 0.5f)) == 10.25f);     // λ = c is still magnification
    CHECK(red(texture_lod(tex, nmn, st, 0.5001f)) == 102.0f);  // minified: NEAREST on level 1
    Sampler nml = with_rule(make_sampler(Filter::nearest_mipmap_linear, Filter::linear));
    CHECK(magnification_switch_point(nml) == 0.5f);
    CHECK(red(texture_lod(tex, nml, st, 0.25f)) == 10.25f);  // with c = 0 it would be ¾·9 + ¼·102
    CHECK(red(texture_lod(tex, nml, st, 0.75f)) == 78.75f);  // minified: levels 0 and 1, ¼·9 + ¾·102
    // The rule does not apply to the LINEAR_MIPMAP_* filters or to a NEAREST magnification filter.
    CHECK(magnification_switch_point(with_rule(make_sampler(Filter::linear_mipmap_nearest, Filter::linear))) == 0.0f);
    CHECK(magnification_switch_point(with_rule(make_sampler(Filter::linear_mipmap_linear, Filter::linear))) == 0.0f);
    CHECK(magnification_switch_point(with_rule(make_sampler(Filter::nearest_mipmap_nearest, Filter::nearest))) ==
          0.0f);
    CHECK_FALSE(select_mip(with_rule(make_sampler(Filter::linear_mipmap_nearest, Filter::linear)), 3, 0.25f).magnified);
    CHECK(select_mip(nmn, 3, 0.25f).magnified);

    // half_switch_over = false: c = 0 always (what llvmpipe does).
    nmn.half_switch_over = false;
    nml.half_switch_over = false;
    CHECK(magnification_switch_point(nmn) == 0.0f);
    CHECK(red(texture_lod(tex, nmn, st, 0.25f)) == 9.0f);     // minified: NEAREST on level 0
    CHECK(red(texture_lod(tex, nml, st, 0.25f)) == 32.25f);   // ¾·9 + ¼·102
    CHECK(red(texture_lod(tex, nmn, st, 0.0f)) == 10.25f);    // λ = 0 is still magnification
}

// ---- Projective lookups ------------------------------------------------------------------------

TEST_CASE("texture_proj_lod equals texture_lod at st = stq.xy / q") {
    const Texture2D<float> tex = ramp_mipmapped();
    const Sampler s = make_sampler(Filter::linear_mipmap_linear, Filter::linear, Wrap::repeat);
    // By hand: (0.875, 1.375, 2) → (0.4375, 0.6875), LINEAR on level 0 → 10.25.
    CHECK(red(texture_proj_lod(tex, s, {0.875f, 1.375f, 2.0f}, 0.0f)) == 10.25f);
    CHECK(red(texture_proj_lod(tex, s, {-0.4375f, -0.6875f, -1.0f}, 0.0f)) == 10.25f);
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> coord(-3.0f, 3.0f), q(0.25f, 4.0f), lod(-1.0f, 3.0f);
    for (int n = 0; n < 500; ++n) {
        const float qq = (n % 2 ? 1.0f : -1.0f) * q(rng);
        const glm::vec3 stq(random_vec<2>(coord, rng), qq);
        const float l = lod(rng);
        const glm::vec4 a = texture_proj_lod(tex, s, stq, l);
        const glm::vec4 b = texture_lod(tex, s, {stq.x / stq.z, stq.y / stq.z}, l);
        INFO("stq = " << stq.x << ", " << stq.y << ", " << stq.z << "; lod " << l);
        CHECK(a == b);
    }
}

// ---- Building textures ---------------------------------------------------------------------------

TEST_CASE("texture_from_rgba8: flips rows, decodes sRGB colour, keeps alpha linear") {
    // 2×2, top row first as files store it.
    const std::uint8_t data[] = {
        255, 0, 0, 255, /**/ 0, 255, 0, 128,   // top row: red, green (alpha 128)
        0, 10, 128, 0, /**/ 255, 255, 255, 255,  // bottom row: (0, 10, 128, 0), white
    };
    const double dec10 = 10.0 / 255.0 / 12.92;                               // linear segment
    const double dec128 = std::pow((128.0 / 255.0 + 0.055) / 1.055, 2.4);  // power segment
    const double dec255 = 1.0;

    const Texture2D<glm::vec4> srgb = texture_from_rgba8(data, 2, 2, true);
    REQUIRE(srgb.level_count() == 1);
    REQUIRE(srgb.width() == 2);
    REQUIRE(srgb.height() == 2);
    const Image2D<glm::vec4>& l = srgb.levels[0];
    // Row 0 (t = 0) is the file's bottom row.
    CHECK(l.at(0, 0).r == 0.0f);
    CHECK(l.at(0, 0).g == doctest::Approx(dec10).epsilon(1e-6));
    CHECK(l.at(0, 0).b == doctest::Approx(dec128).epsilon(1e-6));
    CHECK(l.at(0, 0).a == 0.0f);
    CHECK(l.at(1, 0) == glm::vec4(1.0f));
    CHECK(l.at(0, 1).r == static_cast<float>(dec255));
    CHECK(l.at(0, 1).g == 0.0f);
    CHECK(l.at(1, 1).g == 1.0f);
    CHECK(l.at(1, 1).a == 128.0f / 255.0f);  // alpha is linear: c / 255
    CHECK(dec128 == doctest::Approx(0.2158605).epsilon(1e-6));  // the well-known value

    const Texture2D<glm::vec4> lin = texture_from_rgba8(data, 2, 2, false);
    CHECK(lin.levels[0].at(0, 0).g == 10.0f / 255.0f);
    CHECK(lin.levels[0].at(0, 0).b == 128.0f / 255.0f);
    CHECK(lin.levels[0].at(1, 1).a == 128.0f / 255.0f);

    CHECK_THROWS(texture_from_rgba8(data, 0, 2, false));
}

TEST_CASE("generate_mipmaps: 2x2 box filter, floor-halved sizes, clamping where a side is 1") {
    Texture2D<float> tex;
    tex.levels.push_back(ramp4x4());
    tex.levels.push_back(Image2D<float>(3, 3, -1.0f));  // replaced
    generate_mipmaps(tex);
    REQUIRE(tex.level_count() == 3);
    REQUIRE(tex.levels[1].width == 2);
    REQUIRE(tex.levels[1].height == 2);
    CHECK(tex.levels[1].at(0, 0) == 2.5f);   // mean(0, 1, 4, 5)
    CHECK(tex.levels[1].at(1, 0) == 4.5f);   // mean(2, 3, 6, 7)
    CHECK(tex.levels[1].at(0, 1) == 10.5f);  // mean(8, 9, 12, 13)
    CHECK(tex.levels[1].at(1, 1) == 12.5f);
    CHECK(tex.levels[2].at(0, 0) == 7.5f);

    // 5×3 (texel i + 5j) → 2×1 → 1×1. Level 1 reads columns 0..3 and rows 0..1.
    Texture2D<float> odd;
    Image2D<float> img(5, 3);
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 5; ++i) img.at(i, j) = static_cast<float>(i + 5 * j);
    odd.levels.push_back(img);
    generate_mipmaps(odd);
    REQUIRE(odd.level_count() == 3);
    CHECK(odd.levels[1].width == 2);
    CHECK(odd.levels[1].height == 1);
    CHECK(odd.levels[1].at(0, 0) == 3.0f);  // mean(0, 1, 5, 6)
    CHECK(odd.levels[1].at(1, 0) == 5.0f);  // mean(2, 3, 7, 8)
    CHECK(odd.levels[2].width == 1);
    CHECK(odd.levels[2].at(0, 0) == 4.0f);  // height 1: rows clamp, mean(3, 5, 3, 5)

    // 1×4 column 0, 1, 2, 3 → 1×2 → 1×1: the single column is averaged with itself.
    Texture2D<float> column;
    Image2D<float> col(1, 4);
    for (int j = 0; j < 4; ++j) col.at(0, j) = static_cast<float>(j);
    column.levels.push_back(col);
    generate_mipmaps(column);
    REQUIRE(column.level_count() == 3);
    CHECK(column.levels[1].at(0, 0) == 0.5f);
    CHECK(column.levels[1].at(0, 1) == 2.5f);
    CHECK(column.levels[2].at(0, 0) == 1.5f);

    // 8×2 → 4×1 → 2×1 → 1×1; RGBA works the same.
    Texture2D<glm::vec4> wide;
    wide.levels.push_back(Image2D<glm::vec4>(8, 2, glm::vec4(0.25f, 0.5f, 1.0f, 0.75f)));
    generate_mipmaps(wide);
    REQUIRE(wide.level_count() == 4);
    CHECK(wide.levels[3].width == 1);
    CHECK(wide.levels[3].height == 1);
    CHECK(wide.levels[3].at(0, 0) == glm::vec4(0.25f, 0.5f, 1.0f, 0.75f));

    Texture2D<float> empty;
    generate_mipmaps(empty);
    CHECK(empty.levels.empty());
}

TEST_CASE("an empty (incomplete) texture samples as (0, 0, 0, 1)") {
    const Texture2D<glm::vec4> tex;
    const Sampler s;
    CHECK(texture_lod(tex, s, {0.5f, 0.5f}, 0.0f) == glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    CHECK(texture_grad(tex, s, {0.5f, 0.5f}, {0.1f, 0.0f}, {0.0f, 0.1f}) == glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
}

// ---- Against a real GL (Mesa llvmpipe through the oracle) -------------------------------------

namespace {

// 8×8 RGBA32F with a full chain of 4 levels of random texels, the same for both sides.
Texture2D<glm::vec4> random_texture(std::mt19937& rng) {
    std::uniform_real_distribution<float> value(0.0f, 1.0f);
    Texture2D<glm::vec4> tex;
    for (int d = 0; d < 4; ++d) {
        Image2D<glm::vec4> level(8 >> d, 8 >> d);
        for (glm::vec4& t : level.texels) t = {value(rng), value(rng), value(rng), value(rng)};
        tex.levels.push_back(level);
    }
    return tex;
}

oracle::GlTexture to_gl(const Texture2D<glm::vec4>& tex, const Sampler& s) {
    oracle::GlTexture g;
    g.width = tex.width();
    g.height = tex.height();
    for (const Image2D<glm::vec4>& level : tex.levels) g.levels.emplace_back(level.texels.begin(), level.texels.end());
    g.wrap_s = gl_wrap(s.wrap_s);
    g.wrap_t = gl_wrap(s.wrap_t);
    g.min_filter = gl_filter(s.min_filter);
    g.mag_filter = gl_filter(s.mag_filter);
    g.border_color = s.border_color;
    return g;
}

}  // namespace

TEST_CASE("agrees with llvmpipe: every wrap mode x every filter, textureLod and textureProj") {
    // Random coordinates in [−2.5, 3.5] (every wrap region, both signs) and LODs away from the
    // points where GL lets implementations differ: llvmpipe uses c = 0 (so half_switch_over is
    // off here) and rounds a *_MIPMAP_NEAREST level's halves differently, so no λ has frac(λ) = ½.
    std::mt19937 rng(2024);
    const Texture2D<glm::vec4> tex = random_texture(rng);
    std::uniform_real_distribution<float> coord(-2.5f, 3.5f), q(0.5f, 3.0f);
    const float lods[] = {-1.3f, -0.2f, 0.0f, 0.2f, 0.35f, 0.7f, 1.2f, 1.8f, 2.3f, 3.6f, 6.0f};
    constexpr Wrap wraps[] = {Wrap::repeat, Wrap::mirrored_repeat, Wrap::clamp_to_edge, Wrap::clamp_to_border};
    constexpr Filter mins[] = {Filter::nearest, Filter::linear, Filter::nearest_mipmap_nearest,
                               Filter::linear_mipmap_nearest, Filter::nearest_mipmap_linear,
                               Filter::linear_mipmap_linear};
    int lookups = 0;
    double worst = 0.0;
    for (const Wrap ws : wraps)
        for (const Wrap wt : wraps)
            for (const Filter min : mins)
                for (const Filter mag : {Filter::nearest, Filter::linear}) {
                    Sampler s = make_sampler(min, mag);
                    s.wrap_s = ws;
                    s.wrap_t = wt;
                    s.border_color = {0.25f, 0.5f, 0.75f, 0.125f};
                    s.half_switch_over = false;
                    std::vector<oracle::GlSample> samples;
                    for (const float lod : lods)
                        for (int n = 0; n < 12; ++n) {
                            oracle::GlSample g;
                            g.uv = {coord(rng), coord(rng)};
                            g.lod = lod;
                            if (n % 3 == 2) {  // textureProj at lod 0, uv·q / q
                                g.kind = oracle::GlSample::Kind::texture_proj;
                                g.q = q(rng);
                                g.lod = 0.0f;
                            }
                            samples.push_back(g);
                        }
                    const std::vector<glm::vec4> want = gl().sample(to_gl(tex, s), samples);
                    REQUIRE(want.size() == samples.size());
                    for (std::size_t k = 0; k < samples.size(); ++k) {
                        const oracle::GlSample& g = samples[k];
                        const glm::vec4 got =
                            g.kind == oracle::GlSample::Kind::texture_proj
                                ? texture_proj_lod(tex, s, glm::vec3(g.uv * g.q, g.q), 0.0f)
                                : texture_lod(tex, s, g.uv, g.lod);
                        INFO("wrap " << static_cast<int>(ws) << "/" << static_cast<int>(wt) << ", min "
                                     << static_cast<int>(min) << ", mag " << static_cast<int>(mag) << ", uv "
                                     << g.uv.x << ", " << g.uv.y << ", lod " << g.lod << ", q " << g.q);
                        for (int i = 0; i < 4; ++i) {
                            INFO("component " << i << ": rasterkit " << got[i] << ", GL " << want[k][i]);
                            CHECK(std::abs(got[i] - want[k][i]) <= 1e-5f);
                            worst = std::max(worst, static_cast<double>(std::abs(got[i] - want[k][i])));
                        }
                        ++lookups;
                    }
                }
    MESSAGE(lookups << " lookups compared with llvmpipe; largest difference " << worst);
}

TEST_CASE("agrees with llvmpipe: textureGrad with axis-aligned derivatives, and R32F") {
    // Axis-aligned derivatives, so ρ is the same whether computed exactly (here) or with GL's
    // permitted max-of-components approximation. llvmpipe's log2 is a fast approximation, so
    // λ can differ slightly: *_MIPMAP_NEAREST is compared at λ away from level boundaries, and
    // *_MIPMAP_LINEAR (whose result moves continuously with λ) at integer λ.
    std::mt19937 rng(99);
    const Texture2D<glm::vec4> tex = random_texture(rng);
    std::uniform_real_distribution<float> coord(-1.5f, 2.5f);
    Sampler s = make_sampler(Filter::linear_mipmap_linear, Filter::linear, Wrap::repeat);
    s.half_switch_over = false;
    const auto grad_samples = [&](std::initializer_list<float> lambdas) {
        std::vector<oracle::GlSample> samples;
        for (const float lambda : lambdas)
            for (int n = 0; n < 20; ++n) {
                oracle::GlSample g;
                g.kind = oracle::GlSample::Kind::texture_grad;
                g.uv = {coord(rng), coord(rng)};
                const float d = std::exp2(lambda) / 8.0f;  // texels per pixel = 2^λ
                if (n % 2) {
                    g.dPdx = {d, 0.0f};
                    g.dPdy = {0.0f, d * 0.5f};
                } else {
                    g.dPdx = {0.0f, d * 0.25f};
                    g.dPdy = {-d, 0.0f};
                }
                samples.push_back(g);
            }
        return samples;
    };
    const auto compare = [&](Filter min, const std::vector<oracle::GlSample>& samples) {
        s.min_filter = min;
        const std::vector<glm::vec4> want = gl().sample(to_gl(tex, s), samples);
        REQUIRE(want.size() == samples.size());
        for (std::size_t k = 0; k < samples.size(); ++k) {
            const glm::vec4 got = texture_grad(tex, s, samples[k].uv, samples[k].dPdx, samples[k].dPdy);
            INFO("min " << static_cast<int>(min) << ", uv " << samples[k].uv.x << ", " << samples[k].uv.y
                        << ", dPdx " << samples[k].dPdx.x << ", " << samples[k].dPdx.y);
            for (int i = 0; i < 4; ++i) CHECK(std::abs(got[i] - want[k][i]) <= 1e-4f);
        }
    };
    const auto off_boundary = grad_samples({-0.7f, 0.3f, 0.8f, 1.2f, 2.2f, 2.8f, 4.0f});
    compare(Filter::nearest_mipmap_nearest, off_boundary);
    compare(Filter::linear_mipmap_nearest, off_boundary);
    const auto integer = grad_samples({-1.0f, 1.0f, 2.0f, 3.0f, 5.0f});
    compare(Filter::linear_mipmap_linear, integer);
    compare(Filter::nearest_mipmap_linear, integer);

    // R32F: a single channel returned as (r, 0, 0, 1) by both.
    Texture2D<float> r;
    Image2D<float> img(4, 4);
    std::uniform_real_distribution<float> value(-2.0f, 2.0f);
    for (float& t : img.texels) t = value(rng);
    r.levels.push_back(img);
    oracle::GlTexture g;
    g.format = oracle::TexelFormat::r32f;
    g.width = g.height = 4;
    g.levels.emplace_back();
    for (const float t : img.texels) g.levels[0].push_back({t, 0.0f, 0.0f, 0.0f});
    const Sampler rs = make_sampler(Filter::linear, Filter::linear, Wrap::mirrored_repeat);
    g.wrap_s = g.wrap_t = gl_wrap(rs.wrap_s);
    g.min_filter = g.mag_filter = gl_filter(Filter::linear);
    std::vector<oracle::GlSample> rsamples;
    for (int n = 0; n < 50; ++n) {
        oracle::GlSample p;
        p.uv = {coord(rng), coord(rng)};
        rsamples.push_back(p);
    }
    const std::vector<glm::vec4> want = gl().sample(g, rsamples);
    for (std::size_t k = 0; k < rsamples.size(); ++k) {
        const glm::vec4 got = texture_lod(r, rs, rsamples[k].uv, 0.0f);
        for (int i = 0; i < 4; ++i) CHECK(std::abs(got[i] - want[k][i]) <= 1e-5f);
    }
}
