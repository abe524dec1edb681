// Texel addressing for lanes (GL 4.5 §8.14.2): raster/texture.h's texel_floor and wrap_texel
// applied to every lane of a lane type (Quad, Pack), with their results bit for bit. Shared by the
// lane texture lookups (raster/lane_texture.h) and the lane shadow lookups
// (raster/shadow_sampler.h).
#pragma once

#include "raster/pack.h"
#include "raster/texture.h"

#include <cstring>
#include <type_traits>

namespace rk::detail {

// texel_floor per lane: ⌊u⌋, clamped to ±2^30 (NaN → −2^30).
template <class L>
    requires(!std::is_same_v<L, float>)
[[gnu::always_inline]] inline LaneInt<L> texel_floor(L u) {
    constexpr float limit = 1073741824.0f;
    const L f = floor(u);
    return select(f >= L(limit), LaneInt<L>(1 << 30), select(f > L(-limit), to_int(f), LaneInt<L>(-(1 << 30))));
}

// wrap_texel per lane for a fixed wrap mode: the clamps in int lanes; REPEAT of a power-of-two
// size as i & (size − 1) on Pack (two's complement: i mod size, never negative); every other
// modular wrap lane by lane.
template <Wrap W, class I>
[[gnu::always_inline]] inline I wrap_texel(I i, int size) {
    if constexpr (W == Wrap::clamp_to_edge) {
        return min(max(i, I(0)), I(size - 1));
    } else if constexpr (W == Wrap::clamp_to_border) {
        return min(max(i, I(-1)), I(size));
    } else {
#if RK_PACK_AVX2
        if constexpr (W == Wrap::repeat && std::is_same_v<I, PackInt>)
            if ((size & (size - 1)) == 0) return PackInt(_mm256_and_si256(i.v, _mm256_set1_epi32(size - 1)));
#endif
        constexpr int n = sizeof(I) / sizeof(int);
        alignas(32) int t[n];
        for (int k = 0; k < n; ++k) t[k] = rk::wrap_texel(W, i[k], size);
        I r;
        std::memcpy(&r, t, sizeof r);
        return r;
    }
}

}  // namespace rk::detail
