// Everything fixed-function a draw call is drawn with — GL's state, with GL's defaults.
#pragma once

#include "raster/blend.h"
#include "raster/depth.h"
#include "raster/setup.h"

namespace rk {

struct RenderState {
    // Viewport (a width or height ≤ 0 means the whole framebuffer), scissor, culling, front
    // face, depth clamp and polygon offset.
    RasterState raster;
    DepthState depth;
    BlendState blend;
    int clip_distance_count = 0;  // GL_CLIP_DISTANCE0 .. n-1 enabled
    bool provoking_first = false; // glProvokingVertex(GL_FIRST_VERTEX_CONVENTION); GL's default is last
    bool sample_alpha_to_coverage = false;  // GL_SAMPLE_ALPHA_TO_COVERAGE (multisample framebuffers only)
    bool sample_alpha_to_one = false;       // GL_SAMPLE_ALPHA_TO_ONE: alpha 1 after alpha to coverage
};

}  // namespace rk
