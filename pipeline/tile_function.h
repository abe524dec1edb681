// The fragment stage a draw runs, picked once per draw (pipeline/render_pass.h): one instantiation
// of the lane path per blend path, lane type and sample count — single-sample
// (pipeline/fragment_stage.h, rasterize_tile) or multisample (pipeline/multisample_stage.h,
// rasterize_tile_samples), the wide lanes or their reference (reference_lanes()).
#pragma once

#include "pipeline/fragment_stage.h"
#include "pipeline/multisample_stage.h"

namespace rk {

// The tile function for a draw with blend path P: the wide lane path, or its reference
// instantiation when reference_lanes() is set; into a multisample framebuffer when `multisample`
// (only for shaders that declare it, multisample_shader<FS>()).
template <class V, class FS, BlendPath P>
BinnedDraw::TileFunction tile_function_for(bool multisample) {
    const bool reference = reference_lanes();
    if constexpr (multisample_shader<FS>())
        if (multisample) return reference ? &rasterize_tile_samples<V, FS, P, Quad> : &rasterize_tile_samples<V, FS, P, Pack>;
    return reference ? &rasterize_tile<V, FS, P, Quad> : &rasterize_tile<V, FS, P, Pack>;
}

// The tile function for a draw in a state of blend path `path`: its specialised stage where FS
// declares the path (specialised_blend_paths<FS>()), else the general one.
template <class V, class FS>
BinnedDraw::TileFunction tile_function(BlendPath path, bool multisample = false) {
    constexpr BlendPaths paths = specialised_blend_paths<FS>();
    switch (path) {
        case BlendPath::replace:
            if constexpr (paths.contains(BlendPath::replace))
                return tile_function_for<V, FS, BlendPath::replace>(multisample);
            break;
        case BlendPath::additive:
            if constexpr (paths.contains(BlendPath::additive))
                return tile_function_for<V, FS, BlendPath::additive>(multisample);
            break;
        case BlendPath::premultiplied_over:
            if constexpr (paths.contains(BlendPath::premultiplied_over))
                return tile_function_for<V, FS, BlendPath::premultiplied_over>(multisample);
            break;
        case BlendPath::alpha_over:
            if constexpr (paths.contains(BlendPath::alpha_over))
                return tile_function_for<V, FS, BlendPath::alpha_over>(multisample);
            break;
        case BlendPath::general: break;
    }
    return tile_function_for<V, FS, BlendPath::general>(multisample);
}

}  // namespace rk
