// Counters of what a pass did, stage by stage (rasterkit render --stats prints them).
#pragma once

#include <cstdint>

namespace rk {

struct PassStats {
    // Every submitted triangle is counted once in exactly one of dropped, culled and rasterized:
    //   submitted = dropped + culled + rasterized.
    std::uint64_t triangles_submitted = 0;  // primitives assembled from the index list
    // Nothing of it is left to draw, and not because of culling: outside the view volume (whole,
    // or nothing left after clipping), a non-finite vertex, zero area once snapped to the
    // subpixel grid, or no pixel centre (sample) of the draw region inside it.
    std::uint64_t triangles_dropped = 0;
    std::uint64_t triangles_culled = 0;     // removed by face culling (a clipped one: all its pieces)
    std::uint64_t triangles_rasterized = 0; // at least one piece of it set up and binned
    std::uint64_t triangles_clipped = 0;    // of the submitted, those that needed the clipper (any outcome)
    std::uint64_t triangles_set_up = 0;     // pieces set up and binned: the draw's records (≥ rasterized)
    std::uint64_t fragments_shaded = 0;     // fragment shader invocations
    std::uint64_t fragments_depth_rejected = 0;
    std::uint64_t fragments_written = 0;    // reached the colour attachments (blended or not)
    // Units: fragments_shaded counts fragment shader invocations, one per covered pixel (one per
    // 2×2-quad lane with coverage) whatever the sample count; fragments_depth_rejected and
    // fragments_written count samples (`samples` of them per pixel; 1: samples are pixels).
    std::uint32_t samples = 0;  // samples per pixel of the pass's framebuffer (0: nothing drawn)
    // Draws in a blend state with a specialised path that their fragment shader is not compiled
    // for (FS::blend_paths, pipeline/shader.h): they took the general path, same frame, slower.
    std::uint64_t draws_general_blend = 0;
    double geometry_ms = 0.0;  // vertex shading, clipping, setup, binning
    double raster_ms = 0.0;    // coverage, fragment shading, depth, blend (wall time)

    PassStats& operator+=(const PassStats& o) {
        triangles_submitted += o.triangles_submitted;
        triangles_dropped += o.triangles_dropped;
        triangles_set_up += o.triangles_set_up;
        triangles_clipped += o.triangles_clipped;
        triangles_culled += o.triangles_culled;
        triangles_rasterized += o.triangles_rasterized;
        fragments_shaded += o.fragments_shaded;
        fragments_depth_rejected += o.fragments_depth_rejected;
        fragments_written += o.fragments_written;
        draws_general_blend += o.draws_general_blend;
        samples = samples > o.samples ? samples : o.samples;
        geometry_ms += o.geometry_ms;
        raster_ms += o.raster_ms;
        return *this;
    }
};

}  // namespace rk
