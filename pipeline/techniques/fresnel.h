// Fresnel reflectance of the water surface by Schlick's approximation (the course's water shader):
//     R(θ) = R0 + (1 − R0)·(1 − cos θ)⁵
// θ is the angle between the direction to the eye and the surface normal (for a mirror the normal
// is the half vector of view and reflection direction). R0 is the reflectance at normal incidence,
// ((n1 − n2)/(n1 + n2))² = ((1 − 1.33)/(1 + 1.33))² ≈ 0.02 for air to water. At grazing angles
// (cos θ → 0) R → 1: water seen flat is a mirror, seen from straight above it is nearly clear.
#pragma once

#include "raster/pack.h"

namespace rk {

inline constexpr float water_fresnel_r0 = 0.02f;

// cos_theta is clamped to [0, 1] (a normal turned away from the eye counts as grazing). For one
// fragment (L = float) or lanes (raster/pack.h), the same operations per lane.
template <class L>
L schlick_fresnel(L cos_theta, float r0) {
    // std::clamp(x, 0, 1) = min(max(x, 0), 1), NaN and −0 included.
    const L c = L(1.0f) - min(max(cos_theta, L(0.0f)), L(1.0f));
    const L c2 = c * c;
    return L(r0) + L(1.0f - r0) * (c2 * c2 * c);
}

}  // namespace rk
