// The terrain's texture lookup with its sampler state known at compile time: REPEAT in s and t,
// LINEAR_MIPMAP_LINEAR minification, LINEAR magnification (terrain_sampler()). It computes
// exactly what texture_at_lambda(tex, terrain_sampler(), st, λ) does (raster/texture.h) — the
// same operations in the same order, so the same bits (tests/test_landscape.cpp compares them) —
// without the run-time switches over filter and wrap modes and the border test, which REPEAT never
// needs (every wrapped texel lies inside the level). The terrain reads such a lookup for each of
// its fragments (several per pixel), so this is the inner loop of the camera and reflection passes.
#pragma once

#include "raster/texture.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>

namespace rk {

// Whether a sampler has the state terrain_texture assumes (its λ bias and clamps are applied
// before, by texture_lambda; the switch-over rule does not apply to LINEAR_MIPMAP_LINEAR).
inline bool repeat_trilinear(const Sampler& s) {
    return s.wrap_s == Wrap::repeat && s.wrap_t == Wrap::repeat && s.min_filter == Filter::linear_mipmap_linear &&
           s.mag_filter == Filter::linear;
}

// REPEAT (§8.14.2): i mod size, never negative. For a power-of-two size that is i & (size − 1)
// (two's complement), which spares the division.
inline int repeat_texel(int i, int size) {
    if ((size & (size - 1)) == 0) return i & (size - 1);
    return wrap_texel(Wrap::repeat, i, size);
}

// LINEAR within one level (§8.14.2), as bilinear_footprint + sample_bilinear compute it:
//   u = s·W − ½, i0 = wrap(⌊u⌋), i1 = wrap(⌊u⌋ + 1), α = u − ⌊u⌋ (likewise j0, j1, β),
//   τ = (1 − α)(1 − β)·τ00 + α(1 − β)·τ10 + (1 − α)β·τ01 + αβ·τ11, summed in that order.
inline glm::vec4 repeat_bilinear(const Image2D<glm::vec4>& level, glm::vec2 st) {
    const float u = st.x * static_cast<float>(level.width) - 0.5f;
    const float v = st.y * static_cast<float>(level.height) - 0.5f;
    const int iu = texel_floor(u), iv = texel_floor(v);
    const float alpha = u - std::floor(u), beta = v - std::floor(v);
    const int i0 = repeat_texel(iu, level.width), i1 = repeat_texel(iu + 1, level.width);
    const int j0 = repeat_texel(iv, level.height), j1 = repeat_texel(iv + 1, level.height);
    const glm::vec4* row0 = level.row(j0);
    const glm::vec4* row1 = level.row(j1);
    glm::vec4 sum = ((1.0f - alpha) * (1.0f - beta)) * row0[i0];
    sum += (alpha * (1.0f - beta)) * row0[i1];
    sum += ((1.0f - alpha) * beta) * row1[i0];
    sum += (alpha * beta) * row1[i1];
    return sum;
}

// LINEAR_MIPMAP_LINEAR (§8.14.3) for an already clamped λ (texture_lambda): λ ≤ 0 magnifies
// (LINEAR on level 0; the switch-over point is 0 for this filter pair, §8.15); λ ≥ q reads level
// q alone; otherwise levels d1 = ⌊λ⌋ and d1 + 1, τ = (1 − frac λ)·τ1 + frac λ·τ2.
inline glm::vec4 terrain_texture(const Texture2D<glm::vec4>& tex, glm::vec2 st, float lambda) {
    if (tex.empty()) return {0.0f, 0.0f, 0.0f, 1.0f};
    const int q = std::max(tex.level_count() - 1, 0);
    if (lambda <= 0.0f) return repeat_bilinear(tex.levels[0], st);
    if (lambda >= static_cast<float>(q)) return repeat_bilinear(tex.levels[static_cast<std::size_t>(q)], st);
    const float d1 = std::floor(lambda);
    const int level = static_cast<int>(d1);
    const float weight = lambda - d1;
    glm::vec4 t = repeat_bilinear(tex.levels[static_cast<std::size_t>(level)], st);
    if (weight > 0.0f)
        t = (1.0f - weight) * t + weight * repeat_bilinear(tex.levels[static_cast<std::size_t>(level) + 1], st);
    return t;
}

}  // namespace rk
