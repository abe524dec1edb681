// Procedural noise from an integer hash: the same numbers on every platform and for every thread
// count, with no tables. Used by the particles (their random numbers, the puff texture), the
// fireplace's bark, and any scene that needs terrain-like detail.
//
// value_noise: hashed values on the integer lattice, blended with smoothstep weights
//   w = f²(3 − 2f)  (f the fractional position in the cell), so the noise is C¹ across cells;
// fbm (fractional Brownian motion): octaves of value noise at doubling frequency and halving
//   amplitude,  fbm(p) = Σₒ 2⁻⁽ᵒ⁺¹⁾ · noise(2ᵒ p) / Σₒ 2⁻⁽ᵒ⁺¹⁾,  normalised to [0, 1].
#pragma once

#include <glm/glm.hpp>

#include <cstdint>

namespace rk::noise {

// Chris Wellons' "lowbias32" integer hash: every input bit affects every output bit.
std::uint32_t hash_u32(std::uint32_t x);

// A uniform random number in [0, 1) from (seed, a, b), 24 bits (exact in a float).
float hash01(std::uint32_t seed, std::uint32_t a, std::uint32_t b);

// Value noise in [0, 1] and its fBm of `octaves` octaves (see above).
float value_noise(glm::vec2 p, std::uint32_t seed);
float fbm(glm::vec2 p, int octaves, std::uint32_t seed);

}  // namespace rk::noise
