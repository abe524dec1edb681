// KHR_lights_punctual: directional, point and spot lights as the extension defines them, reduced
// to what a shader needs per fragment — the unit direction l towards the light and the
// illuminance E it delivers at the fragment (on a surface facing the light). The shading is then
//     L_out += f(l, v) · E · max(n·l, 0)            (pbr/brdf.h gives f)
//
// Units (KHR_lights_punctual, "Light Types"): a directional light's intensity is an illuminance
// in lux (lm/m²); a point or spot light's is a luminous intensity in candela (lm/sr), so at
// distance d it delivers E = I/d² lux. colour is a linear RGB factor on the intensity.
//
// Range ("Range Property"): beyond `range` the light has no effect. The extension recommends a
// smooth window on top of the physical inverse square so that the light reaches zero at the
// range without a visible edge:
//     window(d) = clamp(1 − (d/range)⁴, 0, 1),   attenuation = window(d) / d²
// and a light without range (range = 0 here) keeps the pure inverse square.
//
// Spot cone ("Spot"): with cos_θ = dot(spot direction, −l), the cone is full inside innerConeAngle
// and dark outside outerConeAngle, blended in between by the square of a linear ramp in cos θ:
//     scale  = 1 / max(0.001, cos(inner) − cos(outer)),   offset = −cos(outer)·scale
//     cone   = clamp(cos_θ·scale + offset, 0, 1)²
// The 0.001 guards inner = outer (a hard-edged cone). Defaults: inner 0, outer π/4.
//
// Direction: a light shines along its node's local −Z; `direction` here is that world-space
// direction of travel (unit), the node transform applied by the caller.
//
// The functions are written once for one fragment (L = float) and for lanes (L = Quad or Pack,
// raster/lane_vector.h), with the same operations in the same order.
#pragma once

#include "raster/lane_vector.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace rk::pbr {

enum class PunctualType : std::uint8_t { directional, point, spot };

struct PunctualLight {
    PunctualType type = PunctualType::directional;
    glm::vec3 color{1.0f};
    float intensity = 1.0f;                  // lux (directional) or candela (point, spot)
    float range = 0.0f;                      // 0: unlimited (the extension's "undefined")
    glm::vec3 position{0.0f};                // world space; unused for directional
    glm::vec3 direction{0.0f, 0.0f, -1.0f};  // unit direction of travel (node's −Z)
    float inner_cone_angle = 0.0f;           // radians, 0 ≤ inner < outer ≤ π/2
    float outer_cone_angle = 0.7853981634f;  // π/4
};

// The extension's recommended range window times the inverse square.
template <class L>
L range_attenuation(L distance, float range) {
    const L d2 = distance * distance;
    if (range <= 0.0f) return L(1.0f) / d2;
    const L q = distance / L(range);
    const L q2 = q * q;
    return min(max(L(1.0f) - q2 * q2, L(0.0f)), L(1.0f)) / d2;  // std::clamp(·, 0, 1)
}

template <class L>
L spot_attenuation(L cos_theta, float inner_cone_angle, float outer_cone_angle) {
    const float cos_outer = std::cos(outer_cone_angle);
    const float scale = 1.0f / std::max(0.001f, std::cos(inner_cone_angle) - cos_outer);
    const L t = min(max(cos_theta * L(scale) - L(cos_outer * scale), L(0.0f)), L(1.0f));
    return t * t;
}

template <class L>
struct LightSampleOf {
    Vec3<L> l = Vec3<L>(L(0.0f));            // unit, from the fragment towards the light
    Vec3<L> illuminance = Vec3<L>(L(0.0f));  // lux per channel: colour · intensity · attenuation
};
using LightSample = LightSampleOf<float>;

template <class L>
LightSampleOf<L> sample_punctual(const PunctualLight& light, const Vec3<L>& p) {
    LightSampleOf<L> s;
    if (light.type == PunctualType::directional) {
        s.l = Vec3<L>(-light.direction);
        s.illuminance = Vec3<L>(light.color * light.intensity);
        return s;
    }
    const Vec3<L> to_light = Vec3<L>(light.position) - p;
    const L d = length(to_light);
    const Vec3<L> l = to_light / d;
    L a = range_attenuation(d, light.range);
    if (light.type == PunctualType::spot)
        a = a * spot_attenuation(dot(Vec3<L>(light.direction), -l), light.inner_cone_angle, light.outer_cone_angle);
    // A fragment at the light's position receives nothing defined: l and E stay 0.
    const Mask<L> defined = d > L(0.0f);
    s.l = select(defined, l, s.l);
    s.illuminance = select(defined, Vec3<L>(light.color) * (L(light.intensity) * a), s.illuminance);
    return s;
}
inline LightSample sample_punctual(const PunctualLight& light, glm::vec3 p) { return sample_punctual<float>(light, p); }

}  // namespace rk::pbr
