// Bands of a tile for fill-bound work: when a tile holds only a few, large triangles (full-screen
// layers, as in blending passes), each draw touches every pixel of the tile, and the tile is
// overdrawn once per draw. Run that way the destination goes through the cache once per draw: a
// 64×64 RGBA32F tile is 64 KiB, more than an L1 data cache (32–48 KiB), and worse, its rows lie
// width·16 bytes apart — at 1920 pixels 30 KiB, a multiple of 2 KiB — so with 4 KiB of sets per
// way the 64 rows of a tile fall on only two groups of sets, 32 rows on each: far more lines per
// set than the cache has ways, so every draw reads the whole tile from L2 again.
//
// So such a tile runs in bands of 16 rows: all draws over the first band, then all over the next.
// A band of RGBA32F is 16 KiB and puts at most 8 of its lines on one set (16 rows over the two
// groups), within the associativity of the L1 caches of current x86 cores (8–12 ways), so it stays
// in L1 through all the draws. Every pixel still receives the draws, and each draw's triangles, in
// submission order, which is all that GL's per-pixel ordering (§17, blending and depth in
// primitive order) asks for, so the frame is the same bits.
//
// Banding costs one more visit per band of every triangle in the tile (an overlap test, and the
// 16×16 classification of the blocks it covers in that band); that is negligible for a few large
// triangles and not for many small ones, so only tiles with few triangles are banded.
#pragma once

#include "raster/coverage.h"

#include <cstddef>

namespace rk {

inline constexpr int fill_band = 16;                     // rows per band; a multiple of 16 (squares)
inline constexpr std::size_t fill_bound_triangles = 64;  // at most this many triangles (all draws) in a tile

// The rows per band for a tile holding `triangles` triangles over all draws of the pass.
inline int fill_band_rows(std::size_t triangles) { return triangles <= fill_bound_triangles ? fill_band : tile_size; }

}  // namespace rk
