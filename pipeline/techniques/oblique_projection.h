// Oblique near-plane clipping (slides "Near-Plane Clipping", "Clipping im Fragment Shader?"):
// E. Lengyel, "Oblique View Frustum Depth Projection and Clipping" (J. Game Dev. 2005; GDC 2007).
//
// The reflection map must show only what lies on the camera's side of the water. A discard in the
// fragment shader does that but pays for every fragment first; a user clip plane costs a clip
// distance per vertex. Lengyel's observation: the projection's near plane already clips, so move
// it onto the clip plane C and the rasterizer's ordinary near clipping (GL 4.5 §13.5, z ≥ −w)
// removes everything behind C before any fragment is shaded.
//
// Derivation. Let M be a GL projection with rows m1..m4 (clip = (m1·v, m2·v, m3·v, m4·v) for a
// view-space point v) and C = (n, w) a view-space plane with the eye (the origin) on its negative
// side: dot(C, (0,0,0,1)) = C.w < 0. Only the third row is replaced, so clip x, y, w — and with
// them the image and perspective-correct interpolation — stay exactly as they were:
//     m3' = a·C − m4,  a > 0   ⇒   z' = a·dot(C, v) − w
//   near plane:  z' ≥ −w  ⇔  a·dot(C, v) ≥ 0  ⇔  dot(C, v) ≥ 0: the near plane *is* C.
//   far plane:   z' ≤ w   ⇔  a·dot(C, v) ≤ 2w. Near and far plane meet where dot(C, v) = 0 and
//                w = 0, i.e. on the line where C crosses the eye's plane z_view = 0: the new far
//                plane is tilted. The free scale a is chosen so that it passes through the corner
//                Q of the original far rectangle that lies farthest on C's + side,
//                Q = M⁻¹·(sgn C.x, sgn C.y, 1, 1) (clip w of Q is 1), which gives a·dot(C, Q) = 2:
//                    a = 2 / dot(C, Q).
//                The far rectangle's points have dot(C, ·) ≤ dot(C, Q), so the whole original
//                frustum on C's + side stays inside; the new far plane touches the old far
//                rectangle at Q and lies beyond it elsewhere, so more than before is kept.
//   depth order: along a view ray v(t) = (t·u, 1), w = t·k with k = −u_z > 0, so
//                z'/w = a·(n·u)/k − 1 + a·C.w/(k·t); since a·C.w < 0 this grows strictly with t —
//                the order along each ray is preserved, which the depth test needs. (With the eye
//                on the + side, C.w > 0, it would be reversed; that is why the eye must be on the
//                − side, and why the plane's sign flips when the real camera goes below the water.)
//
// What it costs in depth precision. Per ray z_ndc = A + B/t, and a depth step Δz resolves a distance
// step Δt = t²·Δz/|B|. The standard matrix has |B| = 2/(k·(1/n − 1/f)); the oblique one
// |B| = 2·|C.w|/(k·dot(C, Q)) = 2/(k·D_Q/(D·f)) with D = |C.w| the eye's distance from C (|n| = 1)
// and D_Q = f·dot(C, Q) the far corner's. So it resolves depth like a standard projection with
// 1/n − 1/f replaced by D_Q/(D·f): far better than the standard one when the plane is far from the
// eye (D ≫ n, the near plane moved out), and worse without bound as the eye approaches the plane
// (D → 0, a camera grazing the water), where the effective near distance D goes to 0. The ratio is
// |B_oblique|/|B_standard| = D·f·(1/n − 1/f)/D_Q ≈ D/(n·sin φ), φ the far corner's elevation over
// the plane. Numbers (the 60°, n = 1, f = 2500 camera of the landscape, water at 30, on the view
// axis): 108 for the course's camera 62.9 above the water, 1.3 at 0.8 above it, 0.33 at 0.2 above —
// only that close does the reflection map's depth get coarser than the camera's. (For random planes
// 5 % to 60 % of the way to the far plane tests/test_oblique_projection.cpp sees 1.2 to 215.) Besides, the
// depth values are those of the skewed frustum, not the camera's: they order the reflection pass's
// own fragments correctly but cannot be compared with a depth buffer of the standard projection.
#pragma once

#include <glm/glm.hpp>

#include <stdexcept>

namespace rk {

// Returns `projection` with its third row replaced so that its near plane is `view_plane` (view
// space; points with dot(view_plane, v) ≥ 0 are kept). Throws std::invalid_argument when the eye is
// not strictly on the plane's negative side (view_plane.w ≥ 0). When no part of the original
// frustum lies on the kept side (dot(C, Q) ≤ 0) nothing can be visible: the result then has
// z' = −2w, so that every point is clipped.
inline glm::mat4 oblique_near_plane(const glm::mat4& projection, const glm::vec4& view_plane) {
    if (!(view_plane.w < 0.0f))
        throw std::invalid_argument("oblique_near_plane: the eye must lie on the negative side of the clip plane");
    const auto sgn = [](float x) { return x > 0.0f ? 1.0f : (x < 0.0f ? -1.0f : 0.0f); };
    const glm::vec4 q = glm::inverse(projection) * glm::vec4(sgn(view_plane.x), sgn(view_plane.y), 1.0f, 1.0f);
    const glm::vec4 row4(projection[0][3], projection[1][3], projection[2][3], projection[3][3]);
    const float cq = glm::dot(view_plane, q);
    const glm::vec4 row3 = cq > 0.0f ? view_plane * (2.0f / cq) - row4 : -2.0f * row4;
    glm::mat4 m = projection;  // glm is column-major: m[column][row]
    for (int c = 0; c < 4; ++c) m[c][2] = row3[c];
    return m;
}

}  // namespace rk
