#include "scenes/noise.h"

namespace rk::noise {

std::uint32_t hash_u32(std::uint32_t x) {
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}

float hash01(std::uint32_t seed, std::uint32_t a, std::uint32_t b) {
    std::uint32_t h = hash_u32(seed ^ hash_u32(a + 0x632be5abu));
    h = hash_u32(h ^ hash_u32(b + 0x85ebca6bu));
    return static_cast<float>(h >> 8) * (1.0f / 16777216.0f);  // 24 bits: exact in float, < 1
}

float value_noise(glm::vec2 p, std::uint32_t seed) {
    const glm::vec2 cell = glm::floor(p);
    const glm::vec2 f = p - cell;
    const glm::vec2 w = f * f * (3.0f - 2.0f * f);  // smoothstep weights: C¹ across cells
    const auto ix = static_cast<std::uint32_t>(static_cast<std::int32_t>(cell.x));
    const auto iy = static_cast<std::uint32_t>(static_cast<std::int32_t>(cell.y));
    const auto lattice = [&](std::uint32_t dx, std::uint32_t dy) { return hash01(seed, ix + dx, iy + dy); };
    const float bottom = lattice(0, 0) * (1.0f - w.x) + lattice(1, 0) * w.x;
    const float top = lattice(0, 1) * (1.0f - w.x) + lattice(1, 1) * w.x;
    return bottom * (1.0f - w.y) + top * w.y;
}

float fbm(glm::vec2 p, int octaves, std::uint32_t seed) {
    float sum = 0.0f, amplitude = 0.5f, norm = 0.0f;
    for (int o = 0; o < octaves; ++o) {
        sum += amplitude * value_noise(p, seed + static_cast<std::uint32_t>(o) * 1013u);
        norm += amplitude;
        p *= 2.0f;
        amplitude *= 0.5f;
    }
    return sum / norm;
}

}  // namespace rk::noise
