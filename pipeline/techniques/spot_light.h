// A spot light as the course's shadow scene uses it: a point light with inverse-square falloff,
// a smooth cone (full intensity inside cos_inner, none outside cos_outer) and Lambert diffuse
// shading. Its shadow-map matrices are in pipeline/techniques/shadow_pass.h.
//
// Why a second spot light beside glTF's (pbr::PunctualLight in pbr/punctual_light.h): the two are
// different light models, and each scene's frames are defined by its own. The course's light
// carries its shadow frustum (up, fov, near/far planes, fixed by the exercise), its cone is a
// linear or smoothstep ramp between two cosines, and its emission is in the course's units with
// Lambert's 1/π folded in. KHR_lights_punctual's spot has no frustum (the model renderer fits one
// to the scene, cube_shadow.h), a squared ramp between two angles, a range window and photometric
// units (candela). Both share the shadow-map camera, spot_light_matrices.
#pragma once

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace rk {

// How the cone goes from full intensity (cos θ ≥ cos_inner) to none (cos θ ≤ cos_outer), with
//     u = clamp((cos θ − cos_outer) / (cos_inner − cos_outer), 0, 1):
//   linear      cone = u — the usual GLSL spot light; the course's result image for the shadow task matches it
//   smoothstep  cone = u²(3 − 2u) — C¹ at both ends: a brighter centre and a darker rim
enum class ConeProfile : std::uint8_t { linear, smoothstep };

struct SpotLight {
    glm::vec3 position{0.0f, 10.0f, 0.0f};
    glm::vec3 direction{0.0f, -1.0f, 0.0f};  // the cone's axis, normalised
    glm::vec3 up{0.0f, 1.0f, 0.0f};          // for the light's lookAt (not parallel to direction)
    float fov_degrees = 45.0f;               // of the shadow map's frustum: 2 × the outer cone angle
    float near_plane = 1.0f, far_plane = 100.0f;
    float cos_inner = 0.99985f;              // cos 1°
    float cos_outer = 0.92388f;              // cos 22.5°
    ConeProfile cone = ConeProfile::linear;
    // Intensity I on the axis: irradiance E = I / d² at distance d, facing the light. The 1/π of
    // the Lambertian BRDF is folded in (as in the course), so albedo · E is the outgoing radiance.
    float emission = 1.0f;
};

// The smooth cone, with cos θ = dot(direction, −L): 1 inside the inner cone, 0 outside the
// outer one, and in between u or u²(3 − 2u) (ConeProfile), so the spot has a soft edge.
inline float spot_cone(const SpotLight& light, float cos_theta) {
    const float u = std::clamp((cos_theta - light.cos_outer) / (light.cos_inner - light.cos_outer), 0.0f, 1.0f);
    return light.cone == ConeProfile::smoothstep ? u * u * (3.0f - 2.0f * u) : u;
}

// What the light does at one surface point.
struct SpotIllumination {
    glm::vec3 to_light{0.0f};  // L, normalised
    float distance = 0.0f;     // d
    float n_dot_l = 0.0f;      // N·L (may be negative: facing away)
    float irradiance = 0.0f;   // E = I · cone(θ) · max(N·L, 0) / d²
};

// Inverse-square falloff, the cone and Lambert's cosine at point p with unit normal n.
inline SpotIllumination spot_illumination(const SpotLight& light, const glm::vec3& p, const glm::vec3& n) {
    SpotIllumination s;
    const glm::vec3 d = light.position - p;
    const float d2 = glm::dot(d, d);
    s.distance = std::sqrt(d2);
    s.to_light = d / s.distance;
    s.n_dot_l = glm::dot(n, s.to_light);
    const float cone = spot_cone(light, -glm::dot(light.direction, s.to_light));
    s.irradiance = light.emission * cone * std::max(s.n_dot_l, 0.0f) / d2;
    return s;
}

}  // namespace rk
