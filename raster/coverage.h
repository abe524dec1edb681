// Coverage — which pixel centres (x + ½, y + ½) a set-up triangle covers (OpenGL 4.5 §14.6.1).
//
// The framebuffer is divided into 64×64 tiles (pipeline/ bins triangles into them). Within a
// tile, coverage is found hierarchically, as llvmpipe does (lp_rast_tri_tmp.h): 16×16 blocks,
// then 4×4 blocks, each classified against the three edge functions by their extreme corners:
//   - the corner with the largest E is < 0 for some edge → the block is outside (rejected);
//   - the corner with the smallest E is ≥ 0 for all edges → the block is fully covered;
//   - otherwise descend (a 4×4 block is then tested pixel by pixel).
// The result is handed out per 4×4 block as a 16-bit mask (bit 4·row + column, row 0 lowest),
// the unit the fragment stage shades as four 2×2 quads.
#pragma once

#include "raster/block_coverage_lanes.h"
#include "raster/setup.h"

#include <algorithm>
#include <cstdint>

namespace rk {

inline constexpr int tile_size = 64;
inline constexpr int block_size = 4;
inline constexpr std::uint16_t full_block_mask = 0xffff;

// The mask of pixels of the 4×4 block at (bx, by) that lie inside `rect`: the columns [cx0, cx1)
// of one row, replicated to the four rows (× 0x1111), cut to the rows [cy0, cy1).
[[gnu::always_inline]] inline std::uint16_t rect_mask(int bx, int by, const PixelRect& rect) {
    const int cx0 = std::max(rect.x0 - bx, 0), cx1 = std::min(rect.x1 - bx, block_size);
    const int cy0 = std::max(rect.y0 - by, 0), cy1 = std::min(rect.y1 - by, block_size);
    if (cx0 >= cx1 || cy0 >= cy1) return 0;
    const unsigned row = ((1u << cx1) - 1) & ~((1u << cx0) - 1);
    const unsigned rows = ((1u << (4 * cy1)) - 1) & ~((1u << (4 * cy0)) - 1);
    return static_cast<std::uint16_t>(row * 0x1111u & rows);
}

enum class BlockClass { outside, partial, inside };

// Classifies the size×size block of pixels starting at (x, y) against the three edges.
[[gnu::always_inline]] inline BlockClass classify_block(const TriangleSetup& t, int x, int y, int size) {
    bool inside = true;
    for (const EdgeFunction& e : t.edge) {
        const int hi_x = e.dx > 0 ? x + size - 1 : x, hi_y = e.dy > 0 ? y + size - 1 : y;
        const int lo_x = e.dx > 0 ? x : x + size - 1, lo_y = e.dy > 0 ? y : y + size - 1;
        if (e.at(hi_x, hi_y) < 0) return BlockClass::outside;
        if (e.at(lo_x, lo_y) < 0) inside = false;
    }
    return inside ? BlockClass::inside : BlockClass::partial;
}

// Pixel-exact coverage of the 4×4 block at (x, y).
[[gnu::always_inline]] inline std::uint16_t block_coverage(const TriangleSetup& t, int x, int y) {
    std::uint16_t mask = 0;
    const std::int64_t e0 = t.edge[0].at(x, y), e1 = t.edge[1].at(x, y), e2 = t.edge[2].at(x, y);
    for (int j = 0; j < block_size; ++j)
        for (int i = 0; i < block_size; ++i) {
            const bool in = (e0 + t.edge[0].dx * i + t.edge[0].dy * j >= 0) &
                            (e1 + t.edge[1].dx * i + t.edge[1].dy * j >= 0) &
                            (e2 + t.edge[2].dx * i + t.edge[2].dy * j >= 0);
            mask |= static_cast<std::uint16_t>(in) << (4 * j + i);
        }
    return mask;
}

// Calls emit(bx, by, mask) for every 4×4 block of `area` (block-aligned: its corners are
// multiples of 4 in framebuffer pixels, as tiles are) with at least one covered pixel; only
// pixels inside t.bounds are reported.
//
// The masks are block_coverage's; for triangles within the 32-bit range (BlockEdgeLanes) they come
// from the 16-lane evaluation, which is as cheap as classifying the 4×4 block, so the 4×4
// classification is skipped there, and a triangle whose bounds lie within one 16×16 square of
// blocks (the small-triangle path) skips the 16×16 classification too. Fully covered 16×16
// blocks need no per-pixel test at all; those that also lie wholly inside `area` and t.bounds go
// to emit_square(x16, y16) in one call (which must do what emit(bx, by, full_block_mask) does for
// its sixteen blocks), so that a fill path can run through whole squares without a call per
// block. The blocks of one triangle cover disjoint pixels, so the order of the calls is free.
template <class Emit, class EmitSquare>
void rasterize_area(const TriangleSetup& t, const PixelRect& area, Emit&& emit, EmitSquare&& emit_square) {
    const PixelRect r = overlap(area, t.bounds);
    if (r.empty()) return;
    const auto align_down = [](int v, int a) { return v & ~(a - 1); };
    const BlockEdgeLanes lanes(t);

    // Inlined into its three callers: it runs once per block, and as a call it cost a frame
    // and the reload of everything it captures.
    auto do_4x4 = [&](int bx, int by, bool covered) __attribute__((always_inline)) {
        std::uint16_t m = rect_mask(bx, by, r);
        if (!m) return;
        if (!covered) {
            m &= lanes.exact32 ? lanes.coverage(t, bx, by) : block_coverage(t, bx, by);
            if (!m) return;
        }
        emit(bx, by, m);
    };
    const int bx0 = align_down(r.x0, 4), by0 = align_down(r.y0, 4);
    if (lanes.exact32 && r.x1 - bx0 <= 16 && r.y1 - by0 <= 16) {  // small triangle
        for (int by = by0; by < r.y1; by += 4)
            for (int bx = bx0; bx < r.x1; bx += 4) do_4x4(bx, by, false);
        return;
    }
    auto do_16x16 = [&](int x16, int y16) {
        const int x1 = std::min(x16 + 16, r.x1), y1 = std::min(y16 + 16, r.y1);
        const int bxs = std::max(bx0, x16), bys = std::max(by0, y16);
        const BlockClass c16 = classify_block(t, x16, y16, 16);
        if (c16 == BlockClass::outside) return;
        if (c16 == BlockClass::inside && x16 >= r.x0 && y16 >= r.y0 && x16 + 16 <= r.x1 && y16 + 16 <= r.y1) {
            emit_square(x16, y16);
            return;
        }
        for (int by = bys; by < y1; by += 4)
            for (int bx = bxs; bx < x1; bx += 4) {
                if (c16 == BlockClass::inside || lanes.exact32) {
                    do_4x4(bx, by, c16 == BlockClass::inside);
                    continue;
                }
                const BlockClass c4 = classify_block(t, bx, by, 4);
                if (c4 != BlockClass::outside) do_4x4(bx, by, c4 == BlockClass::inside);
            }
    };
    for (int y16 = align_down(r.y0, 16); y16 < r.y1; y16 += 16)
        for (int x16 = align_down(r.x0, 16); x16 < r.x1; x16 += 16) do_16x16(x16, y16);
}

// The same with every fully covered block handed to emit one by one.
template <class Emit>
void rasterize_area(const TriangleSetup& t, const PixelRect& area, Emit&& emit) {
    rasterize_area(t, area, emit, [&](int x16, int y16) {
        for (int by = y16; by < y16 + 16; by += block_size)
            for (int bx = x16; bx < x16 + 16; bx += block_size) emit(bx, by, full_block_mask);
    });
}

}  // namespace rk
