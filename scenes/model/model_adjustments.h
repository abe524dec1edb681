// Changes to a loaded model that the user asks for on the command line, for files that need
// them: two-sided lighting (--double-sided) and smooth normals for meshes without any
// (--smooth-normals [ANGLE]). glTF 2.0 draws a mesh without normals flat (§3.7.2.1) and culls the
// back faces of one-sided materials (§3.9.5), so both are off unless asked for.
#pragma once

#include "scenes/model/model.h"

namespace rk {

// Every material double-sided (no culling, back faces lit with the normal reversed, glTF 2.0
// §3.9.5); meshes with the default material get a double-sided copy of it.
void make_double_sided(Model& model);

// Vertex normals for every mesh that has none: at each corner of a triangle, the sum of the
// normals of the triangles around the same position (welded to a millionth of the mesh's size)
// whose normal is within `crease_degrees` of this triangle's, each weighted by its corner angle
// there (Thürmer and Wüthrich's angle weighting, which Blender's vertex normals use), normalised.
// Edges sharper than the crease stay sharp, so a cube keeps its faces at 60° and a sphere comes
// out smooth. Corners whose normals differ become separate vertices; tangents are dropped (they
// are generated again where a normal texture needs them). Returns the number of meshes given
// normals.
std::size_t smooth_normals(Model& model, float crease_degrees);

}  // namespace rk
