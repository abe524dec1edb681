// A draw call after the geometry stage: its set-up triangles, their varying planes, and the
// triangles binned per 64×64 tile. The fragment stage of the draw is reached through one
// function pointer per (tile, draw) — never per fragment.
#pragma once

#include "pipeline/render_state.h"
#include "pipeline/stats.h"
#include "raster/framebuffer.h"
#include "raster/setup.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace rk {

struct BinnedDraw {
    // Rasterizes and shades `count` triangles (indices into `triangles`, in submission order)
    // inside the pixel rectangle `tile`.
    using TileFunction = void (*)(const BinnedDraw& draw, const Framebuffer& fb, const PixelRect& tile,
                                  const std::uint32_t* triangle_ids, std::size_t count, PassStats& stats);

    TileFunction rasterize_tile = nullptr;
    std::shared_ptr<const void> fragment_shader;  // the draw's own copy of its shader
    RenderState state;
    int varying_count = 0;

    std::vector<TriangleSetup> triangles;
    std::vector<Plane> planes;  // varying_count planes per triangle

    // Bins in compressed rows: tile t holds tile_triangles[tile_begin[t] .. tile_begin[t+1]).
    std::vector<std::uint32_t> tile_begin;
    std::vector<std::uint32_t> tile_triangles;
};

}  // namespace rk
