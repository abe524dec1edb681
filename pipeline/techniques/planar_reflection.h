// Planar reflection (slides "Planare Reflexion", "Ebenentransformation"): the scene is rendered a
// second time, mirrored at the water plane, into a reflection map that the water looks up.
//
// Planes are homogeneous 4-vectors p = (n, w) in Hesse normal form (the slides write (x_n, y_n,
// z_n, −d)): a point x lies on the plane when dot(p, (x, 1)) = n·x + w = 0, and on the side n
// points to when it is > 0. With |n| = 1 the value is the signed distance. The water at height h
// is (0, 1, 0, −h): positive above the water, negative below.
#pragma once

#include <glm/glm.hpp>

namespace rk {

// Reflection about a plane p = (n, w). A point x has the signed distance s = (n·x + w)/|n|² along
// n (in units of |n|), so its mirror image is x − 2·s·n:
//     x' = x − 2·n·(n·x + w)/|n|²  =  (I − 2·n·nᵀ/|n|²)·x − (2·w/|n|²)·n
// The linear part H = I − 2·n·nᵀ/|n|² is a Householder matrix: H·n = −n and H·t = t for every t ⟂ n,
// so its eigenvalues are (−1, 1, 1) and det H = det R = −1 — a reflection, which reverses the
// handedness and with it the winding of every projected triangle (see mirrored_front_face below).
// H is symmetric and H·H = I, so R·R = I: mirroring twice is the identity. n need not be unit.
inline glm::mat4 reflection_matrix(const glm::vec4& plane) {
    const glm::vec3 n(plane);
    const float k = 2.0f / glm::dot(n, n);
    glm::mat4 r(1.0f);  // glm is column-major: r[column][row]
    for (int c = 0; c < 3; ++c)
        for (int row = 0; row < 3; ++row) r[c][row] -= k * n[row] * n[c];
    for (int row = 0; row < 3; ++row) r[3][row] = -k * plane.w * n[row];
    return r;
}

// The horizontal case, the water plane (0, 1, 0, −h): y' = h − (y − h) = 2h − y, x and z unchanged,
//     R_h = translate(0, 2h, 0) · scale(1, −1, 1)
// (the general form with n = (0, 1, 0), w = −h gives the same matrix: H = diag(1, −1, 1), offset
// −2·(−h)·n = (0, 2h, 0)).
inline glm::mat4 reflection_about_height(float h) {
    glm::mat4 r(1.0f);
    r[1][1] = -1.0f;
    r[3][1] = 2.0f * h;
    return r;
}

// Plane transformation by the inverse transpose (slide "Ebenentransformation"). If x' = M·x for the
// points, the plane must change so that the 4D dot product is kept:
//     dot(p', M·x) = p'ᵀ·M·x = p'ᵀ·M·x  and with p' = (M⁻¹)ᵀ·p:  pᵀ·M⁻¹·M·x = pᵀ·x = dot(p, x)
// so x is on p (or on its + side) exactly when M·x is on p' (on its + side). Planes transform like
// normals (a normal is the plane through the origin, w = 0). The *value* dot(p, x) is kept for any
// invertible M; it stays a distance only if M is rigid. Used to bring the world water plane into
// the (mirrored) camera's view space: p_view = (V⁻¹)ᵀ·p_world.
inline glm::vec4 transform_plane(const glm::mat4& M, const glm::vec4& plane) {
    return glm::transpose(glm::inverse(M)) * plane;
}

// The plane oriented so that `eye` lies on its + side: p when dot(p, (eye, 1)) ≥ 0, −p otherwise.
// Both describe the same set of points; the orientation decides which half-space a clip keeps.
// For the reflection map the kept half is the real camera's side of the water (above the water
// for a camera above it, below for one below it), and the mirrored camera is then on the − side,
// which is what oblique_near_plane requires. An eye exactly on the plane keeps p as given.
inline glm::vec4 plane_facing(const glm::vec4& plane, const glm::vec3& eye) {
    return glm::dot(plane, glm::vec4(eye, 1.0f)) < 0.0f ? -plane : plane;
}

// Why the mirrored pass flips the front face: a triangle (a, b, c) is front-facing when its
// window-space signed area is positive (counter-clockwise, GL 4.5 §14.6.1). With det R = −1 the
// mirrored triangle (R·a, R·b, R·c) seen through the same camera has the opposite orientation —
// the signed volume of (eye − a, b − a, c − a) changes sign under a reflection — so every face
// that faced the real camera now winds clockwise. Setting the raster state's front face to
// FrontFace::cw for the mirrored pass (glFrontFace(GL_CW)) restores "front = faces the camera",
// exactly what a glTF node with a negative-determinant transform asks for.

}  // namespace rk
