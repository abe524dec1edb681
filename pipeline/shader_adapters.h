// The per-fragment and quad shader forms (pipeline/shader.h) as lane shaders: thin adapters, so
// that every draw goes through the one fragment-stage body (pipeline/fragment_stage.h,
// shade_lanes) whatever form its shader is written in.
//   FragmentShaderLanes  calls a per-fragment shader once per live lane, with that lane's
//                        varyings and gl_FragCoord, and puts its outputs back into the lanes;
//   QuadShaderLanes      calls a quad shader once per 2×2 quad that has a live lane (helpers
//                        included, as FragmentQuad defines them).
// The shader sees exactly the values the lanes hold, so it computes what it computed before the
// lane path existed, bit for bit. It runs one fragment at a time, though: shaders written in the
// lane form (docs/shaders.md) are the fast ones.
#pragma once

#include "pipeline/blend_path.h"
#include "pipeline/shader.h"
#include "raster/lane_derivatives.h"
#include "raster/lane_vector.h"
#include "raster/lookup_trace.h"

#include <bit>
#include <cstring>
#include <type_traits>

namespace rk {

// The varyings of lane i, as the plain struct V.
template <class V, class L>
V varyings_of_lane(const LaneVaryings<V, L>& v, int i) {
    V out{};
    if constexpr (0 < varying_count<V>) {
        L f[varying_count<V>];
        static_assert(sizeof f == sizeof v, "lane varyings are V's floats as L");
        std::memcpy(static_cast<void*>(f), &v, sizeof f);
        float g[varying_count<V>];
        for (int k = 0; k < varying_count<V>; ++k) g[k] = lane(f[k], i);
        std::memcpy(static_cast<void*>(&out), g, sizeof out);
    }
    return out;
}

// The lane outputs from one FragmentOut per lane.
template <class L>
void set_lane_outputs(LaneOut<L>& out, const FragmentOut (&o)[lane_width<L>]) {
    out.color0 = make_vec4_lanes<L>([&](int i) { return o[i].color0; });
    out.color1 = make_vec4_lanes<L>([&](int i) { return o[i].color1; });
    for (int k = 0; k < max_extra_draw_buffers; ++k)
        out.extra_color[k] = make_vec4_lanes<L>([&](int i) { return o[i].extra_color[k]; });
    out.depth = make_lanes<L>([&](int i) { return o[i].depth; });
    unsigned discarded = 0;
    for (int i = 0; i < lane_width<L>; ++i)
        if (o[i].discarded) discarded |= 1u << i;
    out.discarded = mask_from_bits<L>(discarded);
}

// The traits of the wrapped shader, passed on.
template <class FS>
struct AdaptedTraits {
    static constexpr bool may_discard = rk::may_discard<FS>();
    static constexpr bool writes_depth = rk::writes_depth<FS>();
    static constexpr BlendPaths blend_paths = specialised_blend_paths<FS>();
};

template <class V, class FS>
struct FragmentShaderLanes : AdaptedTraits<FS> {
    const FS* fs;
    template <class L>
    void operator()(const Lanes<V, L>& in, LaneOut<L>& out) const {
        FragmentOut o[lane_width<L>];
        for (unsigned b = in.live; b; b &= b - 1) {
            const int i = std::countr_zero(b);
            o[i].depth = lane(out.depth, i);
            const V v = varyings_of_lane<V, L>(in.v, i);
            const FragmentIn frag{lane(in.frag_coord, i), in.front_facing};
            // The reference lanes of a traced draw: a traced lane runs the shader's recording body,
            // if it has one (raster/lookup_trace.h). The eight-lane path has no such check.
            if constexpr (std::is_same_v<L, Quad> && requires { fs->traced(v, frag, o[i]); }) {
                if (LookupTrace* t = active_lookup_trace(); t && (t->lanes >> i & 1u)) {
                    t->current = i;
                    fs->traced(v, frag, o[i]);
                    t->current = -1;
                    continue;
                }
            }
            (*fs)(v, frag, o[i]);
        }
        set_lane_outputs(out, o);
    }
};

template <class V, class FS>
struct QuadShaderLanes : AdaptedTraits<FS> {
    const FS* fs;
    template <class L>
    void operator()(const Lanes<V, L>& in, LaneOut<L>& out) const {
        FragmentOut o[lane_width<L>];
        for (int q = 0; q < quad_count<L>; ++q) {
            const int origin = quad_lane<L>(q);
            const int lanes[4] = {origin, origin + quad_right<L>, origin + quad_up<L>, origin + quad_up<L> + quad_right<L>};
            FragmentQuad<V> quad;
            quad.front_facing = in.front_facing;
            quad.live = 0;
            for (int k = 0; k < 4; ++k)
                if (!in.is_helper(lanes[k])) quad.live |= 1u << k;
            if (!quad.live) continue;
            FragmentQuadOut qout;
            for (int k = 0; k < 4; ++k) {
                quad.in[k] = varyings_of_lane<V, L>(in.v, lanes[k]);
                quad.frag_coord[k] = lane(in.frag_coord, lanes[k]);
                qout.lane[k].depth = lane(out.depth, lanes[k]);
            }
            (*fs)(quad, qout);
            for (int k = 0; k < 4; ++k) o[lanes[k]] = qout.lane[k];
        }
        set_lane_outputs(out, o);
    }
};

// A draw's shader in the lane form: a lane shader (or DepthOnly) itself, else its adapter.
template <class V, class FS>
decltype(auto) lane_form(const FS& fs) {
    if constexpr (LaneShader<FS, V> || std::is_same_v<FS, DepthOnly>)
        return (fs);
    else if constexpr (QuadShader<FS, V>)
        return QuadShaderLanes<V, FS>{{}, &fs};
    else
        return FragmentShaderLanes<V, FS>{{}, &fs};
}

}  // namespace rk
