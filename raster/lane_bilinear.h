// sample_bilinear (raster/texture.h: LINEAR on one level, GL 4.5 §8.14.2) for the lanes of a lane
// shader, on an RGBA32F image that is no mipmapped texture (a render target read back, such as a
// planar reflection map). The sampler is a FixedSampler with LINEAR filters; with REPEAT or
// CLAMP_TO_EDGE wraps Pack lanes take raster/lane_texture.h's vectorised footprint and gathers
// (sample_bilinear's operations in its order), every other case reads each lane through
// sample_bilinear. Both give sample_bilinear's bits.
#pragma once

#include "raster/lane_texture.h"
#include "raster/lookup_trace.h"

#include <type_traits>

#include <glm/glm.hpp>

namespace rk {

template <Wrap WrapS, Wrap WrapT>
using BilinearSampler = FixedSampler<Filter::linear, Filter::linear, WrapS, WrapT>;

// Reports the traced lane's LINEAR fetch (raster/lookup_trace.h): its four texels and weights.
template <class L>
void trace_fetch(LookupTrace& trace, const Image2D<glm::vec4>& level, const Sampler& s, const PackVec2<L>& st,
                 const Vec4<L>& r) {
    for (int i = 0; i < lane_width<L>; ++i) {
        if (!(trace.lanes >> i & 1u)) continue;
        LookupEvent e;
        e.lane = i;
        e.kind = "fetch";
        e.filter = "LINEAR";
        e.image = &level;
        e.width = level.width;
        e.height = level.height;
        e.st = glm::vec2(lane(st.x, i), lane(st.y, i));
        const BilinearFootprint f = bilinear_footprint({level.width, level.height}, s.wrap_s, s.wrap_t, e.st);
        const glm::vec4 border = border_texel<glm::vec4>(s.border_color);
        for (int k = 0; k < 4; ++k) {
            TexelRead t;
            t.texel = f.texel[k];
            t.weight = f.weight[k];
            t.border = t.texel.x < 0 || t.texel.y < 0 || t.texel.x >= level.width || t.texel.y >= level.height;
            t.value = fetch_texel(level, f.texel[k], border);
            e.texels.push_back(t);
        }
        e.result = lane(r, i);
        trace.events.push_back(std::move(e));
    }
}

template <Wrap WrapS, Wrap WrapT, class L>
Vec4<L> sample_bilinear(const Image2D<glm::vec4>& level, const BilinearSampler<WrapS, WrapT>& s,
                        const PackVec2<L>& st) {
#if RK_PACK_AVX2
    constexpr bool vectorised = (WrapS == Wrap::repeat || WrapS == Wrap::clamp_to_edge) &&
                                (WrapT == Wrap::repeat || WrapT == Wrap::clamp_to_edge);
    if constexpr (std::is_same_v<L, Pack> && vectorised) {
        return detail::bilinear_lanes<WrapS, WrapT>(level, st.x, st.y);
    } else
#endif
    {
        const Sampler rs = s.runtime();
        const Vec4<L> r = make_vec4_lanes<L>(
            [&](int i) { return sample_bilinear(level, rs, glm::vec2(lane(st.x, i), lane(st.y, i))); });
        if constexpr (std::is_same_v<L, Quad>)
            if (LookupTrace* trace = active_lookup_trace()) trace_fetch(*trace, level, rs, st, r);
        return r;
    }
}

}  // namespace rk
