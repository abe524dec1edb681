// The fragment stage into a multisample framebuffer (OpenGL 4.5 §14.3.1 "Multisampling", §17.3
// per-fragment operations applied per sample). It is the single-sample stage's body, shade_lanes
// (pipeline/fragment_stage.h), instantiated with a coverage that is per sample
// (SampleCoverage below): the same lanes, interpolation, shader call, discard and blend paths, and
// only what multisampling changes:
//   coverage  — per sample (raster/multisample_coverage.h); a pixel with ≥ 1 covered sample
//               makes one fragment (a live lane);
//   depth     — window depth interpolated at each sample's position, the depth test and write per
//               sample, in lanes (early, before shading, when the shader can neither discard nor
//               write depth — §14.9 — otherwise after it);
//   shading   — the fragment shader runs ONCE per fragment, at the pixel centre, as GL does
//               without sample shading (§14.3.1.1: with SAMPLE_SHADING off "a single set of
//               colour values" per fragment); gl_FragCoord.z is the centre's depth;
//   alpha to coverage (§17.3.1, when RenderState::sample_alpha_to_coverage) — the fragment's
//               alpha becomes a sample mask ANDed with its coverage (alpha_coverage_mask),
//               then, with RenderState::sample_alpha_to_one, every output's alpha becomes 1;
//   output    — the shader's colour goes to every covered sample that passed the depth test,
//               blended per sample with that sample's destination through the draw's blend path
//               (pipeline/blend_path.h: a specialised one where the shader declares it).
// Like the single-sample stage it runs with L = Pack (eight lanes, two quads) and has its
// reference instantiation L = Quad; tests/test_lane_paths.cpp compares the two.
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

// The depth-buffer texel of sample s of pixel (x, y): interleaved samples (raster/framebuffer.h).
inline float& sample_texel(Image2D<float>& image, int samples, int x, int y, int s) {
    return image.at(x * samples + s, y);
}

// Multisample coverage and depth of a lane group (the interface of PixelLanes,
// pipeline/fragment_stage.h): per sample s, the lanes whose sample s is covered (and passed the
// tests so far) and the depth at that sample's position.
template <class L>
struct SampleLanes {
    static constexpr int width = lane_width<L>;
    int n;                        // samples per pixel
    unsigned bits;                // lanes with at least one sample left
    unsigned covered[max_samples];  // bit i: lane i's sample s is still in the stage
    L z[max_samples];

    [[gnu::always_inline]] void update_bits() {
        bits = 0;
        for (int s = 0; s < n; ++s) bits |= covered[s];
    }
    // GL §17.3.5 per sample; false when no sample passed. Multisample passes are not traced
    // (rasterkit explain traces single-sample passes), so the trace hook is not called.
    template <class Seen>
    [[gnu::always_inline]] bool depth_test(const FragmentContext& c, const LaneGroup<L>& grp, PassStats& stats, Seen&&) {
        Image2D<float>& depth = *c.fb.depth;
        for (int s = 0; s < n; ++s) {
            const unsigned m = covered[s];
            if (!m) continue;
            const L stored = make_lanes<L>(
                [&](int i) { return m >> i & 1u ? sample_texel(depth, n, grp.x(i), grp.y(i), s) : 0.0f; });
            const unsigned passed = m & mask_bits(depth_compare<L>(c.state.depth.func, z[s], stored));
            if (c.depth_write)
                for (unsigned b = passed; b; b &= b - 1) {
                    const int i = std::countr_zero(b);
                    sample_texel(depth, n, grp.x(i), grp.y(i), s) = lane(z[s], i);
                }
            stats.fragments_depth_rejected += static_cast<unsigned>(std::popcount(m) - std::popcount(passed));
            covered[s] = passed;
        }
        update_bits();
        return bits != 0;
    }
    [[gnu::always_inline]] bool keep(Mask<L> m) {
        const unsigned k = mask_bits(m);
        for (int s = 0; s < n; ++s) covered[s] &= k;
        update_bits();
        return bits != 0;
    }
    // gl_FragDepth is the depth of every sample of the fragment.
    [[gnu::always_inline]] void set_depth(L d) {
        for (int s = 0; s < n; ++s) z[s] = d;
    }
    // §17.3.1, before the (late) depth test; false when no sample is left.
    [[gnu::always_inline]] bool alpha_to_coverage(const FragmentContext& c, LaneOut<L>& out) {
        if (c.state.sample_alpha_to_coverage) {
            for (unsigned b = bits; b; b &= b - 1) {
                const int i = std::countr_zero(b);
                const unsigned a = alpha_coverage_mask(lane(out.color0.w, i), n);
                for (int s = 0; s < n; ++s)
                    if (!(a >> s & 1u)) covered[s] &= ~(1u << i);
            }
            update_bits();
        }
        if (c.state.sample_alpha_to_one) {  // every colour output's alpha becomes 1
            out.color0.w = L(1.0f);
            for (Vec4<L>& e : out.extra_color) e.w = L(1.0f);
        }
        return bits != 0;
    }
    // Each live lane's colour into each of its samples, blended with that sample (path P).
    template <BlendPath P, bool>
    [[gnu::always_inline]] void write(const FragmentContext& c, const LaneGroup<L>& grp, const LaneOut<L>& out,
                                      PassStats& stats) {
        for (unsigned b = bits; b; b &= b - 1) {
            const int i = std::countr_zero(b);
            const FragmentOut o = fragment_out(out, i);
            const int x = grp.x(i), y = grp.y(i);
            for (int s = 0; s < n; ++s)
                if (covered[s] >> i & 1u) {
                    write_color<P>(c, x * n + s, y, o);
                    ++stats.fragments_written;
                }
        }
    }
};

// A 4×4 block's covered samples, and the pattern they come from.
struct SampleBlock {
    const BlockSamples& cov;
    const SamplePattern& pattern;
};

// The covered samples of a lane group: the lanes' sample masks (pixels with none are helpers).
struct SampleCoverage {
    const SampleBlock& block;
    unsigned bits;  // lanes with a covered sample
    template <class L>
    [[gnu::always_inline]] SampleLanes<L> lanes(const FragmentContext& c, const TriangleSetup& t,
                                                const LaneGroup<L>& grp, L dx, L dy, L) const {
        SampleLanes<L> r;
        r.n = block.pattern.count;
        r.bits = bits;
        for (int s = 0; s < r.n; ++s) r.covered[s] = 0;
        for (unsigned b = bits; b; b &= b - 1) {
            const int i = std::countr_zero(b);
            const unsigned m = block.cov.samples[4 * LaneGroup<L>::lane_dy(grp.g, i) + LaneGroup<L>::lane_dx(grp.g, i)];
            for (int s = 0; s < r.n; ++s) r.covered[s] |= (m >> s & 1u) << i;
        }
        for (int s = 0; s < r.n; ++s) {
            const SamplePosition p = block.pattern.at[std::size_t(s)];
            r.z[s] = depth_at_lanes(c, t, dx + L(p.offset_x()), dy + L(p.offset_y()));
        }
        return r;
    }
};
template <class L>
[[gnu::always_inline]] inline SampleCoverage group_coverage(const SampleBlock& block, const LaneGroup<L>& grp) {
    return {block, grp.bits(block.cov.pixels)};
}

}  // namespace detail

// The tile function of a draw into a multisample framebuffer (fb.samples > 1), for blend path P
// and lane type L (Pack runs, Quad is the reference), as rasterize_tile is for one sample.
template <class V, class FS, BlendPath P, class L>
void rasterize_tile_samples(const BinnedDraw& draw, const Framebuffer& fb, const PixelRect& tile,
                            const std::uint32_t* triangle_ids, std::size_t count, PassStats& stats) {
    const auto& fs = lane_form<V>(*static_cast<const FS*>(draw.fragment_shader.get()));
    using LFS = std::remove_cvref_t<decltype(fs)>;
    const detail::FragmentContext ctx = detail::make_context<FS>(fb, draw.state);
    const SamplePattern pattern = sample_pattern(fb.samples);
    PassStats local;
    for (std::size_t k = 0; k < count; ++k) {
        const TriangleSetup& t = draw.triangles[triangle_ids[k]];
        const Plane* planes = draw.planes.data() + static_cast<std::size_t>(triangle_ids[k]) * varying_count<V>;
        rasterize_area_samples(t, pattern, tile, [&](int bx, int by, const BlockSamples& cov) {
            detail::shade_block_lanes<V, LFS, P, false, L>(fs, ctx, t, planes, bx, by, detail::SampleBlock{cov, pattern},
                                                           local);
        });
    }
    stats += local;
}

}  // namespace rk
