// Reading and writing the pixels of eight lanes — two rows of four pixels of a 4×4 block, lanes
// 0–3 the lower row, 4–7 the upper — in the attachments' formats, as PackVec4<Pack> (one pack
// per channel: the shaders' and the blend paths' layout):
//   RGBA32F: eight glm::vec4 (AoS) ⇄ four packs — a 4×4 transpose in each 128-bit half.
//   RGBA8:   eight Rgba8 ⇄ four packs, with exactly raster/color.h's conversions:
//            c / 255 (the same correctly rounded division unorm8_to_float's table holds) and
//            float_to_unorm8 (clamp, ·255, round half to even with the 1.5·2²³ addition).
#pragma once

#include "raster/color.h"
#include "raster/lane_vector.h"

#include <glm/glm.hpp>

#include <cstring>

namespace rk {

using PackRgba = PackVec4<Pack>;

#if RK_PACK_AVX2

namespace detail {
// The 4×4 transpose of each 128-bit half: (x0 y0 z0 w0 | ...) rows ⇄ (x0 x1 x2 x3 | ...) columns.
inline void transpose4_halves(__m256& r0, __m256& r1, __m256& r2, __m256& r3) {
    const __m256 t0 = _mm256_unpacklo_ps(r0, r1), t1 = _mm256_unpackhi_ps(r0, r1);
    const __m256 t2 = _mm256_unpacklo_ps(r2, r3), t3 = _mm256_unpackhi_ps(r2, r3);
    r0 = _mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(1, 0, 1, 0));
    r1 = _mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(3, 2, 3, 2));
    r2 = _mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(1, 0, 1, 0));
    r3 = _mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(3, 2, 3, 2));
}
}  // namespace detail

[[gnu::always_inline]] inline PackRgba load_rgba_rows(const glm::vec4* a, const glm::vec4* b) {
    const float* fa = &a[0].x;
    const float* fb = &b[0].x;
    __m256 r0 = _mm256_loadu2_m128(fb + 0, fa + 0), r1 = _mm256_loadu2_m128(fb + 4, fa + 4);
    __m256 r2 = _mm256_loadu2_m128(fb + 8, fa + 8), r3 = _mm256_loadu2_m128(fb + 12, fa + 12);
    detail::transpose4_halves(r0, r1, r2, r3);
    return {Pack(r0), Pack(r1), Pack(r2), Pack(r3)};
}

[[gnu::always_inline]] inline void store_rgba_rows(glm::vec4* a, glm::vec4* b, const PackRgba& v) {
    __m256 r0 = v.x.v, r1 = v.y.v, r2 = v.z.v, r3 = v.w.v;
    detail::transpose4_halves(r0, r1, r2, r3);
    float* fa = &a[0].x;
    float* fb = &b[0].x;
    _mm256_storeu2_m128(fb + 0, fa + 0, r0);
    _mm256_storeu2_m128(fb + 4, fa + 4, r1);
    _mm256_storeu2_m128(fb + 8, fa + 8, r2);
    _mm256_storeu2_m128(fb + 12, fa + 12, r3);
}

[[gnu::always_inline]] inline PackRgba load_rgba8_rows(const Rgba8* a, const Rgba8* b) {
    const __m256i p = _mm256_loadu2_m128i(reinterpret_cast<const __m128i*>(b), reinterpret_cast<const __m128i*>(a));
    const __m256i byte = _mm256_set1_epi32(0xff);
    const __m256 d = _mm256_set1_ps(255.0f);
    const auto channel = [&](int shift) {
        return Pack(_mm256_div_ps(_mm256_cvtepi32_ps(_mm256_and_si256(_mm256_srli_epi32(p, shift), byte)), d));
    };
    return {channel(0), channel(8), channel(16), channel(24)};
}

// float_to_unorm8 per lane, as an int in 0..255.
[[gnu::always_inline]] inline __m256i pack_to_unorm8(Pack f) {
    constexpr float round_magic = 0x1.8p23f;
    const __m256 x = _mm256_mul_ps(f.v, _mm256_set1_ps(255.0f));
    const __m256 rounded = _mm256_sub_ps(_mm256_add_ps(x, _mm256_set1_ps(round_magic)), _mm256_set1_ps(round_magic));
    __m256 r = _mm256_blendv_ps(rounded, _mm256_set1_ps(255.0f), _mm256_cmp_ps(f.v, _mm256_set1_ps(1.0f), _CMP_GE_OQ));
    r = _mm256_and_ps(r, _mm256_cmp_ps(f.v, _mm256_setzero_ps(), _CMP_GT_OQ));  // !(f > 0), also NaN → 0
    return _mm256_cvttps_epi32(r);
}

[[gnu::always_inline]] inline void store_rgba8_rows(Rgba8* a, Rgba8* b, const PackRgba& v) {
    const __m256i p = _mm256_or_si256(
        _mm256_or_si256(pack_to_unorm8(v.x), _mm256_slli_epi32(pack_to_unorm8(v.y), 8)),
        _mm256_or_si256(_mm256_slli_epi32(pack_to_unorm8(v.z), 16), _mm256_slli_epi32(pack_to_unorm8(v.w), 24)));
    _mm256_storeu2_m128i(reinterpret_cast<__m128i*>(b), reinterpret_cast<__m128i*>(a), p);
}

#else

[[gnu::always_inline]] inline PackRgba load_rgba_rows(const glm::vec4* a, const glm::vec4* b) {
    PackRgba r;
    for (int i = 0; i < 8; ++i) {
        const glm::vec4& p = i < 4 ? a[i] : b[i - 4];
        r.x.v[i] = p.x, r.y.v[i] = p.y, r.z.v[i] = p.z, r.w.v[i] = p.w;
    }
    return r;
}
[[gnu::always_inline]] inline void store_rgba_rows(glm::vec4* a, glm::vec4* b, const PackRgba& v) {
    for (int i = 0; i < 8; ++i) (i < 4 ? a[i] : b[i - 4]) = lane(v, i);
}
[[gnu::always_inline]] inline PackRgba load_rgba8_rows(const Rgba8* a, const Rgba8* b) {
    PackRgba r;
    for (int i = 0; i < 8; ++i) {
        const glm::vec4 p = rgba8_to_vec4(i < 4 ? a[i] : b[i - 4]);
        r.x.v[i] = p.x, r.y.v[i] = p.y, r.z.v[i] = p.z, r.w.v[i] = p.w;
    }
    return r;
}
[[gnu::always_inline]] inline void store_rgba8_rows(Rgba8* a, Rgba8* b, const PackRgba& v) {
    for (int i = 0; i < 8; ++i) (i < 4 ? a[i] : b[i - 4]) = vec4_to_rgba8(lane(v, i));
}

#endif

}  // namespace rk
