// The fragment stage of a depth-only draw (a shadow map's light pass), a whole 4×4 block at once.
//
// A depth-only draw keeps of the fragment stage only the depth of each covered pixel and the
// depth test with its write (GL 4.5 §14.6 "Polygons" for the depth plane, §17.3.5 "Depth Buffer
// Test"). The lane path (pipeline/fragment_stage.h, shade_lanes) does exactly that for DepthOnly
// and stays the reference: with L = Quad one 2×2 quad at a time, with L = Pack two rows of the block
// per group. Here the same operations run on all 16 pixels of the block in one AVX-512 register:
//
//   dx = ((bx + i) + ½) − ref_x,  dy = ((by + j) + ½) − ref_y         (pixel p = 4j + i)
//   d  = (a0 + ∂z/∂x·dx) + ∂z/∂y·dy                                    (Plane::at, this order)
//   z  = clamp(clamp(d, z_min, z_max) + offset, min(n, f), max(n, f)) (TriangleSetup::depth_at, §13.6)
//
// with the same IEEE operations and the same comparisons (ordered, so a NaN keeps the value it
// keeps in the reference), so the depth buffer gets the same bits. The block centre x + ½ is
// formed as float(bx) + i + ½ where the reference forms float(bx + i) + ½: both are exact, as
// pixel coordinates are integers far below 2²⁴. The test itself is compiled for the draw's
// comparison function, picked once per tile. tests/test_lane_paths.cpp compares the frames of W4
// and of every scene's light pass against the reference instantiation bit for bit.
//
// Without AVX-512 (or with RASTERKIT_REFERENCE_LANES=1) depth-only draws take the lane path.
#pragma once

#include "pipeline/binned_draw.h"
#include "pipeline/fragment_stage.h"
#include "raster/coverage.h"
#include "raster/depth.h"

#include <bit>
#include <cstdint>

#if defined(__AVX512F__) && defined(__AVX512VL__)
#include <immintrin.h>
#define RK_DEPTH_BLOCK16 1
#else
#define RK_DEPTH_BLOCK16 0
#endif

namespace rk {

#if RK_DEPTH_BLOCK16

namespace detail {

// The AVX-512 comparison predicate of a GL depth function (the ones of Pack's operators).
template <CompareFunc F>
[[gnu::always_inline]] inline __mmask16 depth_compare16(__m512 incoming, __m512 stored) {
    if constexpr (F == CompareFunc::never) return 0;
    else if constexpr (F == CompareFunc::less) return _mm512_cmp_ps_mask(incoming, stored, _CMP_LT_OQ);
    else if constexpr (F == CompareFunc::equal) return _mm512_cmp_ps_mask(incoming, stored, _CMP_EQ_OQ);
    else if constexpr (F == CompareFunc::lequal) return _mm512_cmp_ps_mask(incoming, stored, _CMP_LE_OQ);
    else if constexpr (F == CompareFunc::greater) return _mm512_cmp_ps_mask(incoming, stored, _CMP_GT_OQ);
    else if constexpr (F == CompareFunc::notequal) return _mm512_cmp_ps_mask(incoming, stored, _CMP_NEQ_UQ);
    else if constexpr (F == CompareFunc::gequal) return _mm512_cmp_ps_mask(incoming, stored, _CMP_GE_OQ);
    else return 0xffff;
}

// select(v < lo, lo, select(hi < v, hi, v)) per lane: std::clamp, as clamp_lanes.
[[gnu::always_inline]] inline __m512 clamp16(__m512 v, __m512 lo, __m512 hi) {
    const __m512 upper = _mm512_mask_blend_ps(_mm512_cmp_ps_mask(hi, v, _CMP_LT_OQ), v, hi);
    return _mm512_mask_blend_ps(_mm512_cmp_ps_mask(v, lo, _CMP_LT_OQ), upper, lo);
}

// The depth test (and write) of the covered pixels `mask` of the 4×4 block at (bx, by), which lies
// inside the depth buffer. Returns the number of covered pixels that failed the test.
template <CompareFunc F>
[[gnu::always_inline]] inline unsigned depth_block16(const TriangleSetup& t, float* depth, std::size_t stride,
                                                     bool write, float zmin, float zmax, int bx, int by,
                                                     std::uint16_t mask) {
    const __m512 i = _mm512_setr_ps(0, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3);
    const __m512 j = _mm512_setr_ps(0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3);
    const __m512 half = _mm512_set1_ps(0.5f);
    const __m512 cx = _mm512_add_ps(_mm512_add_ps(_mm512_set1_ps(float(bx)), i), half);
    const __m512 cy = _mm512_add_ps(_mm512_add_ps(_mm512_set1_ps(float(by)), j), half);
    const __m512 dx = _mm512_sub_ps(cx, _mm512_set1_ps(t.ref_x)), dy = _mm512_sub_ps(cy, _mm512_set1_ps(t.ref_y));
    const __m512 d = _mm512_add_ps(_mm512_add_ps(_mm512_set1_ps(t.z.a0), _mm512_mul_ps(_mm512_set1_ps(t.z.dadx), dx)),
                                   _mm512_mul_ps(_mm512_set1_ps(t.z.dady), dy));
    // depth_at's clamp to the vertices' range: d < z_min ? z_min : d > z_max ? z_max : d.
    const __m512 tmin = _mm512_set1_ps(t.z_min), tmax = _mm512_set1_ps(t.z_max);
    const __m512 in_range = _mm512_mask_blend_ps(_mm512_cmp_ps_mask(d, tmin, _CMP_LT_OQ),
                                                 _mm512_mask_blend_ps(_mm512_cmp_ps_mask(d, tmax, _CMP_GT_OQ), d, tmax),
                                                 tmin);
    const __m512 z = clamp16(_mm512_add_ps(in_range, _mm512_set1_ps(t.z_offset)), _mm512_set1_ps(zmin),
                             _mm512_set1_ps(zmax));
    float* row0 = depth + std::size_t(by) * stride + std::size_t(bx);
    float* row1 = row0 + stride;
    float* row2 = row1 + stride;
    float* row3 = row2 + stride;
    __m512 stored = _mm512_zextps128_ps512(_mm_loadu_ps(row0));
    stored = _mm512_insertf32x4(stored, _mm_loadu_ps(row1), 1);
    stored = _mm512_insertf32x4(stored, _mm_loadu_ps(row2), 2);
    stored = _mm512_insertf32x4(stored, _mm_loadu_ps(row3), 3);
    const unsigned pass = depth_compare16<F>(z, stored) & mask;
    if (write && pass) {  // each row's passing lanes, from the block's 16 depths in memory
        alignas(64) float zs[16];
        _mm512_store_ps(zs, z);
        _mm_mask_storeu_ps(row0, __mmask8(pass & 0xf), _mm_load_ps(zs));
        _mm_mask_storeu_ps(row1, __mmask8((pass >> 4) & 0xf), _mm_load_ps(zs + 4));
        _mm_mask_storeu_ps(row2, __mmask8((pass >> 8) & 0xf), _mm_load_ps(zs + 8));
        _mm_mask_storeu_ps(row3, __mmask8((pass >> 12) & 0xf), _mm_load_ps(zs + 12));
    }
    return static_cast<unsigned>(std::popcount(unsigned(mask)) - std::popcount(pass));
}

// The tile loop of a depth-only draw with comparison F.
template <CompareFunc F>
void rasterize_depth_tile(const BinnedDraw& draw, const FragmentContext& ctx, const PixelRect& tile,
                          const std::uint32_t* triangle_ids, std::size_t count, PassStats& stats) {
    Image2D<float>& image = *ctx.fb.depth;
    float* const depth = image.row(0);
    const auto stride = static_cast<std::size_t>(image.width);
    const bool write = ctx.depth_write;
    const float zmin = ctx.zmin, zmax = ctx.zmax;
    const DepthOnly fs;
    std::uint64_t rejected = 0;
    PassStats edge;  // counters of the blocks on a framebuffer edge (the reference path)
    for (std::size_t n = 0; n < count; ++n) {
        if (n + prefetch_distance < count) {
            const char* record = reinterpret_cast<const char*>(&draw.triangles[triangle_ids[n + prefetch_distance]]);
            __builtin_prefetch(record);
            __builtin_prefetch(record + 64);
        }
        const TriangleSetup& t = draw.triangles[triangle_ids[n]];
        rasterize_area(t, tile, [&](int bx, int by, std::uint16_t mask) {
            if (bx + block_size > ctx.width || by + block_size > ctx.height) [[unlikely]]
                shade_block_lanes<NoVaryings, DepthOnly, BlendPath::general, false, Quad>(fs, ctx, t, nullptr, bx, by,
                                                                                         mask, edge);
            else
                rejected += depth_block16<F>(t, depth, stride, write, zmin, zmax, bx, by, mask);
        });
    }
    edge.fragments_depth_rejected += rejected;
    stats += edge;
}

}  // namespace detail

// The tile function of depth-only draws (BinnedDraw::TileFunction) on the AVX-512 path.
inline void rasterize_depth_only_tile(const BinnedDraw& draw, const Framebuffer& fb, const PixelRect& tile,
                                      const std::uint32_t* triangle_ids, std::size_t count, PassStats& stats) {
    const detail::FragmentContext ctx = detail::make_context<DepthOnly>(fb, draw.state);
    if (!ctx.depth_test) return;  // no depth test: a depth-only fragment changes nothing (§17.3.5)
    switch (draw.state.depth.func) {
        case CompareFunc::never:
            return detail::rasterize_depth_tile<CompareFunc::never>(draw, ctx, tile, triangle_ids, count, stats);
        case CompareFunc::less:
            return detail::rasterize_depth_tile<CompareFunc::less>(draw, ctx, tile, triangle_ids, count, stats);
        case CompareFunc::equal:
            return detail::rasterize_depth_tile<CompareFunc::equal>(draw, ctx, tile, triangle_ids, count, stats);
        case CompareFunc::lequal:
            return detail::rasterize_depth_tile<CompareFunc::lequal>(draw, ctx, tile, triangle_ids, count, stats);
        case CompareFunc::greater:
            return detail::rasterize_depth_tile<CompareFunc::greater>(draw, ctx, tile, triangle_ids, count, stats);
        case CompareFunc::notequal:
            return detail::rasterize_depth_tile<CompareFunc::notequal>(draw, ctx, tile, triangle_ids, count, stats);
        case CompareFunc::gequal:
            return detail::rasterize_depth_tile<CompareFunc::gequal>(draw, ctx, tile, triangle_ids, count, stats);
        case CompareFunc::always:
            return detail::rasterize_depth_tile<CompareFunc::always>(draw, ctx, tile, triangle_ids, count, stats);
    }
}

#endif  // RK_DEPTH_BLOCK16

// The 16-lane tile function of single-sample depth-only draws, or null where the lane path must
// run: without AVX-512, or when reference_lanes() is set (then the reference instantiation runs).
inline BinnedDraw::TileFunction depth_only_tile_function() {
#if RK_DEPTH_BLOCK16
    if (!reference_lanes()) return &rasterize_depth_only_tile;
#endif
    return nullptr;
}

}  // namespace rk
