#include "scenes/noise.h"

namespace rk::noise {

std::uint32_t hash_u32(std::uint32_t x) { return hash_lanes<std::uint32_t>(x); }

float hash01(std::uint32_t seed, std::uint32_t a, std::uint32_t b) { return hash01_lanes<float>(seed, a, b); }

float value_noise(glm::vec2 p, std::uint32_t seed) { return value_noise_lanes<float>(p.x, p.y, seed); }

float fbm(glm::vec2 p, int octaves, std::uint32_t seed) { return fbm_lanes<float>(p.x, p.y, octaves, seed); }

}  // namespace rk::noise
