// The "raster-stages" scene: one figure per stage of the rasterizer — the fill rule, clipping,
// tiles and blocks, 2×2 quads, perspective-correct versus noperspective interpolation — each
// drawn by rasterkit itself: the small framebuffers being explained are rendered by the
// pipeline, the clipped pieces come from the clipper, the block classes from the coverage code,
// and the diagrams around them are triangles drawn by the pipeline too (scenes/diagram_canvas.h).
#pragma once

#include "scenes/scene.h"

#include <array>
#include <vector>

namespace rk {

std::unique_ptr<Scene> make_raster_stages_scene();

// The figures' data, also for the tests.
// fill-rule: a fan of seven triangles (three vertices each) around the pixel centre (6.5, 4.5)
// of a 12×9 framebuffer; every vertex is a pixel centre, so many centres lie exactly on edges.
inline constexpr int fill_w = 12, fill_h = 9;
std::vector<glm::vec2> fill_rule_triangles();
// How many of the fan's triangles drew each pixel (rendered by the pipeline, additive blending).
Image2D<float> fill_rule_counts();
// quads: one triangle in a 12×10 framebuffer (window coordinates), and what the pipeline's
// fragment stage ran at each pixel: 0 nothing, 1 a covered lane, 2 a helper lane.
inline constexpr int quad_w = 12, quad_h = 10;
std::array<glm::vec2, 3> quads_triangle();
Image2D<float> quad_lanes();

}  // namespace rk
