// The geometry stage of a draw call (docs/pipeline.md, the first half of a draw):
//   vertex shading → primitive assembly → homogeneous clipping → triangle setup.
// Its output, a BinnedDraw, is binned into tiles by RenderPass.
#pragma once

#include "pipeline/binned_draw.h"
#include "pipeline/shader.h"
#include "raster/clip.h"
#include "raster/setup.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace rk {

namespace detail {

// The triangle a clipped piece came from: its clip positions, varyings and plane solver.
struct ParentTriangle {
    ClippedFrom geometry;  // clip positions and plane solver, for setup
    const float* const (&varyings)[3];
};

// Sets up one triangle and, if it produces fragments, appends it with the planes of its
// varyings (smooth: plane of v/w; noperspective: plane of v; flat: the provoking value).
// A piece of a clipped triangle takes its smooth planes from its parent (setup does the same
// for depth and 1/w).
template <class V>
void emit_triangle(const WindowVertex (&w)[3], const float* const (&varyings)[3], int provoking,
                   const RenderState& state, const PixelRect& region, BinnedDraw& out, PassStats& stats,
                   const ParentTriangle* parent = nullptr) {
    TriangleSetup setup;
    bool culled = false;
    if (!setup_triangle(w, state.raster, region, setup, &culled, parent ? &parent->geometry : nullptr)) {
        if (culled) ++stats.triangles_culled;
        return;
    }
    const bool from_parent = parent && parent->geometry.solver.valid;
    ++stats.triangles_rasterized;
    out.triangles.push_back(setup);
    constexpr int n = varying_count<V>;
    if constexpr (n > 0) {
        const PlaneSolver solver(w);
        for (int k = 0; k < n; ++k) {
            const float v0 = varyings[0][k], v1 = varyings[1][k], v2 = varyings[2][k];
            switch (interpolation_of<V>(k)) {
                case Interpolation::smooth:
                    out.planes.push_back(
                        from_parent ? parent->geometry.solver.solve_over_w(parent->varyings[0][k], parent->varyings[1][k],
                                                                  parent->varyings[2][k], setup.ref_x, setup.ref_y)
                                    : solver.solve(v0 * w[0].inv_w, v1 * w[1].inv_w, v2 * w[2].inv_w));
                    break;
                case Interpolation::noperspective: out.planes.push_back(solver.solve(v0, v1, v2)); break;
                case Interpolation::flat: out.planes.push_back(Plane{varyings[provoking][k], 0.0f, 0.0f}); break;
            }
        }
    }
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

}  // namespace detail

// The region a draw may touch: framebuffer ∩ viewport ∩ scissor (llvmpipe's "draw region").
inline PixelRect draw_region(const RenderState& state, int fb_width, int fb_height) {
    const Viewport& vp = state.raster.viewport;
    PixelRect r{0, 0, fb_width, fb_height};
    r = overlap(r, PixelRect{vp.x, vp.y, vp.x + vp.width, vp.y + vp.height});
    if (state.raster.scissor_test) r = overlap(r, state.raster.scissor);
    return r;
}

template <class Vertex, class VS>
void run_geometry_stage(std::span<const Vertex> vertices, std::span<const std::uint32_t> indices, const VS& vs,
                        const RenderState& state, const PixelRect& region, BinnedDraw& out, PassStats& stats) {
    using V = typename VS::Varyings;
    check_varyings<V>();
    if (state.clip_distance_count < 0 || state.clip_distance_count > max_clip_distances)
        throw std::invalid_argument("clip_distance_count must be 0.." + std::to_string(max_clip_distances));

    // Vertex shading: every vertex once (a post-transform cache of unlimited size).
    std::vector<VertexOut<V>> shaded(vertices.size());
    for (std::size_t i = 0; i < vertices.size(); ++i) vs(vertices[i], shaded[i]);

    const ClipConfig clip{varying_count<V>, state.clip_distance_count, state.raster.depth_clamp, flat_mask_of<V>()};
    std::vector<std::uint32_t> codes(vertices.size());
    std::vector<WindowVertex> window(vertices.size());
    for (std::size_t i = 0; i < vertices.size(); ++i) {
        codes[i] = outcode(shaded[i].position, shaded[i].clip_distance, clip);
        if (codes[i] == 0) window[i] = to_window(shaded[i].position, state.raster.viewport);
    }

    const std::size_t count = indices.empty() ? vertices.size() / 3 : indices.size() / 3;
    // Reserve for the unclipped case: growing these by doubling page-faults in every frame.
    out.triangles.reserve(out.triangles.size() + count);
    out.planes.reserve(out.planes.size() + count * static_cast<std::size_t>(varying_count<V>));
    const int provoking = state.provoking_first ? 0 : 2;
    for (std::size_t t = 0; t < count; ++t) {
        std::uint32_t idx[3];
        for (int k = 0; k < 3; ++k) {
            idx[k] = indices.empty() ? static_cast<std::uint32_t>(3 * t + k) : indices[3 * t + k];
            if (idx[k] >= vertices.size())
                throw std::out_of_range("index " + std::to_string(idx[k]) + " of triangle " + std::to_string(t) +
                                        " is past the " + std::to_string(vertices.size()) + " vertices");
        }
        ++stats.triangles_submitted;
        const std::uint32_t c0 = codes[idx[0]], c1 = codes[idx[1]], c2 = codes[idx[2]];
        if ((c0 | c1 | c2) & outcode_invalid) continue;  // NaN/Inf: dropped
        if (c0 & c1 & c2) continue;                      // entirely outside one plane
        if ((c0 | c1 | c2) == 0) {
            const WindowVertex w[3] = {window[idx[0]], window[idx[1]], window[idx[2]]};
            const float* const var[3] = {detail::floats_of(shaded[idx[0]].varyings),
                                         detail::floats_of(shaded[idx[1]].varyings),
                                         detail::floats_of(shaded[idx[2]].varyings)};
            detail::emit_triangle<V>(w, var, provoking, state, region, out, stats);
            continue;
        }
        // Crosses a plane: clip, then draw the polygon as a fan (p0, p_i, p_i+1), which keeps
        // the winding. The clipper already gave every vertex the provoking vertex's flat values.
        ++stats.triangles_clipped;
        ClipVertex poly[max_clipped_vertices];
        const int n = clip_triangle(detail::to_clip_vertex(shaded[idx[0]], clip.clip_distance_count),
                                    detail::to_clip_vertex(shaded[idx[1]], clip.clip_distance_count),
                                    detail::to_clip_vertex(shaded[idx[2]], clip.clip_distance_count), provoking,
                                    clip, poly);
        WindowVertex pw[max_clipped_vertices];
        for (int i = 0; i < n; ++i) pw[i] = to_window(poly[i].position, state.raster.viewport);
        const glm::vec4 parent_clip[3] = {shaded[idx[0]].position, shaded[idx[1]].position, shaded[idx[2]].position};
        const float* const parent_var[3] = {detail::floats_of(shaded[idx[0]].varyings),
                                            detail::floats_of(shaded[idx[1]].varyings),
                                            detail::floats_of(shaded[idx[2]].varyings)};
        const HomogeneousPlaneSolver solver(parent_clip, state.raster.viewport);
        const detail::ParentTriangle parent{{parent_clip, solver}, parent_var};
        for (int i = 1; i + 1 < n; ++i) {
            const WindowVertex w[3] = {pw[0], pw[i], pw[i + 1]};
            const float* const var[3] = {poly[0].varyings, poly[i].varyings, poly[i + 1].varyings};
            detail::emit_triangle<V>(w, var, provoking, state, region, out, stats, &parent);
        }
    }
}

}  // namespace rk
