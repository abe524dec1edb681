// The terrain's procedural textures (grass, rock, sand) and the water's wave normals: tiling
// RGBA32F textures with a full mip chain, sampled trilinearly by the terrain's lane shader
// (raster/lane_texture.h) so that distant ground reads a coarse level instead of aliasing.
#pragma once

#include "raster/lane_texture.h"
#include "raster/texture.h"

#include <glm/glm.hpp>

namespace rk {

struct TerrainTextures {
    Texture2D<glm::vec4> grass, rock, sand;
    Texture2D<glm::vec4> waves;  // water normal map: xyz = tangent-space normal (z up), a = 1
    float grass_period = 24.0f;  // world units per repetition
    float rock_period = 40.0f;
    float sand_period = 16.0f;
    float wave_period = 48.0f;
};

// All four, `size` × `size` texels each (a power of two: the noise tiles with that period).
TerrainTextures make_terrain_textures(int size = 256);

// Trilinear (LINEAR_MIPMAP_LINEAR), repeat, fixed at compile time (raster/lane_texture.h: the lane
// shaders' lookups then take the vectorised trilinear REPEAT path).
using TerrainSampler = TrilinearSampler<Wrap::repeat, Wrap::repeat>;
inline TerrainSampler terrain_sampler() { return {}; }

}  // namespace rk
