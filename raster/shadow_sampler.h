// The depth-comparison sampler of shadow mapping — GLSL's sampler2DShadow on a texture with
// TEXTURE_COMPARE_MODE = COMPARE_REF_TO_TEXTURE (OpenGL 4.5 §8.23.1 "Depth Texture Comparison
// Mode") — and percentage-closer filtering built from it.
//
// A lookup texture(shadow_map, vec3(s, t, D_ref)) does not return a depth: it compares the
// reference D_ref (the receiver's own depth as the light sees it) with the stored depth D_t
// (the nearest caster's) and returns r = 1 where the comparison passes (lit) and 0 where it
// fails (shadowed), for LEQUAL:
//     r = 1 if D_ref ≤ D_t, else 0.
// Filtering happens *after* the comparison (§8.23.1: with a LINEAR filter "r may be computed by
// comparing more than one depth texture value to the texture reference value … proportional to
// the number of comparison passes"): LINEAR compares each of the four texels of the bilinear
// footprint and weights the four 0/1 results bilinearly, as llvmpipe and GPUs do. Filtering the
// depths first and comparing once would give a hard 0/1 edge at a blurred position instead.
//
// Shadow maps are one level (a depth attachment), so there is no mipmapping: the filter is the
// same for minification and magnification. DEPTH_COMPONENT32F is a float format, so neither
// D_ref nor D_t is clamped to [0, 1] (§8.23.1 clamps only fixed-point depth formats).
#pragma once

#include "raster/depth.h"
#include "raster/image.h"
#include "raster/lookup_trace.h"
#include "raster/lane_texels.h"
#include "raster/pack.h"
#include "raster/texture.h"

#include <glm/glm.hpp>

#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

namespace rk {

// A sampler object in compare mode (GL 4.5 §8.2, §8.23). The defaults are the course's shadow
// map: NEAREST, CLAMP_TO_BORDER with border depth 1 (so points outside the light's frustum
// compare D_ref ≤ 1 and are lit), LEQUAL.
struct ShadowSampler {
    Filter filter = Filter::nearest;  // nearest or linear (TEXTURE_MIN_FILTER = MAG_FILTER)
    Wrap wrap_s = Wrap::clamp_to_border, wrap_t = Wrap::clamp_to_border;
    CompareFunc compare_func = CompareFunc::lequal;  // TEXTURE_COMPARE_FUNC
    float border_depth = 1.0f;                        // TEXTURE_BORDER_COLOR.r
};

// r of §8.23.1 for one texel: 1 if `D_ref <func> D_t` holds, else 0. The table of the eight
// functions is glDepthFunc's with D_ref as the incoming and D_t as the stored value
// (LEQUAL: D_ref ≤ D_t, GREATER: D_ref > D_t, NEVER: 0, ALWAYS: 1, …).
inline float shadow_compare(CompareFunc func, float d_ref, float d_t) {
    return depth_compare(func, d_ref, d_t) ? 1.0f : 0.0f;
}

// GLSL texture(sampler2DShadow, vec3(s, t, D_ref)) on a one-level depth texture.
//   NEAREST: r = cmp(D_ref, D_t(i, j)) for the texel containing (s, t)   (§8.14.2)
//   LINEAR:  r = Σ_k w_k · cmp(D_ref, D_t(texel_k)) over the bilinear footprint
//            (w = (1 − α)(1 − β), α(1 − β), (1 − α)β, αβ): compare first, then filter.
inline float texture_shadow(const Image2D<float>& map, const ShadowSampler& s, glm::vec3 str) {
    const glm::ivec2 size{map.width, map.height};
    const glm::vec2 st{str.x, str.y};
    if (s.filter == Filter::nearest) {
        const glm::ivec2 ij = nearest_texel(size, s.wrap_s, s.wrap_t, st);
        return shadow_compare(s.compare_func, str.z, fetch_texel(map, ij, s.border_depth));
    }
    const BilinearFootprint f = bilinear_footprint(size, s.wrap_s, s.wrap_t, st);
    float r = 0.0f;
    for (int k = 0; k < 4; ++k) r += f.weight[k] * shadow_compare(s.compare_func, str.z, fetch_texel(map, f.texel[k], s.border_depth));
    return r;
}

// ---- The sampler compiled for one state (as llvmpipe compiles its samplers) ----------------------

// A ShadowSampler whose filter, wraps and compare function are template arguments: a shader
// that holds one gets texture_shadow with no run-time switch on the state (only the border
// depth stays a value). Its lookups equal texture_shadow with runtime() bit for bit.
template <Filter F, Wrap WrapS, Wrap WrapT, CompareFunc Func>
struct FixedShadowSampler {
    static_assert(F == Filter::nearest || F == Filter::linear, "a shadow map has one level");
    float border_depth = 1.0f;
    ShadowSampler runtime() const { return ShadowSampler{F, WrapS, WrapT, Func, border_depth}; }
};

// One fragment: texture_shadow with the constant state (the switches fold away when inlined).
template <Filter F, Wrap WrapS, Wrap WrapT, CompareFunc Func>
[[gnu::always_inline]] inline float texture_shadow(const Image2D<float>& map,
                                                   const FixedShadowSampler<F, WrapS, WrapT, Func>& s, float u,
                                                   float v, float d_ref) {
    return texture_shadow(map, s.runtime(), glm::vec3(u, v, d_ref));
}

namespace detail {

// fetch_texel per lane: the texel at (i, j), or the border depth outside the level.
template <Wrap WrapS, Wrap WrapT, class L>
inline L fetch_texel(const Image2D<float>& map, LaneInt<L> i, LaneInt<L> j, float border) {
    if constexpr (WrapS == Wrap::clamp_to_border || WrapT == Wrap::clamp_to_border) {
        using I = LaneInt<L>;
        const Mask<L> outside = (i < I(0)) | (j < I(0)) | !(i < I(map.width)) | !(j < I(map.height));
        const Mask<L> inside = !outside;
        const I index = select(inside, j * I(map.width) + i, I(0));
        return gather(map.texels.data(), index, inside, L(border));
    } else {
        return gather(map.texels.data(), j * LaneInt<L>(map.width) + i, mask_from_bits<L>(~0u), L(border));
    }
}

}  // namespace detail

// The texels a PCF lookup of kernel size n compares (shadow_pcf's taps), each with its weight, depth
// and comparison result: what `rasterkit explain` shows of a shadow lookup.
std::vector<TexelRead> shadow_taps(const Image2D<float>& map, const ShadowSampler& s, glm::vec3 str, int n);

// Reports lane active_lookup_trace()->lane of a reference-lane (Quad) shadow lookup, when this
// thread traces a fragment (raster/lookup_trace.h); `r` is what the lanes got.
template <class L>
void trace_shadow_lookup(const Image2D<float>& map, const ShadowSampler& s, L u, L v, L d_ref, L r, int n) {
    LookupTrace* trace = active_lookup_trace();
    if (!trace) return;
    for (int i = 0; i < lane_width<L>; ++i) {
        if (!(trace->lanes >> i & 1u)) continue;
        LookupEvent e;
        e.lane = i;
        e.kind = "shadow";
        e.filter = n <= 1   ? "NEAREST"
                   : n == 2 ? "LINEAR (2x2 PCF)"
                            : "PCF " + std::to_string(n) + "x" + std::to_string(n);
        e.image = &map;
        e.width = map.width;
        e.height = map.height;
        e.st = glm::vec2(lane(u, i), lane(v, i));
        e.d_ref = lane(d_ref, i);
        e.texels = shadow_taps(map, s, glm::vec3(e.st, e.d_ref), n);
        e.result = glm::vec4(lane(r, i), 0.0f, 0.0f, 0.0f);
        trace->events.push_back(std::move(e));
    }
}

// A quad or eight fragments: texture_shadow's arithmetic per lane, the state fixed at compile time.
template <Filter F, Wrap WrapS, Wrap WrapT, CompareFunc Func, class L>
    requires(!std::is_same_v<L, float>)
inline L texture_shadow(const Image2D<float>& map, const FixedShadowSampler<F, WrapS, WrapT, Func>& s, L u, L v,
                        L d_ref) {
    using I = LaneInt<L>;
    // The comparison of raster/depth.h per lane; Func is a constant, so its switch folds away.
    const auto compare = [&](L d_t) { return select(depth_compare<L>(Func, d_ref, d_t), L(1.0f), L(0.0f)); };
    const L w(static_cast<float>(map.width)), h(static_cast<float>(map.height));
    if constexpr (F == Filter::nearest) {
        const I i = detail::wrap_texel<WrapS>(detail::texel_floor(u * w), map.width);
        const I j = detail::wrap_texel<WrapT>(detail::texel_floor(v * h), map.height);
        const L r = compare(detail::fetch_texel<WrapS, WrapT, L>(map, i, j, s.border_depth));
        if constexpr (std::is_same_v<L, Quad>) trace_shadow_lookup(map, s.runtime(), u, v, d_ref, r, 1);
        return r;
    } else {
        const L x = u * w - L(0.5f), y = v * h - L(0.5f);
        const I iu = detail::texel_floor(x), iv = detail::texel_floor(y);
        const L alpha = x - floor(x), beta = y - floor(y);
        const I j0 = detail::wrap_texel<WrapT>(iv, map.height), j1 = detail::wrap_texel<WrapT>(iv + 1, map.height);
        L t00, t10, t01, t11;  // D_t at (i0, j0), (i1, j0), (i0, j1), (i1, j1)
        if (WrapS == Wrap::clamp_to_edge && WrapT != Wrap::clamp_to_border && map.width >= 2) {
            // Both columns from one pair load per row. With i = clamp(iu, 0, W − 2), the pair holds
            // columns i and i + 1, and the clamped columns of the footprint are among them:
            //   iu ≤ −1:          i0 = i1 = 0 = i
            //   0 ≤ iu ≤ W − 2:   i0 = iu = i, i1 = i + 1
            //   iu ≥ W − 1:       i0 = i1 = W − 1 = i + 1
            // so D_t(i0) is the pair's second texel where iu > W − 2, else its first, and D_t(i1) is
            // its first where iu < 0, else its second: the same texels as fetch_texel's, bit for bit.
            const I i = min(max(iu, I(0)), I(map.width - 2));
            const Mask<L> right = iu > I(map.width - 2), left = iu < I(0);
            L a0, b0, a1, b1;
            gather_pairs(map.texels.data(), j0 * I(map.width) + i, a0, b0);
            gather_pairs(map.texels.data(), j1 * I(map.width) + i, a1, b1);
            t00 = select(right, b0, a0), t10 = select(left, a0, b0);
            t01 = select(right, b1, a1), t11 = select(left, a1, b1);
        } else {
            const I i0 = detail::wrap_texel<WrapS>(iu, map.width);
            const I i1 = detail::wrap_texel<WrapS>(iu + 1, map.width);
            t00 = detail::fetch_texel<WrapS, WrapT, L>(map, i0, j0, s.border_depth);
            t10 = detail::fetch_texel<WrapS, WrapT, L>(map, i1, j0, s.border_depth);
            t01 = detail::fetch_texel<WrapS, WrapT, L>(map, i0, j1, s.border_depth);
            t11 = detail::fetch_texel<WrapS, WrapT, L>(map, i1, j1, s.border_depth);
        }
        const L one(1.0f);
        L r(0.0f);
        r = r + ((one - alpha) * (one - beta)) * compare(t00);
        r = r + (alpha * (one - beta)) * compare(t10);
        r = r + ((one - alpha) * beta) * compare(t01);
        r = r + (alpha * beta) * compare(t11);
        if constexpr (std::is_same_v<L, Quad>) trace_shadow_lookup(map, s.runtime(), u, v, d_ref, r, 2);
        return r;
    }
}

// Percentage-closer filtering (Reeves, Salesin & Cook 1987) with an n×n kernel: the fraction of
// comparisons that pass, taken over n×n texels around (s, t).
//   n = 1: one NEAREST compare — the plain shadow test, hard edges.
//   n = 2: one LINEAR compare (the "hardware PCF" GPUs give sampler2DShadow for free): the 2×2
//          texels around (s, t), bilinear weights — edges become a one-texel ramp.
//   n ≥ 3: n × n NEAREST compares at texel offsets (i, j), i, j ∈ {−(n − 1)/2, …, (n − 1)/2}
//          (half-integers for even n), averaged with equal weights:
//              r = 1/n² · Σ_ij cmp(D_ref, D_t(s + i/W, t + j/H))
//          — a box filter n texels wide, n² + 1 grey levels.
// s.filter is ignored (n selects it). n < 1 is treated as 1.
float shadow_pcf(const Image2D<float>& map, const ShadowSampler& s, glm::vec3 str, int n);

}  // namespace rk
