// sample_bilinear (raster/texture.h: LINEAR on one level, GL 4.5 §8.14.2) for the lanes of a lane
// shader, on an RGBA32F image that is no mipmapped texture (a render target read back, such as a
// planar reflection map). The sampler is a FixedSampler with LINEAR filters; with REPEAT or
// CLAMP_TO_EDGE wraps Pack lanes take raster/lane_texture.h's vectorised footprint and gathers
// (sample_bilinear's operations in its order), every other case reads each lane through
// sample_bilinear. Both give sample_bilinear's bits.
#pragma once

#include "raster/lane_texture.h"

#include <glm/glm.hpp>

namespace rk {

template <Wrap WrapS, Wrap WrapT>
using BilinearSampler = FixedSampler<Filter::linear, Filter::linear, WrapS, WrapT>;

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
        return make_vec4_lanes<L>(
            [&](int i) { return sample_bilinear(level, rs, glm::vec2(lane(st.x, i), lane(st.y, i))); });
    }
}

}  // namespace rk
