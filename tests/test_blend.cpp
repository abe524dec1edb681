// Tests of the blend unit (raster/blend.*) and the colour conversions it uses (raster/color.*).
//
// The reference here is written again from the spec, in double precision: GL 4.5 table 17.1
// (equations) and table 17.2 + ARB_blend_func_extended (factors) as a table of (R, G, B, A)
// rows, §17.3.6 clamping for unorm targets, §2.3.5 unorm conversion, §8.24 / §17.3.7 sRGB. It
// never calls the implementation's factor or equation functions.
//
// Float targets are compared for exact equality. That is sound because every input is a dyadic
// rational with few bits (multiples of 1/8 or 1/256 of small magnitude): every product and sum
// in the blend is then exactly representable in float, so any evaluation order (and FMA
// contraction, which -march=native allows) gives the one exact result, and the double
// reference equals it. The test asserts that exactness of the reference too.
//
// The last test runs every state through Mesa llvmpipe (tests/oracle) as well.
#include "raster/blend.h"
#include "raster/color.h"

#include <doctest/doctest.h>

#include <cstring>

#include "mirror_draw.h"  // the oracle, gl() and the GL enum mappings
#include "random_draws.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

using namespace rk;
using namespace rk::test;

namespace rk {
// For doctest's failure messages.
std::ostream& operator<<(std::ostream& o, const Rgba8& c) {
    return o << "Rgba8(" << int(c.r) << ", " << int(c.g) << ", " << int(c.b) << ", " << int(c.a) << ")";
}
}  // namespace rk

namespace {

constexpr BlendEquation all_equations[] = {BlendEquation::add, BlendEquation::subtract,
                                           BlendEquation::reverse_subtract, BlendEquation::min,
                                           BlendEquation::max};
constexpr BlendFactor all_factors[] = {
    BlendFactor::zero,
    BlendFactor::one,
    BlendFactor::src_color,
    BlendFactor::one_minus_src_color,
    BlendFactor::dst_color,
    BlendFactor::one_minus_dst_color,
    BlendFactor::src_alpha,
    BlendFactor::one_minus_src_alpha,
    BlendFactor::dst_alpha,
    BlendFactor::one_minus_dst_alpha,
    BlendFactor::constant_color,
    BlendFactor::one_minus_constant_color,
    BlendFactor::constant_alpha,
    BlendFactor::one_minus_constant_alpha,
    BlendFactor::src_alpha_saturate,
    BlendFactor::src1_color,
    BlendFactor::one_minus_src1_color,
    BlendFactor::src1_alpha,
    BlendFactor::one_minus_src1_alpha,
};
constexpr int equation_count = 5;
constexpr int factor_count = 19;

const char* factor_name(BlendFactor f) {
    constexpr const char* names[] = {"ZERO",
                                     "ONE",
                                     "SRC_COLOR",
                                     "ONE_MINUS_SRC_COLOR",
                                     "DST_COLOR",
                                     "ONE_MINUS_DST_COLOR",
                                     "SRC_ALPHA",
                                     "ONE_MINUS_SRC_ALPHA",
                                     "DST_ALPHA",
                                     "ONE_MINUS_DST_ALPHA",
                                     "CONSTANT_COLOR",
                                     "ONE_MINUS_CONSTANT_COLOR",
                                     "CONSTANT_ALPHA",
                                     "ONE_MINUS_CONSTANT_ALPHA",
                                     "SRC_ALPHA_SATURATE",
                                     "SRC1_COLOR",
                                     "ONE_MINUS_SRC1_COLOR",
                                     "SRC1_ALPHA",
                                     "ONE_MINUS_SRC1_ALPHA"};
    return names[static_cast<int>(f)];
}
const char* equation_name(BlendEquation e) {
    constexpr const char* names[] = {"FUNC_ADD", "FUNC_SUBTRACT", "FUNC_REVERSE_SUBTRACT", "MIN", "MAX"};
    return names[static_cast<int>(e)];
}

std::string describe(const BlendState& s) {
    std::ostringstream o;
    o << "rgb " << equation_name(s.equation_rgb) << "(" << factor_name(s.src_factor_rgb) << ", "
      << factor_name(s.dst_factor_rgb) << ")  alpha " << equation_name(s.equation_alpha) << "("
      << factor_name(s.src_factor_alpha) << ", " << factor_name(s.dst_factor_alpha) << ")";
    return o.str();
}

// ---- The reference, in double, written from the spec tables -----------------------------------

using D4 = std::array<double, 4>;

D4 d4(glm::vec4 v) { return {v.r, v.g, v.b, v.a}; }

struct RefIn {
    D4 s0, s1, d, c;  // Source Color 0, Source Color 1, destination, constant colour
};

// Table 17.2 (+ ARB_blend_func_extended): one row per factor, giving (S_R, S_G, S_B, S_A).
D4 ref_factor(BlendFactor f, const RefIn& in) {
    const D4& s0 = in.s0;
    const D4& s1 = in.s1;
    const D4& d = in.d;
    const D4& c = in.c;
    switch (f) {
        case BlendFactor::zero: return {0, 0, 0, 0};
        case BlendFactor::one: return {1, 1, 1, 1};
        case BlendFactor::src_color: return {s0[0], s0[1], s0[2], s0[3]};
        case BlendFactor::one_minus_src_color: return {1 - s0[0], 1 - s0[1], 1 - s0[2], 1 - s0[3]};
        case BlendFactor::dst_color: return {d[0], d[1], d[2], d[3]};
        case BlendFactor::one_minus_dst_color: return {1 - d[0], 1 - d[1], 1 - d[2], 1 - d[3]};
        case BlendFactor::src_alpha: return {s0[3], s0[3], s0[3], s0[3]};
        case BlendFactor::one_minus_src_alpha: return {1 - s0[3], 1 - s0[3], 1 - s0[3], 1 - s0[3]};
        case BlendFactor::dst_alpha: return {d[3], d[3], d[3], d[3]};
        case BlendFactor::one_minus_dst_alpha: return {1 - d[3], 1 - d[3], 1 - d[3], 1 - d[3]};
        case BlendFactor::constant_color: return {c[0], c[1], c[2], c[3]};
        case BlendFactor::one_minus_constant_color: return {1 - c[0], 1 - c[1], 1 - c[2], 1 - c[3]};
        case BlendFactor::constant_alpha: return {c[3], c[3], c[3], c[3]};
        case BlendFactor::one_minus_constant_alpha: return {1 - c[3], 1 - c[3], 1 - c[3], 1 - c[3]};
        case BlendFactor::src_alpha_saturate: {
            const double f_sat = s0[3] < 1 - d[3] ? s0[3] : 1 - d[3];  // f = min(As0, 1 − Ad)
            return {f_sat, f_sat, f_sat, 1};
        }
        case BlendFactor::src1_color: return {s1[0], s1[1], s1[2], s1[3]};
        case BlendFactor::one_minus_src1_color: return {1 - s1[0], 1 - s1[1], 1 - s1[2], 1 - s1[3]};
        case BlendFactor::src1_alpha: return {s1[3], s1[3], s1[3], s1[3]};
        case BlendFactor::one_minus_src1_alpha: return {1 - s1[3], 1 - s1[3], 1 - s1[3], 1 - s1[3]};
    }
    FAIL("unknown factor");
    return {};
}

// Table 17.1 for one component.
double ref_equation(BlendEquation e, double s, double d, double sf, double df) {
    switch (e) {
        case BlendEquation::add: return s * sf + d * df;
        case BlendEquation::subtract: return s * sf - d * df;
        case BlendEquation::reverse_subtract: return d * df - s * sf;
        case BlendEquation::min: return s < d ? s : d;
        case BlendEquation::max: return s > d ? s : d;
    }
    FAIL("unknown equation");
    return 0;
}

// R, G, B take the RGB equation and the RGB factors' R, G, B; A takes the alpha equation and the
// alpha factors' A.
D4 ref_blend(const BlendState& st, const RefIn& in) {
    const D4 sf_rgb = ref_factor(st.src_factor_rgb, in), df_rgb = ref_factor(st.dst_factor_rgb, in);
    const D4 sf_a = ref_factor(st.src_factor_alpha, in), df_a = ref_factor(st.dst_factor_alpha, in);
    D4 r{};
    for (int i = 0; i < 3; ++i) r[i] = ref_equation(st.equation_rgb, in.s0[i], in.d[i], sf_rgb[i], df_rgb[i]);
    r[3] = ref_equation(st.equation_alpha, in.s0[3], in.d[3], sf_a[3], df_a[3]);
    return r;
}

double clamp01(double x) { return x < 0 ? 0 : x > 1 ? 1 : x; }
D4 clamp01(D4 v) {
    for (double& x : v) x = clamp01(x);
    return v;
}
// §8.24 and §17.3.7, in double (exponent 1/2.4).
double ref_srgb_decode(double cs) { return cs <= 0.04045 ? cs / 12.92 : std::pow((cs + 0.055) / 1.055, 2.4); }
double ref_srgb_encode(double cl) {
    if (cl <= 0) return 0;
    if (cl < 0.0031308) return 12.92 * cl;
    if (cl < 1) return 1.055 * std::pow(cl, 1 / 2.4) - 0.055;
    return 1;
}

// The GL result for an RGBA8 / SRGB8_ALPHA8 target before the final rounding: sources and
// constant clamped, destination c/255 (sRGB-decoded), blended, clamped, sRGB-encoded; times 255.
D4 ref_unorm8_scaled(const BlendState& st, glm::vec4 s0, glm::vec4 s1, Rgba8 dst, bool srgb) {
    RefIn in{clamp01(d4(s0)), clamp01(d4(s1)), {dst.r / 255.0, dst.g / 255.0, dst.b / 255.0, dst.a / 255.0},
             clamp01(d4(st.constant_color))};
    if (srgb)
        for (int i = 0; i < 3; ++i) in.d[i] = ref_srgb_decode(in.d[i]);
    D4 r = st.enabled ? clamp01(ref_blend(st, in)) : in.s0;
    if (srgb)
        for (int i = 0; i < 3; ++i) r[i] = ref_srgb_encode(r[i]);
    for (double& x : r) x *= 255.0;
    return r;
}

std::array<int, 4> bytes(Rgba8 c) { return {c.r, c.g, c.b, c.a}; }

BlendState make_state(BlendEquation eq_rgb, BlendFactor src_rgb, BlendFactor dst_rgb, BlendEquation eq_a,
                      BlendFactor src_a, BlendFactor dst_a, glm::vec4 constant = glm::vec4(0.0f)) {
    BlendState s;
    s.enabled = true;
    s.equation_rgb = eq_rgb;
    s.src_factor_rgb = src_rgb;
    s.dst_factor_rgb = dst_rgb;
    s.equation_alpha = eq_a;
    s.src_factor_alpha = src_a;
    s.dst_factor_alpha = dst_a;
    s.constant_color = constant;
    return s;
}

BlendState func(BlendFactor src, BlendFactor dst, glm::vec4 constant = glm::vec4(0.0f)) {
    return make_state(BlendEquation::add, src, dst, BlendEquation::add, src, dst, constant);
}

// Every equation × source factor × destination factor for RGB; the alpha channel gets the
// triple shifted by (2, 5, 11) indices, so every triple occurs for alpha too, paired with a
// different RGB triple (which also catches RGB and alpha state being mixed up).
template <class F>
void for_each_state(glm::vec4 constant, F&& f) {
    for (int e = 0; e < equation_count; ++e)
        for (int s = 0; s < factor_count; ++s)
            for (int d = 0; d < factor_count; ++d)
                f(make_state(all_equations[e], all_factors[s], all_factors[d], all_equations[(e + 2) % equation_count],
                             all_factors[(s + 5) % factor_count], all_factors[(d + 11) % factor_count], constant));
}

struct FloatCase {
    glm::vec4 src0, src1, dst, constant;
};

// Dyadic inputs (multiples of 1/8 in [−1, 2]): outside [0, 1] on purpose, because float
// targets must not clamp anything; alpha pairs cover both branches of SRC_ALPHA_SATURATE.
const FloatCase float_cases[] = {
    {{0.75f, -0.5f, 1.5f, 0.25f}, {0.5f, 2.0f, -0.25f, 0.75f}, {0.25f, 1.25f, -1.0f, 0.5f}, {1.75f, 0.5f, -0.5f, 0.25f}},
    {{0.5f, 0.25f, 1.0f, 0.75f}, {0.125f, 0.375f, 0.625f, 0.875f}, {0.75f, 0.25f, 0.5f, 0.375f}, {0.25f, 0.75f, 0.5f, 0.625f}},
    {{-0.25f, 0.5f, 2.0f, 1.5f}, {1.0f, -1.0f, 0.5f, -0.5f}, {1.0f, 0.0f, 0.75f, 1.25f}, {0.0f, 1.0f, 0.25f, -0.75f}},
    {{0.125f, 0.875f, 0.0f, 0.0f}, {0.25f, 0.0f, 1.0f, 1.0f}, {0.625f, 0.125f, 1.0f, 1.0f}, {0.375f, 0.625f, 0.875f, 1.0f}},
};

}  // namespace

// ---- Colour conversions (raster/color.*) ------------------------------------------------------

TEST_CASE("unorm8 conversion follows GL 4.5 §2.3.5") {
    for (int c = 0; c < 256; ++c) {
        INFO("c = " << c);
        CHECK(unorm8_to_float(static_cast<std::uint8_t>(c)) == static_cast<float>(c / 255.0));  // f = c / 255
        CHECK(float_to_unorm8(static_cast<float>(c / 255.0)) == c);                             // round trip
        // Just inside the rounding interval [c − ½, c + ½) / 255 of c.
        if (c > 0) CHECK(float_to_unorm8(static_cast<float>((c - 0.49) / 255.0)) == c);
        if (c < 255) CHECK(float_to_unorm8(static_cast<float>((c + 0.49) / 255.0)) == c);
    }
    CHECK(float_to_unorm8(-1.0f) == 0);
    CHECK(float_to_unorm8(2.0f) == 255);
    CHECK(float_to_unorm8(std::nanf("")) == 0);
    CHECK(float_to_unorm8(0.25f) == 64);  // 63.75
}

TEST_CASE("float_to_unorm8 rounds as lrint does (ties to even), over a sweep of every 61st float in [0, 1]") {
    int differ = 0, ties = 0;
    for (std::uint32_t bits = 0; bits <= 0x3f800000u; bits += 61) {
        float f;
        std::memcpy(&f, &bits, sizeof f);
        differ += float_to_unorm8(f) != static_cast<int>(std::lrint(f * 255.0f));
    }
    // Exact ties k + ½ = f·255: both must pick the even neighbour.
    for (int k = 0; k < 255; ++k) {
        const float f = static_cast<float>((k + 0.5) / 255.0);
        if (f * 255.0f != k + 0.5f) continue;  // not exactly a tie in float
        ++ties;
        differ += float_to_unorm8(f) != static_cast<int>(std::lrint(f * 255.0f));
    }
    CHECK(differ == 0);
    MESSAGE("exact ties checked: " << ties);
}

TEST_CASE("sRGB conversions follow GL 4.5 §8.24 and §17.3.7") {
    for (int c = 0; c < 256; ++c) {
        INFO("c = " << c);
        const double want = ref_srgb_decode(c / 255.0);
        CHECK(srgb8_to_linear(static_cast<std::uint8_t>(c)) == doctest::Approx(want).epsilon(1e-6));
        CHECK(srgb_to_linear(static_cast<float>(c / 255.0)) == doctest::Approx(want).epsilon(1e-5));
        // Encoding the decoded value gives the code back (the 8-bit sRGB round trip is exact).
        CHECK(linear_to_srgb8(srgb8_to_linear(static_cast<std::uint8_t>(c))) == c);
    }
    CHECK(srgb8_to_linear(0) == 0.0f);
    CHECK(srgb8_to_linear(255) == 1.0f);
    for (double cl : {0.0001, 0.003, 0.0031308, 0.01, 0.18, 0.5, 0.9, 0.999}) {
        INFO("cl = " << cl);
        CHECK(linear_to_srgb(static_cast<float>(cl)) == doctest::Approx(ref_srgb_encode(cl)).epsilon(1e-5));
    }
    CHECK(linear_to_srgb(-0.5f) == 0.0f);
    CHECK(linear_to_srgb(1.0f) == 1.0f);
    CHECK(linear_to_srgb(7.0f) == 1.0f);
    CHECK(linear_to_srgb8(0.5f) == 188);  // 1.055 · 0.5^(1/2.4) − 0.055 = 0.7354 → 187.52
    // Pixels: R, G, B converted, alpha linear.
    const Rgba8 px{128, 128, 128, 128};
    CHECK(srgb8_alpha8_to_linear(px).a == unorm8_to_float(128));
    CHECK(linear_to_srgb8_alpha8(glm::vec4(0.5f, 0.5f, 0.5f, 0.25f)) == Rgba8{188, 188, 188, 64});
}

// ---- Every equation and factor pair ----------------------------------------------------------

TEST_CASE("float targets: every equation x every factor pair, RGB and alpha, exact") {
    int blends = 0;
    for (const FloatCase& fc : float_cases) {
        for_each_state(fc.constant, [&](const BlendState& st) {
            const glm::vec4 got = blend_float(st, fc.src0, fc.src1, fc.dst);
            const D4 want = ref_blend(st, RefIn{d4(fc.src0), d4(fc.src1), d4(fc.dst), d4(fc.constant)});
            for (int i = 0; i < 4; ++i) {
                INFO(describe(st) << ", component " << i << ", want " << want[i] << ", got " << got[i]);
                REQUIRE(static_cast<double>(static_cast<float>(want[i])) == want[i]);  // the reference is exact in float
                CHECK(got[i] == static_cast<float>(want[i]));
            }
            ++blends;
        });
    }
    CHECK(blends == 4 * equation_count * factor_count * factor_count);
}

TEST_CASE("RGBA8 and SRGB8_ALPHA8 targets: every equation x every factor pair, exact away from rounding ties") {
    // Sources and constant colours deliberately out of [0, 1]: unorm targets clamp them (§17.3.6),
    // which changes e.g. ONE_MINUS_SRC_COLOR by far more than 1 LSB if forgotten.
    struct UnormCase {
        glm::vec4 src0, src1;
        Rgba8 dst;
        glm::vec4 constant;
    };
    std::vector<UnormCase> cases = {
        {{0.75f, -0.5f, 1.5f, 0.25f}, {0.5f, 2.0f, -0.25f, 0.75f}, {64, 200, 0, 128}, {1.75f, 0.5f, -0.5f, 0.25f}},
        {{0.5f, 0.25f, 1.0f, 0.75f}, {0.125f, 0.375f, 0.625f, 0.875f}, {191, 64, 128, 96}, {0.25f, 0.75f, 0.5f, 0.625f}},
        {{0.3f, 0.6f, 0.9f, 0.45f}, {0.7f, 0.2f, 0.1f, 0.35f}, {255, 1, 37, 255}, {0.1f, 0.9f, 0.33f, 0.66f}},
        {{0.0f, 1.0f, 0.02f, 0.0f}, {1.0f, 0.0f, 0.6f, 1.0f}, {0, 255, 12, 0}, {0.0f, 1.0f, 0.5f, 0.0f}},
    };
    std::mt19937 rng(1234);
    std::uniform_real_distribution<float> value(-0.25f, 1.25f);
    std::uniform_int_distribution<int> byte(0, 255);
    const auto rnd4 = [&] { return random_vec<4>(value, rng); };
    for (int k = 0; k < 6; ++k)
        cases.push_back({rnd4(), rnd4(),
                         Rgba8{static_cast<std::uint8_t>(byte(rng)), static_cast<std::uint8_t>(byte(rng)),
                               static_cast<std::uint8_t>(byte(rng)), static_cast<std::uint8_t>(byte(rng))},
                         rnd4()});

    // Within 1 LSB always; and exactly the rounded reference unless the reference lies within
    // `margin` of a rounding tie k + ½. Ties are frequent (dst = k/255 times a dyadic factor),
    // and there the implementation rounds half to even (GL allows either neighbour) while the
    // reference here rounds half up. The sRGB margin is wider because the spec's encode exponent
    // 0.41666 differs from the reference's 1/2.4 by up to ~0.003 LSB.
    int blends = 0, near_tie = 0;
    for (const bool srgb : {false, true}) {
        const double margin = srgb ? 1e-2 : 1e-3;
        for (const UnormCase& uc : cases) {
            for_each_state(uc.constant, [&](const BlendState& st) {
                const auto got = bytes(blend_unorm8(st, uc.src0, uc.src1, uc.dst, srgb));
                const D4 want = ref_unorm8_scaled(st, uc.src0, uc.src1, uc.dst, srgb);
                for (int i = 0; i < 4; ++i) {
                    INFO(std::string(srgb ? "sRGB " : "RGBA8 ") << describe(st) << ", component " << i << ", want " << want[i]
                                                     << " (x255), got " << got[i]);
                    CHECK(std::abs(got[i] - want[i]) <= 1.0);
                    const double frac = want[i] - std::floor(want[i]);
                    if (std::abs(frac - 0.5) > margin)
                        CHECK(got[i] == static_cast<int>(std::floor(want[i] + 0.5)));
                    else
                        ++near_tie;
                }
                ++blends;
            });
        }
    }
    CHECK(blends == 2 * static_cast<int>(cases.size()) * equation_count * factor_count * factor_count);
    MESSAGE("unorm8: " << blends << " blends; " << near_tie << " of " << 4 * blends
                       << " components lie at a rounding tie and were checked to 1 LSB only");
}

// ---- Disabled blending, equations, particular factors ----------------------------------------

TEST_CASE("blending disabled writes src0 (clamped and converted on unorm targets)") {
    BlendState st = func(BlendFactor::zero, BlendFactor::one);
    st.enabled = false;
    const glm::vec4 src0(2.0f, -1.0f, 0.25f, 0.5f), src1(0.5f), dst(0.125f);
    const glm::vec4 got = blend_float(st, src0, src1, dst);
    CHECK(got.r == 2.0f);
    CHECK(got.g == -1.0f);
    CHECK(got.b == 0.25f);
    CHECK(got.a == 0.5f);
    CHECK(blend_unorm8(st, src0, src1, Rgba8{1, 2, 3, 4}, false) == Rgba8{255, 0, 64, 128});
    CHECK(blend_unorm8(st, glm::vec4(0.5f, 0.0f, 1.0f, 0.25f), src1, Rgba8{1, 2, 3, 4}, true) == Rgba8{188, 0, 255, 64});
}

TEST_CASE("equations, literal values (factors ONE, ONE; MIN and MAX ignore the factors)") {
    const glm::vec4 s(0.5f, 0.25f, 0.75f, 1.0f), d(0.25f, 0.5f, 0.5f, 0.25f);
    struct Case {
        BlendEquation eq;
        glm::vec4 want;
    };
    const Case cases[] = {
        {BlendEquation::add, {0.75f, 0.75f, 1.25f, 1.25f}},
        {BlendEquation::subtract, {0.25f, -0.25f, 0.25f, 0.75f}},
        {BlendEquation::reverse_subtract, {-0.25f, 0.25f, -0.25f, -0.75f}},
        {BlendEquation::min, {0.25f, 0.25f, 0.5f, 0.25f}},
        {BlendEquation::max, {0.5f, 0.5f, 0.75f, 1.0f}},
    };
    for (const Case& c : cases) {
        for (const BlendFactor f : {BlendFactor::one, BlendFactor::zero}) {
            if (f == BlendFactor::zero && c.eq != BlendEquation::min && c.eq != BlendEquation::max) continue;
            const BlendState st = make_state(c.eq, f, f, c.eq, f, f);
            const glm::vec4 got = blend_float(st, s, glm::vec4(0.0f), d);
            INFO(describe(st));
            for (int i = 0; i < 4; ++i) CHECK(got[i] == c.want[i]);
        }
    }
    // Unorm: the subtraction's negative results clamp to 0, the sum's > 1 to 1.
    const Rgba8 d8{64, 128, 128, 64};
    CHECK(blend_unorm8(make_state(BlendEquation::subtract, BlendFactor::one, BlendFactor::one, BlendEquation::subtract,
                                  BlendFactor::one, BlendFactor::one),
                       glm::vec4(0.0f, 1.0f, 0.25f, 0.0f), glm::vec4(0.0f), d8, false) == Rgba8{0, 127, 0, 0});
    CHECK(blend_unorm8(func(BlendFactor::one, BlendFactor::one), glm::vec4(1.0f, 0.75f, 0.25f, 1.0f), glm::vec4(0.0f),
                       d8, false) == Rgba8{255, 255, 192, 255});
}

TEST_CASE("SRC_ALPHA_SATURATE as source and as destination factor") {
    // f = min(As, 1 − Ad); RGB factor (f, f, f), alpha factor 1 (table 17.2).
    const glm::vec4 src0(0.5f, 0.25f, 1.0f, 0.75f);
    const glm::vec4 dst_a_half(0.25f, 0.5f, 0.75f, 0.5f);    // f = min(0.75, 0.5) = 0.5
    const glm::vec4 dst_a_eighth(0.25f, 0.5f, 0.75f, 0.125f);  // f = min(0.75, 0.875) = 0.75
    const auto check4 = [](glm::vec4 got, glm::vec4 want) {
        for (int i = 0; i < 4; ++i) {
            INFO("component " << i);
            CHECK(got[i] == want[i]);
        }
    };
    const BlendState as_src = func(BlendFactor::src_alpha_saturate, BlendFactor::zero);
    check4(blend_float(as_src, src0, glm::vec4(0.0f), dst_a_half), {0.25f, 0.125f, 0.5f, 0.75f});
    check4(blend_float(as_src, src0, glm::vec4(0.0f), dst_a_eighth), {0.375f, 0.1875f, 0.75f, 0.75f});
    const BlendState as_dst = func(BlendFactor::zero, BlendFactor::src_alpha_saturate);
    check4(blend_float(as_dst, src0, glm::vec4(0.0f), dst_a_half), {0.125f, 0.25f, 0.375f, 0.5f});
    check4(blend_float(as_dst, src0, glm::vec4(0.0f), dst_a_eighth), {0.1875f, 0.375f, 0.5625f, 0.125f});
    // Unorm: with Ad = 0, f = As (clamped to 1 here): src0 = (1, 0.5, 0.25, 1.5) → (1, 0.5, 0.25, 1).
    CHECK(blend_unorm8(as_src, glm::vec4(1.0f, 0.5f, 0.25f, 1.5f), glm::vec4(0.0f), Rgba8{10, 20, 30, 0}, false) ==
          Rgba8{255, 128, 64, 255});
}

TEST_CASE("constant colour factors") {
    const glm::vec4 c(0.25f, 0.5f, 0.75f, 0.125f);
    const glm::vec4 src0(1.0f, 0.5f, 0.25f, 1.0f), dst(0.5f);
    struct Case {
        BlendFactor f;
        glm::vec4 as_src;  // src0 · F   (dst factor ZERO)
        glm::vec4 as_dst;  // dst · F    (src factor ZERO)
    };
    const Case cases[] = {
        {BlendFactor::constant_color, {0.25f, 0.25f, 0.1875f, 0.125f}, {0.125f, 0.25f, 0.375f, 0.0625f}},
        {BlendFactor::one_minus_constant_color, {0.75f, 0.25f, 0.0625f, 0.875f}, {0.375f, 0.25f, 0.125f, 0.4375f}},
        {BlendFactor::constant_alpha, {0.125f, 0.0625f, 0.03125f, 0.125f}, glm::vec4(0.0625f)},
        {BlendFactor::one_minus_constant_alpha, {0.875f, 0.4375f, 0.21875f, 0.875f}, glm::vec4(0.4375f)},
    };
    for (const Case& k : cases) {
        INFO(factor_name(k.f));
        const glm::vec4 a = blend_float(func(k.f, BlendFactor::zero, c), src0, glm::vec4(0.0f), dst);
        const glm::vec4 b = blend_float(func(BlendFactor::zero, k.f, c), src0, glm::vec4(0.0f), dst);
        for (int i = 0; i < 4; ++i) {
            CHECK(a[i] == k.as_src[i]);
            CHECK(b[i] == k.as_dst[i]);
        }
    }
    // The constant colour is clamped for unorm targets, not for float targets.
    const glm::vec4 wild(2.0f, -1.0f, 0.25f, 1.5f);
    const BlendState st = func(BlendFactor::constant_color, BlendFactor::zero, wild);
    CHECK(blend_unorm8(st, glm::vec4(1.0f), glm::vec4(0.0f), Rgba8{}, false) == Rgba8{255, 0, 64, 255});
    const glm::vec4 f = blend_float(st, glm::vec4(1.0f), glm::vec4(0.0f), glm::vec4(0.0f));
    CHECK(f.r == 2.0f);
    CHECK(f.g == -1.0f);
    CHECK(f.b == 0.25f);
    CHECK(f.a == 1.5f);
}

TEST_CASE("dual-source blending with piglit's values and an asymmetric Source Color 1") {
    // piglit arb_blend_func_extended: dst, src0, src1 below. src1 = 0.5 makes 1 − src1 = src1,
    // so a second, asymmetric src1 tells SRC1 from ONE_MINUS_SRC1 and colour from alpha.
    const glm::vec4 dst(0.75f, 0.25f, 0.25f, 0.5f), src0(1.0f, 0.25f, 0.75f, 0.25f);
    const glm::vec4 src1_piglit(0.5f), src1_asym(0.25f, 0.5f, 0.75f, 0.125f);
    struct Case {
        BlendFactor f;
        glm::vec4 src1;
        glm::vec4 as_src;  // glBlendFunc(f, ZERO): src0 · F
        glm::vec4 as_dst;  // glBlendFunc(ONE, f):  src0 + dst · F
    };
    const Case cases[] = {
        {BlendFactor::src1_color, src1_piglit, {0.5f, 0.125f, 0.375f, 0.125f}, {1.375f, 0.375f, 0.875f, 0.5f}},
        {BlendFactor::one_minus_src1_color, src1_piglit, {0.5f, 0.125f, 0.375f, 0.125f}, {1.375f, 0.375f, 0.875f, 0.5f}},
        {BlendFactor::src1_alpha, src1_piglit, {0.5f, 0.125f, 0.375f, 0.125f}, {1.375f, 0.375f, 0.875f, 0.5f}},
        {BlendFactor::one_minus_src1_alpha, src1_piglit, {0.5f, 0.125f, 0.375f, 0.125f}, {1.375f, 0.375f, 0.875f, 0.5f}},
        {BlendFactor::src1_color, src1_asym, {0.25f, 0.125f, 0.5625f, 0.03125f}, {1.1875f, 0.375f, 0.9375f, 0.3125f}},
        {BlendFactor::one_minus_src1_color, src1_asym, {0.75f, 0.125f, 0.1875f, 0.21875f},
         {1.5625f, 0.375f, 0.8125f, 0.6875f}},
        {BlendFactor::src1_alpha, src1_asym, {0.125f, 0.03125f, 0.09375f, 0.03125f}, {1.09375f, 0.28125f, 0.78125f, 0.3125f}},
        {BlendFactor::one_minus_src1_alpha, src1_asym, {0.875f, 0.21875f, 0.65625f, 0.21875f},
         {1.65625f, 0.46875f, 0.96875f, 0.6875f}},
    };
    for (const Case& k : cases) {
        INFO(factor_name(k.f) << " with src1 = (" << k.src1.r << ", " << k.src1.g << ", " << k.src1.b << ", " << k.src1.a
                              << ")");
        const glm::vec4 a = blend_float(func(k.f, BlendFactor::zero), src0, k.src1, dst);
        const glm::vec4 b = blend_float(func(BlendFactor::one, k.f), src0, k.src1, dst);
        for (int i = 0; i < 4; ++i) {
            CHECK(a[i] == k.as_src[i]);
            CHECK(b[i] == k.as_dst[i]);
        }
    }
    // The water preset on an RGBA8 target, dst = (191, 64, 64, 128) ≈ piglit's dst:
    // src0 + src1 · dst = (1 + 0.375, 0.25 + 0.1255, 0.75 + 0.1255, 0.25 + 0.2510) → clamp, ×255.
    CHECK(blend_unorm8(blend_dual_source_water(), src0, src1_piglit, Rgba8{191, 64, 64, 128}, false) ==
          Rgba8{255, 96, 223, 128});
}

// ---- Presets and the slides' identities --------------------------------------------------------

TEST_CASE("presets are the slides' glBlendFunc calls, same factors for RGB and alpha") {
    struct Case {
        const char* name;
        BlendState st;
        BlendFactor src, dst;
    };
    const Case cases[] = {
        {"alpha", blend_alpha(), BlendFactor::src_alpha, BlendFactor::one_minus_src_alpha},
        {"additive", blend_additive(), BlendFactor::one, BlendFactor::one},
        {"weighted additive", blend_weighted_additive(), BlendFactor::src_alpha, BlendFactor::one},
        {"premultiplied additive", blend_premultiplied_additive(), BlendFactor::one, BlendFactor::one},
        {"premultiplied alpha", blend_premultiplied_alpha(), BlendFactor::one, BlendFactor::one_minus_src_alpha},
        {"dual-source water", blend_dual_source_water(), BlendFactor::one, BlendFactor::src1_color},
    };
    for (const Case& c : cases) {
        INFO(c.name);
        CHECK(c.st.enabled);
        CHECK(c.st.equation_rgb == BlendEquation::add);
        CHECK(c.st.equation_alpha == BlendEquation::add);
        CHECK(c.st.src_factor_rgb == c.src);
        CHECK(c.st.dst_factor_rgb == c.dst);
        CHECK(c.st.src_factor_alpha == c.src);
        CHECK(c.st.dst_factor_alpha == c.dst);
        CHECK(c.st.write_mask == glm::bvec4(true));
    }
    // The slides' formulas on one literal fragment: As = 0.25.
    const glm::vec4 s(0.5f, 1.0f, 0.25f, 0.25f), d(0.5f, 0.25f, 1.0f, 0.5f), s1(0.5f, 0.25f, 0.0f, 1.0f);
    const glm::vec4 alpha = blend_float(blend_alpha(), s, s1, d);  // As·S + (1 − As)·D
    CHECK(alpha.r == 0.5f);
    CHECK(alpha.g == 0.4375f);
    CHECK(alpha.b == 0.8125f);
    CHECK(alpha.a == 0.4375f);  // As·As + (1 − As)·Ad: glBlendFunc uses the same factors for alpha
    const glm::vec4 water = blend_float(blend_dual_source_water(), s, s1, d);  // S0 + S1·D
    CHECK(water.r == 0.75f);
    CHECK(water.g == 1.0625f);
    CHECK(water.b == 0.25f);
    CHECK(water.a == 0.75f);
}

TEST_CASE("premultiplied alpha subsumes the other modes (slide identities, exact)") {
    // Dyadic inputs k/256 (colours up to 4 for HDR): rgb·α is exact in float, so computing the
    // product in the "shader" (here) or in the blend unit gives the same bits.
    std::mt19937 rng(42);
    std::uniform_int_distribution<int> unit(0, 256), hdr(0, 1024);
    const auto k256 = [](int k) { return static_cast<float>(k) / 256.0f; };
    std::uniform_real_distribution<float> any(-10.0f, 10.0f);
    for (int n = 0; n < 2000; ++n) {
        const glm::vec3 rgb(k256(hdr(rng)), k256(hdr(rng)), k256(hdr(rng)));
        const float a = k256(unit(rng));
        const glm::vec4 dst(k256(hdr(rng)), k256(hdr(rng)), k256(hdr(rng)), k256(unit(rng)));
        const glm::vec4 none(0.0f);
        INFO("rgb = (" << rgb.r << ", " << rgb.g << ", " << rgb.b << "), a = " << a << ", dst = (" << dst.r << ", "
                       << dst.g << ", " << dst.b << ", " << dst.a << ")");

        // Additive: Source Alpha = 0. All four channels agree, for any float input.
        const glm::vec4 src_any(any(rng), any(rng), any(rng), 0.0f), dst_any(any(rng), any(rng), any(rng), any(rng));
        const glm::vec4 pa0 = blend_float(blend_premultiplied_alpha(), src_any, none, dst_any);
        const glm::vec4 add = blend_float(blend_additive(), src_any, none, dst_any);
        for (int i = 0; i < 4; ++i) CHECK(pa0[i] == add[i]);

        // Alpha blending: Source Color *= Source Alpha (RGB; the alpha channels differ by design:
        // premultiplied stores As + (1 − As)·Ad, blend_alpha stores As·As + (1 − As)·Ad).
        const glm::vec4 pa = blend_float(blend_premultiplied_alpha(), glm::vec4(rgb * a, a), none, dst);
        const glm::vec4 al = blend_float(blend_alpha(), glm::vec4(rgb, a), none, dst);
        for (int i = 0; i < 3; ++i) CHECK(pa[i] == al[i]);
        CHECK(pa.a == a + (1.0f - a) * dst.a);

        // Weighted additive: Source Color *= Source Alpha, then Source Alpha = 0 (RGB).
        const glm::vec4 pw = blend_float(blend_premultiplied_alpha(), glm::vec4(rgb * a, 0.0f), none, dst);
        const glm::vec4 wa = blend_float(blend_weighted_additive(), glm::vec4(rgb, a), none, dst);
        for (int i = 0; i < 3; ++i) CHECK(pw[i] == wa[i]);
        CHECK(pw.a == dst.a);

        // Premultiplied additive = weighted additive with the product taken in the shader (RGB).
        const glm::vec4 pad = blend_float(blend_premultiplied_additive(), glm::vec4(rgb * a, a), none, dst);
        for (int i = 0; i < 3; ++i) CHECK(pad[i] == wa[i]);
    }
}

// ---- Write mask and per-draw queries -------------------------------------------------------------

TEST_CASE("write mask keeps the masked channels") {
    const glm::bvec4 mask(true, false, true, false);
    const glm::vec4 m = apply_write_mask(mask, glm::vec4(1.0f, 2.0f, 3.0f, 4.0f), glm::vec4(5.0f, 6.0f, 7.0f, 8.0f));
    CHECK(m.r == 1.0f);
    CHECK(m.g == 6.0f);
    CHECK(m.b == 3.0f);
    CHECK(m.a == 8.0f);
    CHECK(apply_write_mask(glm::bvec4(false, true, false, true), Rgba8{1, 2, 3, 4}, Rgba8{5, 6, 7, 8}) == Rgba8{5, 2, 7, 4});
    CHECK(apply_write_mask(glm::bvec4(true), Rgba8{1, 2, 3, 4}, Rgba8{5, 6, 7, 8}) == Rgba8{1, 2, 3, 4});
}

TEST_CASE("reads_src1 and reads_dst") {
    BlendState off;
    CHECK_FALSE(reads_src1(off));
    CHECK_FALSE(reads_dst(off));
    off.src_factor_rgb = BlendFactor::src1_color;  // ignored while blending is disabled
    off.dst_factor_rgb = BlendFactor::dst_color;
    CHECK_FALSE(reads_src1(off));
    CHECK_FALSE(reads_dst(off));

    CHECK(reads_src1(blend_dual_source_water()));
    CHECK(reads_dst(blend_dual_source_water()));
    CHECK_FALSE(reads_src1(blend_premultiplied_alpha()));
    CHECK(reads_dst(blend_additive()));

    CHECK_FALSE(reads_dst(func(BlendFactor::one, BlendFactor::zero)));
    CHECK_FALSE(reads_dst(func(BlendFactor::constant_color, BlendFactor::zero)));
    CHECK(reads_dst(func(BlendFactor::dst_color, BlendFactor::zero)));
    CHECK(reads_dst(func(BlendFactor::one_minus_dst_alpha, BlendFactor::zero)));
    CHECK(reads_dst(func(BlendFactor::src_alpha_saturate, BlendFactor::zero)));  // reads Ad
    CHECK(reads_dst(make_state(BlendEquation::min, BlendFactor::one, BlendFactor::zero, BlendEquation::add,
                               BlendFactor::one, BlendFactor::zero)));
    CHECK(reads_dst(make_state(BlendEquation::add, BlendFactor::one, BlendFactor::zero, BlendEquation::add,
                               BlendFactor::one, BlendFactor::one_minus_src_alpha)));

    for (const BlendFactor f : {BlendFactor::src1_color, BlendFactor::one_minus_src1_color, BlendFactor::src1_alpha,
                                BlendFactor::one_minus_src1_alpha}) {
        INFO(factor_name(f));
        CHECK(reads_src1(func(f, BlendFactor::zero)));
        CHECK(reads_src1(func(BlendFactor::one, f)));
        // Only in the alpha factors:
        CHECK(reads_src1(make_state(BlendEquation::add, BlendFactor::one, BlendFactor::zero, BlendEquation::add,
                                    BlendFactor::one, f)));
        // Under MIN/MAX the factors are ignored:
        CHECK_FALSE(reads_src1(make_state(BlendEquation::max, f, f, BlendEquation::min, f, f)));
    }
    // Every non-SRC1 factor: no.
    for (int i = 0; i < 15; ++i) CHECK_FALSE(reads_src1(func(all_factors[i], all_factors[14 - i])));
}

// ---- Against a real GL (Mesa llvmpipe through the oracle) -------------------------------------

namespace {

constexpr int oracle_width = 16, oracle_height = 16;  // one pixel per state

// One draw per state, each into its own pixel (a 1×1 viewport), over the clear colour as dst.
// Flat colours, so the fragment colours are exactly the vertex colours.
std::vector<oracle::GlDraw> draws_for_states(const std::vector<BlendState>& states, glm::vec4 src0, glm::vec4 src1) {
    std::vector<oracle::GlDraw> draws;
    for (std::size_t k = 0; k < states.size(); ++k) {
        const BlendState& st = states[k];
        oracle::GlDraw d;
        d.interpolation = oracle::Interpolation::flat;
        for (const glm::vec2 p : {glm::vec2(-1, -1), glm::vec2(3, -1), glm::vec2(-1, 3)}) {
            oracle::GlVertex v;
            v.position = {p, 0.0f, 1.0f};
            v.color0 = src0;
            v.color1 = src1;
            d.vertices.push_back(v);
        }
        d.viewport[0] = static_cast<int>(k) % oracle_width;
        d.viewport[1] = static_cast<int>(k) / oracle_width;
        d.viewport[2] = d.viewport[3] = 1;
        d.blend = true;
        d.dual_source = true;
        d.equation_rgb = gl_equation(st.equation_rgb);
        d.equation_alpha = gl_equation(st.equation_alpha);
        d.src_rgb = gl_factor(st.src_factor_rgb);
        d.dst_rgb = gl_factor(st.dst_factor_rgb);
        d.src_alpha = gl_factor(st.src_factor_alpha);
        d.dst_alpha = gl_factor(st.dst_factor_alpha);
        for (int i = 0; i < 4; ++i) d.blend_color[i] = st.constant_color[i];
        draws.push_back(d);
    }
    return draws;
}

}  // namespace

// 190 states — every equation with every factor, each factor in all four roles (RGB source and
// destination, alpha source and destination) — on all three target kinds; the full 1805-state
// matrix follows at the end of this file for RGBA32F and RGBA8.
std::vector<BlendState> oracle_states(glm::vec4 constant) {
    std::vector<BlendState> states;
    for (int family = 0; family < 2; ++family)
        for (int e = 0; e < equation_count; ++e)
            for (int f = 0; f < factor_count; ++f)
                states.push_back(make_state(all_equations[e], all_factors[f], all_factors[(f + 7 + 4 * family) % factor_count],
                                            all_equations[(e + 1 + family) % equation_count],
                                            all_factors[(f + 3 + 5 * family) % factor_count], all_factors[f], constant));
    return states;
}

TEST_CASE("agrees with llvmpipe: every equation and factor, RGBA32F exact, RGBA8 and SRGB8_ALPHA8 nearly") {
    oracle::GlOracle& oracle = gl();

    // RGBA32F with the dyadic float cases (values outside [0, 1] included): bit-exact.
    for (int c = 0; c < 2; ++c) {
        const FloatCase& fc = float_cases[c];
        const std::vector<BlendState> states = oracle_states(fc.constant);
        oracle::GlFrameSpec spec;
        spec.width = oracle_width;
        spec.height = oracle_height;
        spec.clear_color = fc.dst;
        const oracle::GlFrame f = oracle.render(spec, draws_for_states(states, fc.src0, fc.src1));
        for (std::size_t k = 0; k < states.size(); ++k) {
            const glm::vec4 want = f.color_at(static_cast<int>(k) % oracle_width, static_cast<int>(k) / oracle_width);
            const glm::vec4 got = blend_float(states[k], fc.src0, fc.src1, fc.dst);
            INFO("RGBA32F case " << c << ", " << describe(states[k]));
            for (int i = 0; i < 4; ++i) {
                INFO("component " << i << ": rasterkit " << got[i] << ", GL " << want[i]);
                CHECK(got[i] == want[i]);
            }
        }
    }

    // RGBA8 and SRGB8_ALPHA8. llvmpipe blends 8-bit targets in 8-bit fixed point, so sources are
    // multiples of 1/255 (or out of range, to be clamped): its quantisation of the sources is then
    // lossless and only the rounding of products differs — within 1 LSB. On sRGB targets a result
    // near 0 after cancellation (e.g. REVERSE_SUBTRACT of two nearly equal terms) is amplified by
    // the encode's slope 12.92, so llvmpipe's approximate decode/encode can be 2 LSB away there:
    // for dst.b = 119/255 → stored sRGB 182 → decoded 0.46775, d·0.8 − 0.8·(1 − Ad) is 0.00087,
    // encoded 2.85 → 3 (rasterkit), where llvmpipe stores 1.
    const glm::vec4 src0(51 / 255.0f, 1.5f, 204 / 255.0f, 102 / 255.0f);
    const glm::vec4 src1(153 / 255.0f, 17 / 255.0f, -0.5f, 187 / 255.0f);
    const glm::vec4 constant(85 / 255.0f, 238 / 255.0f, 2.0f, 34 / 255.0f);
    const glm::vec4 clear(170 / 255.0f, 68 / 255.0f, 119 / 255.0f, 136 / 255.0f);
    const std::vector<BlendState> states = oracle_states(constant);
    for (const bool srgb : {false, true}) {
        const std::string target = srgb ? "SRGB8_ALPHA8" : "RGBA8";
        oracle::GlFrameSpec spec;
        spec.width = oracle_width;
        spec.height = oracle_height;
        spec.unorm8 = !srgb;
        spec.srgb8 = srgb;
        spec.clear_color = clear;
        // The destination is whatever GL stored for the clear colour.
        const Rgba8 dst = vec4_to_rgba8(oracle.render(spec, {}).color_at(0, 0));
        const oracle::GlFrame f = oracle.render(spec, draws_for_states(states, src0, src1));
        int differ = 0, largest = 0;
        for (std::size_t k = 0; k < states.size(); ++k) {
            const glm::vec4 want = f.color_at(static_cast<int>(k) % oracle_width, static_cast<int>(k) / oracle_width);
            const auto got = bytes(blend_unorm8(states[k], src0, src1, dst, srgb));
            INFO(target << " " << describe(states[k]));
            for (int i = 0; i < 4; ++i) {
                const int gl_byte = static_cast<int>(std::lround(want[i] * 255.0f));
                INFO("component " << i << ": rasterkit " << got[i] << ", GL " << gl_byte);
                CHECK(std::abs(got[i] - gl_byte) <= (srgb && i < 3 ? 2 : 1));
                differ += got[i] != gl_byte;
                largest = std::max(largest, std::abs(got[i] - gl_byte));
            }
        }
        MESSAGE(target << ": " << differ << " of " << 4 * states.size() << " components differ from llvmpipe, by at most "
                       << largest << " LSB");
    }
}

// The full matrix against llvmpipe on a float target: every equation × every source factor ×
// every destination factor for RGB, and (shifted, see for_each_state) for alpha — 1805 blend
// states, each its own draw into its own pixel, bit-exact with dyadic inputs. llvmpipe compiles
// every state (the bulk of this test's run time).
TEST_CASE("agrees with llvmpipe: the full equation x factor-pair matrix on RGBA32F, bit-exact") {
    oracle::GlOracle& oracle = gl();
    const FloatCase& fc = float_cases[0];
    std::vector<BlendState> states;
    for_each_state(fc.constant, [&](const BlendState& s) { states.push_back(s); });
    REQUIRE(states.size() == 1805);
    oracle::GlFrameSpec spec;
    spec.width = 64;
    spec.height = 29;  // 64 × 29 = 1856 pixels ≥ 1805 states
    spec.clear_color = fc.dst;
    std::vector<oracle::GlDraw> draws = draws_for_states(states, fc.src0, fc.src1);
    for (std::size_t k = 0; k < draws.size(); ++k) {  // lay them out on the wider target
        draws[k].viewport[0] = static_cast<int>(k) % spec.width;
        draws[k].viewport[1] = static_cast<int>(k) / spec.width;
    }
    const oracle::GlFrame f = oracle.render(spec, draws);
    int exact = 0;
    for (std::size_t k = 0; k < states.size(); ++k) {
        const glm::vec4 want = f.color_at(static_cast<int>(k) % spec.width, static_cast<int>(k) / spec.width);
        const glm::vec4 got = blend_float(states[k], fc.src0, fc.src1, fc.dst);
        INFO(describe(states[k]));
        CHECK(got == want);
        exact += got == want;
    }
    MESSAGE(exact << " of " << states.size() << " blend states bit-identical to llvmpipe on RGBA32F");
}

// And the full matrix on RGBA8 (≤ 1 LSB: llvmpipe blends in 8-bit fixed point) with the
// unorm inputs of the test above (multiples of 1/255, some out of range to be clamped).
TEST_CASE("agrees with llvmpipe: the full equation x factor-pair matrix on RGBA8, within 1 LSB") {
    oracle::GlOracle& oracle = gl();
    const glm::vec4 src0(51 / 255.0f, 1.5f, 204 / 255.0f, 102 / 255.0f);
    const glm::vec4 src1(153 / 255.0f, 17 / 255.0f, -0.5f, 187 / 255.0f);
    const glm::vec4 constant(85 / 255.0f, 238 / 255.0f, 2.0f, 34 / 255.0f);
    const glm::vec4 clear(170 / 255.0f, 68 / 255.0f, 119 / 255.0f, 136 / 255.0f);
    std::vector<BlendState> states;
    for_each_state(constant, [&](const BlendState& s) { states.push_back(s); });
    oracle::GlFrameSpec spec;
    spec.width = 64;
    spec.height = 29;
    spec.unorm8 = true;
    spec.clear_color = clear;
    const Rgba8 dst = vec4_to_rgba8(oracle.render(spec, {}).color_at(0, 0));
    std::vector<oracle::GlDraw> draws = draws_for_states(states, src0, src1);
    for (std::size_t k = 0; k < draws.size(); ++k) {
        draws[k].viewport[0] = static_cast<int>(k) % spec.width;
        draws[k].viewport[1] = static_cast<int>(k) / spec.width;
    }
    const oracle::GlFrame f = oracle.render(spec, draws);
    int differ = 0;
    for (std::size_t k = 0; k < states.size(); ++k) {
        const glm::vec4 want = f.color_at(static_cast<int>(k) % spec.width, static_cast<int>(k) / spec.width);
        const auto got = bytes(blend_unorm8(states[k], src0, src1, dst, false));
        INFO(describe(states[k]));
        for (int i = 0; i < 4; ++i) {
            const int gl_byte = static_cast<int>(std::lround(want[i] * 255.0f));
            CHECK(std::abs(got[i] - gl_byte) <= 1);
            differ += got[i] != gl_byte;
        }
    }
    MESSAGE("RGBA8 full matrix: " << differ << " of " << 4 * states.size()
                                  << " components differ from llvmpipe (by 1 LSB at most)");
}
