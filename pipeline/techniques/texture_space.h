// Homogeneous texture space (slide "Homogener Texturraum"): a scale by ½ and a translation by ½
// applied in clip space, so that after the perspective division a point's clip coordinates have
// become texture coordinates.
//
// For a clip-space point (a', b', d', d) the slide's matrix gives
//     ⎛0.5  0   0  0.5⎞ ⎛a'⎞   ⎛0.5·a' + 0.5·d⎞              ⎛0.5·a'/d + 0.5⎞
//     ⎜ 0  0.5  0  0.5⎟ ⎜b'⎟ = ⎜0.5·b' + 0.5·d⎟ ,  and  / d = ⎜0.5·b'/d + 0.5⎟
//     ⎜ 0   0   1   0 ⎟ ⎜d'⎟   ⎜      d'      ⎟              ⎜     d'/d     ⎟
//     ⎝ 0   0   0   1 ⎠ ⎝d ⎠   ⎝      d       ⎠              ⎝       1      ⎠
// i.e. NDC [−1, 1] becomes [0, 1]. It works *before* the division because it is linear in
// homogeneous coordinates: (0.5·a' + 0.5·d)/d = 0.5·(a'/d) + 0.5. So it can be folded into the
// matrix that takes a world point to the light's (or the reflection camera's) clip space —
// RVP_to_tex = T(0.5)·S(0.5)·P·V for the planar reflection — and applied per vertex.
//
// When the division is needed, and why: a perspective projection (a spot light) gives w ≠ 1
// that varies across a triangle, and texture coordinates are x/w, y/w — not linear in the
// camera's screen. So the vertex shader outputs the *homogeneous* 4-vector (which is linear in
// world space, hence interpolated exactly by perspective-correct interpolation) and the
// fragment shader divides per fragment. Dividing per vertex and interpolating s = x/w would be
// wrong inside large triangles. An orthographic projection (a directional light) has w = 1
// everywhere, so there the division is a no-op and may be skipped.
#pragma once

#include "pipeline/techniques/clip_space.h"

#include <glm/glm.hpp>

namespace rk {

// The slide's matrix: x, y from clip space to homogeneous texture space; z and w unchanged.
inline glm::mat4 homogeneous_texture_space() {
    // = clip_space_translation(½, ½)·clip_space_scale(½, ½); the products are exact.
    return clip_space_translation(glm::vec2(0.5f)) * clip_space_scale(glm::vec2(0.5f));
}

// The shadow-mapping variant: z is mapped too, z' = 0.5·z + 0.5·w, so that after the division
// p.z is the window depth z_w = 0.5·z_ndc + 0.5 that the light pass stored (glDepthRange(0, 1),
// GL 4.5 §13.8.1) and can be compared with the shadow map directly:
//     p = (T(0.5)·S(0.5)·VP_light · x_world).xyz / w = pos_light_clip.xyz / w · 0.5 + 0.5
inline glm::mat4 shadow_texture_space() {
    glm::mat4 m = homogeneous_texture_space();
    m[2][2] = 0.5f;
    m[3][2] = 0.5f;  // z' = 0.5·z + 0.5·w
    return m;
}

// The perspective division p.xyz / p.w (GLSL textureProj does it inside the lookup).
inline glm::vec3 dehomogenize(const glm::vec4& p) { return glm::vec3(p) / p.w; }

// The planar reflection's lookup matrix (the course's RVP_to_tex):
//     RVP_to_tex = T(½)·S(½)·P·V = homogeneous_texture_space()·P·V
// with V the mirrored view V_reflected = V_camera·R (planar_reflection.h) and P the projection the
// reflection map was rendered with (usually P_oblique, oblique_projection.h — it differs from the
// camera's only in the third row, which the texture lookup does not use). A world point x is
// looked up at (RVP_to_tex·(x, 1)).xy / w.
//
// Point or direction? The water shader can project the water point P itself, RVP_to_tex·(P, 1),
// or the reflection direction r = reflect(d, n) as a point at infinity, RVP_to_tex·(r, 0) (the
// course's water shader does the latter, so that a wave normal n bends the lookup). For flat water
// the two are the same point of the map: R·(r, 0) = (H·H·d, 0) = (d, 0) (H the Householder part,
// H·H = I), so the direction variant projects the view direction d from the camera's eye E, while
// the point variant projects P = E + t·d. A perspective P has no constant term in x, y and w
// (its fourth column is (0, 0, p_z, 0)) and V·(E, 1) = (0, 0, 0, 1), hence
//     clip(P) = t·clip(d, 0) + (0, 0, p_z, 0)
// and x/w, y/w agree exactly, at every distance. In float they differ by rounding only, and that
// rounding is not the same: V·(P, 1) subtracts the large camera translation from P, which near the
// camera (t small) cancels to a small difference, so the point variant's texture coordinate is off
// by up to ≈ 5·ε·|E|/t there (ε = 2⁻²⁴; the factor measured in tests/test_planar_reflection.cpp),
// while the direction variant, whose P − E is exact in float for P near E, stays within a few ε at
// every distance. From the course's camera (|E| ≈ 1060) the water is at least 120 units away and
// the two differ by < 10⁻⁶; from a camera 0.8 units above the water the point variant is off by
// 1.2·10⁻⁴ at 1.5 units (0.06 texel of a 512² map). Far from the camera both are accurate. With waves (n not
// the plane's normal) only the direction variant sees the normal; it treats the reflected scene as
// infinitely far away, so the bend is the same angle whatever the distance of what is reflected.
inline glm::mat4 reflection_texture_matrix(const glm::mat4& projection, const glm::mat4& view) {
    return homogeneous_texture_space() * projection * view;
}

}  // namespace rk
