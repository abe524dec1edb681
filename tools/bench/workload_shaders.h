// The shaders of the benchmark workloads (docs/performance.md), as the reference benchmark's
// GLSL has them. The fragment shaders are lane-generic (pipeline/shader.h): the benchmark runs
// their eight-lane instantiation, tests/test_lane_paths.cpp compares it with the one-fragment one.
#pragma once

#include "tools/bench/workload_geometry.h"
#include "pipeline/blend_path.h"
#include "pipeline/shader.h"
#include "raster/shadow_sampler.h"

namespace rk::bench {

// ---- W1: full-screen quads of one premultiplied colour.
struct FullScreenVS {
    using Varyings = NoVaryings;
    void operator()(const glm::vec2& p, VertexOut<NoVaryings>& out) const { out.position = glm::vec4(p, 0.0f, 1.0f); }
};
struct ConstantColorFS {
    static constexpr BlendPaths blend_paths = {BlendPath::premultiplied_over};  // W1's blend state
    glm::vec4 color;
    template <class L>
    void operator()(const Lanes<NoVaryings, L>&, LaneOut<L>& out) const {
        out.color0 = Vec4<L>(color);
    }
};
// W1's shader compiled without a path for W1's blend state: its draws take the general blend
// unit (the bench's W1_general: what a blend state without a specialised path costs).
struct GeneralBlendConstantColorFS : ConstantColorFS {
    static constexpr BlendPaths blend_paths = {BlendPath::replace};
};

// ---- W2 and W3: identity-MVP colour triangles.
template <class L>
struct ColorVaryingsOf {
    Vec3<L> color;
};
using ColorVaryings = ColorVaryingsOf<float>;
struct MvpColorVS {
    using Varyings = ColorVaryings;
    glm::mat4 mvp{1.0f};  // identity, but a real 4×4 transform per vertex
    void operator()(const ColorVertex& v, VertexOut<ColorVaryings>& out) const {
        out.position = mvp * glm::vec4(v.position, 1.0f);
        out.varyings.color = v.color;
    }
};
struct ColorFS {
    template <class L>
    void operator()(const Lanes<ColorVaryings, L>& in, LaneOut<L>& out) const {
        out.color0 = Vec4<L>(in.v.color, L(1.0f));
    }
};

// ---- W4: the depth-only light pass and the lit, shadowed camera pass.
struct LightVS {
    using Varyings = NoVaryings;
    glm::mat4 light;
    void operator()(const TerrainVertex& v, VertexOut<NoVaryings>& out) const {
        out.position = light * glm::vec4(v.position, 1.0f);
    }
};
template <class L>
struct TerrainVaryingsOf {
    Vec3<L> normal;
    Vec3<L> shadow;  // the light's window coordinates (s, t, depth)
};
using TerrainVaryings = TerrainVaryingsOf<float>;
struct TerrainVS {
    using Varyings = TerrainVaryings;
    glm::mat4 camera, light;
    void operator()(const TerrainVertex& v, VertexOut<TerrainVaryings>& out) const {
        const glm::vec4 p(v.position, 1.0f);
        const glm::vec4 lc = light * p;
        out.varyings.normal = v.normal;
        out.varyings.shadow = glm::vec3(lc) / lc.w * 0.5f + 0.5f;
        out.position = camera * p;
    }
};
// The shadow map's sampler: LEQUAL, clamp to edge; LINEAR (2×2 PCF) or NEAREST.
template <Filter F>
using TerrainShadowSampler = FixedShadowSampler<F, Wrap::clamp_to_edge, Wrap::clamp_to_edge, CompareFunc::lequal>;

template <class Sampler>
struct TerrainFS {
    const Image2D<float>* map;
    Sampler sampler;
    glm::vec3 light_dir;
    template <class L>
    void operator()(const Lanes<TerrainVaryings, L>& in, LaneOut<L>& out) const {
        const Vec3<L> n = normalize(in.v.normal);
        const L ndl = max(dot(n, Vec3<L>(light_dir)), L(0.0f));
        const L lit = texture_shadow(*map, sampler, in.v.shadow.x, in.v.shadow.y, in.v.shadow.z - L(w4_shadow_bias));
        out.color0 = Vec4<L>(Vec3<L>(0.55f, 0.70f, 0.40f) * (L(0.15f) + L(0.85f) * ndl * lit), L(1.0f));
    }
};

}  // namespace rk::bench
