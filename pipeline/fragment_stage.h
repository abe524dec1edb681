// The fragment stage of a draw call, run per 64×64 tile (docs/pipeline.md, the second half of a draw):
//   coverage → early depth (when the shader allows) → fragment shading in 2×2 quads
//   → depth test/write → blend unit → colour buffer.
// Templated on the varyings and the fragment shader, so the shader is inlined into the loop.
#pragma once

#include "pipeline/binned_draw.h"
#include "pipeline/blend_path.h"
#include "pipeline/shader.h"
#include "raster/blend.h"
#include "raster/depth.h"
#include "raster/rasterize.h"

#include <algorithm>
#include <cstring>
#include <type_traits>

namespace rk {

namespace detail {

// Interpolates the varyings of one fragment: smooth ones as (v/w)(x, y) · w, i.e. GL's
// f = Σ aᵢ fᵢ/wᵢ / Σ aᵢ/wᵢ (§14.6.1 eq. 14.9); noperspective ones linearly; flat ones are
// constant planes.
template <class V>
V interpolate(const Plane* planes, float dx, float dy, float w) {
    V v;
    if constexpr (varying_count<V> > 0) {
        float f[varying_count<V>];
        for (int k = 0; k < varying_count<V>; ++k) {
            f[k] = planes[k].at(dx, dy);
            if (interpolation_of<V>(k) == Interpolation::smooth) f[k] *= w;
        }
        std::memcpy(&v, f, sizeof(V));
    }
    return v;
}

// What stays the same for every fragment of a draw inside one tile.
struct FragmentContext {
    const Framebuffer& fb;
    const RenderState& state;
    bool depth_test, depth_write;
    float zmin, zmax;
    bool write_color;
};

// Late part of a fragment's life: late depth (if the shader may discard or writes depth),
// depth write, then blending into the colour attachment. `depth` points into the depth
// buffer, or is null without a depth test.
template <class FS, BlendPath P>
inline void output_fragment(const FragmentContext& c, int px, int py, float z, float* depth,
                            const FragmentOut& out, PassStats& stats) {
    constexpr bool late_depth = may_discard<FS>() || writes_depth<FS>();
    if constexpr (may_discard<FS>())
        if (out.discarded) return;
    if constexpr (late_depth) {
        if constexpr (writes_depth<FS>()) z = std::clamp(out.depth, c.zmin, c.zmax);
        if (c.depth_test) {
            if (!depth_compare(c.state.depth.func, z, *depth)) {
                ++stats.fragments_depth_rejected;
                return;
            }
            if (c.depth_write) *depth = z;
        }
    }
    if (!c.write_color) return;
    const BlendState& b = c.state.blend;
    if (c.fb.color) {
        glm::vec4& dst = c.fb.color->at(px, py);
        dst = blend_float_path<P>(b, out.color0, out.color1, dst);
    } else {
        Rgba8& dst = c.fb.color8->at(px, py);
        const Rgba8 v = blend_unorm8(b, out.color0, out.color1, dst, c.fb.srgb8);
        dst = apply_write_mask(b.write_mask, v, dst);
    }
    ++stats.fragments_blended;
}

}  // namespace detail

template <class V, class FS, BlendPath P = BlendPath::general>
void rasterize_tile(const BinnedDraw& draw, const Framebuffer& fb, const PixelRect& tile,
                    const std::uint32_t* triangle_ids, std::size_t count, PassStats& stats) {
    const FS& fs = *static_cast<const FS*>(draw.fragment_shader.get());
    const RenderState& st = draw.state;
    constexpr int nv = varying_count<V>;
    constexpr bool depth_only = std::is_same_v<FS, DepthOnly>;
    constexpr bool late_depth = may_discard<FS>() || writes_depth<FS>();
    constexpr bool quad_shader = QuadShader<FS, V>;

    // GL §17.3.5: with the depth test disabled (or no depth buffer) the test passes and the
    // depth buffer is not written. Window depth is clamped to [min(n,f), max(n,f)] (§13.6).
    const bool depth_test = st.depth.test && fb.depth != nullptr;
    const glm::bvec4 m = st.blend.write_mask;
    const detail::FragmentContext ctx{fb,
                                      st,
                                      depth_test,
                                      depth_test && st.depth.write,
                                      std::min(st.raster.viewport.depth_near, st.raster.viewport.depth_far),
                                      std::max(st.raster.viewport.depth_near, st.raster.viewport.depth_far),
                                      (fb.color || fb.color8) && !depth_only && (m.r || m.g || m.b || m.a)};

    // Counted on this function's stack and added once at the end, so the counters can live in
    // registers in the loops below.
    PassStats local;
    for (std::size_t n = 0; n < count; ++n) {
        const TriangleSetup& t = draw.triangles[triangle_ids[n]];
        const Plane* planes = draw.planes.data() + static_cast<std::size_t>(triangle_ids[n]) * nv;

        rasterize_area(t, tile, [&](int bx, int by, std::uint16_t mask) {
            // The 4×4 block is shaded as four 2×2 quads.
            for (int q = 0; q < 4; ++q) {
                const int qx = bx + 2 * (q & 1), qy = by + 2 * (q >> 1);
                const unsigned shift = 8 * (q >> 1) + 2 * (q & 1);
                unsigned live = ((mask >> shift) & 3u) | (((mask >> (shift + 4)) & 3u) << 2);
                if (!live) continue;

                // Plane offsets and depth of the four lanes (straight-line code the compiler
                // can keep in one vector register per quantity).
                float z[4], dx[4], dy[4];
                for (int lane = 0; lane < 4; ++lane) {
                    dx[lane] = float(qx + (lane & 1)) + 0.5f - t.ref_x;
                    dy[lane] = float(qy + (lane >> 1)) + 0.5f - t.ref_y;
                }
                for (int lane = 0; lane < 4; ++lane)
                    z[lane] = std::clamp(t.depth_at(dx[lane], dy[lane]), ctx.zmin, ctx.zmax);
                float* depth[4] = {nullptr, nullptr, nullptr, nullptr};
                if (depth_test) {
                    float* row0 = fb.depth->row(qy) + qx;
                    float* row1 = fb.depth->row(qy + 1) + qx;
                    depth[0] = row0, depth[1] = row0 + 1, depth[2] = row1, depth[3] = row1 + 1;
                    // Early depth test: allowed when the shader can neither discard nor change
                    // depth, because the result is then the same as testing afterwards.
                    if constexpr (!late_depth) {
                        for (int lane = 0; lane < 4; ++lane) {
                            if (!(live & (1u << lane))) continue;
                            if (!depth_compare(st.depth.func, z[lane], *depth[lane])) {
                                ++local.fragments_depth_rejected;
                                live &= ~(1u << lane);
                                continue;
                            }
                            if (ctx.depth_write) *depth[lane] = z[lane];
                        }
                    }
                }
                // Depth-only passes (shadow maps) stop here: no interpolation, no shading.
                if constexpr (depth_only) continue;
                if (!live) continue;

                if constexpr (quad_shader) {
                    FragmentQuad<V> quad;
                    FragmentQuadOut out;
                    quad.front_facing = t.front_facing;
                    quad.live = live;
                    for (int lane = 0; lane < 4; ++lane) {
                        const float inv_w = t.inv_w.at(dx[lane], dy[lane]);
                        quad.in[lane] = detail::interpolate<V>(planes, dx[lane], dy[lane], 1.0f / inv_w);
                        quad.frag_coord[lane] = glm::vec4(qx + (lane & 1) + 0.5f, qy + (lane >> 1) + 0.5f, z[lane], inv_w);
                        out.lane[lane].depth = z[lane];
                    }
                    fs(quad, out);
                    for (int lane = 0; lane < 4; ++lane) {
                        if (!(live & (1u << lane))) continue;  // helpers never write
                        ++local.fragments_shaded;
                        detail::output_fragment<FS, P>(ctx, qx + (lane & 1), qy + (lane >> 1), z[lane], depth[lane],
                                                    out.lane[lane], local);
                    }
                } else {
                    for (int lane = 0; lane < 4; ++lane) {
                        if (!(live & (1u << lane))) continue;
                        const float inv_w = t.inv_w.at(dx[lane], dy[lane]);
                        const V in = detail::interpolate<V>(planes, dx[lane], dy[lane], 1.0f / inv_w);
                        FragmentOut out;
                        out.depth = z[lane];
                        const float fx = qx + (lane & 1) + 0.5f, fy = qy + (lane >> 1) + 0.5f;
                        fs(in, FragmentIn{glm::vec4(fx, fy, z[lane], inv_w), t.front_facing}, out);
                        ++local.fragments_shaded;
                        detail::output_fragment<FS, P>(ctx, qx + (lane & 1), qy + (lane >> 1), z[lane], depth[lane], out,
                                                    local);
                    }
                }
            }
        });
    }
    stats += local;
}

}  // namespace rk
