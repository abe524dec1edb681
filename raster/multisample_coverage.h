// Multisample coverage — which samples of which pixels a set-up triangle covers (OpenGL 4.5
// §14.3.1 "Multisampling", §14.6.1 applied per sample: "a sample is covered when its location is
// inside the polygon", with the fill rule deciding locations exactly on an edge).
//
// The single-sample rasterizer (raster/coverage.h) tests pixel centres. For sample s of a pattern
// (raster/sample_pattern.h) at (ox, oy) 1/256-pixel units from the centre, the edge function of
// setup, E(P) = A·P_x + B·P_y + C (fill-rule bias in C), is
//   E_s(px, py) = E(px, py) + A·ox + B·oy = E(px, py) + (dx·ox + dy·oy) / 256
// (EdgeFunction's dx, dy are A, B times 256), an exact integer offset per edge and sample: every
// sample is then tested with the same E ≥ 0 and the same tie-break as a pixel centre.
//
// Traversal is raster/coverage.h's, with the block classification widened by the extreme sample
// offsets of each edge: a block is outside an edge when even its most-inside sample is outside
// (E + max_s offset < 0 at its largest corner), inside when even its least-inside sample is
// inside (E + min_s offset ≥ 0 at its smallest corner). The result is handed out per 4×4 block
// as the pixels with any covered sample and one sample mask per pixel (bit s: sample s covered).
// Triangle setup widens a multisample triangle's bounds to every pixel it overlaps, and binning
// its tile-level reject by half a pixel (raster/setup.cpp, pipeline/binning.cpp).
#pragma once

#include "raster/coverage.h"
#include "raster/sample_pattern.h"

#include <algorithm>
#include <cstdint>

namespace rk {

// The covered samples of one 4×4 block: bit p of `pixels` (p = 4·row + column) is set when
// samples[p] ≠ 0.
struct BlockSamples {
    std::uint16_t pixels = 0;
    std::uint8_t samples[16] = {};
};

// A triangle's edges as seen from each sample of a pattern.
struct SampleEdges {
    int count = 1;
    std::int64_t offset[3][max_samples] = {};  // E_s − E at the pixel centre, per edge and sample
    std::int64_t lo[3] = {}, hi[3] = {};       // min and max of offset[i][·]

    SampleEdges(const TriangleSetup& t, const SamplePattern& p) : count(p.count) {
        for (int i = 0; i < 3; ++i) {
            const std::int64_t a = t.edge[i].dx / subpixel_one, b = t.edge[i].dy / subpixel_one;
            lo[i] = hi[i] = a * p.at[0].fixed_x() + b * p.at[0].fixed_y();
            for (int s = 0; s < count; ++s) {
                offset[i][s] = a * p.at[std::size_t(s)].fixed_x() + b * p.at[std::size_t(s)].fixed_y();
                lo[i] = std::min(lo[i], offset[i][s]);
                hi[i] = std::max(hi[i], offset[i][s]);
            }
        }
    }
};

// classify_block (raster/coverage.h) for samples: outside / inside for every sample of the block.
inline BlockClass classify_block_samples(const TriangleSetup& t, const SampleEdges& se, int x, int y, int size) {
    bool inside = true;
    for (int i = 0; i < 3; ++i) {
        const EdgeFunction& e = t.edge[i];
        const int hi_x = e.dx > 0 ? x + size - 1 : x, hi_y = e.dy > 0 ? y + size - 1 : y;
        const int lo_x = e.dx > 0 ? x : x + size - 1, lo_y = e.dy > 0 ? y : y + size - 1;
        if (e.at(hi_x, hi_y) + se.hi[i] < 0) return BlockClass::outside;
        if (e.at(lo_x, lo_y) + se.lo[i] < 0) inside = false;
    }
    return inside ? BlockClass::inside : BlockClass::partial;
}

// Sample-exact coverage of the pixels `m` of the 4×4 block at (x, y).
inline void block_sample_coverage(const TriangleSetup& t, const SampleEdges& se, int x, int y, std::uint16_t m,
                                  BlockSamples& out) {
    out.pixels = 0;
    for (int p = 0; p < 16; ++p) {
        out.samples[p] = 0;
        if (!(m & (1u << p))) continue;
        const int px = x + (p & 3), py = y + (p >> 2);
        const std::int64_t e0 = t.edge[0].at(px, py), e1 = t.edge[1].at(px, py), e2 = t.edge[2].at(px, py);
        unsigned s_mask = 0;
        for (int s = 0; s < se.count; ++s) {
            const bool in = (e0 + se.offset[0][s] >= 0) & (e1 + se.offset[1][s] >= 0) & (e2 + se.offset[2][s] >= 0);
            s_mask |= unsigned(in) << s;
        }
        out.samples[p] = std::uint8_t(s_mask);
        if (s_mask) out.pixels |= std::uint16_t(1u << p);
    }
}

// Calls emit(bx, by, const BlockSamples&) for every 4×4 block of `area` (block-aligned, as for
// rasterize_area) with at least one covered sample; only pixels inside t.bounds are reported.
template <class Emit>
void rasterize_area_samples(const TriangleSetup& t, const SamplePattern& pattern, const PixelRect& area, Emit&& emit) {
    const PixelRect r = overlap(area, t.bounds);
    if (r.empty()) return;
    const SampleEdges se(t, pattern);
    const std::uint8_t all = std::uint8_t((1u << pattern.count) - 1u);
    const auto align_down = [](int v, int a) { return v & ~(a - 1); };
    BlockSamples b;
    auto do_4x4 = [&](int bx, int by, bool covered) {
        const std::uint16_t m = rect_mask(bx, by, r);
        if (!m) return;
        if (covered) {
            b.pixels = m;
            for (int p = 0; p < 16; ++p) b.samples[p] = (m & (1u << p)) ? all : 0;
        } else {
            block_sample_coverage(t, se, bx, by, m, b);
            if (!b.pixels) return;
        }
        emit(bx, by, static_cast<const BlockSamples&>(b));
    };
    for (int y16 = align_down(r.y0, 16); y16 < r.y1; y16 += 16)
        for (int x16 = align_down(r.x0, 16); x16 < r.x1; x16 += 16) {
            const BlockClass c16 = classify_block_samples(t, se, x16, y16, 16);
            if (c16 == BlockClass::outside) continue;
            const int x1 = std::min(x16 + 16, r.x1), y1 = std::min(y16 + 16, r.y1);
            for (int by = std::max(align_down(r.y0, 4), y16); by < y1; by += 4)
                for (int bx = std::max(align_down(r.x0, 4), x16); bx < x1; bx += 4) {
                    if (c16 == BlockClass::inside) {
                        do_4x4(bx, by, true);
                        continue;
                    }
                    const BlockClass c4 = classify_block_samples(t, se, bx, by, 4);
                    if (c4 != BlockClass::outside) do_4x4(bx, by, c4 == BlockClass::inside);
                }
        }
}

}  // namespace rk
