// Tangents for normal mapping where a glTF file has none (glTF 2.0 §3.7.2.1: "When tangents are
// not specified, client implementations SHOULD calculate tangents using default MikkTSpace
// algorithms with the specified vertex positions, normals, and texture coordinates").
//
// Debian has no MikkTSpace library, so this is a small generator that follows MikkTSpace's
// construction where it matters for the result:
//   per triangle, the texture-space directions in object space — with e1 = p1 − p0,
//   e2 = p2 − p0 and (du1, dv1), (du2, dv2) the matching texture-coordinate differences,
//       T = ( dv2·e1 − dv1·e2) / det,   B = (−du2·e1 + du1·e2) / det,   det = du1·dv2 − du2·dv1
//   (the solution of e = du·T + dv·B for both edges), with v taken upwards in the image: glTF's
//   v runs down (origin top left), while the normal texture's +Y — its green channel — points up
//   the image (OpenGL's convention, glTF 2.0 §3.9.3), so B is along −∂p/∂v. Exporters do the
//   same when they run MikkTSpace on bottom-left-origin coordinates; an ordinary, unmirrored
//   layout then has w = +1 and B = N × T, which is what viewers without tangents assume;
//   per corner, T and B projected into the plane of that vertex's normal and normalised, then
//   weighted by the corner's angle (so a vertex's result does not depend on how its fan is cut
//   into triangles) and summed per vertex; the sum's T is orthonormalised against N
//   (Gram-Schmidt), and the sign w = ±1 says whether B = w·(N × T) or −(N × T) (mirrored UVs).
// Where it differs from MikkTSpace: MikkTSpace splits a vertex whose corners disagree in
// handedness or whose tangents diverge sharply into several; here the index buffer is kept, so
// a vertex on a UV mirror seam averages both sides (its w follows the larger weight). On meshes
// without such seams — the usual case, and every test model here — the tangents agree with
// MikkTSpace's to within the per-corner projection (both are angle-weighted and orthonormalised).
// Degenerate UVs (det = 0) give no direction; a vertex left without any gets an arbitrary
// tangent perpendicular to N, so the frame is always orthonormal.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace rk {

// One tangent (xyz unit, w = ±1) per vertex. `normals` and `texcoords` have positions.size()
// elements; `indices` is a triangle list.
std::vector<glm::vec4> generate_tangents(std::span<const glm::vec3> positions, std::span<const glm::vec3> normals,
                                         std::span<const glm::vec2> texcoords, std::span<const std::uint32_t> indices);

// A unit vector perpendicular to the unit vector n.
glm::vec3 any_perpendicular(glm::vec3 n);

}  // namespace rk
