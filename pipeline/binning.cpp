#include "pipeline/binning.h"

#include "raster/coverage.h"

#include <vector>

namespace rk {

void bin_triangles(BinnedDraw& draw, int tiles_x, int tiles_y) {
    const std::size_t tiles = static_cast<std::size_t>(tiles_x) * tiles_y;
    draw.tile_begin.assign(tiles + 1, 0);
    const auto for_each_tile = [&](const TriangleSetup& t, auto&& f) {
        const int tx0 = t.bounds.x0 / tile_size, tx1 = (t.bounds.x1 - 1) / tile_size;
        const int ty0 = t.bounds.y0 / tile_size, ty1 = (t.bounds.y1 - 1) / tile_size;
        for (int ty = ty0; ty <= ty1; ++ty)
            for (int tx = tx0; tx <= tx1; ++tx) f(static_cast<std::size_t>(ty) * tiles_x + tx);
    };
    // Counting sort by tile: count, prefix-sum, fill (keeps submission order within a tile).
    for (const TriangleSetup& t : draw.triangles) for_each_tile(t, [&](std::size_t i) { ++draw.tile_begin[i + 1]; });
    for (std::size_t i = 0; i < tiles; ++i) draw.tile_begin[i + 1] += draw.tile_begin[i];
    draw.tile_triangles.resize(draw.tile_begin[tiles]);
    std::vector<std::uint32_t> cursor(draw.tile_begin.begin(), draw.tile_begin.end() - 1);
    for (std::uint32_t id = 0; id < draw.triangles.size(); ++id)
        for_each_tile(draw.triangles[id], [&](std::size_t i) { draw.tile_triangles[cursor[i]++] = id; });
}

}  // namespace rk
