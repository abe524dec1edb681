// Reading and writing the pixels of eight lanes — two rows of four pixels of a 4×4 block, lanes
// 0–3 the lower row, 4–7 the upper — in the attachments' formats:
//   RGBA32F: in the image's own layout (PixelPacks: four packs of two whole pixels), in which
//            the blend paths blend without transposing the destination: the shader's colour
//            (one pack per channel) is transposed to it instead, once per lane group — or once
//            per 16×16 square when it is uniform, since the compiler hoists it.
//   RGBA8:   eight Rgba8 ⇄ four packs, one per channel (shifts and masks give the channels
//            directly), with exactly raster/color.h's conversions: c / 255 (the same correctly
//            rounded quotient unorm8_to_float's table holds) and float_to_unorm8 (clamp, ·255,
//            round half to even with the 1.5·2²³ addition).
#pragma once

#include "raster/color.h"
#include "raster/lane_vector.h"

#include <glm/glm.hpp>

#include <cstring>

namespace rk {

using PackRgba = PackVec4<Pack>;

#if RK_PACK_AVX2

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

// ---- The pixels' own layout -----------------------------------------------------------------------
// PixelPacks: the eight pixels of a lane group as four packs of two whole pixels, channels in
// memory order (r g b a r' g' b' a'): pack k holds lanes 2k and 2k + 1, so packs 0, 1 are the
// lower row (pixels 0–1, 2–3) and packs 2, 3 the upper. An RGBA32F row of four pixels is then two
// plain 256-bit loads; blending channel by channel in this layout evaluates per channel exactly
// the operations of the lane layout, so the results are the same bits.
struct PixelPacks {
    Pack p[4];
};

// Lane layout → pixel layout: (x0..x7, y0..y7, z0..z7, w0..w7) → (x0 y0 z0 w0 x1 y1 z1 w1), ….
[[gnu::always_inline]] inline PixelPacks to_pixel_layout(const PackRgba& v) {
    const __m256 t0 = _mm256_unpacklo_ps(v.x.v, v.y.v), t1 = _mm256_unpackhi_ps(v.x.v, v.y.v);
    const __m256 t2 = _mm256_unpacklo_ps(v.z.v, v.w.v), t3 = _mm256_unpackhi_ps(v.z.v, v.w.v);
    // u0 = pixel 0 | pixel 4, u1 = 1 | 5, u2 = 2 | 6, u3 = 3 | 7.
    const __m256 u0 = _mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(1, 0, 1, 0));
    const __m256 u1 = _mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(3, 2, 3, 2));
    const __m256 u2 = _mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(1, 0, 1, 0));
    const __m256 u3 = _mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(3, 2, 3, 2));
    return {{Pack(_mm256_permute2f128_ps(u0, u1, 0x20)), Pack(_mm256_permute2f128_ps(u2, u3, 0x20)),
             Pack(_mm256_permute2f128_ps(u0, u1, 0x31)), Pack(_mm256_permute2f128_ps(u2, u3, 0x31))}};
}

// Each pixel's alpha in all four of its channels.
[[gnu::always_inline]] inline Pack alpha_broadcast(Pack p) { return {_mm256_permute_ps(p.v, _MM_SHUFFLE(3, 3, 3, 3))}; }

// Pack k where bit 2k (its first pixel) or 2k + 1 (its second) of `bits` is set: a, else b.
[[gnu::always_inline]] inline PixelPacks select_pixels(unsigned bits, const PixelPacks& a, const PixelPacks& b) {
    const __m256i pixel_bit = _mm256_setr_epi32(1, 1, 1, 1, 2, 2, 2, 2);
    PixelPacks r;
    for (int k = 0; k < 4; ++k) {
        const __m256i m = _mm256_and_si256(_mm256_set1_epi32(static_cast<int>(bits >> (2 * k))), pixel_bit);
        r.p[k] = Pack(_mm256_blendv_ps(b.p[k].v, a.p[k].v, _mm256_castsi256_ps(_mm256_cmpeq_epi32(m, pixel_bit))));
    }
    return r;
}

[[gnu::always_inline]] inline PixelPacks load_pixels(const glm::vec4* a, const glm::vec4* b) {
    return {{Pack::load(&a[0].x), Pack::load(&a[2].x), Pack::load(&b[0].x), Pack::load(&b[2].x)}};
}
[[gnu::always_inline]] inline void store_pixels(glm::vec4* a, glm::vec4* b, const PixelPacks& v) {
    v.p[0].store(&a[0].x), v.p[1].store(&a[2].x), v.p[2].store(&b[0].x), v.p[3].store(&b[2].x);
}

#else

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

struct PixelPacks {
    Pack p[4];
};
[[gnu::always_inline]] inline PixelPacks to_pixel_layout(const PackRgba& v) {
    PixelPacks r;
    for (int i = 0; i < 8; ++i) {
        float* q = &r.p[i / 2].v[4 * (i % 2)];
        q[0] = v.x.v[i], q[1] = v.y.v[i], q[2] = v.z.v[i], q[3] = v.w.v[i];
    }
    return r;
}
[[gnu::always_inline]] inline Pack alpha_broadcast(Pack p) { return Pack::map([&](int i) { return p.v[i | 3]; }); }
[[gnu::always_inline]] inline PixelPacks select_pixels(unsigned bits, const PixelPacks& a, const PixelPacks& b) {
    PixelPacks r;
    for (int k = 0; k < 4; ++k)
        r.p[k] = Pack::map([&](int i) { return (bits >> (2 * k + i / 4)) & 1u ? a.p[k].v[i] : b.p[k].v[i]; });
    return r;
}
[[gnu::always_inline]] inline PixelPacks load_pixels(const glm::vec4* a, const glm::vec4* b) {
    return {{Pack::load(&a[0].x), Pack::load(&a[2].x), Pack::load(&b[0].x), Pack::load(&b[2].x)}};
}
[[gnu::always_inline]] inline void store_pixels(glm::vec4* a, glm::vec4* b, const PixelPacks& v) {
    v.p[0].store(&a[0].x), v.p[1].store(&a[2].x), v.p[2].store(&b[0].x), v.p[3].store(&b[2].x);
}
#endif

}  // namespace rk
