// Procedural noise from an integer hash: the same numbers on every platform and for every thread
// count, with no tables. Used by the particles (their random numbers, the puff texture), the
// fireplace's bark, and any scene that needs terrain-like detail.
//
// value_noise: hashed values on the integer lattice, blended with smoothstep weights
//   w = f²(3 − 2f)  (f the fractional position in the cell), so the noise is C¹ across cells;
// fbm (fractional Brownian motion): octaves of value noise at doubling frequency and halving
//   amplitude,  fbm(p) = Σₒ 2⁻⁽ᵒ⁺¹⁾ · noise(2ᵒ p) / Σₒ 2⁻⁽ᵒ⁺¹⁾,  normalised to [0, 1].
//
// Each function is written once as a template over the lane type L (float: one value; Quad or
// Pack: the lanes of a lane shader, raster/pack.h) and gives the same bits for every L; the
// uint32 arithmetic of the hash is done modulo 2^32 in the lane type's int lanes.
#pragma once

#include "raster/lane_vector.h"
#include "raster/pack.h"

#include <glm/glm.hpp>

#include <cmath>
#include <cstdint>
#include <type_traits>

namespace rk::noise {

// The uint32 lanes of L: std::uint32_t for one value, LaneInt<L> (modulo-2^32 arithmetic, logical
// shifts) for lanes.
template <class L>
struct U32Of {
    using type = LaneInt<L>;
};
template <>
struct U32Of<float> {
    using type = std::uint32_t;
};
template <class L>
using U32 = typename U32Of<L>::type;

template <class U>
U u32(std::uint32_t c) {
    if constexpr (std::is_same_v<U, std::uint32_t>)
        return c;
    else
        return U(static_cast<int>(c));
}

template <class U>
U hash_lanes(U x) {
    x = x ^ (x >> 16);
    x = x * u32<U>(0x7feb352du);
    x = x ^ (x >> 15);
    x = x * u32<U>(0x846ca68bu);
    x = x ^ (x >> 16);
    return x;
}

template <class L>
L hash01_lanes(std::uint32_t seed, U32<L> a, U32<L> b) {
    using U = U32<L>;
    U h = hash_lanes<U>(u32<U>(seed) ^ hash_lanes<U>(a + u32<U>(0x632be5abu)));
    h = hash_lanes<U>(h ^ hash_lanes<U>(b + u32<U>(0x85ebca6bu)));
    if constexpr (std::is_same_v<L, float>)
        return static_cast<float>(h >> 8) * (1.0f / 16777216.0f);  // 24 bits: exact in float, < 1
    else
        return to_float(h >> 8) * L(1.0f / 16777216.0f);
}

// value_noise and fbm at (x, y) per lane.
template <class L>
L value_noise_lanes(L x, L y, std::uint32_t seed) {
    using std::floor;
    using U = U32<L>;
    const L cx = floor(x), cy = floor(y);
    const L fx = x - cx, fy = y - cy;
    const L wx = fx * fx * (L(3.0f) - L(2.0f) * fx);  // smoothstep weights: C¹ across cells
    const L wy = fy * fy * (L(3.0f) - L(2.0f) * fy);
    U ix, iy;
    if constexpr (std::is_same_v<L, float>) {
        ix = static_cast<std::uint32_t>(static_cast<std::int32_t>(cx));
        iy = static_cast<std::uint32_t>(static_cast<std::int32_t>(cy));
    } else {
        ix = to_int(cx), iy = to_int(cy);
    }
    const U one = u32<U>(1u);
    const L bottom = hash01_lanes<L>(seed, ix, iy) * (L(1.0f) - wx) + hash01_lanes<L>(seed, ix + one, iy) * wx;
    const L top = hash01_lanes<L>(seed, ix, iy + one) * (L(1.0f) - wx) + hash01_lanes<L>(seed, ix + one, iy + one) * wx;
    return bottom * (L(1.0f) - wy) + top * wy;
}

template <class L>
L fbm_lanes(L x, L y, int octaves, std::uint32_t seed) {
    L sum(0.0f);
    float amplitude = 0.5f, norm = 0.0f;
    for (int o = 0; o < octaves; ++o) {
        sum = sum + L(amplitude) * value_noise_lanes<L>(x, y, seed + static_cast<std::uint32_t>(o) * 1013u);
        norm += amplitude;
        x = x * L(2.0f), y = y * L(2.0f);
        amplitude *= 0.5f;
    }
    return sum / L(norm);
}

// Chris Wellons' "lowbias32" integer hash: every input bit affects every output bit.
std::uint32_t hash_u32(std::uint32_t x);

// A uniform random number in [0, 1) from (seed, a, b), 24 bits (exact in a float).
float hash01(std::uint32_t seed, std::uint32_t a, std::uint32_t b);

// Value noise in [0, 1] and its fBm of `octaves` octaves (see above).
float value_noise(glm::vec2 p, std::uint32_t seed);
float fbm(glm::vec2 p, int octaves, std::uint32_t seed);

}  // namespace rk::noise
