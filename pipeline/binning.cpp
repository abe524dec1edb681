#include "pipeline/binning.h"

#include "raster/coverage.h"

#include <cstdlib>

namespace rk {

void bin_triangle(const TriangleSetup& t, std::uint32_t local, const TileGrid& grid, BatchBins& bins, bool multisample) {
    const int tx0 = t.bounds.x0 / tile_size, tx1 = (t.bounds.x1 - 1) / tile_size;
    const int ty0 = t.bounds.y0 / tile_size, ty1 = (t.bounds.y1 - 1) / tile_size;
    const auto add = [&](int tx, int ty) {
        const auto tile = static_cast<std::uint32_t>(ty * grid.tiles_x + tx);
        ++bins.tile_count[tile];
        bins.entries.push_back({tile, local});
    };
    if (tx0 == tx1 && ty0 == ty1) {  // the common small triangle: its bounds are in one tile
        add(tx0, ty0);
        return;
    }
    // The reject corner of each edge, once per triangle: E is largest over a square at the
    // corner towards the edge's inward normal.
    std::int64_t corner_c[3];
    for (int i = 0; i < 3; ++i) {
        const EdgeFunction& e = t.edge[i];
        corner_c[i] = e.c + (e.dx > 0 ? e.dx * (tile_size - 1) : 0) + (e.dy > 0 ? e.dy * (tile_size - 1) : 0);
        // Samples lie less than half a pixel from their centre: E grows by < (|dx| + |dy|)/2 there.
        if (multisample) corner_c[i] += (std::abs(e.dx) + std::abs(e.dy)) / 2;
    }
    for (int ty = ty0; ty <= ty1; ++ty)
        for (int tx = tx0; tx <= tx1; ++tx) {
            const int x = tx * tile_size, y = ty * tile_size;
            bool outside = false;
            for (int i = 0; i < 3; ++i) outside |= corner_c[i] + t.edge[i].dx * x + t.edge[i].dy * y < 0;
            if (!outside) add(tx, ty);
        }
}

void merge_bins(std::span<BatchBins> batches, const TileGrid& grid, BinnedDraw& draw) {
    const std::size_t tiles = grid.count();
    draw.tile_begin.resize(tiles + 1);
    std::uint32_t place = 0;
    for (std::size_t t = 0; t < tiles; ++t) {
        draw.tile_begin[t] = place;
        for (BatchBins& b : batches) {
            const std::uint32_t n = b.tile_count[t];
            b.tile_count[t] = place;
            place += n;
        }
    }
    draw.tile_begin[tiles] = place;
    draw.tile_triangles.resize_uninitialized(place);
}

void fill_bins(BatchBins& bins, BinnedDraw& draw) {
    std::uint32_t* out = draw.tile_triangles.data();
    for (const BatchBins::Entry& e : bins.entries) out[bins.tile_count[e.tile]++] = bins.record_of(e.local);
}

}  // namespace rk
