// Binning: sorting a draw's set-up triangles into the 64×64 tiles they may cover, so the
// fragment stage can run tile by tile (each tile on one worker, in submission order).
//
// The geometry stage runs a draw's primitives in fixed-size batches on all workers; each batch
// bins its own triangles as it sets them up (BatchBins: one entry per (tile, triangle), and a
// count per tile). merge_bins then lays the bins out tile by tile, batch after batch — so every
// tile lists its triangles in submission order, whichever worker ran which batch — and
// fill_bins writes each batch's entries into their places (the batches in parallel again).
#pragma once

#include "pipeline/binned_draw.h"

#include <cstdint>
#include <span>
#include <vector>

namespace rk {

struct TileGrid {
    int tiles_x = 0, tiles_y = 0;  // row-major, row 0 at the bottom
    std::size_t count() const { return static_cast<std::size_t>(tiles_x) * static_cast<std::size_t>(tiles_y); }
};

// One batch's bins. Its triangles are numbered locally in emission order; the first `slots` of
// them are the draw's records first_slot + k, the rest (clipping can make more triangles than a
// batch has slots) are records spill_first + (k − slots).
// Batches run side by side on different workers and write their bins' vectors once per triangle,
// so each batch's struct has cache lines of its own (no false sharing between neighbours).
struct alignas(64) BatchBins {
    struct Entry {
        std::uint32_t tile, local;
    };
    std::vector<std::uint32_t> tile_count;  // per tile; merge_bins turns it into the batch's first place
    std::vector<Entry> entries;            // in emission order
    std::uint32_t first_slot = 0, slots = 0, spill_first = 0;

    void reset(std::size_t tiles) {
        tile_count.assign(tiles, 0);
        entries.clear();
    }
    std::uint32_t record_of(std::uint32_t local) const {
        return local < slots ? first_slot + local : spill_first + (local - slots);
    }
};

// Bins triangle `local` of a batch into every tile its bounds touch, except tiles whose 64×64
// square lies wholly outside one of its edges (the tile-level trivial reject: for an edge with
// inward normal (dx, dy) the square's corner of largest E is at +63 in x when dx > 0 and in y
// when dy > 0; E < 0 there means no pixel centre of the tile is inside that edge).
// With `multisample` the reject is widened by half a pixel, as samples lie off the centres.
void bin_triangle(const TriangleSetup& t, std::uint32_t local, const TileGrid& grid, BatchBins& bins,
                  bool multisample = false);

// Sets draw.tile_begin (tile t holds draw.tile_triangles[tile_begin[t] .. tile_begin[t+1])) from
// the batches' counts, tile by tile and, inside a tile, batch by batch; then each batch's
// tile_count holds the place of its first entry in each tile. Sizes draw.tile_triangles.
void merge_bins(std::span<BatchBins> batches, const TileGrid& grid, BinnedDraw& draw);

// Writes one batch's entries (after merge_bins) as record numbers into draw.tile_triangles.
void fill_bins(BatchBins& bins, BinnedDraw& draw);

}  // namespace rk
