// Counters of what a pass did, stage by stage (rasterkit render --stats prints them).
#pragma once

#include <cstdint>

namespace rk {

struct PassStats {
    std::uint64_t triangles_submitted = 0;  // primitives assembled from the index list
    std::uint64_t triangles_clipped = 0;    // needed the clipper (crossed a clip plane)
    std::uint64_t triangles_culled = 0;     // dropped by face culling
    std::uint64_t triangles_rasterized = 0; // set up and binned (after clipping and culling)
    std::uint64_t fragments_shaded = 0;     // fragment shader invocations
    std::uint64_t fragments_depth_rejected = 0;
    std::uint64_t fragments_written = 0;    // reached the colour attachments (blended or not)
    // Draws in a blend state with a specialised path that their fragment shader is not compiled
    // for (FS::blend_paths, pipeline/shader.h): they took the general path, same frame, slower.
    std::uint64_t draws_general_blend = 0;
    double geometry_ms = 0.0;  // vertex shading, clipping, setup, binning
    double raster_ms = 0.0;    // coverage, fragment shading, depth, blend (wall time)

    PassStats& operator+=(const PassStats& o) {
        triangles_submitted += o.triangles_submitted;
        triangles_clipped += o.triangles_clipped;
        triangles_culled += o.triangles_culled;
        triangles_rasterized += o.triangles_rasterized;
        fragments_shaded += o.fragments_shaded;
        fragments_depth_rejected += o.fragments_depth_rejected;
        fragments_written += o.fragments_written;
        draws_general_blend += o.draws_general_blend;
        geometry_ms += o.geometry_ms;
        raster_ms += o.raster_ms;
        return *this;
    }
};

}  // namespace rk
