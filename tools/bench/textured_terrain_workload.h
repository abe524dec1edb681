// W6 of `rasterkit bench` (docs/performance.md): a 512 × 512-vertex height field (six sine waves,
// high ground steepened into mountains) lit by a low sun, in two passes per frame: the depth-only
// shadow pass into a 2048² map (as W4's) and the camera pass into 1920×1080 RGBA8 + depth, whose
// fragment shader reads three trilinear REPEAT textures (grass, rock, sand: bench/procedural_textures.h),
// mixes them by slope and height and multiplies by the 2×2-PCF shadow lookup.
#pragma once

#include "tools/bench/workload_geometry.h"
#include "tools/bench/workload_shaders.h"
#include "tools/bench/workloads.h"
#include "raster/lane_texture.h"

namespace rk::bench {

// The mesh (x = (i − 255.5)·0.5, z likewise, height and analytic normal in double), the sun
// (light_dir), the light's orthographic box fitted to the terrain's bounds and the camera
// perspective(40°, 1920/1080, 1, 400) · lookAt((0, 45, −120), (0, 0, −62), +y), both matrices
// the reference's float32 entries.
Terrain w6_terrain();

inline constexpr float w6_sand_level = -5.5f;  // sand below this height, over a one-unit ramp
inline constexpr glm::vec3 w6_sun_color{0.95f, 0.88f, 0.75f}, w6_sky_color{0.22f, 0.26f, 0.33f};

template <class L>
struct LandscapeVaryingsOf {
    Vec3<L> position;  // world
    Vec3<L> normal;
    Vec3<L> shadow;  // the light's window coordinates (s, t, depth)
};
using LandscapeVaryings = LandscapeVaryingsOf<float>;

// W4's vertex shader (TerrainVS) and the world position.
struct LandscapeVS {
    using Varyings = LandscapeVaryings;
    TerrainVS terrain;
    void operator()(const TerrainVertex& v, VertexOut<LandscapeVaryings>& out) const {
        VertexOut<TerrainVaryings> t;
        terrain(v, t);
        out.position = t.position;
        out.varyings = {v.position, t.varyings.normal, t.varyings.shadow};
    }
};

struct LandscapeTextures {
    Texture2D<glm::vec4> grass, rock, sand;
};

// albedo = mix(mix(grass, sand, clamp(level − y, 0, 1)), rock, smoothstep(0.5, 0.75, sin slope)),
// colour = albedo · (sun · (n·L)⁺ · lit + sky); the three textures are read for every fragment.
struct LandscapeFS {
    const Image2D<float>* map = nullptr;
    const LandscapeTextures* textures = nullptr;
    glm::vec3 sun_dir;
    TrilinearSampler<Wrap::repeat, Wrap::repeat> sampler;
    TerrainShadowSampler<Filter::linear> shadow_sampler;
    template <class L>
    void operator()(const Lanes<LandscapeVaryings, L>& in, LaneOut<L>& out) const {
        const Vec3<L> n = normalize(in.v.normal);
        const PackVec2<L> xz{in.v.position.x, in.v.position.z};
        const Vec3<L> grass = xyz(texture(textures->grass, sampler, xz * L(0.25f)));
        const Vec3<L> rock = xyz(texture(textures->rock, sampler, xz * L(0.125f)));
        const Vec3<L> sand = xyz(texture(textures->sand, sampler, xz * L(0.25f)));
        const L slope = sqrt(max(L(1.0f) - n.y * n.y, L(0.0f)));  // the sine of the slope angle
        const L t = min(max((slope - L(0.5f)) / (L(0.75f) - L(0.5f)), L(0.0f)), L(1.0f));
        const L rock_weight = t * t * (L(3.0f) - L(2.0f) * t);  // smoothstep(0.5, 0.75, slope)
        const L sand_weight = min(max(L(w6_sand_level) - in.v.position.y, L(0.0f)), L(1.0f));
        const Vec3<L> albedo = mix(mix(grass, sand, sand_weight), rock, rock_weight);
        const L ndl = max(dot(n, Vec3<L>(sun_dir)), L(0.0f));
        const L lit =
            texture_shadow(*map, shadow_sampler, in.v.shadow.x, in.v.shadow.y, in.v.shadow.z - L(w4_shadow_bias));
        out.color0 = Vec4<L>(albedo * (Vec3<L>(w6_sun_color) * (ndl * lit) + Vec3<L>(w6_sky_color)), L(1.0f));
    }
};

// The measurements W6_terrain_both (shadow pass, then camera pass), W6_terrain_shadow_pass and
// W6_terrain_camera_pass. Their checks: the textures' checksums, fragment counts, the camera
// image's mean colour and depth and the shadow map's mean depth.
std::vector<Measurement> w6_measurements(int threads);

}  // namespace rk::bench
