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

#include <glm/glm.hpp>

namespace rk {

// The slide's matrix: x, y from clip space to homogeneous texture space; z and w unchanged.
inline glm::mat4 homogeneous_texture_space() {
    glm::mat4 m(1.0f);  // glm is column-major: m[column][row]
    m[0][0] = 0.5f;
    m[1][1] = 0.5f;
    m[3][0] = 0.5f;  // x' = 0.5·x + 0.5·w
    m[3][1] = 0.5f;  // y' = 0.5·y + 0.5·w
    return m;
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

}  // namespace rk
