// Shadow maps of lights that shine from a point: a perspective map for a spot light and a cube of
// six perspective maps for a point light (omnidirectional shadow mapping).
//
// Spot: the map's frustum is the cone's bounding pyramid, fov = 2·outer angle, widened by a margin
// of `margin_texels` texels on each side so that the 3×3 PCF taps and the normal offset of a
// receiver on the cone's rim still land inside the map: with a = tan(outer), the map spans
// tan(fov/2) = a·(1 + 2·margin/size) (a texel at the rim is 2a/size wide in tangent units).
//
// Point: six 90° faces around the light, one per major axis, selected as GL selects the face of a
// cube map (GL 4.5 §8.13, table 8.19): for r = p − light, the face is that of the coordinate with
// the largest magnitude and its sign (+X, −X, +Y, −Y, +Z, −Z, faces 0..5; ties go to x, then y).
// Each face's frustum is widened by the same margin (tan(fov/2) = 1 + 2·margin/size), so a point
// whose major axis picks a face has its PCF neighbourhood inside that face: no seams between the
// faces, without GL's seamless filtering across edges (§8.13.1).
//
// The depth a face stores and a receiver is compared with: the face's projected (window) depth,
// not the distance |r|. In the face's view the view axis is the major axis, so a point's view
// depth is z_v = |r_major| and its window depth z_w = f/(f − n)·(1 − n/z_v) — exactly the value
// the light pass interpolated for a caster at that point, so D_ref and the stored D_t come from
// the same function and the comparison is exact at a caster's own surface. Along one texel's ray
// z_v = |r|·cos α grows with the distance |r|, so "nearer in window depth" is "nearer in distance":
// both orders agree, and the projected depth needs no fragment shader (the light pass stays
// depth-only; storing |r| would need a shader writing gl_FragDepth or a colour target) and keeps
// the window-depth biases of shadow_bias.h, converted for perspective (perspective_depth_bias).
#pragma once

#include "pipeline/techniques/shadow_pass.h"

#include <glm/glm.hpp>

namespace rk {

// The cube face GL 4.5 §8.13 selects for direction r: 0 +X, 1 −X, 2 +Y, 3 −Y, 4 +Z, 5 −Z.
inline int cube_face(const glm::vec3& r) {
    const glm::vec3 a = glm::abs(r);
    if (a.x >= a.y && a.x >= a.z) return r.x >= 0.0f ? 0 : 1;
    if (a.y >= a.z) return r.y >= 0.0f ? 2 : 3;
    return r.z >= 0.0f ? 4 : 5;
}

// The unit axis of face `face` (the view direction of its light pass).
glm::vec3 cube_face_axis(int face);

// Face `face` of a point light at `position`: lookAt along the face's axis, a square perspective
// projection with tan(fov/2) = 1 + 2·margin_texels/size and near/far planes n, f.
LightMatrices cube_face_matrices(const glm::vec3& position, int face, float near_plane, float far_plane, int size,
                                 float margin_texels);

// The fov (radians) of a spot light's map for spot_light_matrices: tan(fov/2) = tan(outer)·(1 + 2·margin/size).
// outer_cone_angle in radians, below π/2 (a wider cone needs the cube).
float spot_map_fov(float outer_cone_angle, int size, float margin_texels);

// The near and far planes of a light at `position` whose casters lie in the sphere (centre,
// radius) and which reaches `range` (0 = unlimited): casters are between d − r and d + r from it
// (d = |centre − position|), and none beyond the range matters (its light ends there):
//   n = max(0.99·(d − r), 10⁻⁴·f),  f = min(d + r, range)
// n is kept at 10⁻⁴·f at least so that window depth keeps resolution (z_w = f/(f − n)·(1 − n/z_v)
// crowds towards 1 as n/f shrinks). Returns false when no caster is within reach (f ≤ n).
bool point_light_depth_range(const glm::vec3& position, const glm::vec3& centre, float radius, float range,
                             float& near_plane, float& far_plane);

}  // namespace rk
