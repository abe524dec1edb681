// Small procedural meshes for the built-in scenes: box (slab), cylinder, torus, sphere.
// Each is an indexed triangle list with per-vertex normals, counter-clockwise seen from outside
// (GL's default front face), in its own object space; place it with transformed().
#pragma once

#include "pipeline/bounds.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace rk {

struct MeshVertex {
    glm::vec3 position;
    glm::vec3 normal;  // unit, outward
};

struct TriangleMesh {
    std::vector<MeshVertex> vertices;
    std::vector<std::uint32_t> indices;  // three per triangle

    std::size_t triangle_count() const { return indices.size() / 3; }
    // Appends `other` (indices shifted).
    void append(const TriangleMesh& other);
};

// The axis-aligned box [lo, hi]: 6 faces with flat normals (24 vertices, 12 triangles).
TriangleMesh make_box(const glm::vec3& lo, const glm::vec3& hi);

// A cylinder around +y from y = 0 to y = height, with flat caps; `segments` around.
TriangleMesh make_cylinder(float radius, float height, int segments);

// A torus around +y, centred at the origin: the tube of radius `minor` follows the circle of
// radius `major` in the xz plane. `rings` steps around the axis, `sides` around the tube.
TriangleMesh make_torus(float major, float minor, int rings, int sides);

// A UV sphere centred at the origin: `slices` around +y, `stacks` from pole to pole.
TriangleMesh make_sphere(float radius, int slices, int stacks);

// The mesh with positions M·p and normals normalize((M⁻¹)ᵀ·n) (normals transform with the
// inverse transpose so they stay perpendicular to the surface under non-uniform scaling).
TriangleMesh transformed(const TriangleMesh& mesh, const glm::mat4& m);

// The smallest axis-aligned box holding all vertices.
Bounds mesh_bounds(const TriangleMesh& mesh);

}  // namespace rk
