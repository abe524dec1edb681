// Texture lookups in lane shaders: GLSL's texture(), textureLod() and textureGrad() for a lane
// type L (Quad, the reference, or Pack), the same lookups as raster/texture.h's one-fragment
// functions (GL 4.5 §8.14–§8.15) and bit for bit their results:
//   texture(tex, s, st)            λ from the quad's coarse derivatives of st (§8.14.1), one λ per
//                                  quad as llvmpipe computes it, so every lane of a quad reads the
//                                  same levels;
//   texture_lod(tex, s, st, lod)   λ_base = lod;
//   texture_grad(tex, s, st, dPdx, dPdy)  λ_base from the given derivatives, which must be equal
//                                  across each quad (the quad's own, or those moved by a uniform
//                                  matrix: a texture transform);
//   texture_at_lambda(tex, s, st, λ) for an already clamped λ.
//
// The sampler is a run-time Sampler or a FixedSampler whose filters and wraps are template
// arguments (as llvmpipe compiles a sampler for its state). For a fixed LINEAR_MIPMAP_LINEAR /
// LINEAR sampler with REPEAT or CLAMP_TO_EDGE wraps on an RGBA32F texture, Pack lanes take a
// vectorised path: the bilinear footprint of eight lanes in vector registers and their texels
// by gathers, with the operations of sample_bilinear in its order. Every other case reads each
// lane through the one-fragment functions, which is the same lookup, only slower.
#pragma once

#include "raster/lane_derivatives.h"
#include "raster/lane_texels.h"
#include "raster/lane_vector.h"
#include "raster/pack.h"
#include "raster/texture.h"

#include <glm/glm.hpp>

namespace rk {

// A sampler object whose filters and wraps are fixed at compile time; the LOD clamps and bias
// stay values. runtime() is the same state as a Sampler.
template <Filter Min, Filter Mag, Wrap WrapS, Wrap WrapT>
struct FixedSampler {
    static_assert(Mag == Filter::nearest || Mag == Filter::linear, "a magnification filter is NEAREST or LINEAR");
    glm::vec4 border_color{0.0f};
    float min_lod = -1000.0f, max_lod = 1000.0f, lod_bias = 0.0f;
    Sampler runtime() const {
        Sampler s;
        s.wrap_s = WrapS, s.wrap_t = WrapT;
        s.min_filter = Min, s.mag_filter = Mag;
        s.border_color = border_color;
        s.min_lod = min_lod, s.max_lod = max_lod, s.lod_bias = lod_bias;
        return s;
    }
};
// The trilinear sampler of raster/texture.h's trilinear_sampler with fixed wraps.
template <Wrap WrapS, Wrap WrapT>
using TrilinearSampler = FixedSampler<Filter::linear_mipmap_linear, Filter::linear, WrapS, WrapT>;

inline const Sampler& runtime_sampler(const Sampler& s) { return s; }
template <Filter Min, Filter Mag, Wrap WrapS, Wrap WrapT>
Sampler runtime_sampler(const FixedSampler<Min, Mag, WrapS, WrapT>& s) {
    return s.runtime();
}

namespace detail {

#if RK_PACK_AVX2
// One RGBA32F texel per lane: eight 16-byte loads, transposed to the four channels (the same
// values as four gathers of the channels, with a quarter of the loads).
[[gnu::always_inline]] inline PackVec4<Pack> gather_rgba(const float* base, PackInt texel) {
    alignas(32) int index[pack_width];
    _mm256_store_si256(reinterpret_cast<__m256i*>(index), texel.v);
    const auto pair = [&](int lo, int hi) {  // texel of lane lo in the low half, of lane hi in the high
        return _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(base + 4 * std::ptrdiff_t(index[lo]))),
                                    _mm_loadu_ps(base + 4 * std::ptrdiff_t(index[hi])), 1);
    };
    const __m256 t04 = pair(0, 4), t15 = pair(1, 5), t26 = pair(2, 6), t37 = pair(3, 7);
    const __m256 xy01 = _mm256_unpacklo_ps(t04, t15), zw01 = _mm256_unpackhi_ps(t04, t15);  // and 4, 5
    const __m256 xy23 = _mm256_unpacklo_ps(t26, t37), zw23 = _mm256_unpackhi_ps(t26, t37);  // and 6, 7
    return {Pack(_mm256_shuffle_ps(xy01, xy23, 0x44)), Pack(_mm256_shuffle_ps(xy01, xy23, 0xee)),
            Pack(_mm256_shuffle_ps(zw01, zw23, 0x44)), Pack(_mm256_shuffle_ps(zw01, zw23, 0xee))};
}

// sample_bilinear on eight lanes of one level (wraps fixed, no border texels):
//   u = s·W − ½, i0 = wrap(⌊u⌋), i1 = wrap(⌊u⌋ + 1), α = u − ⌊u⌋ (likewise j, β),
//   τ = (1 − α)(1 − β)·τ00, += α(1 − β)·τ10, += (1 − α)β·τ01, += αβ·τ11.
template <Wrap WrapS, Wrap WrapT>
[[gnu::always_inline]] inline PackVec4<Pack> bilinear_lanes(const Image2D<glm::vec4>& level, Pack s, Pack t) {
    const Pack u = s * Pack(static_cast<float>(level.width)) - Pack(0.5f);
    const Pack v = t * Pack(static_cast<float>(level.height)) - Pack(0.5f);
    const PackInt iu = texel_floor(u), iv = texel_floor(v);
    const Pack alpha = u - floor(u), beta = v - floor(v);
    const PackInt i0 = wrap_texel<WrapS>(iu, level.width), i1 = wrap_texel<WrapS>(iu + PackInt(1), level.width);
    const PackInt j0 = wrap_texel<WrapT>(iv, level.height), j1 = wrap_texel<WrapT>(iv + PackInt(1), level.height);
    const PackInt row0 = j0 * PackInt(level.width), row1 = j1 * PackInt(level.width);
    const float* base = &level.texels.data()->x;
    const Pack one(1.0f);
    const Pack w00 = (one - alpha) * (one - beta), w10 = alpha * (one - beta);
    const Pack w01 = (one - alpha) * beta, w11 = alpha * beta;
    PackVec4<Pack> sum = w00 * gather_rgba(base, row0 + i0);
    sum = sum + w10 * gather_rgba(base, row0 + i1);
    sum = sum + w01 * gather_rgba(base, row1 + i0);
    sum = sum + w11 * gather_rgba(base, row1 + i1);
    return sum;
}
#endif

}  // namespace detail

// GLSL texture() for an already clamped λ per lane (texture_at_lambda of raster/texture.h).
// λ must be equal across each quad (what texture() and textureLod() with a quad-uniform lod give).
template <class Texel, class L>
Vec4<L> texture_at_lambda(const Texture2D<Texel>& tex, const Sampler& s, const PackVec2<L>& st, L lambda) {
    return make_vec4_lanes<L>([&](int i) {
        return texture_at_lambda(tex, s, glm::vec2(lane(st.x, i), lane(st.y, i)), lane(lambda, i));
    });
}
// The same for a FixedSampler: its run-time state, lane by lane. The overload below, more
// specialised, is the vectorised lookup for the states it serves; overload resolution picks it.
template <class Texel, Filter Min, Filter Mag, Wrap WrapS, Wrap WrapT, class L>
Vec4<L> texture_at_lambda(const Texture2D<Texel>& tex, const FixedSampler<Min, Mag, WrapS, WrapT>& s,
                          const PackVec2<L>& st, L lambda) {
    return texture_at_lambda(tex, s.runtime(), st, lambda);
}

#if RK_PACK_AVX2
// The vectorised trilinear lookup (LINEAR_MIPMAP_LINEAR, LINEAR) with REPEAT or CLAMP_TO_EDGE:
// texture_at_lambda's select_mip per quad, then the levels each quad reads, bilinear on eight lanes
// per level read. The two quads of a Pack usually read the same levels; where they do not, each
// level set is read for all lanes and every lane keeps its own quad's.
template <Wrap WrapS, Wrap WrapT>
    requires((WrapS == Wrap::repeat || WrapS == Wrap::clamp_to_edge) &&
             (WrapT == Wrap::repeat || WrapT == Wrap::clamp_to_edge))
PackVec4<Pack> texture_at_lambda(const Texture2D<glm::vec4>& tex, const TrilinearSampler<WrapS, WrapT>& s,
                                 const PackVec2<Pack>& st, Pack lambda) {
    if (tex.empty()) return PackVec4<Pack>(Pack(0.0f), Pack(0.0f), Pack(0.0f), Pack(1.0f));
    const Sampler rs = s.runtime();
    const auto levels = [&](const MipSelection& m) {
        PackVec4<Pack> t = detail::bilinear_lanes<WrapS, WrapT>(tex.levels[std::size_t(m.level0)], st.x, st.y);
        if (m.level1_weight > 0.0f) {
            const Pack w(m.level1_weight);
            t = (Pack(1.0f) - w) * t +
                w * detail::bilinear_lanes<WrapS, WrapT>(tex.levels[std::size_t(m.level1)], st.x, st.y);
        }
        return t;
    };
    const MipSelection m0 = select_mip(rs, tex.level_count(), lambda[quad_lane<Pack>(0)]);
    const MipSelection m1 = select_mip(rs, tex.level_count(), lambda[quad_lane<Pack>(1)]);
    if (m0.level0 != m1.level0) {
        const PackMask second = PackMask::from_bits(0xccu);  // lanes 2, 3, 6, 7: quad 1
        return select(second, levels(m1), levels(m0));
    }
    // One first level for both quads; where a quad's weight is > 0 its second level is the next
    // one (select_mip), so one more read serves both, each lane with its quad's weight.
    PackVec4<Pack> t = detail::bilinear_lanes<WrapS, WrapT>(tex.levels[std::size_t(m0.level0)], st.x, st.y);
    if (m0.level1_weight > 0.0f || m1.level1_weight > 0.0f) {
        const Pack w = per_quad<Pack>([&](int q) { return q == 0 ? m0.level1_weight : m1.level1_weight; });
        const PackVec4<Pack> t1 =
            detail::bilinear_lanes<WrapS, WrapT>(tex.levels[std::size_t(m0.level0) + 1], st.x, st.y);
        t = select(w > Pack(0.0f), (Pack(1.0f) - w) * t + w * t1, t);
    }
    return t;
}
#endif

// GLSL texture(sampler2D, st) in a lane shader: λ from the quad's coarse derivatives of st.
template <class Texel, class S, class L>
Vec4<L> texture(const Texture2D<Texel>& tex, const S& s, const PackVec2<L>& st) {
    if (tex.empty()) return Vec4<L>(L(0.0f), L(0.0f), L(0.0f), L(1.0f));
    const PackVec2<L> dx = dFdx(st), dy = dFdy(st);
    const glm::ivec2 size(tex.width(), tex.height());
    const Sampler& rs = runtime_sampler(s);
    const L lambda = per_quad<L>([&](int q) {
        const int l = quad_lane<L>(q);
        const glm::vec2 ddx(lane(dx.x, l), lane(dx.y, l)), ddy(lane(dy.x, l), lane(dy.y, l));
        return texture_lambda(rs, lod_from_derivatives(size, ddx, ddy));
    });
    return texture_at_lambda(tex, s, st, lambda);
}

// GLSL textureLod(sampler2D, st, lod) in a lane shader (lod equal across each quad).
template <class Texel, class S, class L>
Vec4<L> texture_lod(const Texture2D<Texel>& tex, const S& s, const PackVec2<L>& st, L lod) {
    const Sampler& rs = runtime_sampler(s);
    const L lambda = per_quad<L>([&](int q) { return texture_lambda(rs, lane(lod, quad_lane<L>(q))); });
    return texture_at_lambda(tex, s, st, lambda);
}

// GLSL textureGrad(sampler2D, st, dPdx, dPdy) in a lane shader, with a run-time sampler (a glTF
// file's): λ per quad from the derivatives of its top-left lane. On Pack lanes a trilinear
// (LINEAR_MIPMAP_LINEAR, LINEAR) sampler with REPEAT or CLAMP_TO_EDGE wraps takes the vectorised
// lookup of its FixedSampler (the same state: λ is already clamped, so only the filters and wraps
// matter); other states read each lane through raster/texture.h.
template <class Texel, class L>
Vec4<L> texture_grad(const Texture2D<Texel>& tex, const Sampler& s, const PackVec2<L>& st, const PackVec2<L>& dPdx,
                     const PackVec2<L>& dPdy) {
    if (tex.empty()) return Vec4<L>(L(0.0f), L(0.0f), L(0.0f), L(1.0f));
    const glm::ivec2 size(tex.width(), tex.height());
    const L lambda = per_quad<L>([&](int q) {
        const int l = quad_lane<L>(q);
        const glm::vec2 ddx(lane(dPdx.x, l), lane(dPdx.y, l)), ddy(lane(dPdy.x, l), lane(dPdy.y, l));
        return texture_lambda(s, lod_from_derivatives(size, ddx, ddy));
    });
#if RK_PACK_AVX2
    if constexpr (std::is_same_v<L, Pack> && std::is_same_v<Texel, glm::vec4>) {
        const auto fast = [](Wrap w) { return w == Wrap::repeat || w == Wrap::clamp_to_edge; };
        if (s.min_filter == Filter::linear_mipmap_linear && s.mag_filter == Filter::linear && fast(s.wrap_s) &&
            fast(s.wrap_t)) {
            const auto wrap_t = [&]<Wrap S>() {
                return s.wrap_t == Wrap::repeat ? texture_at_lambda(tex, TrilinearSampler<S, Wrap::repeat>{}, st, lambda)
                                                : texture_at_lambda(tex, TrilinearSampler<S, Wrap::clamp_to_edge>{}, st,
                                                                    lambda);
            };
            return s.wrap_s == Wrap::repeat ? wrap_t.template operator()<Wrap::repeat>()
                                            : wrap_t.template operator()<Wrap::clamp_to_edge>();
        }
    }
#endif
    return texture_at_lambda(tex, s, st, lambda);
}

}  // namespace rk
