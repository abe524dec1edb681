// The fragment stage into a multisample framebuffer (OpenGL 4.5 §14.3.1 "Multisampling", §17.3
// per-fragment operations applied per sample). The single-sample stage is pipeline/fragment_stage.h;
// this one reuses its pieces (the context, interpolation, the late depth test, the blend unit and
// the write masks through output_fragment) and changes only what multisampling changes:
//   coverage  — per sample (raster/multisample_coverage.h); a pixel with ≥ 1 covered sample
//               makes one fragment;
//   depth     — window depth interpolated at each sample's position, the depth test and write per
//               sample (early, before shading, when the shader can neither discard nor write
//               depth — §14.9 — otherwise after it);
//   shading   — the fragment shader runs ONCE per fragment, at the pixel centre, as GL does
//               without sample shading (§14.3.1.1: with SAMPLE_SHADING off "a single set of
//               colour values" per fragment); gl_FragCoord.z is the centre's depth;
//   alpha to coverage (§17.3.1, when RenderState::sample_alpha_to_coverage) — the fragment's
//               alpha becomes a sample mask ANDed with its coverage (alpha_coverage_mask),
//               then, with RenderState::sample_alpha_to_one, every output's alpha becomes 1;
//   output    — the shader's colour goes to every covered sample that passed the depth test,
//               blended per sample with that sample's destination.
// All shader forms are supported: quad shaders per 2×2 quad (helpers = pixels with no covered
// sample), per-fragment shaders, and lane-generic ones through their one-fragment (float)
// instantiation. The blend runs through BlendPath::general, proven equal to the specialised paths
// (tests/test_blend_path.cpp), so there is one multisample instantiation per shader, not five.
#pragma once

#include "pipeline/fragment_stage.h"
#include "raster/multisample_coverage.h"
#include "raster/sample_pattern.h"

#include <algorithm>
#include <bit>
#include <cmath>

namespace rk {

// GL §17.3.1 "Alpha to Coverage": the alpha of colour 0, clamped to [0, 1], becomes a mask with a
// number of set bits "proportional to alpha" — how they are chosen is implementation-dependent
// (GPUs dither them over pixels). rasterkit sets the first round(alpha·samples) samples, with no
// dithering: deterministic, and alpha 0 / 1 give no / all samples as GL requires.
inline unsigned alpha_coverage_mask(float alpha, int samples) {
    const float a = std::clamp(alpha, 0.0f, 1.0f);  // NaN → 0 below
    const int n = a > 0.0f ? static_cast<int>(std::lround(a * float(samples))) : 0;
    return (1u << n) - 1u;
}

namespace detail {

// One 2×2 quad of a multisample block: QuadLanes for the centres (z at the centre) and the lanes'
// sample masks.
struct SampleQuad {
    QuadLanes q;
    unsigned samples[4];  // bit s: sample s covered (and, after early depth, passed)
};

// The depth-buffer texel of sample s of pixel (x, y): interleaved samples (raster/framebuffer.h).
inline float& sample_texel(Image2D<float>& image, int samples, int x, int y, int s) {
    return image.at(x * samples + s, y);
}

// The fragment shader once for the quad (its live lanes, and helpers for derivatives), in the
// lane form (pipeline/shader_adapters.h) with L = Quad; `out` per lane.
template <class V, class FS>
inline void shade_sample_quad(const FS& fs, const TriangleSetup& t, const Plane* planes, const QuadLanes& q,
                              FragmentOut (&out)[4], PassStats& stats) {
    float inv_w[4];
    for (int lane = 0; lane < 4; ++lane) inv_w[lane] = t.inv_w.at(q.dx[lane], q.dy[lane]);
    Lanes<V, Quad> in;
    if constexpr (0 < varying_count<V>) {
        // interpolate: smooth varyings as (v/w)(x, y) · w, the others as they are.
        Quad f[varying_count<V>];
        for (int k = 0; k < varying_count<V>; ++k)
            f[k] = Quad::map([&](int lane) {
                const float v = planes[k].at(q.dx[lane], q.dy[lane]);
                return interpolation_of<V>(k) == Interpolation::smooth ? v * (1.0f / inv_w[lane]) : v;
            });
        std::memcpy(static_cast<void*>(&in.v), f, sizeof f);
    }
    in.frag_coord = Vec4<Quad>(Quad::map([&](int lane) { return float(q.qx + (lane & 1)) + 0.5f; }),
                               Quad::map([&](int lane) { return float(q.qy + (lane >> 1)) + 0.5f; }),
                               Quad::map([&](int lane) { return q.z[lane]; }), Quad::map([&](int lane) { return inv_w[lane]; }));
    in.front_facing = t.front_facing;
    in.live = q.live;
    LaneOut<Quad> lout;
    lout.depth = in.frag_coord.z;
    lane_form<V>(fs)(in, lout);
    for (int lane = 0; lane < 4; ++lane) {
        out[lane] = fragment_out(lout, lane);
        out[lane].depth = lout.depth[lane];
        out[lane].discarded = lout.discarded[lane];
    }
    stats.fragments_shaded += static_cast<unsigned>(std::popcount(q.live));
}

// A 4×4 block's covered samples through the stage. fragments_depth_rejected and
// fragments_written count samples; fragments_shaded counts shader invocations (pixels).
template <class V, class FS>
inline void shade_block_samples(const FS& fs, const FragmentContext& c, const SamplePattern& pattern,
                                const TriangleSetup& t, const Plane* planes, int bx, int by, const BlockSamples& cov,
                                PassStats& stats) {
    constexpr bool depth_only = std::is_same_v<FS, DepthOnly>;
    constexpr bool late_depth = !depth_only && (may_discard<FS>() || writes_depth<FS>());
    const int n = pattern.count;
    for (int qi = 0; qi < 4; ++qi) {
        QuadLanes q;
        q.qx = bx + 2 * (qi & 1);
        q.qy = by + 2 * (qi >> 1);
        unsigned smask[4];
        q.live = 0;
        for (int lane = 0; lane < 4; ++lane) {
            smask[lane] = cov.samples[4 * (q.qy - by + (lane >> 1)) + (q.qx - bx + (lane & 1))];
            if (smask[lane]) q.live |= 1u << lane;
        }
        if (!q.live) continue;
        // Centres, for shading; depth per sample, for the tests.
        float zs[4][max_samples];
        for (int lane = 0; lane < 4; ++lane) {
            q.dx[lane] = float(q.qx + (lane & 1)) + 0.5f - t.ref_x;
            q.dy[lane] = float(q.qy + (lane >> 1)) + 0.5f - t.ref_y;
            q.z[lane] = std::clamp(t.depth_at(q.dx[lane], q.dy[lane]), c.zmin, c.zmax);
            q.depth[lane] = nullptr;
            for (unsigned b = smask[lane]; b; b &= b - 1) {
                const int s = std::countr_zero(b);
                const SamplePosition p = pattern.at[std::size_t(s)];
                zs[lane][s] = std::clamp(t.depth_at(q.dx[lane] + p.offset_x(), q.dy[lane] + p.offset_y()), c.zmin,
                                         c.zmax);
            }
        }
        if constexpr (!late_depth) {
            if (c.depth_test) {
                for (int lane = 0; lane < 4; ++lane) {
                    const int x = q.qx + (lane & 1), y = q.qy + (lane >> 1);
                    for (unsigned b = smask[lane]; b; b &= b - 1) {
                        const int s = std::countr_zero(b);
                        if (!depth_test_and_write(c.state.depth.func, c.depth_write, zs[lane][s],
                                                  sample_texel(*c.fb.depth, n, x, y, s))) {
                            ++stats.fragments_depth_rejected;
                            smask[lane] &= ~(1u << s);
                        }
                    }
                    if (!smask[lane]) q.live &= ~(1u << lane);
                }
            }
        }
        if constexpr (depth_only) continue;
        if (!q.live) continue;
        FragmentOut out[4];
        shade_sample_quad<V, FS>(fs, t, planes, q, out, stats);
        for (int lane = 0; lane < 4; ++lane) {
            if (!(q.live & (1u << lane))) continue;
            unsigned m = smask[lane];
            if (c.state.sample_alpha_to_coverage) m &= alpha_coverage_mask(out[lane].color0.a, n);
            if (c.state.sample_alpha_to_one) {  // §17.3.1: every colour output's alpha becomes 1
                out[lane].color0.a = 1.0f;
                for (glm::vec4& e : out[lane].extra_color) e.a = 1.0f;
            }
            const int x = q.qx + (lane & 1), y = q.qy + (lane >> 1);
            for (unsigned b = m; b; b &= b - 1) {
                const int s = std::countr_zero(b);
                float* depth = c.depth_test ? &sample_texel(*c.fb.depth, n, x, y, s) : nullptr;
                output_fragment<FS, BlendPath::general>(c, x * n + s, y, zs[lane][s], depth, out[lane], stats);
            }
        }
    }
}

}  // namespace detail

// Whether shader FS may draw into multisample framebuffers (FS::multisample, pipeline/shader.h).
// Only those shaders get this stage compiled: it is a fragment stage of its own, and the
// built-in scenes render single-sampled.
template <class FS>
constexpr bool multisample_shader() {
    if constexpr (requires { FS::multisample; })
        return FS::multisample;
    else
        return false;
}

// The tile function of a draw into a multisample framebuffer (fb.samples > 1).
template <class V, class FS>
void rasterize_tile_samples(const BinnedDraw& draw, const Framebuffer& fb, const PixelRect& tile,
                            const std::uint32_t* triangle_ids, std::size_t count, PassStats& stats) {
    const FS& fs = *static_cast<const FS*>(draw.fragment_shader.get());
    const detail::FragmentContext ctx = detail::make_context<FS>(fb, draw.state);
    const SamplePattern pattern = sample_pattern(fb.samples);
    PassStats local;
    for (std::size_t k = 0; k < count; ++k) {
        const TriangleSetup& t = draw.triangles[triangle_ids[k]];
        const Plane* planes = draw.planes.data() + static_cast<std::size_t>(triangle_ids[k]) * varying_count<V>;
        rasterize_area_samples(t, pattern, tile, [&](int bx, int by, const BlockSamples& cov) {
            detail::shade_block_samples<V, FS>(fs, ctx, pattern, t, planes, bx, by, cov, local);
        });
    }
    stats += local;
}

}  // namespace rk
