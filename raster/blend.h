// The blend unit: OpenGL 4.5 §17.3.6 (Blending) and ARB_blend_func_extended (dual-source).
//
//   result_rgb = equation_rgb(src0.rgb * S_rgb, dst.rgb * D_rgb)
//   result_a   = equation_alpha(src0.a * S_a, dst.a * D_a)
// where S and D are the source and destination factors; MIN and MAX ignore the factors.
// src1 is "Source Color 1" (fragment output index 1), read only by the SRC1 factors.
//
// Two target kinds, as GL distinguishes them (§17.3.6):
//   float targets (RGBA32F, the pipeline's colour buffers): nothing is clamped — not the
//     sources, the constant colour, the destination, the factors nor the result: blend_float.
//   unorm targets (RGBA8, SRGB8_ALPHA8): sources, constant colour and destination are in
//     [0, 1] before blending, the result is clamped and rounded to 8 bits (§2.3.5.2); an sRGB
//     destination is decoded to linear before blending and the result encoded back (§17.3.6,
//     §17.3.7), alpha staying linear: blend_unorm8.
// The write masks (glColorMask / glColorMaski, §17.4.2) are not part of blending; apply each
// draw buffer's with apply_write_mask after blending.
//
// Everything per fragment is inline, allocation-free and switches on small enums, so a caller
// that knows the state can let the compiler fold the switches away (later specialisation).
#pragma once

#include "raster/color.h"

#include <glm/glm.hpp>

#include <array>
#include <cstdint>

namespace rk {

enum class BlendEquation : std::uint8_t { add, subtract, reverse_subtract, min, max };

enum class BlendFactor : std::uint8_t {
    zero,
    one,
    src_color,
    one_minus_src_color,
    dst_color,
    one_minus_dst_color,
    src_alpha,
    one_minus_src_alpha,
    dst_alpha,
    one_minus_dst_alpha,
    constant_color,
    one_minus_constant_color,
    constant_alpha,
    one_minus_constant_alpha,
    src_alpha_saturate,
    src1_color,
    one_minus_src1_color,
    src1_alpha,
    one_minus_src1_alpha,
};

struct BlendState {
    bool enabled = false;
    BlendEquation equation_rgb = BlendEquation::add;
    BlendEquation equation_alpha = BlendEquation::add;
    BlendFactor src_factor_rgb = BlendFactor::one;
    BlendFactor dst_factor_rgb = BlendFactor::zero;
    BlendFactor src_factor_alpha = BlendFactor::one;
    BlendFactor dst_factor_alpha = BlendFactor::zero;
    glm::vec4 constant_color{0.0f};            // glBlendColor
    // The colour write masks (GL 4.5 §17.4.2), one per draw buffer as glColorMaski(buf, r, g, b, a)
    // sets them: write_mask is draw buffer 0's, extra_write_mask[i] draw buffer i + 1's (the
    // framebuffer's extra_color[i]). glColorMask(r, g, b, a) is set_color_mask: all of them.
    glm::bvec4 write_mask{true, true, true, true};
    std::array<glm::bvec4, 3> extra_write_mask{glm::bvec4(true), glm::bvec4(true), glm::bvec4(true)};
    void set_color_mask(glm::bvec4 mask) {
        write_mask = mask;
        extra_write_mask.fill(mask);
    }
};

// ---- The reference implementation, one piece per spec table ----------------------------------

// The values a blend factor can read. For unorm targets they are already clamped to [0, 1].
struct BlendInputs {
    glm::vec4 src0;      // Source Color 0 (fragment output index 0)
    glm::vec4 src1;      // Source Color 1 (fragment output index 1)
    glm::vec4 dst;       // the colour buffer before blending (linear)
    glm::vec4 constant;  // glBlendColor
};

// GL 4.5 table 17.2 (+ ARB_blend_func_extended), RGB column.
// SRC_ALPHA_SATURATE is (f, f, f) with f = min(As0, 1 − Ad); since ARB_blend_func_extended
// (core in GL 3.3) it is valid as a destination factor too, with the same value.
inline glm::vec3 blend_factor_rgb(BlendFactor f, const BlendInputs& in) {
    switch (f) {
        case BlendFactor::zero: return glm::vec3(0.0f);
        case BlendFactor::one: return glm::vec3(1.0f);
        case BlendFactor::src_color: return glm::vec3(in.src0);
        case BlendFactor::one_minus_src_color: return 1.0f - glm::vec3(in.src0);
        case BlendFactor::dst_color: return glm::vec3(in.dst);
        case BlendFactor::one_minus_dst_color: return 1.0f - glm::vec3(in.dst);
        case BlendFactor::src_alpha: return glm::vec3(in.src0.a);
        case BlendFactor::one_minus_src_alpha: return glm::vec3(1.0f - in.src0.a);
        case BlendFactor::dst_alpha: return glm::vec3(in.dst.a);
        case BlendFactor::one_minus_dst_alpha: return glm::vec3(1.0f - in.dst.a);
        case BlendFactor::constant_color: return glm::vec3(in.constant);
        case BlendFactor::one_minus_constant_color: return 1.0f - glm::vec3(in.constant);
        case BlendFactor::constant_alpha: return glm::vec3(in.constant.a);
        case BlendFactor::one_minus_constant_alpha: return glm::vec3(1.0f - in.constant.a);
        case BlendFactor::src_alpha_saturate: return glm::vec3(glm::min(in.src0.a, 1.0f - in.dst.a));
        case BlendFactor::src1_color: return glm::vec3(in.src1);
        case BlendFactor::one_minus_src1_color: return 1.0f - glm::vec3(in.src1);
        case BlendFactor::src1_alpha: return glm::vec3(in.src1.a);
        case BlendFactor::one_minus_src1_alpha: return glm::vec3(1.0f - in.src1.a);
    }
    return glm::vec3(0.0f);
}

// GL 4.5 table 17.2 (+ ARB_blend_func_extended), alpha column. The *_COLOR factors use the
// alpha of the same colour; SRC_ALPHA_SATURATE's alpha factor is 1.
inline float blend_factor_alpha(BlendFactor f, const BlendInputs& in) {
    switch (f) {
        case BlendFactor::zero: return 0.0f;
        case BlendFactor::one: return 1.0f;
        case BlendFactor::src_color:
        case BlendFactor::src_alpha: return in.src0.a;
        case BlendFactor::one_minus_src_color:
        case BlendFactor::one_minus_src_alpha: return 1.0f - in.src0.a;
        case BlendFactor::dst_color:
        case BlendFactor::dst_alpha: return in.dst.a;
        case BlendFactor::one_minus_dst_color:
        case BlendFactor::one_minus_dst_alpha: return 1.0f - in.dst.a;
        case BlendFactor::constant_color:
        case BlendFactor::constant_alpha: return in.constant.a;
        case BlendFactor::one_minus_constant_color:
        case BlendFactor::one_minus_constant_alpha: return 1.0f - in.constant.a;
        case BlendFactor::src_alpha_saturate: return 1.0f;
        case BlendFactor::src1_color:
        case BlendFactor::src1_alpha: return in.src1.a;
        case BlendFactor::one_minus_src1_color:
        case BlendFactor::one_minus_src1_alpha: return 1.0f - in.src1.a;
    }
    return 0.0f;
}

// GL 4.5 table 17.1, for T = glm::vec3 (RGB) or float (alpha):
//   add: s·S + d·D   subtract: s·S − d·D   reverse_subtract: d·D − s·S
//   min: min(s, d)   max: max(s, d)        (the factors are not used)
template <class T>
inline T blend_equation(BlendEquation e, const T& s, const T& d, const T& s_factor, const T& d_factor) {
    switch (e) {
        case BlendEquation::add: return s * s_factor + d * d_factor;
        case BlendEquation::subtract: return s * s_factor - d * d_factor;
        case BlendEquation::reverse_subtract: return d * d_factor - s * s_factor;
        case BlendEquation::min: return glm::min(s, d);
        case BlendEquation::max: return glm::max(s, d);
    }
    return s;
}

// Both equations on the given inputs, no clamping. The core shared by both target kinds.
inline glm::vec4 blend_inputs(const BlendState& state, const BlendInputs& in) {
    const glm::vec3 rgb = blend_equation(state.equation_rgb, glm::vec3(in.src0), glm::vec3(in.dst),
                                         blend_factor_rgb(state.src_factor_rgb, in),
                                         blend_factor_rgb(state.dst_factor_rgb, in));
    const float a = blend_equation(state.equation_alpha, in.src0.a, in.dst.a,
                                   blend_factor_alpha(state.src_factor_alpha, in),
                                   blend_factor_alpha(state.dst_factor_alpha, in));
    return glm::vec4(rgb, a);
}

// ---- Target kinds -------------------------------------------------------------------------------

// A floating-point colour buffer (GL 4.5 §17.3.6: "If the color buffer is floating-point, no
// clamping occurs"): returns the blended colour, or src0 when blending is disabled.
inline glm::vec4 blend_float(const BlendState& state, glm::vec4 src0, glm::vec4 src1, glm::vec4 dst) {
    if (!state.enabled) return src0;
    return blend_inputs(state, BlendInputs{src0, src1, dst, state.constant_color});
}

// An 8-bit unsigned normalized colour buffer: GL_RGBA8, or GL_SRGB8_ALPHA8 (with
// FRAMEBUFFER_SRGB enabled) when srgb is set. Returns the new 8-bit value.
//   GL 4.5 §17.3.6: for fixed-point buffers the source and destination values and the factors
//     are clamped to [0, 1] before the equation; and (§17.3.6, Blend Color) the constant colour
//     is clamped to [0, 1] when computing factors for unsigned normalized destinations.
//   §17.3.6: an sRGB destination's R, G, B are linearized (as in §8.24) before blending.
//   §17.3.7: the result's R, G, B are encoded linear → sRGB (which clamps to [0, 1]);
//   §2.3.5.2: each component is clamped to [0, 1] and rounded to the nearest of c / 255.
// With blending disabled the clamped src0 is converted (and sRGB-encoded) the same way.
// Arithmetic is float; a GL implementation may blend in 8-bit fixed point (llvmpipe does),
// which can differ from this in the last bit.
inline Rgba8 blend_unorm8(const BlendState& state, glm::vec4 src0, glm::vec4 src1, Rgba8 dst, bool srgb) {
    const auto clamp01 = [](glm::vec4 v) { return glm::clamp(v, 0.0f, 1.0f); };
    glm::vec4 result = clamp01(src0);
    if (state.enabled) {
        const glm::vec4 dst_linear = srgb ? srgb8_alpha8_to_linear(dst) : rgba8_to_vec4(dst);
        // All inputs are in [0, 1], hence so are all factors (the spec's factor clamp is implied).
        result = blend_inputs(state, BlendInputs{result, clamp01(src1), dst_linear, clamp01(state.constant_color)});
    }
    return srgb ? linear_to_srgb8_alpha8(result) : vec4_to_rgba8(result);
}

// glColorMask (GL 4.5 §17.4.2): channels whose mask is false keep the old value.
inline glm::vec4 apply_write_mask(glm::bvec4 mask, glm::vec4 blended, glm::vec4 old) {
    return {mask.r ? blended.r : old.r, mask.g ? blended.g : old.g, mask.b ? blended.b : old.b,
            mask.a ? blended.a : old.a};
}
inline Rgba8 apply_write_mask(glm::bvec4 mask, Rgba8 blended, Rgba8 old) {
    return {mask.r ? blended.r : old.r, mask.g ? blended.g : old.g, mask.b ? blended.b : old.b,
            mask.a ? blended.a : old.a};
}

// ---- Per-draw queries -----------------------------------------------------------------------------

// True when blending is enabled and a factor that is used (not under MIN/MAX) reads Source
// Color 1 (SRC1_COLOR, SRC1_ALPHA and their ONE_MINUS_ forms): the fragment shader's second
// output matters (dual-source blending).
bool reads_src1(const BlendState& state);

// True when blending is enabled and the blended colour can depend on the destination: MIN or
// MAX, a destination factor other than ZERO, or a factor that reads the destination (DST_*,
// ONE_MINUS_DST_*, SRC_ALPHA_SATURATE). When false the colour buffer need not be read for
// blending (dst · 0 is taken as 0, as GL implementations do). The write mask is separate: a
// masked channel keeps the old value whatever this says.
bool reads_dst(const BlendState& state);

// ---- Named presets: the blend modes of the "Blending" slides ----------------------------------
// Each is glEnable(GL_BLEND) + glBlendEquation(GL_FUNC_ADD) + glBlendFunc(src, dst). glBlendFunc
// sets the RGB and the alpha factors alike, so every preset uses the same factors for alpha as
// for RGB — exactly the state the slides' GL calls produce. (For the non-premultiplied presets
// this makes the stored alpha e.g. As·As + (1 − As)·Ad for blend_alpha; use the premultiplied
// presets when the destination alpha must be a coverage.) Constant colour and write mask keep
// their defaults.

// "Alpha Blending": Final = As · Src + (1 − As) · Dst.
// glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA).
BlendState blend_alpha();

// "Additives Blending": Final = Src + Dst. glBlendFunc(GL_ONE, GL_ONE).
BlendState blend_additive();

// "Gewichtetes Additives Blending" (weighted additive): Final = As · Src + Dst.
// glBlendFunc(GL_SRC_ALPHA, GL_ONE).
BlendState blend_weighted_additive();

// "Vormultipliziertes Additives Blending" (premultiplied additive): Final = Src + Dst, where the
// shader already multiplied Src by its alpha. The same GL state as blend_additive
// (glBlendFunc(GL_ONE, GL_ONE)); the name records the input convention.
BlendState blend_premultiplied_additive();

// "Vormultipliziertes Alpha Blending" (premultiplied alpha): Final = Src + (1 − As) · Dst.
// glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA). The slide's point: it subsumes the others —
// As = 0 gives additive; Src.rgb *= As gives alpha blending; Src.rgb *= As then As = 0 gives
// weighted additive — so differently blended effects can share one draw call.
BlendState blend_premultiplied_alpha();

// "Wasser" (dual-source): Final = 1 · Src0 + Src1 · Dst, with Src0 = add_color (output index 0)
// and Src1 = mul_color (output index 1). glBlendFunc(GL_ONE, GL_SRC1_COLOR).
BlendState blend_dual_source_water();

}  // namespace rk
