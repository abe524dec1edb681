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
#pragma once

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
inline float range_attenuation(float distance, float range) {
    const float d2 = distance * distance;
    if (range <= 0.0f) return 1.0f / d2;
    const float q = distance / range;
    const float q2 = q * q;
    return std::clamp(1.0f - q2 * q2, 0.0f, 1.0f) / d2;
}

inline float spot_attenuation(float cos_theta, float inner_cone_angle, float outer_cone_angle) {
    const float cos_outer = std::cos(outer_cone_angle);
    const float scale = 1.0f / std::max(0.001f, std::cos(inner_cone_angle) - cos_outer);
    const float t = std::clamp(cos_theta * scale - cos_outer * scale, 0.0f, 1.0f);
    return t * t;
}

struct LightSample {
    glm::vec3 l{0.0f};            // unit, from the fragment towards the light
    glm::vec3 illuminance{0.0f};  // lux per channel: colour · intensity · attenuation
};

inline LightSample sample_punctual(const PunctualLight& light, glm::vec3 p) {
    LightSample s;
    if (light.type == PunctualType::directional) {
        s.l = -light.direction;
        s.illuminance = light.color * light.intensity;
        return s;
    }
    const glm::vec3 to_light = light.position - p;
    const float d = glm::length(to_light);
    if (!(d > 0.0f)) return s;  // a fragment at the light's position receives nothing defined
    s.l = to_light / d;
    float a = range_attenuation(d, light.range);
    if (light.type == PunctualType::spot)
        a *= spot_attenuation(glm::dot(light.direction, -s.l), light.inner_cone_angle, light.outer_cone_angle);
    s.illuminance = light.color * (light.intensity * a);
    return s;
}

}  // namespace rk::pbr
