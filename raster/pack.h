// Pack: eight float lanes, the wide instantiation of the lane-generic fragment stage and shaders
// (docs/performance.md). With AVX2 it is one 256-bit register; without it (RASTERKIT_NATIVE=OFF
// on a baseline x86-64 target, or another CPU) an array of eight floats with the same
// operations, so the code builds and gives the same results everywhere.
//
// Every operation is the IEEE operation of C++ float on each lane, including the corner cases
// (NaN, ±inf, denormals, −0); tests/test_pack.cpp checks each against scalar float:
//   a + b, a − b, a · b, a / b, sqrt(a)      correctly rounded, as float (-ffp-contract=off:
//                                             nothing is fused into an FMA here either)
//   a < b, a ≤ b, a > b, a ≥ b, a == b        false when either is NaN; a != b true then
//   max(a, b)  ≡ std::max(a, b) = a < b ? b : a   (so NaN in b gives a, NaN in a gives a)
//   min(a, b)  ≡ std::min(a, b) = b < a ? b : a
//   floor(a)                                  std::floor
// Denormals are not flushed (the project never sets FTZ/DAZ), so they survive as in float.
//
// The lane-generic code is written once for a lane type L: Quad (raster/scalar_lanes.h, one 2×2
// quad: the readable reference) and Pack; scalar helper code also uses L = float (Mask<float> = bool).
#pragma once

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <type_traits>

#include "raster/scalar_lanes.h"

#if defined(__AVX2__)
#include <immintrin.h>
#define RK_PACK_AVX2 1
#else
#define RK_PACK_AVX2 0
#endif

namespace rk {

inline constexpr int pack_width = 8;

#if RK_PACK_AVX2

// Eight lane flags, as all-ones / all-zeros lanes (what AVX compares produce).
struct PackMask {
    __m256 v;
    friend PackMask operator&(PackMask a, PackMask b) { return {_mm256_and_ps(a.v, b.v)}; }
    friend PackMask operator|(PackMask a, PackMask b) { return {_mm256_or_ps(a.v, b.v)}; }
    friend PackMask operator!(PackMask a) { return {_mm256_xor_ps(a.v, _mm256_castsi256_ps(_mm256_set1_epi32(-1)))}; }
    // Bit i is lane i.
    unsigned bits() const { return static_cast<unsigned>(_mm256_movemask_ps(v)); }
    static PackMask from_bits(unsigned bits) {
        const __m256i lane_bit = _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128);
        const __m256i b = _mm256_and_si256(_mm256_set1_epi32(static_cast<int>(bits)), lane_bit);
        return {_mm256_castsi256_ps(_mm256_cmpeq_epi32(b, lane_bit))};
    }
};

// Eight int32 lanes (texel coordinates).
struct PackInt {
    __m256i v;
    PackInt() = default;
    PackInt(__m256i x) : v(x) {}
    PackInt(int x) : v(_mm256_set1_epi32(x)) {}
    friend PackInt operator+(PackInt a, PackInt b) { return {_mm256_add_epi32(a.v, b.v)}; }
    friend PackInt operator-(PackInt a, PackInt b) { return {_mm256_sub_epi32(a.v, b.v)}; }
    friend PackInt operator*(PackInt a, PackInt b) { return {_mm256_mullo_epi32(a.v, b.v)}; }  // mod 2^32
    friend PackInt operator^(PackInt a, PackInt b) { return {_mm256_xor_si256(a.v, b.v)}; }
    // Logical shift right: the lanes as uint32.
    friend PackInt operator>>(PackInt a, int n) { return {_mm256_srl_epi32(a.v, _mm_cvtsi32_si128(n))}; }
    friend PackMask operator<(PackInt a, PackInt b) { return {_mm256_castsi256_ps(_mm256_cmpgt_epi32(b.v, a.v))}; }
    friend PackMask operator>(PackInt a, PackInt b) { return {_mm256_castsi256_ps(_mm256_cmpgt_epi32(a.v, b.v))}; }
    int operator[](int i) const {
        alignas(32) int t[8];
        _mm256_store_si256(reinterpret_cast<__m256i*>(t), v);
        return t[i];
    }
};

struct Pack {
    __m256 v;
    Pack() = default;
    Pack(__m256 x) : v(x) {}
    Pack(float x) : v(_mm256_set1_ps(x)) {}
    static Pack load(const float* p) { return {_mm256_loadu_ps(p)}; }
    void store(float* p) const { _mm256_storeu_ps(p, v); }
    // Lanes 0–3 from a[0..3], lanes 4–7 from b[0..3] (two rows of a 4×4 block).
    static Pack load_rows(const float* a, const float* b) {
        return {_mm256_set_m128(_mm_loadu_ps(b), _mm_loadu_ps(a))};
    }
    void store_rows(float* a, float* b) const {
        _mm_storeu_ps(a, _mm256_castps256_ps128(v));
        _mm_storeu_ps(b, _mm256_extractf128_ps(v, 1));
    }
    float operator[](int i) const {
        alignas(32) float t[8];
        _mm256_store_ps(t, v);
        return t[i];
    }

    friend Pack operator+(Pack a, Pack b) { return {_mm256_add_ps(a.v, b.v)}; }
    friend Pack operator-(Pack a, Pack b) { return {_mm256_sub_ps(a.v, b.v)}; }
    friend Pack operator*(Pack a, Pack b) { return {_mm256_mul_ps(a.v, b.v)}; }
    friend Pack operator/(Pack a, Pack b) { return {_mm256_div_ps(a.v, b.v)}; }
    friend Pack operator-(Pack a) { return {_mm256_xor_ps(a.v, _mm256_set1_ps(-0.0f))}; }
    Pack& operator+=(Pack b) { return *this = *this + b; }
    Pack& operator-=(Pack b) { return *this = *this - b; }
    Pack& operator*=(Pack b) { return *this = *this * b; }
    Pack& operator/=(Pack b) { return *this = *this / b; }

    friend PackMask operator<(Pack a, Pack b) { return {_mm256_cmp_ps(a.v, b.v, _CMP_LT_OQ)}; }
    friend PackMask operator<=(Pack a, Pack b) { return {_mm256_cmp_ps(a.v, b.v, _CMP_LE_OQ)}; }
    friend PackMask operator>(Pack a, Pack b) { return {_mm256_cmp_ps(a.v, b.v, _CMP_GT_OQ)}; }
    friend PackMask operator>=(Pack a, Pack b) { return {_mm256_cmp_ps(a.v, b.v, _CMP_GE_OQ)}; }
    friend PackMask operator==(Pack a, Pack b) { return {_mm256_cmp_ps(a.v, b.v, _CMP_EQ_OQ)}; }
    friend PackMask operator!=(Pack a, Pack b) { return {_mm256_cmp_ps(a.v, b.v, _CMP_NEQ_UQ)}; }
};

// m ? a : b per lane.
inline Pack select(PackMask m, Pack a, Pack b) { return {_mm256_blendv_ps(b.v, a.v, m.v)}; }
inline PackInt select(PackMask m, PackInt a, PackInt b) {
    return {_mm256_castps_si256(_mm256_blendv_ps(_mm256_castsi256_ps(b.v), _mm256_castsi256_ps(a.v), m.v))};
}
// maxps(x, y) is x > y ? x : y, so std::max(a, b) = a < b ? b : a is maxps(b, a); likewise min.
inline Pack max(Pack a, Pack b) { return {_mm256_max_ps(b.v, a.v)}; }
inline Pack min(Pack a, Pack b) { return {_mm256_min_ps(b.v, a.v)}; }
inline Pack sqrt(Pack a) { return {_mm256_sqrt_ps(a.v)}; }
inline Pack floor(Pack a) { return {_mm256_round_ps(a.v, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC)}; }
// Truncation toward zero of values already known to fit an int (static_cast<int>).
inline PackInt to_int(Pack a) { return {_mm256_cvttps_epi32(a.v)}; }
inline Pack to_float(PackInt a) { return {_mm256_cvtepi32_ps(a.v)}; }
// base[index[i]] per lane, for lanes in m; other lanes get `fallback`.
inline Pack gather(const float* base, PackInt index, PackMask m, Pack fallback) {
    return {_mm256_mask_i32gather_ps(fallback.v, base, index.v, m.v, 4)};
}
inline Pack lane_index() { return {_mm256_setr_ps(0, 1, 2, 3, 4, 5, 6, 7)}; }
// |a| (std::fabs: the sign bit cleared, so −0 gives +0 and NaN stays NaN).
inline Pack abs(Pack a) { return {_mm256_andnot_ps(_mm256_set1_ps(-0.0f), a.v)}; }
inline PackInt max(PackInt a, PackInt b) { return {_mm256_max_epi32(a.v, b.v)}; }
inline PackInt min(PackInt a, PackInt b) { return {_mm256_min_epi32(a.v, b.v)}; }
// base[index[i]] and base[index[i] + 1] per lane (two neighbouring texels of a row). With
// AVX-512 one gather of eight 64-bit pairs, split into the low and high floats: half the loads
// of two float gathers, from the same cache lines.
inline void gather_pairs(const float* base, PackInt index, Pack& first, Pack& second) {
#if defined(__AVX512F__)
    // The masked and zero-masked forms (all lanes on): g++ 12 warns that the unmasked ones'
    // undefined pass-through "may be used uninitialized".
    const __m512i pairs =
        _mm512_castpd_si512(_mm512_mask_i32gather_pd(_mm512_setzero_pd(), __mmask8(0xff), index.v, base, 4));
    first = {_mm256_castsi256_ps(_mm512_maskz_cvtepi64_epi32(__mmask8(0xff), pairs))};
    const __m512i high = _mm512_maskz_srli_epi64(__mmask8(0xff), pairs, 32);
    second = {_mm256_castsi256_ps(_mm512_maskz_cvtepi64_epi32(__mmask8(0xff), high))};
#else
    first = {_mm256_i32gather_ps(base, index.v, 4)};
    second = {_mm256_i32gather_ps(base + 1, index.v, 4)};
#endif
}

#else  // the portable fallback: the same operations lane by lane (raster/scalar_lanes.h)

using PackMask = ScalarMask<pack_width>;
using PackInt = ScalarInt<pack_width>;
using Pack = ScalarLanes<pack_width>;
inline Pack lane_index() { return Pack::map([](int i) { return static_cast<float>(i); }); }

#endif

inline bool any(PackMask m) { return m.bits() != 0; }

inline bool all(PackMask m) { return m.bits() == 0xffu; }
inline int count(PackMask m) { return std::popcount(m.bits()); }

// The same vocabulary for one lane (L = float), so lane-generic code reads the same for both.
inline float select(bool m, float a, float b) { return m ? a : b; }
inline int select(bool m, int a, int b) { return m ? a : b; }
inline float max(float a, float b) { return std::max(a, b); }
inline float min(float a, float b) { return std::min(a, b); }
inline float abs(float a) { return std::fabs(a); }
inline bool any(bool m) { return m; }
inline bool all(bool m) { return m; }
inline int count(bool m) { return m ? 1 : 0; }

// Lane-type traits: the mask and int types of L, and its width.
template <class L>
struct LaneTraits;
template <>
struct LaneTraits<float> {
    using Mask = bool;
    using Int = int;
    static constexpr int width = 1;
};
template <>
struct LaneTraits<Pack> {
    using Mask = PackMask;
    using Int = PackInt;
    static constexpr int width = pack_width;
};
template <>
struct LaneTraits<Quad> {
    using Mask = ScalarMask<4>;
    using Int = ScalarInt<4>;
    static constexpr int width = 4;
};
template <class L>
using Mask = typename LaneTraits<L>::Mask;
template <class L>
using LaneInt = typename LaneTraits<L>::Int;
template <class L>
inline constexpr int lane_width = LaneTraits<L>::width;

// The lane flags as bits (bit i = lane i) and back.
inline unsigned mask_bits(bool m) { return m ? 1u : 0u; }
inline unsigned mask_bits(PackMask m) { return m.bits(); }
inline unsigned mask_bits(ScalarMask<4> m) { return m.bits(); }
template <class L>
Mask<L> mask_from_bits(unsigned bits) {
    if constexpr (std::is_same_v<L, float>)
        return (bits & 1u) != 0;
    else
        return Mask<L>::from_bits(bits);
}

// A lane type from one float per lane: lane i is f(i).
template <class L, class F>
L make_lanes(F f) {
    if constexpr (std::is_same_v<L, float>) {
        return f(0);
    } else {
        alignas(32) float t[lane_width<L>];
        for (int i = 0; i < lane_width<L>; ++i) t[i] = f(i);
        return L::load(t);
    }
}

// Lane i of a value, as float.
inline float lane(float v, int) { return v; }
template <class L>
    requires(!std::is_same_v<L, float>)
float lane(const L& v, int i) {
    return v[i];
}

}  // namespace rk
