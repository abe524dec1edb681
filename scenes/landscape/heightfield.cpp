#include "scenes/landscape/heightfield.h"

#include "scenes/noise.h"

#include <cmath>
#include <thread>

namespace rk {

// Heterogeneous fBm ("heterogeneous terrain", Musgrave): octave k adds
//   Δ_k = gain^k · n_k(p · lacunarity^k) · v_{k−1}
// to the running value v (v_0 = n_0), i.e. each octave's detail is scaled by the height built so
// far. Low ground (v small) stays smooth — beaches and lake beds — and high ground gets rough,
// as real mountains do; plain fBm would be equally rough everywhere. n is value noise in [0, 1];
// every octave has its own seed and a shifted lattice so their grid lines do not coincide.
float terrain_noise(const HeightfieldParams& params, glm::vec2 xz) {
    glm::vec2 p = xz / params.base_period;
    float v = noise::value_noise(p, params.seed);
    float amplitude = 1.0f;
    for (int k = 1; k < params.octaves; ++k) {
        p = p * params.lacunarity + glm::vec2(17.31f, -9.77f);
        amplitude *= params.gain;
        v += amplitude * noise::value_noise(p, params.seed + 7919u * static_cast<std::uint32_t>(k)) * v;
    }
    return v;
}

namespace {

// The noise value to height: v ≈ 0.2 .. 2 is spread so that about half of the ground lies under
// the water at 0.3 · scale and the rest rises in steepening hills (the power > 1 flattens the low
// ground and sharpens peaks). The lowest ground is 0.18 · scale: shallow lakes whose bottom shows
// through the water, as in the course's figure: below the water line x = 0.3 the ground is
// lifted linearly, 0.18 + 0.4·x (continuous at 0.3), so lake beds lie 0 .. 12 units deep.
float shape_height(float v, float lift) {
    const float s = std::max(v - 0.25f, 0.0f) / 1.15f;
    const float x = std::max(s * std::sqrt(s) * 1.25f + lift, 0.0f);
    return x >= 0.3f ? x : 0.18f + 0.4f * x;
}

}  // namespace

Heightfield::Heightfield(const HeightfieldParams& params) : params_(params) {
    const std::size_t nx = static_cast<std::size_t>(params.size_x), nz = static_cast<std::size_t>(params.size_z);
    heights_.resize(nx * nz);
    // Rows are independent: two workers take alternate rows (deterministic for any count).
    const auto fill = [&](int first, int step) {
        for (int j = first; j < params_.size_z; j += step)
            for (int i = 0; i < params_.size_x; ++i)
                heights_[static_cast<std::size_t>(j) * nx + static_cast<std::size_t>(i)] =
                    sample_height(world_xz(float(i), float(j)));
    };
    std::thread other(fill, 1, 2);
    fill(0, 2);
    other.join();
}

float Heightfield::sample_height(glm::vec2 xz) const {
    float lift = 0.0f;  // the landmarks, in units of the height scale
    for (const Landmark& l : params_.landmarks) {
        const glm::vec2 d = xz - l.centre;
        lift += l.lift / params_.height_scale * std::exp(-std::sqrt(glm::dot(d, d)) / l.radius);
    }
    return params_.height_scale * shape_height(terrain_noise(params_, xz), lift);
}

float Heightfield::height(float x, float z) const {
    const glm::vec2 g = glm::vec2(x, z) - params_.origin;
    const int i = static_cast<int>(std::floor(g.x)), j = static_cast<int>(std::floor(g.y));
    const float fx = g.x - float(i), fz = g.y - float(j);
    const float h0 = at(i, j) * (1.0f - fx) + at(i + 1, j) * fx;
    const float h1 = at(i, j + 1) * (1.0f - fx) + at(i + 1, j + 1) * fx;
    return h0 * (1.0f - fz) + h1 * fz;
}

glm::vec2 Heightfield::range(int i0, int j0, int i1, int j1) const {
    glm::vec2 r(at(i0, j0));
    for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) {
            const float h = at(i, j);
            r.x = std::min(r.x, h);
            r.y = std::max(r.y, h);
        }
    return r;
}

Bounds Heightfield::bounds() const {
    const glm::vec2 r = range(0, 0, params_.size_x - 1, params_.size_z - 1);
    const glm::vec2 lo = params_.origin, hi = world_xz(float(params_.size_x - 1), float(params_.size_z - 1));
    return {{lo.x, r.x, lo.y}, {hi.x, r.y, hi.y}};
}

}  // namespace rk
