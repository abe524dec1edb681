// The check of a scene or model frame in `rasterkit bench`: the frame the timed run produced (the
// wide lane paths on N threads) against the same request rendered by the readable reference
// (set_reference_lanes(true), pipeline/fragment_stage.h) on one thread. They must be equal bit for
// bit, colour and depth: the fast paths evaluate the same IEEE operations per fragment, and tiles
// own their pixels whatever thread draws them, so any difference is a bug, and a fast wrong frame
// fails the benchmark.
#pragma once

#include "scenes/scene.h"

#include <string>

namespace rk::bench {

// Empty when `frame`'s colour and depth equal `reference`'s bit for bit (+0 and −0 differ, a NaN
// equals only the same NaN); else one line naming the image, how many pixels differ and the
// first of them in row order (window coordinates: x right, y up from the bottom row), e.g.
//   "colour: 3 of 262144 pixels differ, the first at (17, 40): (0.5, 0.25, 0, 1), reference (0.5, 0.25, 0, 0.99999994)"
std::string compare_frames(const RenderedFrame& reference, const RenderedFrame& frame);

}  // namespace rk::bench
