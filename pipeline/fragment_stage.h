// The fragment stage of a draw call, run per 64×64 tile (docs/pipeline.md, the second half of a draw):
//   coverage (4×4 blocks) → per 2×2 quad: lane positions and depth → early depth test (when the
//   shader allows) → fragment shading → late depth test → blend unit → colour attachments.
// Templated on the varyings and the fragment shader, so the shader is inlined into the loop.
// Each stage below is one function; rasterize_tile only strings them together.
#pragma once

#include "pipeline/binned_draw.h"
#include "pipeline/blend_path.h"
#include "pipeline/shader.h"
#include "raster/blend.h"
#include "raster/coverage.h"
#include "raster/depth.h"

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
    if constexpr (0 < varying_count<V>) {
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
    bool write_color;  // attachment 0 and the extra ones are written at all
    int extra_color;   // extra colour attachment slots in use (multiple render targets)
};

// GL §17.3.5: with the depth test disabled (or no depth buffer) the test passes and the depth
// buffer is not written. Window depth is clamped to [min(n,f), max(n,f)] (§13.6).
template <class FS>
FragmentContext make_context(const Framebuffer& fb, const RenderState& st) {
    const bool depth_test = st.depth.test && fb.depth != nullptr;
    // Colour is written at all when some present draw buffer has some channel enabled.
    const bool color0 = (fb.color || fb.color8) && glm::any(st.blend.write_mask);
    bool extra = false;
    for (int i = 0; i < fb.extra_color_count(); ++i)
        extra = extra || (fb.extra_color[std::size_t(i)] && glm::any(st.blend.extra_write_mask[std::size_t(i)]));
    return FragmentContext{fb,
                           st,
                           depth_test,
                           depth_test && st.depth.write,
                           std::min(st.raster.viewport.depth_near, st.raster.viewport.depth_far),
                           std::max(st.raster.viewport.depth_near, st.raster.viewport.depth_far),
                           (color0 || extra) && !std::is_same_v<FS, DepthOnly>,
                           fb.extra_color_count()};
}

// One 2×2 quad of a 4×4 block: its lanes (x, y), (x+1, y), (x, y+1), (x+1, y+1).
struct QuadLanes {
    int qx, qy;
    unsigned live;       // bit i: lane i is covered (and, after early depth, passed)
    float dx[4], dy[4];  // pixel centres relative to the triangle's reference point
    float z[4];          // window depth, clamped to the depth range
    float* depth[4];     // the lanes' depth-buffer texels, or null without a depth test
};

// Stage: lane positions and depth (straight-line code the compiler can keep in one vector
// register per quantity).
inline void locate_quad(const TriangleSetup& t, const FragmentContext& c, QuadLanes& q) {
    for (int lane = 0; lane < 4; ++lane) {
        q.dx[lane] = float(q.qx + (lane & 1)) + 0.5f - t.ref_x;
        q.dy[lane] = float(q.qy + (lane >> 1)) + 0.5f - t.ref_y;
    }
    for (int lane = 0; lane < 4; ++lane) q.z[lane] = std::clamp(t.depth_at(q.dx[lane], q.dy[lane]), c.zmin, c.zmax);
    for (float*& d : q.depth) d = nullptr;
    if (c.depth_test) {
        float* row0 = c.fb.depth->row(q.qy) + q.qx;
        float* row1 = c.fb.depth->row(q.qy + 1) + q.qx;
        q.depth[0] = row0, q.depth[1] = row0 + 1, q.depth[2] = row1, q.depth[3] = row1 + 1;
    }
}

// Stage: early depth test, before shading. Allowed when the shader can neither discard nor
// change depth, because the result is then the same as testing afterwards (§14.9).
inline void early_depth(const FragmentContext& c, QuadLanes& q, PassStats& stats) {
    for (int lane = 0; lane < 4; ++lane) {
        if (!(q.live & (1u << lane))) continue;
        if (!depth_test_and_write(c.state.depth.func, c.depth_write, q.z[lane], *q.depth[lane])) {
            ++stats.fragments_depth_rejected;
            q.live &= ~(1u << lane);
        }
    }
}

static_assert(std::tuple_size_v<decltype(BlendState::extra_write_mask)> == Framebuffer::max_extra_color,
              "one write mask per extra draw buffer");

// Stage: colour output of one fragment — blending into attachment 0, then the extra draw
// buffers replaced, each through its own write mask (glColorMaski, GL 4.5 §17.4.2).
template <BlendPath P>
[[gnu::always_inline]] inline void write_color(const FragmentContext& c, int px, int py, const FragmentOut& out) {
    const BlendState& b = c.state.blend;
    if (c.fb.color) {
        glm::vec4& dst = c.fb.color->at(px, py);
        dst = blend_float_path<P>(b, out.color0, out.color1, dst);
    } else if (c.fb.color8) {
        Rgba8& dst = c.fb.color8->at(px, py);
        dst = blend_unorm8_path<P>(b, out.color0, out.color1, dst, c.fb.srgb8);
    }
    for (int i = 0; i < c.extra_color; ++i)
        if (Image2D<glm::vec4>* image = c.fb.extra_color[static_cast<std::size_t>(i)]) {
            glm::vec4& dst = image->at(px, py);
            dst = apply_write_mask(b.extra_write_mask[static_cast<std::size_t>(i)], out.extra_color[i], dst);
        }
}

// Stage: the late part of a fragment's life — discard, late depth test (if the shader may
// discard or writes depth), then the colour output. `depth` points into the depth buffer, or
// is null without a depth test.
template <class FS, BlendPath P>
[[gnu::always_inline]] inline void output_fragment(const FragmentContext& c, int px, int py, float z, float* depth,
                                                   const FragmentOut& out, PassStats& stats) {
    constexpr bool late_depth = may_discard<FS>() || writes_depth<FS>();
    if constexpr (may_discard<FS>())
        if (out.discarded) return;
    if constexpr (late_depth) {
        if constexpr (writes_depth<FS>()) z = std::clamp(out.depth, c.zmin, c.zmax);
        if (c.depth_test && !depth_test_and_write(c.state.depth.func, c.depth_write, z, *depth)) {
            ++stats.fragments_depth_rejected;
            return;
        }
    }
    if (!c.write_color) return;
    write_color<P>(c, px, py, out);
    ++stats.fragments_written;
}

// Stage: shading of one quad by a quad shader (called once; helper lanes are shaded for
// derivatives but never written).
template <class V, class FS, BlendPath P>
inline void shade_quad(const FS& fs, const FragmentContext& c, const TriangleSetup& t, const Plane* planes,
                       const QuadLanes& q, PassStats& stats) {
    FragmentQuad<V> quad;
    FragmentQuadOut out;
    quad.front_facing = t.front_facing;
    quad.live = q.live;
    for (int lane = 0; lane < 4; ++lane) {
        const float inv_w = t.inv_w.at(q.dx[lane], q.dy[lane]);
        quad.in[lane] = interpolate<V>(planes, q.dx[lane], q.dy[lane], 1.0f / inv_w);
        quad.frag_coord[lane] = glm::vec4(q.qx + (lane & 1) + 0.5f, q.qy + (lane >> 1) + 0.5f, q.z[lane], inv_w);
        out.lane[lane].depth = q.z[lane];
    }
    fs(quad, out);
    for (int lane = 0; lane < 4; ++lane) {
        if (!(q.live & (1u << lane))) continue;  // helpers never write
        ++stats.fragments_shaded;
        output_fragment<FS, P>(c, q.qx + (lane & 1), q.qy + (lane >> 1), q.z[lane], q.depth[lane], out.lane[lane],
                               stats);
    }
}

// Stage: shading of a quad's live lanes one fragment at a time.
template <class V, class FS, BlendPath P>
inline void shade_fragments(const FS& fs, const FragmentContext& c, const TriangleSetup& t, const Plane* planes,
                            const QuadLanes& q, PassStats& stats) {
    for (int lane = 0; lane < 4; ++lane) {
        if (!(q.live & (1u << lane))) continue;
        const float inv_w = t.inv_w.at(q.dx[lane], q.dy[lane]);
        const V in = interpolate<V>(planes, q.dx[lane], q.dy[lane], 1.0f / inv_w);
        FragmentOut out;
        out.depth = q.z[lane];
        const float fx = q.qx + (lane & 1) + 0.5f, fy = q.qy + (lane >> 1) + 0.5f;
        fs(in, FragmentIn{glm::vec4(fx, fy, q.z[lane], inv_w), t.front_facing}, out);
        ++stats.fragments_shaded;
        output_fragment<FS, P>(c, q.qx + (lane & 1), q.qy + (lane >> 1), q.z[lane], q.depth[lane], out, stats);
    }
}

// A covered 4×4 block (coverage `mask`, bit 4·row + column) as four 2×2 quads.
template <class V, class FS, BlendPath P>
inline void shade_block(const FS& fs, const FragmentContext& c, const TriangleSetup& t, const Plane* planes, int bx,
                        int by, std::uint16_t mask, PassStats& stats) {
    constexpr bool late_depth = may_discard<FS>() || writes_depth<FS>();
    for (int qi = 0; qi < 4; ++qi) {
        QuadLanes q;
        q.qx = bx + 2 * (qi & 1);
        q.qy = by + 2 * (qi >> 1);
        const unsigned shift = 8 * (qi >> 1) + 2 * (qi & 1);
        q.live = ((mask >> shift) & 3u) | (((mask >> (shift + 4)) & 3u) << 2);
        if (!q.live) continue;
        locate_quad(t, c, q);
        if constexpr (!late_depth)
            if (c.depth_test) early_depth(c, q, stats);
        // Depth-only passes (shadow maps) stop here: no interpolation, no shading.
        if constexpr (std::is_same_v<FS, DepthOnly>) continue;
        if (!q.live) continue;
        if constexpr (QuadShader<FS, V>)
            shade_quad<V, FS, P>(fs, c, t, planes, q, stats);
        else
            shade_fragments<V, FS, P>(fs, c, t, planes, q, stats);
    }
}

}  // namespace detail

template <class V, class FS, BlendPath P = BlendPath::general>
void rasterize_tile(const BinnedDraw& draw, const Framebuffer& fb, const PixelRect& tile,
                    const std::uint32_t* triangle_ids, std::size_t count, PassStats& stats) {
    const FS& fs = *static_cast<const FS*>(draw.fragment_shader.get());
    const detail::FragmentContext ctx = detail::make_context<FS>(fb, draw.state);
    // Counted on this function's stack and added once at the end, so the counters can live in
    // registers in the loops below.
    PassStats local;
    for (std::size_t n = 0; n < count; ++n) {
        const TriangleSetup& t = draw.triangles[triangle_ids[n]];
        const Plane* planes = draw.planes.data() + static_cast<std::size_t>(triangle_ids[n]) * varying_count<V>;
        rasterize_area(t, tile, [&](int bx, int by, std::uint16_t mask) {
            detail::shade_block<V, FS, P>(fs, ctx, t, planes, bx, by, mask, local);
        });
    }
    stats += local;
}

}  // namespace rk
