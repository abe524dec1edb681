// Specialised blend paths for the common blend states, for float and for 8-bit (RGBA8, sRGB8)
// targets.
//
// The blend unit (raster/blend.h) evaluates GL's general formula with a switch per factor. A
// draw whose state is one of the frequent cases instead gets a fragment stage compiled for
// exactly that formula, chosen once per draw (never per fragment). Each path evaluates the
// same float expression as blend_float does for that state, so results are bit-identical
// (tests/test_blend_path.cpp checks this) — only the switches are gone. The 8-bit paths do
// what blend_unorm8 does around that expression (clamp the source, decode the destination,
// encode the result); none of the specialised states reads Source Color 1 or the constant
// colour, so their clamps can be left out.
#pragma once

#include "raster/blend.h"

#include <cstdint>
#include <initializer_list>

namespace rk {

enum class BlendPath : std::uint8_t {
    replace,             // blending off, all channels written: dst = src0
    additive,            // (ONE, ONE), add:                     dst = src0 + dst
    premultiplied_over,  // (ONE, ONE_MINUS_SRC_ALPHA), add:     dst = src0 + dst·(1 − src0.a)
    alpha_over,          // (SRC_ALPHA, ONE_MINUS_SRC_ALPHA), add: dst = src0·a + dst·(1 − a)
    general,             // anything else: the full blend unit, with the write mask
};

// A set of specialised blend paths: those a fragment shader's stage is compiled for. The
// general path is always there (every state can take it, with the same result), so it is in
// every set.
struct BlendPaths {
    std::uint8_t bits = 0;
    constexpr BlendPaths(std::initializer_list<BlendPath> paths) {
        for (const BlendPath p : paths) bits = std::uint8_t(bits | (1u << unsigned(p)));
    }
    constexpr bool contains(BlendPath p) const { return p == BlendPath::general || ((bits >> unsigned(p)) & 1u) != 0; }
};
inline constexpr BlendPaths all_blend_paths{BlendPath::replace, BlendPath::additive, BlendPath::premultiplied_over,
                                            BlendPath::alpha_over};

// The specialised blend paths a fragment shader is compiled for: FS::blend_paths where it
// declares them (pipeline/shader.h), else blending off (replace). Each path is a whole fragment
// stage (and its reference instantiation) compiled for that shader, so a shader gets only those
// of the states it is drawn with; a draw in a state that FS has no path for takes the general
// path, which gives the same frame, bit for bit (tests/test_blend_path.cpp), only slower
// (PassStats::draws_general_blend counts such draws).
template <class FS>
constexpr BlendPaths specialised_blend_paths() {
    if constexpr (requires { FS::blend_paths; })
        return FS::blend_paths;
    else
        return BlendPaths{BlendPath::replace};
}

inline BlendPath classify_blend(const BlendState& b) {
    const bool all_channels = b.write_mask.r && b.write_mask.g && b.write_mask.b && b.write_mask.a;
    if (!all_channels) return BlendPath::general;
    if (!b.enabled) return BlendPath::replace;
    const bool same = b.equation_rgb == BlendEquation::add && b.equation_alpha == BlendEquation::add &&
                      b.src_factor_rgb == b.src_factor_alpha && b.dst_factor_rgb == b.dst_factor_alpha;
    if (!same) return BlendPath::general;
    if (b.src_factor_rgb == BlendFactor::one && b.dst_factor_rgb == BlendFactor::one) return BlendPath::additive;
    if (b.src_factor_rgb == BlendFactor::one && b.dst_factor_rgb == BlendFactor::one_minus_src_alpha)
        return BlendPath::premultiplied_over;
    if (b.src_factor_rgb == BlendFactor::src_alpha && b.dst_factor_rgb == BlendFactor::one_minus_src_alpha)
        return BlendPath::alpha_over;
    return BlendPath::general;
}

// The new colour of a float target for blend path P (write mask applied).
template <BlendPath P>
inline glm::vec4 blend_float_path(const BlendState& b, const glm::vec4& src0, const glm::vec4& src1,
                                  const glm::vec4& dst) {
    if constexpr (P == BlendPath::replace) {
        return src0;
    } else if constexpr (P == BlendPath::additive) {
        return src0 * 1.0f + dst * 1.0f;
    } else if constexpr (P == BlendPath::premultiplied_over) {
        return src0 * 1.0f + dst * (1.0f - src0.a);
    } else if constexpr (P == BlendPath::alpha_over) {
        return src0 * src0.a + dst * (1.0f - src0.a);
    } else {
        const glm::vec4 v = b.enabled ? blend_float(b, src0, src1, dst) : src0;
        return apply_write_mask(b.write_mask, v, dst);
    }
}

// The new value of an 8-bit target (RGBA8, or sRGB8_ALPHA8 when srgb) for blend path P (write
// mask applied), bit-identical to blend_unorm8 + apply_write_mask.
template <BlendPath P>
[[gnu::always_inline]] inline Rgba8 blend_unorm8_path(const BlendState& b, const glm::vec4& src0, const glm::vec4& src1, Rgba8 dst,
                               bool srgb) {
    if constexpr (P == BlendPath::general) {
        return apply_write_mask(b.write_mask, blend_unorm8(b, src0, src1, dst, srgb), dst);
    } else {
        // glm::clamp's min(max(x, 0), 1), written out so it is inlined (NaN stays NaN, then 0).
        const auto clamp01 = [](float x) {
            const float m = x < 0.0f ? 0.0f : x;
            return 1.0f < m ? 1.0f : m;
        };
        const glm::vec4 s(clamp01(src0.r), clamp01(src0.g), clamp01(src0.b), clamp01(src0.a));
        glm::vec4 result = s;
        if constexpr (P != BlendPath::replace) {
            const glm::vec4 d = srgb ? srgb8_alpha8_to_linear(dst) : rgba8_to_vec4(dst);
            result = blend_float_path<P>(b, s, s, d);
        }
        return srgb ? linear_to_srgb8_alpha8(result) : vec4_to_rgba8(result);
    }
}

}  // namespace rk
