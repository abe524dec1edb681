// W5 of `rasterkit bench` (docs/performance.md): a fire with a rising smoke plume and sparks,
// 4096 camera-facing textured quads drawn back to front in one draw with premultiplied "over"
// blending into a 1920×1080 RGBA32F target without depth — about 15 layers of overdraw, sprites
// from 4 px to 350 px wide, a trilinear clamp-to-edge lookup of the 256² puff texture per fragment.
// The particles come from the reference benchmark's generator (hash_f01, float32 throughout).
#pragma once

#include "tools/bench/workload_geometry.h"
#include "tools/bench/workloads.h"
#include "pipeline/blend_path.h"
#include "pipeline/render_pass.h"
#include "pipeline/shader.h"
#include "raster/lane_texture.h"

#include <cstdint>
#include <vector>

namespace rk::bench {

// One corner of a sprite: its particle's centre (world), the corner (±1, ±1), the half-size
// (world units) and the premultiplied tint's colour and alpha.
struct SpriteVertex {
    glm::vec3 center;
    glm::vec2 corner;
    float size;
    glm::vec4 color;
};

inline constexpr int w5_particle_count = 4096;

// The sprites in draw order (ascending z, ties by generation order), four vertices and two
// triangles (4p, 4p+1, 4p+2), (4p, 4p+2, 4p+3) each, and the camera: view = lookAt((0, 1.8, 6),
// (0, 1.8, 0), +y), projection = perspective(50°, 1920/1080, 0.1, 100).
struct SpriteField {
    std::vector<SpriteVertex> vertices;
    std::vector<std::uint32_t> indices;
    int sparks = 0;  // particles of the spark kind (tiny, bright, opaque tint)
    glm::mat4 view, projection;
};
SpriteField w5_sprites();

template <class L>
struct SpriteVaryingsOf {
    Vec2<L> uv;
    Vec4<L> color;
};
using SpriteVaryings = SpriteVaryingsOf<float>;

// Camera-facing: the corner expands the centre in view space, pv.xy += corner·size.
struct SpriteVS {
    using Varyings = SpriteVaryings;
    glm::mat4 view, projection;
    void operator()(const SpriteVertex& v, VertexOut<SpriteVaryings>& out) const {
        glm::vec4 pv = view * glm::vec4(v.center, 1.0f);
        const glm::vec2 offset = v.corner * v.size;
        pv.x += offset.x;
        pv.y += offset.y;
        out.position = projection * pv;
        out.varyings.uv = v.corner * 0.5f + 0.5f;
        out.varyings.color = v.color;
    }
};

// texture(puff, uv) (trilinear, clamp to edge, implicit LOD), tinted and premultiplied:
// vec4(t.rgb · tint.rgb, t.a) · tint.a.
struct SpriteFS {
    static constexpr BlendPaths blend_paths = {BlendPath::premultiplied_over};
    const Texture2D<glm::vec4>* puff = nullptr;
    TrilinearSampler<Wrap::clamp_to_edge, Wrap::clamp_to_edge> sampler;
    template <class L>
    void operator()(const Lanes<SpriteVaryings, L>& in, LaneOut<L>& out) const {
        const Vec4<L> t = texture(*puff, sampler, in.v.uv);
        out.color0 = Vec4<L>(xyz(t) * xyz(in.v.color), t.w) * in.v.color.w;
    }
};

// The frame's one draw (no clear, no finish): blending ONE, ONE_MINUS_SRC_ALPHA, depth test off.
void draw_sprites(RenderPass& pass, const SpriteField& field, const Texture2D<glm::vec4>& puff);

// The measurement W5_particles_trilinear: the clear, the draw and finish. Its check: the puff
// texture's checksum, the fragment count and the image's mean colour.
std::vector<Measurement> w5_measurements(int threads);

}  // namespace rk::bench
