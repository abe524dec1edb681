// Fresnel reflectance by Schlick's approximation, for the course's water shader and for glTF's
// BRDF (pbr/brdf.h, with a coloured R0 for metals):
//     R(θ) = R0 + (1 − R0)·(1 − cos θ)⁵
// θ is the angle between the direction to the eye and the surface normal (for a mirror the normal
// is the half vector of view and reflection direction). R0 is the reflectance at normal incidence,
// ((n1 − n2)/(n1 + n2))² = ((1 − 1.33)/(1 + 1.33))² ≈ 0.02 for air to water. At grazing angles
// (cos θ → 0) R → 1: water seen flat is a mirror, seen from straight above it is nearly clear.
// For one value (L = float) or lanes (raster/pack.h), the same operations per lane.
#pragma once

#include "raster/pack.h"

namespace rk {

inline constexpr float water_fresnel_r0 = 0.02f;

// Schlick's weight (1 − cos θ)⁵. cos_theta is clamped to [0, 1] (a normal turned away from the eye
// counts as grazing); std::clamp(x, 0, 1) = min(max(x, 0), 1), NaN and −0 included.
template <class L>
L schlick_weight(L cos_theta) {
    const L c = L(1.0f) - min(max(cos_theta, L(0.0f)), L(1.0f));
    const L c2 = c * c;
    return c2 * c2 * c;
}

// R0 + (1 − R0)·weight: a float R0, or per channel for a coloured one (glm::vec3); for lanes R0
// and the weight as lanes (L, Vec3<L>).
template <class R, class W>
inline R schlick_mix(const R& r0, W weight) {
    return r0 + (R(1.0f) - r0) * weight;
}

template <class L>
L schlick_fresnel(L cos_theta, float r0) {
    return L(r0) + L(1.0f - r0) * schlick_weight(cos_theta);
}

}  // namespace rk
