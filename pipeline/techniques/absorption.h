// Absorption under water (slide "Absorptionsmodell"): Beer's law. Light that travels a path of
// length s through a medium with extinction coefficient σ_t (per colour channel, per unit length)
// keeps the fraction
//     T(s) = e^(−σ_t·s),
// and since e^(−σ(s0 + s1)) = e^(−σ s0)·e^(−σ s1), transmittance is multiplicative along a path:
// T(s0 + s1) = T(s0)·T(s1). The terrain seen through the water is lit by sunlight that went down
// through the water to it (length d_sun) and then back up to the eye (length d_eye), so its colour
// is multiplied by T(d_eye + d_sun) = T(d_eye)·T(d_sun). The water is the half-space y < h.
#pragma once

#include "raster/lane_vector.h"
#include "raster/pack.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

namespace rk {

// σ_t chosen so that 5 units of water transmit (0.6, 0.8, 0.8): e^(−5σ) = c ⇔ σ = −ln(c)/5
// = −0.2·ln(c). Red is absorbed most, so deep water turns blue-green.
inline glm::vec3 water_extinction() { return -0.2f * glm::vec3(std::log(0.6f), std::log(0.8f), std::log(0.8f)); }

// The functions below are for one fragment (glm vectors, float) and for lanes (Vec3<L>, L of
// raster/pack.h, in lane shaders) alike: the same operations per lane, the branches as selects.

// T(s) = e^(−σ_t·s) per channel. s = +∞ (a path that never leaves the water) gives 0, except for a
// channel with σ_t = 0, which transmits fully whatever the length. (Lanes take std::exp per lane.)
inline glm::vec3 transmittance(const glm::vec3& sigma_t, float path_length) {
    glm::vec3 t;
    for (int i = 0; i < 3; ++i) t[i] = sigma_t[i] == 0.0f ? 1.0f : std::exp(-sigma_t[i] * path_length);
    return t;
}
template <class L>
    requires(!std::is_same_v<L, float>)
PackVec3<L> transmittance(const glm::vec3& sigma_t, L path_length) {
    const auto channel = [&](int i) {
        if (sigma_t[i] == 0.0f) return L(1.0f);
        const L x = L(-sigma_t[i]) * path_length;
        // e^(±0) = 1 exactly: lanes above the water (path length 0) need no std::exp.
        if (!any(x != L(0.0f))) return L(1.0f);
        return make_lanes<L>([&](int k) {
            const float e = lane(x, k);
            return e == 0.0f ? 1.0f : std::exp(e);
        });
    };
    return {channel(0), channel(1), channel(2)};
}

// The length of the part of the segment p → eye that lies under the water (y < h). With the
// heights below the surface a = h − p.y and b = h − eye.y (positive under water) and L = |eye − p|:
//     a, b ≤ 0: 0 (all above);   a, b ≥ 0: L (all below);
//     otherwise the segment crosses y = h at the fraction a/(a − b) from p (similar triangles),
//     and the submerged piece is the one at the end that is under water:
//         L·max(a, 0)/|a − b| + L·max(b, 0)/|a − b|   (one of the two terms is 0).
template <class V3 = glm::vec3>
auto underwater_length_to_eye(const V3& p, const glm::vec3& eye, float water_height) {
    using L = decltype(p.x);
    const L a = L(water_height) - p.y;
    const L b(water_height - eye.y);
    const L segment = length(V3(eye) - p);
    const Mask<L> above = (a <= L(0.0f)) & (b <= L(0.0f)), below = (a >= L(0.0f)) & (b >= L(0.0f));
    const L crossing = segment * (max(a, L(0.0f)) + max(b, L(0.0f))) / abs(a - b);
    return select(above, L(0.0f), select(below, segment, crossing));
}

// The length of the ray from p toward the sun (direction toward_sun, need not be unit; the
// opposite of the light's propagation direction) until it leaves the water at y = h. For p under
// water, depth a = h − p.y > 0 and the ray rises by u.y per unit length (u = normalized
// toward_sun), so it reaches the surface after a / u.y. 0 for p on or above the water; +∞ when
// the sun is at or below the horizon (u.y ≤ 0) and the ray never comes up.
template <class V3 = glm::vec3>
auto underwater_length_to_sun(const V3& p, const glm::vec3& toward_sun, float water_height) {
    using L = decltype(p.x);
    const L a = L(water_height) - p.y;
    const glm::vec3 u = glm::normalize(toward_sun);
    const L submerged = u.y <= 0.0f ? L(std::numeric_limits<float>::infinity()) : a / L(u.y);
    return select(a <= L(0.0f), L(0.0f), submerged);
}

}  // namespace rk
