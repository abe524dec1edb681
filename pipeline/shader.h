// Shaders are plain C++ callables, inlined into the pipeline's per-tile loops: no virtual call
// per vertex or fragment (docs/pipeline.md).
//
// A vertex shader is a type with
//     using Varyings = V;                       // what it hands to the fragment shader
//     void operator()(const Vertex& in, VertexOut<V>& out) const;
// It writes out.position (gl_Position, clip space), out.varyings and, when clip planes are
// enabled in RenderState, out.clip_distance (gl_ClipDistance).
//
// Varyings are a struct of floats (nothing else). Each float is interpolated `smooth`
// (perspective-correct) unless the struct declares, per float,
//     static constexpr std::array<Interpolation, N> interpolation = {...};
//
// A fragment shader is a type with
//     void operator()(const V& in, const FragmentIn& frag, FragmentOut& out) const;
// or, when it needs screen-space derivatives (texture LOD, dFdx/dFdy), a quad shader with
//     void operator()(const FragmentQuad<V>& quad, FragmentQuadOut& out) const;
// which is called once per 2×2 quad. Both may have the optional traits that tell the pipeline
// what it does, so early depth testing can be used
// when it is invisible (GL 4.5 §14.9 / §15: early tests are allowed when the shader neither
// discards nor writes depth):
//     static constexpr bool may_discard = true;   // it may call out.discard()
//     static constexpr bool writes_depth = true;  // it sets out.depth (gl_FragDepth)
// and the traits that say which fragment stages to compile for it (each is a whole loop with the
// shader inlined, so a shader gets only those it is used with):
//     static constexpr BlendPaths blend_paths = {BlendPath::premultiplied_over};
//         // the blend states it gets a fast path for (pipeline/blend_path.h; default: blending
//         // off). A draw in any other state takes the general blend unit: the same frame, slower.
//     static constexpr bool multisample = true;   // it may draw into multisample framebuffers
//         // (default false: such a draw throws std::logic_error)
//
// Lane-generic shaders, the form every draw runs (docs/shaders.md; the two forms above are run
// through adapters onto it, pipeline/shader_adapters.h):
//     template <class L>  // L = rk::Quad: one 2×2 quad, the readable reference; L = rk::Pack: 8 lanes
//     void operator()(const Lanes<V, L>& in, LaneOut<L>& out) const;
// Their varyings are a class template instantiated on float,
//     template <class L> struct ColorVaryingsOf { Vec3<L> color; };
//     using ColorVaryings = ColorVaryingsOf<float>;            // Vec3<float> is glm::vec3
// so that Lanes<V, L>::v is the same struct with every float an L (in.v.color.x is an L).
// Lanes<V, L> also has frag_coord as Vec4<L> and front_facing; LaneOut<L> has color0, color1,
// extra_color[i] as Vec4<L>, depth as L and discard(Mask<L>). Porting a per-fragment shader is
// mechanical: float → L, glm::vec3 → Vec3<L> (dot, normalize, max, min, mix, clamp and the
// samplers exist for both, raster/lane_vector.h, raster/lane_texture.h), a branch on a per-fragment value
// → select(mask, a, b). Both instantiations do the same IEEE operations in the same order (no
// contraction), so they agree bit for bit (tests/test_lane_paths.cpp). Both run the shader on
// whole quads, also on lanes that are not covered (helpers: their results are dropped, and they
// make dFdx/dFdy exist), so a lane shader must not have side effects.
#pragma once

#include "raster/clip.h"
#include "raster/lane_vector.h"
#include "raster/pack.h"

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <type_traits>

namespace rk {

enum class Interpolation : std::uint8_t { smooth, noperspective, flat };

struct NoVaryings {};

template <class V>
inline constexpr int varying_count = std::is_empty_v<V> ? 0 : static_cast<int>(sizeof(V) / sizeof(float));

template <class V>
constexpr Interpolation interpolation_of(int i) {
    if constexpr (requires { V::interpolation; })
        return V::interpolation[static_cast<std::size_t>(i)];
    else
        return Interpolation::smooth;
}

template <class V>
constexpr std::uint32_t flat_mask_of() {
    std::uint32_t m = 0;
    for (int i = 0; i < varying_count<V>; ++i)
        if (interpolation_of<V>(i) == Interpolation::flat) m |= 1u << i;
    return m;
}

template <class V>
constexpr void check_varyings() {
    static_assert(std::is_trivially_copyable_v<V>, "varyings must be a plain struct of floats");
    static_assert(std::is_empty_v<V> || sizeof(V) % sizeof(float) == 0, "varyings must be floats only");
    static_assert(varying_count<V> <= max_varyings, "too many varyings (max_varyings floats)");
}

template <class V>
struct VertexOut {
    glm::vec4 position{0.0f, 0.0f, 0.0f, 1.0f};
    float clip_distance[max_clip_distances] = {};
    V varyings{};
};

// What a fragment shader sees besides its varyings.
struct FragmentIn {
    glm::vec4 frag_coord;  // gl_FragCoord: (x + ½, y + ½, z_w, 1/w_clip)
    bool front_facing;     // gl_FrontFacing
};

// Multiple render targets (GL 4.5 §17.4.1 "Selecting Buffers for Writing", glDrawBuffers): a
// fragment shader may write one colour per draw buffer. Output location 0 is color0 (and
// color1, its second source for dual-source blending, §17.3.6.3: GL allows dual-source
// blending with one draw buffer only); location 1 + i is extra_color[i] and goes to the
// framebuffer's extra_color[i] attachment, replacing what is there (no blending; the colour
// write mask applies, as glColorMask applies to every draw buffer).
inline constexpr int max_draw_buffers = 4;
inline constexpr int max_extra_draw_buffers = max_draw_buffers - 1;

struct FragmentOut {
    glm::vec4 color0{0.0f};  // output location 0, index 0: "Source Color 0"
    glm::vec4 color1{0.0f};  // output location 0, index 1: "Source Color 1" (dual-source blending)
    glm::vec4 extra_color[max_extra_draw_buffers] = {};  // output locations 1, 2, 3
    float depth = 0.0f;      // gl_FragDepth, initialised to gl_FragCoord.z
    bool discarded = false;
    void discard() { discarded = true; }
};

// A 2×2 quad of fragments, for shaders that take screen-space derivatives. Lanes are ordered
// (x, y), (x+1, y), (x, y+1), (x+1, y+1). Lanes outside `live` are helper invocations: their
// inputs are interpolated (extrapolated) like the others so derivatives exist, but whatever
// they output is never written (GLSL 4.50 §7.1 gl_HelperInvocation: helper invocations exist
// only to compute derivatives and have no side effects).
template <class V>
struct FragmentQuad {
    V in[4];
    glm::vec4 frag_coord[4];
    bool front_facing;
    unsigned live;  // bit i: lane i is a real fragment (covered, and passed early depth)
    bool is_helper(int lane) const { return !(live & (1u << lane)); }
};

struct FragmentQuadOut {
    FragmentOut lane[4];
};

// Coarse derivatives, one per quad as llvmpipe computes them for texture LOD:
//   dFdx = v(x+1, y) − v(x, y),  dFdy = v(x, y+1) − v(x, y).
template <class T>
T dFdx(const T (&v)[4]) {
    return v[1] - v[0];
}
template <class T>
T dFdy(const T (&v)[4]) {
    return v[2] - v[0];
}

// A fragment shader is a quad shader when it can be called on a whole quad.
template <class FS, class V>
concept QuadShader = requires(const FS& fs, const FragmentQuad<V>& q, FragmentQuadOut& o) { fs(q, o); };

template <class FS>
constexpr bool may_discard() {
    if constexpr (requires { FS::may_discard; }) return FS::may_discard;
    return false;
}
template <class FS>
constexpr bool writes_depth() {
    if constexpr (requires { FS::writes_depth; }) return FS::writes_depth;
    return false;
}

// ---- Lane-generic shaders ------------------------------------------------------------------------

// V's floats, each an L, in V's order: the lane varyings of a varyings struct that is not a
// class template over its float type (the per-fragment and quad shaders' varyings).
template <class V, class L>
struct FloatLanes {
    L f[varying_count<V>];
};

// V's varyings with every float an L: V = T<float> gives T<L>; NoVaryings stays empty; any other
// struct of floats gives FloatLanes<V, L>.
template <class V, class L>
struct RebindVaryings {
    using type = FloatLanes<V, L>;
};
template <template <class> class T, class L>
struct RebindVaryings<T<float>, L> {
    using type = T<L>;
};
template <class L>
struct RebindVaryings<NoVaryings, L> {
    using type = NoVaryings;
};
template <class V, class L>
using LaneVaryings = typename RebindVaryings<V, L>::type;

template <class V, class L>
struct Lanes {
    LaneVaryings<V, L> v;
    Vec4<L> frag_coord;  // gl_FragCoord per lane: (x + ½, y + ½, z_w, 1/w_clip)
    bool front_facing;   // gl_FrontFacing (one triangle per call)
    unsigned live;       // bit i: lane i is a real fragment; the others are helper invocations
    bool is_helper(int lane) const { return !(live & (1u << lane)); }
};

template <class L>
struct LaneOut {
    Vec4<L> color0 = Vec4<L>(L(0.0f));
    Vec4<L> color1 = Vec4<L>(L(0.0f));
    Vec4<L> extra_color[max_extra_draw_buffers] = {Vec4<L>(L(0.0f)), Vec4<L>(L(0.0f)), Vec4<L>(L(0.0f))};
    L depth = L(0.0f);  // gl_FragDepth, initialised to gl_FragCoord.z
    Mask<L> discarded = mask_from_bits<L>(0);
    void discard(Mask<L> m) { discarded = discarded | m; }
};

// A fragment shader is lane-generic when both instantiations can be called.
template <class V>
concept RebindableVaryings = requires { typename LaneVaryings<V, float>; };
template <class FS, class V>
concept LaneShader = RebindableVaryings<V> && requires(const FS& fs, const Lanes<V, Quad>& in1, LaneOut<Quad>& out1,
                              const Lanes<V, Pack>& in8, LaneOut<Pack>& out8) {
    fs(in1, out1);
    fs(in8, out8);
};

// The fragment shader of depth-only passes (shadow maps). With it the pipeline does not
// interpolate varyings or run any shading at all — only coverage and the depth test/write —
// which is why GPUs render shadow maps so much faster than colour passes.
struct DepthOnly {
    static constexpr bool multisample = true;  // a depth pre-pass may fill a multisample depth buffer
    template <class V>
    void operator()(const V&, const FragmentIn&, FragmentOut&) const {}
    template <class V, class L>
    void operator()(const Lanes<V, L>&, LaneOut<L>&) const {}
};

// Whether shader FS may draw into multisample framebuffers (FS::multisample above). Only those
// shaders get the multisample stage (pipeline/multisample_stage.h) compiled, for each of their
// blend paths and both lane types.
template <class FS>
constexpr bool multisample_shader() {
    if constexpr (requires { FS::multisample; })
        return FS::multisample;
    else
        return false;
}
}  // namespace rk
