// The geometry stage of a draw call (docs/pipeline.md, the first half of a draw):
//   vertex shading → primitive assembly → homogeneous clipping → triangle setup → binning.
// Its output, a BinnedDraw, holds the set-up triangles and their tile bins.
//
// It runs on all of a pass's workers (llvmpipe's front end is single-threaded): the vertices in
// chunks, then the primitives in batches of batch_triangles, each batch clipping, setting up and
// binning its own triangles into records it owns (batch b: records b·batch_triangles onwards).
// The batches' bins are then merged tile by tile in batch order (pipeline/binning.h). Chunk and
// batch sizes are constants, not derived from the thread count, so the BinnedDraw — and with it
// the frame — is the same for any number of threads.
#pragma once

#include "pipeline/binned_draw.h"
#include "pipeline/binning.h"
#include "pipeline/pixel_trace.h"
#include "pipeline/shader.h"
#include "pipeline/thread_pool.h"
#include "raster/clip.h"
#include "raster/setup.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <new>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

namespace rk {

inline constexpr std::size_t vertex_chunk = 4096;     // vertices shaded per task
inline constexpr std::size_t batch_triangles = 2048;  // primitives per batch (task)
// Draws whose records exceed this many bytes store them with non-temporal stores (below).
inline constexpr std::size_t stream_records_above = std::size_t(32) << 20;

// What one batch produced besides the records in its own slots. Like BatchBins, on cache lines
// of its own: its counters change once per triangle while the neighbouring batch runs on
// another worker.
struct alignas(64) GeometryBatch {
    std::vector<TriangleSetup> spill;  // triangles past the batch's slots (clipping made more)
    std::vector<Plane> spill_planes;
    std::uint32_t used = 0;  // slots written
    PassStats stats;
    std::string error;  // the first bad index of the batch; the batch stops there
};

// A pass's scratch memory for the geometry stage, kept from draw to draw and frame to frame.
struct GeometryScratch {
    std::vector<std::max_align_t> shaded, codes, window;  // raw storage, typed per draw
    std::vector<GeometryBatch> batches;
    std::vector<BatchBins> bins;  // batch b's bins

    template <class T>
    static T* storage(std::vector<std::max_align_t>& buffer, std::size_t n) {
        static_assert(alignof(T) <= alignof(std::max_align_t));
        const std::size_t words = (n * sizeof(T) + sizeof(std::max_align_t) - 1) / sizeof(std::max_align_t);
        if (buffer.size() < words) buffer.resize(words);
        return reinterpret_cast<T*>(buffer.data());
    }
};

namespace detail {

// The triangle a clipped piece came from: its clip positions, varyings and plane solver.
struct ParentTriangle {
    ClippedFrom geometry;  // clip positions and plane solver, for setup
    const float* const (&varyings)[3];
};

// Stores one 128-byte record with non-temporal stores, which write whole cache lines without
// reading them first. A draw with more records than the caches hold (W2's million triangles
// are 128 MB) has them evicted before any tile reads them, so a normal store costs a read of
// the line for ownership and a write back: a third of the record traffic saved. The batch ends
// with a store fence (end_streaming) so the records are visible when the pool's run returns.
[[gnu::always_inline]] inline void stream_record(TriangleSetup* dst, const TriangleSetup& src) {
#if defined(__AVX512F__)
    const auto* s = reinterpret_cast<const __m512i*>(&src);
    auto* d = reinterpret_cast<__m512i*>(dst);
    _mm512_stream_si512(d, _mm512_load_si512(s));
    _mm512_stream_si512(d + 1, _mm512_load_si512(s + 1));
#elif defined(__AVX2__)
    const auto* s = reinterpret_cast<const __m256i*>(&src);
    auto* d = reinterpret_cast<__m256i*>(dst);
    for (int i = 0; i < 4; ++i) _mm256_stream_si256(d + i, _mm256_load_si256(s + i));
#else
    *dst = src;
#endif
}
inline void end_streaming() {
#if defined(__SSE2__)
    _mm_sfence();
#endif
}

// Where a batch writes its triangles: its slots in the draw's records, then its spill.
struct BatchSink {
    TriangleSetup* slots;
    Plane* slot_planes;
    std::uint32_t slot_count;
    int plane_count;      // planes per triangle: varying_count<V> (the records' stride)
    bool compute_planes;  // false: the fragment shader reads no varyings, the planes stay unset
    bool stream;          // store the slots' records with stream_record
    GeometryBatch& batch;
    BatchBins& bins;
    const TileGrid& grid;
};

// Sets up one triangle and, if it produces fragments, stores it with the planes of its
// varyings (smooth: plane of v/w; noperspective: plane of v; flat: the provoking value) and bins it.
// A piece of a clipped triangle takes its smooth planes from its parent (setup does the same
// for depth and 1/w).
// What became of a triangle (or a clipped piece) at setup.
enum class Emitted { binned, culled, empty };

// `trace`: the trace policy (pipeline/pixel_trace.h), NoTrace or GeometryTracer.
template <class V, class Trace = NoTrace>
Emitted emit_triangle(const WindowVertex (&w)[3], const float* const (&varyings)[3], int provoking,
                      const RenderState& state, const PixelRect& region, BatchSink& sink,
                      const ParentTriangle* parent = nullptr, Trace* trace = nullptr) {
    PassStats& stats = sink.batch.stats;
    TriangleSetup setup;
    bool culled = false;
    // A single-sample depth-only draw reads no 1/w (pipeline/depth_only_stage.h): its plane is skipped.
    const bool inv_w_plane = sink.compute_planes || state.raster.samples > 1;
    if (!setup_triangle(w, state.raster, region, setup, &culled, parent ? &parent->geometry : nullptr,
                        inv_w_plane)) {
        if constexpr (Trace::enabled)
            if (culled) trace->culled(w, state);
        return culled ? Emitted::culled : Emitted::empty;
    }
    const bool from_parent = parent && parent->geometry.solver.valid;
    ++stats.triangles_set_up;
    GeometryBatch& b = sink.batch;
    const std::uint32_t local = b.used < sink.slot_count ? b.used : sink.slot_count + std::uint32_t(b.spill.size());
    Plane* planes;
    if (b.used < sink.slot_count) {
        if (sink.stream)
            stream_record(sink.slots + b.used, setup);
        else
            sink.slots[b.used] = setup;
        planes = sink.slot_planes + std::size_t(b.used) * std::size_t(sink.plane_count);
        ++b.used;
    } else {
        b.spill.push_back(setup);
        b.spill_planes.resize(b.spill_planes.size() + std::size_t(sink.plane_count));
        planes = b.spill_planes.data() + b.spill_planes.size() - std::size_t(sink.plane_count);
    }
    bin_triangle(setup, local, sink.grid, sink.bins, state.raster.samples > 1);
    if constexpr (Trace::enabled) trace->binned(local, setup);
    constexpr int n = varying_count<V>;
    if constexpr (n > 0) {
        if (!sink.compute_planes) return Emitted::binned;
        const PlaneSolver solver(w);
        for (int k = 0; k < n; ++k) {
            const float v0 = varyings[0][k], v1 = varyings[1][k], v2 = varyings[2][k];
            switch (interpolation_of<V>(k)) {
                case Interpolation::smooth:
                    planes[k] = from_parent ? parent->geometry.solver.solve_over_w(
                                                  parent->varyings[0][k], parent->varyings[1][k],
                                                  parent->varyings[2][k], setup.ref_x, setup.ref_y)
                                            : solver.solve(v0 * w[0].inv_w, v1 * w[1].inv_w, v2 * w[2].inv_w);
                    break;
                case Interpolation::noperspective: planes[k] = solver.solve(v0, v1, v2); break;
                case Interpolation::flat: planes[k] = Plane{varyings[provoking][k], 0.0f, 0.0f}; break;
            }
        }
    }
    return Emitted::binned;
}

// Counts a submitted triangle by what became of it (PassStats: dropped, culled or rasterized).
inline void count_outcome(PassStats& stats, Emitted e) {
    if (e == Emitted::binned)
        ++stats.triangles_rasterized;
    else if (e == Emitted::culled)
        ++stats.triangles_culled;
    else
        ++stats.triangles_dropped;
}

template <class V>
ClipVertex to_clip_vertex(const VertexOut<V>& v, int clip_distances) {
    ClipVertex c;
    c.position = v.position;
    for (int i = 0; i < clip_distances; ++i) c.clip_distance[i] = v.clip_distance[i];
    if constexpr (varying_count<V> > 0) std::memcpy(c.varyings, &v.varyings, sizeof(V));
    return c;
}

template <class V>
const float* floats_of(const V& v) {
    return reinterpret_cast<const float*>(&v);
}

// The shaded vertices of a draw and what is known of each before assembly.
template <class V>
struct ShadedVertices {
    const VertexOut<V>* out;
    const std::uint32_t* codes;   // clip outcodes
    const WindowVertex* window;   // window coordinates (set where the outcode is 0)
    std::size_t count;
};

// Primitives [first, last) of a draw: assembly, clipping, setup and binning into `sink`.
template <class V, class Trace = NoTrace>
void run_batch(const ShadedVertices<V>& sv, std::span<const std::uint32_t> indices, std::size_t first,
               std::size_t last, const RenderState& state, const ClipConfig& clip, const PixelRect& region,
               BatchSink& sink, Trace* trace = nullptr) {
    PassStats& stats = sink.batch.stats;
    const int provoking = state.provoking_first ? 0 : 2;
    const VertexOut<V>* shaded = sv.out;
    for (std::size_t t = first; t < last; ++t) {
        std::uint32_t idx[3];
        for (int k = 0; k < 3; ++k) {
            idx[k] = indices.empty() ? static_cast<std::uint32_t>(3 * t + k) : indices[3 * t + k];
            if (idx[k] >= sv.count) {
                sink.batch.error = "index " + std::to_string(idx[k]) + " of triangle " + std::to_string(t) +
                                   " is past the " + std::to_string(sv.count) + " vertices";
                return;
            }
        }
        ++stats.triangles_submitted;
        const std::uint32_t c0 = sv.codes[idx[0]], c1 = sv.codes[idx[1]], c2 = sv.codes[idx[2]];
        if constexpr (Trace::enabled) {
            const glm::vec4 p[3] = {shaded[idx[0]].position, shaded[idx[1]].position, shaded[idx[2]].position};
            const float* const d[3] = {shaded[idx[0]].clip_distance, shaded[idx[1]].clip_distance,
                                       shaded[idx[2]].clip_distance};
            trace->begin(static_cast<int>(t), p, d, clip.clip_distance_count, state);
        }
        if (((c0 | c1 | c2) & outcode_invalid) ||  // NaN/Inf
            (c0 & c1 & c2)) {                      // entirely outside one plane
            if constexpr (Trace::enabled) trace->rejected(c0, c1, c2);
            ++stats.triangles_dropped;
            continue;
        }
        if ((c0 | c1 | c2) == 0) {
            const WindowVertex w[3] = {sv.window[idx[0]], sv.window[idx[1]], sv.window[idx[2]]};
            const float* const var[3] = {floats_of(shaded[idx[0]].varyings), floats_of(shaded[idx[1]].varyings),
                                         floats_of(shaded[idx[2]].varyings)};
            const Emitted e = emit_triangle<V, Trace>(w, var, provoking, state, region, sink, nullptr, trace);
            if constexpr (Trace::enabled) trace->end(e == Emitted::binned, e == Emitted::culled);
            count_outcome(stats, e);
            continue;
        }
        if constexpr (Trace::enabled) trace->clipped(c0, c1, c2);
        // Crosses a plane: clip, then draw the polygon as a fan (p0, p_i, p_i+1), which keeps
        // the winding. The clipper already gave every vertex the provoking vertex's flat values.
        ++stats.triangles_clipped;
        ClipVertex poly[max_clipped_vertices];
        const int n = clip_triangle(to_clip_vertex(shaded[idx[0]], clip.clip_distance_count),
                                    to_clip_vertex(shaded[idx[1]], clip.clip_distance_count),
                                    to_clip_vertex(shaded[idx[2]], clip.clip_distance_count), provoking, clip, poly);
        WindowVertex pw[max_clipped_vertices];
        for (int i = 0; i < n; ++i) pw[i] = to_window(poly[i].position, state.raster.viewport);
        const glm::vec4 parent_clip[3] = {shaded[idx[0]].position, shaded[idx[1]].position, shaded[idx[2]].position};
        const float* const parent_var[3] = {floats_of(shaded[idx[0]].varyings), floats_of(shaded[idx[1]].varyings),
                                            floats_of(shaded[idx[2]].varyings)};
        const HomogeneousPlaneSolver solver(parent_clip, state.raster.viewport);
        const ParentTriangle parent{{parent_clip, solver}, parent_var};
        // The triangle's outcome: rasterized if any piece was binned, else culled if any was.
        Emitted outcome = Emitted::empty;
        for (int i = 1; i + 1 < n; ++i) {
            const WindowVertex w[3] = {pw[0], pw[i], pw[i + 1]};
            const float* const var[3] = {poly[0].varyings, poly[i].varyings, poly[i + 1].varyings};
            const Emitted e = emit_triangle<V, Trace>(w, var, provoking, state, region, sink, &parent, trace);
            if (e == Emitted::binned || (e == Emitted::culled && outcome == Emitted::empty)) outcome = e;
        }
        if constexpr (Trace::enabled) trace->end(outcome == Emitted::binned, outcome == Emitted::culled);
        count_outcome(stats, outcome);
    }
}

}  // namespace detail

// The region a draw may touch: framebuffer ∩ viewport ∩ scissor (llvmpipe's "draw region").
inline PixelRect draw_region(const RenderState& state, int fb_width, int fb_height) {
    const Viewport& vp = state.raster.viewport;
    PixelRect r{0, 0, fb_width, fb_height};
    r = overlap(r, PixelRect{vp.x, vp.y, vp.x + vp.width, vp.y + vp.height});
    if (state.raster.scissor_test) r = overlap(r, state.raster.scissor);
    return r;
}

// Runs the geometry stage of one draw on `pool` and fills `out` (records, planes, bins).
// `planes_needed` = false: the fragment shader reads no varyings (a depth-only pass), so no
// varying planes are computed. Throws std::out_of_range for an index past the vertices (the
// first such triangle in submission order). Trace = GeometryTracer: the traced instantiation,
// recording into out.trace (pipeline/pixel_trace.h).
template <class Vertex, class VS, class Trace = NoTrace>
void run_geometry_stage(std::span<const Vertex> vertices, std::span<const std::uint32_t> indices, const VS& vs,
                        const RenderState& state, const PixelRect& region, const TileGrid& grid, bool planes_needed,
                        ThreadPool& pool, GeometryScratch& scratch, BinnedDraw& out, PassStats& stats) {
    using V = typename VS::Varyings;
    check_varyings<V>();
    if (state.clip_distance_count < 0 || state.clip_distance_count > max_clip_distances)
        throw std::invalid_argument("clip_distance_count must be 0.." + std::to_string(max_clip_distances));

    // Vertex shading: every vertex once (a post-transform cache of unlimited size), with its
    // outcode and, when inside every plane, its window position.
    const std::size_t nv = vertices.size();
    auto* shaded = GeometryScratch::storage<VertexOut<V>>(scratch.shaded, nv);
    auto* codes = GeometryScratch::storage<std::uint32_t>(scratch.codes, nv);
    auto* window = GeometryScratch::storage<WindowVertex>(scratch.window, nv);
    const ClipConfig clip{varying_count<V>, state.clip_distance_count, state.raster.depth_clamp, flat_mask_of<V>()};
    const int chunks = static_cast<int>((nv + vertex_chunk - 1) / vertex_chunk);
    pool.run(chunks, [&](int c, int) {
        const std::size_t end = std::min(nv, (std::size_t(c) + 1) * vertex_chunk);
        for (std::size_t i = std::size_t(c) * vertex_chunk; i < end; ++i) {
            VertexOut<V>* v = ::new (static_cast<void*>(shaded + i)) VertexOut<V>{};
            vs(vertices[i], *v);
            codes[i] = outcode(v->position, v->clip_distance, clip);
            if (codes[i] == 0) window[i] = to_window(v->position, state.raster.viewport);
        }
    });
    const detail::ShadedVertices<V> sv{shaded, codes, window, nv};

    // Primitives in batches; batch b owns records [b·batch_triangles, (b+1)·batch_triangles).
    const std::size_t count = indices.empty() ? nv / 3 : indices.size() / 3;
    constexpr int plane_count = varying_count<V>;
    const std::size_t nb = (count + batch_triangles - 1) / batch_triangles;
    if (scratch.batches.size() < nb) scratch.batches.resize(nb);
    if (scratch.bins.size() < nb) scratch.bins.resize(nb);
    out.triangles.resize_uninitialized(count);
    const bool stream = count * sizeof(TriangleSetup) > stream_records_above;
    out.planes.resize_uninitialized(count * std::size_t(plane_count));
    pool.run(static_cast<int>(nb), [&](int bi, int) {
        GeometryBatch& b = scratch.batches[std::size_t(bi)];
        const std::size_t first = std::size_t(bi) * batch_triangles, last = std::min(count, first + batch_triangles);
        BatchBins& bins = scratch.bins[std::size_t(bi)];
        bins.reset(grid.count());
        b.spill.clear();
        b.spill_planes.clear();
        b.used = 0;
        b.stats = PassStats{};
        b.error.clear();
        detail::BatchSink sink{out.triangles.data() + first,
                               out.planes.data() + first * std::size_t(plane_count),
                               static_cast<std::uint32_t>(last - first),
                               plane_count,
                               planes_needed,
                               stream,
                               b,
                               bins,
                               grid};
        if constexpr (Trace::enabled) {
            GeometryTracer trace;
            trace.draw = out.trace.get();
            trace.batch = static_cast<std::uint32_t>(bi);
            detail::run_batch<V, Trace>(sv, indices, first, last, state, clip, region, sink, &trace);
        } else {
            detail::run_batch<V>(sv, indices, first, last, state, clip, region, sink);
        }
        if (stream) detail::end_streaming();
    });
    const std::span<GeometryBatch> batches(scratch.batches.data(), nb);
    for (const GeometryBatch& b : batches)
        if (!b.error.empty()) throw std::out_of_range(b.error);

    // Spilled triangles go after the slots, batch by batch.
    const std::span<BatchBins> bins(scratch.bins.data(), nb);
    std::size_t spill = 0;
    for (std::size_t b = 0; b < nb; ++b) {
        bins[b].first_slot = static_cast<std::uint32_t>(b * batch_triangles);
        bins[b].slots = static_cast<std::uint32_t>(std::min(count - b * batch_triangles, batch_triangles));
        bins[b].spill_first = static_cast<std::uint32_t>(count + spill);
        spill += batches[b].spill.size();
    }
    if (spill > 0) {
        out.triangles.resize_uninitialized(count + spill);
        out.planes.resize_uninitialized((count + spill) * std::size_t(plane_count));
        for (std::size_t b = 0; b < nb; ++b) {
            std::copy(batches[b].spill.begin(), batches[b].spill.end(), out.triangles.data() + bins[b].spill_first);
            std::copy(batches[b].spill_planes.begin(), batches[b].spill_planes.end(),
                      out.planes.data() + std::size_t(bins[b].spill_first) * std::size_t(plane_count));
        }
    }
    for (const GeometryBatch& b : batches) {
        stats += b.stats;
        out.triangle_count += b.stats.triangles_set_up;
    }
    if constexpr (Trace::enabled) {
        for (const BatchBins& b : bins) out.trace->batch_layout.push_back({b.first_slot, b.slots, b.spill_first});
        out.trace->resolve();
    }
    if (out.triangle_count == 0) return;

    // The bins, tile by tile in batch order, then each batch writes its entries.
    merge_bins(bins, grid, out);
    pool.run(static_cast<int>(nb), [&](int b, int) { fill_bins(bins[std::size_t(b)], out); });
}

}  // namespace rk
