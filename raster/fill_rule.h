// The fill rule: which triangle owns a pixel centre that lies exactly on an edge shared by two
// triangles (OpenGL 4.5 §14.6.1 "Basic Polygon Rasterization").
//
// GL only demands that such a centre is covered by exactly one of the triangles sharing the
// edge (no gaps, no double blending); which one is left to the implementation. rasterkit uses
// llvmpipe's rule, so coverage can be diffed against it pixel for pixel. Stated in GL window
// coordinates (y up):
//
//   a centre on an edge belongs to the triangle when the edge is a *left* edge (the interior
//   lies towards +x) or a *bottom* horizontal edge (the interior lies towards +y).
//
// Derivation. Triangle setup writes each edge, from vertex j to vertex k of a counter-clockwise
// triangle, as E(P) = A·P_x + B·P_y + C with A = y_j − y_k, B = x_k − x_j, so that (A, B) is the
// inward normal and E > 0 inside. Two triangles sharing the edge see it with opposite normals,
// (A, B) and (−A, −B), so exactly one of them has A > 0, or, when A = 0 (horizontal edge),
// exactly one has B > 0. Giving the tie E = 0 to that one triangle satisfies GL's rule:
//   A > 0          ⇔ the interior is towards +x: a left edge;
//   A = 0 and B > 0 ⇔ horizontal, interior towards +y: a bottom edge.
// Every other edge must have E > 0 strictly. Coordinates are integers (1/256 px), so E > 0 is
// E − 1 ≥ 0: the rule folds into the edge constant, and the rasterizer tests E ≥ 0 everywhere.
#pragma once

#include <cstdint>

namespace rk {

// True when the edge with inward normal (a, b) owns the centres lying exactly on it.
constexpr bool edge_owns_ties(std::int64_t a, std::int64_t b) { return a > 0 || (a == 0 && b > 0); }

// What to add to the edge constant C so that "covered" is E ≥ 0 for every edge: 0 for an edge
// that owns its ties, −1 (E > 0 ⇔ E − 1 ≥ 0 in integers) for the others.
constexpr std::int64_t fill_rule_bias(std::int64_t a, std::int64_t b) { return edge_owns_ties(a, b) ? 0 : -1; }

}  // namespace rk
