// The geometry of the benchmark workloads W1–W4 (docs/performance.md): the same vertices,
// indices and matrices that the OpenGL reference benchmark draws on llvmpipe, generated with
// the same float arithmetic, so both renderers do the same work and reach the same check values.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace rk::bench {

inline constexpr int frame_width = 1920, frame_height = 1080;

// A vertex of W2 and W3: position (x, y, z) and colour (r, g, b), as six floats.
struct ColorVertex {
    glm::vec3 position;
    glm::vec3 color;
};

// A vertex of W4: position and normal.
struct TerrainVertex {
    glm::vec3 position;
    glm::vec3 normal;
};

// W1: the constant premultiplied colour of quad i (0..15) and the full-screen quad's two
// triangles (−1,−1) (1,−1) (1,1) and (−1,−1) (1,1) (−1,1).
glm::vec4 w1_color(int i);
std::vector<glm::vec2> w1_quad();

// W2: a 1000 × 500 grid of quads over NDC [−1, 1]², two triangles each (1,000,000 triangles).
struct IndexedMesh {
    std::vector<ColorVertex> vertices;
    std::vector<std::uint32_t> indices;
};
IndexedMesh w2_grid();

// W3: 100,000 random equilateral triangles of 20 px² (non-indexed), from the 32-bit LCG
// s ← 1664525 s + 1013904223, f = (s >> 8)·2⁻²⁴, seed 1, 13 draws per triangle.
std::vector<ColorVertex> w3_triangles();

// W4: the 256 × 256-quad heightfield y = 0.1 sin 5x cos 5z, its light and camera.
struct Terrain {
    std::vector<TerrainVertex> vertices;
    std::vector<std::uint32_t> indices;
    glm::vec3 light_dir;  // unit vector towards the light
    glm::mat4 light_view_projection;
    glm::mat4 camera_view_projection;
};
inline constexpr int w4_shadow_map_size = 2048;
inline constexpr float w4_shadow_bias = 0.002f;
Terrain w4_terrain();

}  // namespace rk::bench
