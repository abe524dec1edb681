// Binning: sorting a draw's set-up triangles into the 64×64 tiles they may cover, so the
// fragment stage can run tile by tile (each tile on one worker, in submission order).
#pragma once

#include "pipeline/binned_draw.h"

namespace rk {

// Fills draw.tile_begin / tile_triangles from the triangles' bounds (tiles_x × tiles_y tiles,
// row-major, row 0 at the bottom). Each tile keeps the triangles in submission order.
void bin_triangles(BinnedDraw& draw, int tiles_x, int tiles_y);

}  // namespace rk
