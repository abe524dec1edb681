// Triangulation of one polygon face with any number of corners (OBJ's f lines): concave faces,
// and keyhole faces whose hole is joined to the outline by a bridge edge traversed twice
// (assimp's concave_polygon.obj is such a ring), come out as the area they enclose.
//
// Method: the face's plane is its Newell normal N = Σ (p_i − p_{i+1}) × (p_i + p_{i+1}) / 2
// (its length is the polygon's vector area, so it is right for concave and non-planar faces);
// the corners are projected onto that plane. A convex face (every turn to the same side, no
// corner repeated) is a fan. Any other face goes to the GLU tessellator (SGI's libtess, in
// Debian's libglu1-mesa: the polygon tessellator of OpenGL applications, built for exactly these
// degenerate contours), with the odd winding rule: the bridge's two traversals cancel, so a
// keyhole ring is filled as a ring. libGLU is loaded with dlopen on the first such face, so runs
// that triangulate none do not load it. Every triangle is then wound as the face is (counter-
// clockwise about N). A vertex that GLU creates where edges cross (a self-intersecting face) is
// replaced by the nearest corner: faces that cross themselves are not reproduced exactly.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace rk::detail {

// The Newell normal of the polygon (not normalised; zero for a degenerate face).
glm::dvec3 newell_normal(std::span<const glm::vec3> corners);

// Triangles as corner indices (three per triangle, each < corners.size()), counter-clockwise
// about the Newell normal. Empty for a face without area. On failure (libGLU cannot be loaded,
// or the tessellator reports an error) returns false and says why in `error`.
bool triangulate_polygon(std::span<const glm::vec3> corners, std::vector<std::uint32_t>& triangles,
                         std::string& error);

}  // namespace rk::detail
