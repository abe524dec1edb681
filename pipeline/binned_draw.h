// A draw call after the geometry stage: its set-up triangles, their varying planes, and the
// triangles binned per 64×64 tile. The fragment stage of the draw is reached through one
// function pointer per (tile, draw) — never per fragment.
#pragma once

#include "pipeline/record_array.h"
#include "pipeline/render_state.h"
#include "pipeline/stats.h"
#include "raster/framebuffer.h"
#include "raster/setup.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace rk {

struct DrawTrace;

struct BinnedDraw {
    // Rasterizes and shades `count` triangles (indices into `triangles`, in submission order)
    // inside the pixel rectangle `tile`.
    using TileFunction = void (*)(const BinnedDraw& draw, const Framebuffer& fb, const PixelRect& tile,
                                  const std::uint32_t* triangle_ids, std::size_t count, PassStats& stats);

    TileFunction rasterize_tile = nullptr;
    std::shared_ptr<const void> fragment_shader;  // the draw's own copy of its shader
    RenderState state;
    int varying_count = 0;

    // The set-up triangles and varying_count planes per triangle, record i's at planes[i·varying_count].
    // Written by the geometry stage's batches in parallel, each into records it owns; records
    // of triangles that produced nothing are left unset, and no bin names them.
    RecordArray<TriangleSetup> triangles;
    RecordArray<Plane> planes;
    std::size_t triangle_count = 0;  // triangles set up and binned

    // Bins in compressed rows: tile t holds tile_triangles[tile_begin[t] .. tile_begin[t+1]).
    std::vector<std::uint32_t> tile_begin;
    RecordArray<std::uint32_t> tile_triangles;

    // Set for a draw recorded while a pixel trace is active (pipeline/pixel_trace.h): its tile
    // function is the traced instantiation, which records into it. Null for every other draw.
    std::shared_ptr<DrawTrace> trace;
};

}  // namespace rk
