// Coverage of a 4×4 block with all 16 pixels at once, in exact 32-bit lanes — the fast form of
// block_coverage (raster/coverage.h), which evaluates the 64-bit edge functions pixel by pixel
// and stays the readable reference; tests/test_coverage.cpp checks the two agree bit for bit.
//
// Why 32 bits are exact here. In the block at (x, y) an edge is E(x+i, y+j) = E₀ + dx·i + dy·j
// with E₀ = E(x, y) and i, j ∈ [0, 3], so the 16 offsets dx·i + dy·j lie within ±S, S = 3(|dx| + |dy|).
// Only the sign of E₀ + offset matters (covered iff ≥ 0). Clamping E₀ to [−(S+1), S+1] keeps every
// sign: if E₀ > S+1, then E₀ + offset ≥ 1 and (S+1) + offset ≥ 1; if E₀ < −(S+1), both are ≤ −1.
// The clamped sums then lie within ±(2S+1), which fits int32 when S < 2³⁰, i.e. when
// |dx| + |dy| < 2³⁰/3 for all three edges. dx, dy are 256× the snapped vertex differences
// (raster/setup.cpp), so this holds for every triangle whose edges span less than about 5461
// pixels in x plus y; larger triangles keep the 64-bit reference (BlockEdgeLanes::exact32 false).
//
// A pixel is covered iff all three edges are ≥ 0, i.e. iff the sign bit of E₀|E₁|E₂ is clear, so a
// block costs three broadcasts, six additions, four ORs and two sign-bit extractions (AVX2: rows
// 0–1 in one register of eight int32, rows 2–3 in another); without AVX2 the same arithmetic runs
// lane by lane.
#pragma once

#include "raster/pack.h"
#include "raster/setup.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>

namespace rk {

// What a triangle's 4×4 blocks share: per edge the 16 offsets dx·i + dy·j (lane 4j + i) and S + 1.
struct BlockEdgeLanes {
    static constexpr std::int64_t max_span = (std::int64_t(1) << 30) / 3;  // |dx| + |dy| below this
    bool exact32 = false;
    std::int64_t bound[3] = {};  // S + 1 per edge
#if RK_PACK_AVX2
    __m256i lo[3], hi[3];  // offsets of rows 0–1 and rows 2–3
#else
    std::int32_t off[3][16] = {};
#endif

    [[gnu::always_inline]] explicit BlockEdgeLanes(const TriangleSetup& t) {
        for (const EdgeFunction& e : t.edge)
            if (std::llabs(e.dx) + std::llabs(e.dy) >= max_span) return;
        exact32 = true;
#if RK_PACK_AVX2
        // Lane p of rows 0–1 is pixel (p mod 4, p div 4), of rows 2–3 pixel (p mod 4, 2 + p div 4).
        const __m256i i = _mm256_setr_epi32(0, 1, 2, 3, 0, 1, 2, 3);
        const __m256i j_lo = _mm256_setr_epi32(0, 0, 0, 0, 1, 1, 1, 1), j_hi = _mm256_add_epi32(j_lo, _mm256_set1_epi32(2));
#endif
        for (int k = 0; k < 3; ++k) {
            const EdgeFunction& e = t.edge[k];
            bound[k] = 3 * (std::llabs(e.dx) + std::llabs(e.dy)) + 1;
            // |dx·i + dy·j| ≤ S < 2³⁰, so the products and sums below are exact in int32.
            const std::int32_t dx = static_cast<std::int32_t>(e.dx), dy = static_cast<std::int32_t>(e.dy);
#if RK_PACK_AVX2
            const __m256i vx = _mm256_mullo_epi32(_mm256_set1_epi32(dx), i);
            lo[k] = _mm256_add_epi32(vx, _mm256_mullo_epi32(_mm256_set1_epi32(dy), j_lo));
            hi[k] = _mm256_add_epi32(vx, _mm256_mullo_epi32(_mm256_set1_epi32(dy), j_hi));
#else
            for (int p = 0; p < 16; ++p) off[k][p] = dx * (p & 3) + dy * (p >> 2);
#endif
        }
    }

    // The coverage mask (bit 4·row + column) of the block at (x, y); only when exact32.
    [[gnu::always_inline]] std::uint16_t coverage(const TriangleSetup& t, int x, int y) const {
        std::int32_t e0[3];
        for (int k = 0; k < 3; ++k)
            e0[k] = static_cast<std::int32_t>(std::clamp(t.edge[k].at(x, y), -bound[k], bound[k]));
#if RK_PACK_AVX2
        const __m256i b0 = _mm256_set1_epi32(e0[0]), b1 = _mm256_set1_epi32(e0[1]), b2 = _mm256_set1_epi32(e0[2]);
        const __m256i vlo = _mm256_or_si256(_mm256_or_si256(_mm256_add_epi32(b0, lo[0]), _mm256_add_epi32(b1, lo[1])),
                                            _mm256_add_epi32(b2, lo[2]));
        const __m256i vhi = _mm256_or_si256(_mm256_or_si256(_mm256_add_epi32(b0, hi[0]), _mm256_add_epi32(b1, hi[1])),
                                            _mm256_add_epi32(b2, hi[2]));
        const unsigned out = static_cast<unsigned>(_mm256_movemask_ps(_mm256_castsi256_ps(vlo))) |
                             (static_cast<unsigned>(_mm256_movemask_ps(_mm256_castsi256_ps(vhi))) << 8);
        return static_cast<std::uint16_t>(~out);
#else
        unsigned mask = 0;
        for (int p = 0; p < 16; ++p) {
            const std::int32_t v = (e0[0] + off[0][p]) | (e0[1] + off[1][p]) | (e0[2] + off[2][p]);
            mask |= static_cast<unsigned>(v >= 0) << p;
        }
        return static_cast<std::uint16_t>(mask);
#endif
    }
};

}  // namespace rk
