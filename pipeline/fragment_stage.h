// The fragment stage of a draw call, run per 64×64 tile (docs/pipeline.md, the second half of a draw):
//   coverage (4×4 blocks) → per group of lanes: positions and depth → early depth test (when the
//   shader allows) → interpolation → fragment shading → discard → late depth test → blend unit →
//   colour attachments.
// Templated on the varyings and the fragment shader, so the shader is inlined into the loop.
//
// There is one body, shade_lanes<L>, written once for a lane type L, and every draw runs it:
// lane shaders directly, per-fragment and quad shaders through their adapters
// (pipeline/shader_adapters.h), depth-only passes without shading. With L = Quad it shades one
// 2×2 quad at a time — the readable reference; with L = Pack eight lanes (two rows of a 4×4
// block, two quads) at once — the path that runs. Lanes come in whole quads so that shaders can
// take derivatives (raster/lane_derivatives.h). Both evaluate the same IEEE operations per
// fragment, so their frames are bit-identical (tests/test_lane_paths.cpp renders every scene both
// ways); `RASTERKIT_REFERENCE_LANES=1` in the environment, or set_reference_lanes(true), makes
// draws recorded afterwards take the reference. Fragments of one triangle never share a pixel, so
// shading them in any order, or together, leaves the same framebuffer. The multisample stage
// (pipeline/multisample_stage.h) is this body with per-sample coverage and depth (SampleLanes).
#pragma once

#include "pipeline/binned_draw.h"
#include "pipeline/blend_path.h"
#include "pipeline/fragment_trace.h"
#include "pipeline/pixel_trace.h"
#include "pipeline/shader.h"
#include "pipeline/shader_adapters.h"
#include "raster/pack_pixels.h"
#include "raster/blend.h"
#include "raster/coverage.h"
#include "raster/depth.h"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cstdlib>
#include <cstring>
#include <type_traits>

namespace rk {

namespace detail {

// What stays the same for every fragment of a draw inside one tile.
struct FragmentContext {
    const Framebuffer& fb;
    const RenderState& state;
    bool depth_test, depth_write;
    float zmin, zmax;
    bool write_color;  // attachment 0 and the extra ones are written at all
    int extra_color;   // extra colour attachment slots in use (multiple render targets)
    int width, height; // the framebuffer's size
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
                           fb.extra_color_count(),
                           fb.width(),
                           fb.height()};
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

// ---- The lane path ------------------------------------------------------------------------------

// Plane::at for lanes: a0 + dadx·dx + dady·dy, in that order.
template <class L>
[[gnu::always_inline]] inline L plane_at(const Plane& p, L dx, L dy) {
    return L(p.a0) + L(p.dadx) * dx + L(p.dady) * dy;
}

// std::clamp(v, lo, hi) = v < lo ? lo : hi < v ? hi : v, per lane.
template <class L>
[[gnu::always_inline]] inline L clamp_lanes(L v, float lo, float hi) {
    return select(v < L(lo), L(lo), select(L(hi) < v, L(hi), v));
}

// The pixels of lane group g of the 4×4 block at (bx, by). Lane i of a group is pixel (x(i), y(i))
// and bit p of the block's coverage mask is its pixel (bx + p mod 4, by + p div 4):
//   Quad: 4 groups, the block's 2×2 quads (g = 0 1 / 2 3 from the bottom left), lane i at
//         (qx + i mod 2, qy + i div 2);
//   Pack: 2 groups of two rows, lane i at (bx + i mod 4, by + 2g + i div 4), i.e. two quads.
template <class L>
struct LaneGroup {
    static constexpr int width = lane_width<L>;
    static constexpr int count = 16 / width;
    static_assert(width == 4 || width == 8, "a lane group is one quad or two");
    int bx, by, g;
    // The lane's offset from (bx, by) in x and y.
    [[gnu::always_inline]] static constexpr int lane_dx(int g, int i) {
        return width == 4 ? 2 * (g & 1) + (i & 1) : i & 3;
    }
    [[gnu::always_inline]] static constexpr int lane_dy(int g, int i) {
        return width == 4 ? 2 * (g >> 1) + (i >> 1) : 2 * g + (i >> 2);
    }
    [[gnu::always_inline]] int x(int i) const { return bx + lane_dx(g, i); }
    [[gnu::always_inline]] int y(int i) const { return by + lane_dy(g, i); }
    [[gnu::always_inline]] unsigned bits(std::uint16_t mask) const {
        if constexpr (width == 4) {
            const unsigned shift = 8 * (g >> 1) + 2 * (g & 1);
            return ((mask >> shift) & 3u) | (((mask >> (shift + 4)) & 3u) << 2);
        } else {
            return (mask >> (g * width)) & ((1u << width) - 1u);
        }
    }
    // Pixel centres x + ½, y + ½ per lane.
    [[gnu::always_inline]] L centre_x() const {
        if constexpr (width == 4)
            return L::map([&](int i) { return float(x(i)) + 0.5f; });
        else
            return (L(float(bx)) + select(lane_index() < L(4.0f), lane_index(), lane_index() - L(4.0f))) + L(0.5f);
    }
    [[gnu::always_inline]] L centre_y() const {
        if constexpr (width == 4)
            return L::map([&](int i) { return float(y(i)) + 0.5f; });
        else
            return (L(float(by + 2 * g)) + select(lane_index() < L(4.0f), L(0.0f), L(1.0f))) + L(0.5f);
    }
    template <class T>
    [[gnu::always_inline]] T* row_at(Image2D<T>& image, int row) const {
        return image.row(by + 2 * g + row) + bx;
    }
    // A depth-buffer value per lane (the lanes in `bits`; a quad may reach past the framebuffer's
    // edge, the others read 0), and its write where `m` is set.
    [[gnu::always_inline]] L load(Image2D<float>& image, unsigned bits) const {
        if constexpr (width == 4)
            return L::map([&](int i) { return bits >> i & 1u ? image.at(x(i), y(i)) : 0.0f; });
        else
            return Pack::load_rows(row_at(image, 0), row_at(image, 1));
    }
    [[gnu::always_inline]] void store(Image2D<float>& image, Mask<L> m, L v, L old) const {
        if constexpr (width == 4) {
            for (int i = 0; i < width; ++i)
                if (m[i]) image.at(x(i), y(i)) = v[i];
        } else {
            if (any(m)) select(m, v, old).store_rows(row_at(image, 0), row_at(image, 1));
        }
    }
};

// One lane of a LaneOut as a FragmentOut, for the per-fragment colour output.
template <class L>
FragmentOut fragment_out(const LaneOut<L>& out, int i) {
    FragmentOut o;
    o.color0 = lane(out.color0, i);
    o.color1 = lane(out.color1, i);
    for (int k = 0; k < max_extra_draw_buffers; ++k) o.extra_color[k] = lane(out.extra_color[k], i);
    return o;
}

// The blend path's expression for lanes (blend_float_path for a specialised path, GL's
// equation with the state's factors written out).
template <BlendPath P, class V4, class L>
[[gnu::always_inline]] inline V4 blend_lanes(const V4& s, const V4& d) {
    if constexpr (P == BlendPath::replace)
        return s;
    else if constexpr (P == BlendPath::additive)
        return s * L(1.0f) + d * L(1.0f);
    else if constexpr (P == BlendPath::premultiplied_over)
        return s * L(1.0f) + d * (L(1.0f) - s.w);
    else
        return s * s.w + d * (L(1.0f) - s.w);
}

// The same expression on pixels in their own layout (PixelPacks: whole pixels, channels in
// memory order), each channel with its own pixel's source alpha: per channel the operations and
// their order are blend_lanes', so the results are its bits.
template <BlendPath P>
[[gnu::always_inline]] inline Pack blend_pixels(Pack s, Pack d) {
    if constexpr (P == BlendPath::replace)
        return s;
    else if constexpr (P == BlendPath::additive)
        return s * Pack(1.0f) + d * Pack(1.0f);
    else if constexpr (P == BlendPath::premultiplied_over)
        return s * Pack(1.0f) + d * (Pack(1.0f) - alpha_broadcast(s));
    else
        return s * alpha_broadcast(s) + d * (Pack(1.0f) - alpha_broadcast(s));
}

// Whether eight lanes can write their colour through the packs: a specialised blend path into a
// float or RGBA8 target, no extra draw buffers. Decided once per tile (packed_output below).
template <BlendPath P>
bool packed_output(const FragmentContext& c) {
    return P != BlendPath::general && c.extra_color == 0 && (c.fb.color || (c.fb.color8 && !c.fb.srgb8));
}

// Stage: colour output of the live lanes (`bits`) of a group: through the packs when `Packed`
// (packed_output holds), else lane by lane with write_color, the one-fragment stage. The two are
// separate instantiations so that the packed one keeps the lanes' outputs in registers.
template <BlendPath P, bool Packed, class L>
[[gnu::always_inline]] inline void write_color_lanes(const FragmentContext& c, const LaneGroup<L>& grp, unsigned bits,
                                                     const LaneOut<L>& out) {
    if constexpr (std::is_same_v<L, Pack> && P != BlendPath::general && Packed) {
        if (c.fb.color) {
            glm::vec4* r0 = grp.row_at(*c.fb.color, 0);
            glm::vec4* r1 = grp.row_at(*c.fb.color, 1);
            const PixelPacks s = to_pixel_layout(out.color0);
            const PixelPacks d = load_pixels(r0, r1);
            PixelPacks v;
            for (int k = 0; k < 4; ++k) v.p[k] = blend_pixels<P>(s.p[k], d.p[k]);
            store_pixels(r0, r1, bits == 0xffu ? v : select_pixels(bits, v, d));
        } else {
            Rgba8* r0 = grp.row_at(*c.fb.color8, 0);
            Rgba8* r1 = grp.row_at(*c.fb.color8, 1);
            // blend_unorm8_path: clamp the source to [0, 1] (glm::clamp: min(max(x, 0), 1)),
            // decode the destination, blend, encode.
            const auto clamp01 = [](Pack x) { return min(max(x, Pack(0.0f)), Pack(1.0f)); };
            const PackRgba s(clamp01(out.color0.x), clamp01(out.color0.y), clamp01(out.color0.z),
                             clamp01(out.color0.w));
            const PackRgba d = load_rgba8_rows(r0, r1);
            const PackRgba v = P == BlendPath::replace ? s : blend_lanes<P, PackRgba, Pack>(s, d);
            store_rgba8_rows(r0, r1, bits == 0xffu ? v : select<Pack>(PackMask::from_bits(bits), v, d));
        }
        return;
    }
    for (unsigned b = bits; b; b &= b - 1) {
        const int i = std::countr_zero(b);
        write_color<P>(c, grp.x(i), grp.y(i), fragment_out(out, i));
    }
}

// TriangleSetup::depth_at for lanes, then the clamp to the depth range [zmin, zmax].
template <class L>
[[gnu::always_inline]] inline L depth_at_lanes(const FragmentContext& c, const TriangleSetup& t, L dx, L dy) {
    const L d = plane_at(t.z, dx, dy);
    return clamp_lanes(select(d < L(t.z_min), L(t.z_min), select(d > L(t.z_max), L(t.z_max), d)) + L(t.z_offset),
                       c.zmin, c.zmax);
}

// Single-sample coverage and depth of a lane group: each lane is one pixel, tested at its centre.
// The multisample stage has the same interface with a depth per sample (SampleLanes,
// pipeline/multisample_stage.h); shade_lanes is written once against it.
template <class L>
struct PixelLanes {
    Mask<L> live;
    unsigned bits;  // = live: the lanes still in the stage
    L z;
    // GL §17.3.5: the depth test (and write) of the live lanes; false when none passed. `seen`
    // receives (fragment depth, stored depth, lanes passed): the trace policy's hook.
    template <class Seen>
    [[gnu::always_inline]] bool depth_test(const FragmentContext& c, const LaneGroup<L>& grp, PassStats& stats,
                                           Seen&& seen) {
        const L stored = grp.load(*c.fb.depth, bits);
        const Mask<L> pass = live & depth_compare<L>(c.state.depth.func, z, stored);
        if (c.depth_write) grp.store(*c.fb.depth, pass, z, stored);
        const unsigned passed = mask_bits(pass);
        seen(z, stored, passed);
        stats.fragments_depth_rejected += static_cast<unsigned>(std::popcount(bits) - std::popcount(passed));
        bits = passed;
        live = pass;
        return bits != 0;
    }
    // Keeps the lanes of `m` (the ones the shader did not discard); false when none is left.
    [[gnu::always_inline]] bool keep(Mask<L> m) {
        live = live & m;
        bits = mask_bits(live);
        return bits != 0;
    }
    [[gnu::always_inline]] void set_depth(L d) { z = d; }  // the shader's gl_FragDepth
    // Alpha to coverage is a multisample operation (§17.3.1): nothing to do with one sample.
    [[gnu::always_inline]] bool alpha_to_coverage(const FragmentContext&, LaneOut<L>&) { return true; }
    template <BlendPath P, bool Packed>
    [[gnu::always_inline]] void write(const FragmentContext& c, const LaneGroup<L>& grp, const LaneOut<L>& out,
                                      PassStats& stats) {
        write_color_lanes<P, Packed, L>(c, grp, bits, out);
        stats.fragments_written += static_cast<unsigned>(std::popcount(bits));
    }
};

// The covered pixels of a lane group, for a single-sample framebuffer.
struct PixelCoverage {
    unsigned bits;
    template <class L>
    [[gnu::always_inline]] PixelLanes<L> lanes(const FragmentContext&, const TriangleSetup&, const LaneGroup<L>&, L,
                                               L, L z) const {
        return {mask_from_bits<L>(bits), bits, z};
    }
};
// The lane group `grp` of a 4×4 block's single-sample coverage mask.
template <class L>
[[gnu::always_inline]] inline PixelCoverage group_coverage(std::uint16_t mask, const LaneGroup<L>& grp) {
    return {grp.bits(mask)};
}

// One group of lanes of a block through the whole fragment stage: position and depth, early
// depth test (when the shader allows), interpolation, shading, discard, alpha to coverage, late
// depth test, colour. Each step is the one-fragment stage's, per lane. `coverage` is the group's
// (PixelCoverage, or SampleCoverage of a multisample framebuffer): it decides what a depth test
// and a colour write are — per pixel, or per sample — while the shader runs once per pixel.
// `trace` is the trace policy (pipeline/pixel_trace.h): NoTrace, whose hooks (`tl`) are empty, or
// FragmentTracer (single-sample passes only).
template <class V, class FS, BlendPath P, bool Packed, class L, class Coverage, class Trace = NoTrace>
[[gnu::always_inline]] inline void shade_lanes(const FS& fs, const FragmentContext& c, const TriangleSetup& t,
                                               const Plane* planes, const LaneGroup<L>& grp, const Coverage& coverage,
                                               PassStats& stats, const Trace& trace = {}) {
    constexpr bool depth_only = std::is_same_v<FS, DepthOnly>;
    constexpr bool late_depth = !depth_only && (may_discard<FS>() || writes_depth<FS>());
    const L cx = grp.centre_x(), cy = grp.centre_y();
    const L dx = cx - L(t.ref_x), dy = cy - L(t.ref_y);
    const L z = depth_at_lanes(c, t, dx, dy);
    auto cov = coverage.lanes(c, t, grp, dx, dy, z);
    [[maybe_unused]] FragmentLaneTrace<L, Trace> tl(trace, c, t, grp, cov.bits);
    tl.depth(z);
    if constexpr (!late_depth)
        if (c.depth_test && !cov.depth_test(c, grp, stats, [&](L zt, L stored, unsigned passed) {
                tl.early(zt, stored, passed);
            }))
            return;
    if constexpr (depth_only) {
        return;
    } else {
        Lanes<V, L> in;
        const L inv_w = plane_at(t.inv_w, dx, dy);
        if constexpr (0 < varying_count<V>) {
            using LV = LaneVaryings<V, L>;
            static_assert(sizeof(LV) == varying_count<V> * sizeof(L), "lane varyings must be the floats of V as L");
            const L w = L(1.0f) / inv_w;
            L f[varying_count<V>];
            for (int k = 0; k < varying_count<V>; ++k) {
                f[k] = plane_at(planes[k], dx, dy);
                if (interpolation_of<V>(k) == Interpolation::smooth) f[k] = f[k] * w;
            }
            std::memcpy(static_cast<void*>(&in.v), f, sizeof(LV));
        }
        in.frag_coord = Vec4<L>(cx, cy, z, inv_w);
        in.front_facing = t.front_facing;
        in.live = cov.bits;
        if constexpr (0 < varying_count<V>)
            tl.inputs(reinterpret_cast<const L*>(&in.v), varying_count<V>, inv_w, t.front_facing);
        LaneOut<L> out;
        out.depth = z;
        tl.shader_begin();
        fs(in, out);
        tl.shader_end(out);
        stats.fragments_shaded += static_cast<unsigned>(std::popcount(cov.bits));
        if constexpr (may_discard<FS>())
            if (!cov.keep(!out.discarded)) return;
        if (!cov.alpha_to_coverage(c, out)) return;
        if constexpr (late_depth) {
            if constexpr (writes_depth<FS>()) cov.set_depth(clamp_lanes(out.depth, c.zmin, c.zmax));
            if (c.depth_test && !cov.depth_test(c, grp, stats, [&](L zt, L stored, unsigned passed) {
                    tl.late(zt, stored, passed);
                }))
                return;
        }
        if (!c.write_color) {
            tl.no_color();
            return;
        }
        tl.before(c);
        cov.template write<P, Packed>(c, grp, out, stats);
        tl.after(c, cov.bits);
    }
}

// A covered 4×4 block through the lane path. The wide instantiation needs the whole block inside
// the framebuffer (it reads and writes two rows of four); a block on a framebuffer edge that is
// not a multiple of 4 takes the reference instantiation, which gives the same result.
// Flattened: the shader, its samplers and the pixel I/O are inlined into one loop body, so the
// lanes' values stay in registers.
template <class V, class FS, BlendPath P, bool Packed, class L, class Block, class Trace = NoTrace>
[[gnu::flatten]] inline void shade_block_lanes(const FS& fs, const FragmentContext& c, const TriangleSetup& t,
                                               const Plane* planes, int bx, int by, const Block& block,
                                               PassStats& stats, const Trace& trace = {}) {
    if constexpr (!std::is_same_v<L, Quad>) {
        if (bx + block_size > c.width || by + block_size > c.height) {
            shade_block_lanes<V, FS, P, false, Quad, Block, Trace>(fs, c, t, planes, bx, by, block, stats, trace);
            return;
        }
    }
    for (int g = 0; g < LaneGroup<L>::count; ++g) {
        const LaneGroup<L> grp{bx, by, g};
        const auto coverage = group_coverage(block, grp);
        if (coverage.bits)
            shade_lanes<V, FS, P, Packed, L, std::decay_t<decltype(coverage)>, Trace>(fs, c, t, planes, grp, coverage,
                                                                                       stats, trace);
    }
}

// A fully covered 16×16 square (rasterize_area's emit_square) through the lane path: the sixteen
// blocks of shade_block_lanes with full masks, in one flattened function, so that what is the same
// for every lane group of the square — a uniform colour and its transpose to the pixel layout — is
// computed once per square, and no call is made per block. The square lies inside the tile, so
// inside the framebuffer.
template <class V, class FS, BlendPath P, bool Packed, class L>
[[gnu::flatten]] inline void shade_square_lanes(const FS& fs, const FragmentContext& c, const TriangleSetup& t,
                                                const Plane* planes, int x16, int y16, PassStats& stats) {
    constexpr unsigned all_lanes = (1u << lane_width<L>) - 1u;
    const auto run = [&](const FS& shader) {
        for (int by = y16; by < y16 + 16; by += block_size)
            for (int bx = x16; bx < x16 + 16; bx += block_size)
                for (int g = 0; g < LaneGroup<L>::count; ++g)
                    shade_lanes<V, FS, P, Packed, L>(shader, c, t, planes, LaneGroup<L>{bx, by, g},
                                                     PixelCoverage{all_lanes}, stats);
    };
    // A small shader is copied to the stack first: the compiler then knows that the colour
    // stores cannot change its uniforms (floats, like the pixels), and computes what depends
    // only on them once per square instead of once per lane group.
    if constexpr (std::is_trivially_copyable_v<FS> && sizeof(FS) <= 128) {
        const FS local = fs;
        run(local);
    } else {
        run(fs);
    }
}

}  // namespace detail

// Whether draws recorded from now on take the reference (one-fragment) instantiation of the lane
// path; false unless RASTERKIT_REFERENCE_LANES=1 is set in the environment.
inline std::atomic<bool>& reference_lanes_flag() {
    static std::atomic<bool> flag{[] {
        const char* e = std::getenv("RASTERKIT_REFERENCE_LANES");
        return e && e[0] == '1';
    }()};
    return flag;
}
inline void set_reference_lanes(bool on) { reference_lanes_flag().store(on); }
inline bool reference_lanes() { return reference_lanes_flag().load(); }

// The tile function of a draw. L is the lane type of the lane path (used when FS is lane-generic
// or DepthOnly): Pack runs, float is the reference.
inline constexpr std::size_t prefetch_distance = 4;  // triangles ahead

// Trace = FragmentTracer: the traced instantiation (pipeline/pixel_trace.h), for the draw's trace.
template <class V, class FS, BlendPath P = BlendPath::general, class L = Pack, class Trace = NoTrace>
void rasterize_tile(const BinnedDraw& draw, const Framebuffer& fb, const PixelRect& tile,
                    const std::uint32_t* triangle_ids, std::size_t count, PassStats& stats) {
    // The shader in the lane form: itself, or the adapter of a per-fragment or quad shader.
    const auto& fs = lane_form<V>(*static_cast<const FS*>(draw.fragment_shader.get()));
    Trace trace{};
    if constexpr (Trace::enabled) trace = FragmentTracer{draw.trace.get(), draw.triangles.data()};
    using LFS = std::remove_cvref_t<decltype(fs)>;
    const detail::FragmentContext ctx = detail::make_context<FS>(fb, draw.state);
    // Counted on this function's stack and added once at the end, so the counters can live in
    // registers in the loops below.
    PassStats local;
    const auto run = [&](auto packed) {
        for (std::size_t n = 0; n < count; ++n) {
            // The records of a tile's triangles lie anywhere in the draw's storage (random order
            // for scattered small triangles): fetch the ones a few steps ahead into the cache.
            if (n + prefetch_distance < count) {
                const std::uint32_t ahead = triangle_ids[n + prefetch_distance];
                const char* record = reinterpret_cast<const char*>(&draw.triangles[ahead]);
                __builtin_prefetch(record);
                __builtin_prefetch(record + 64);
                if constexpr (0 < varying_count<V>) {  // first and last byte: they may straddle a line
                    const Plane* p = draw.planes.data() + static_cast<std::size_t>(ahead) * varying_count<V>;
                    __builtin_prefetch(p);
                    __builtin_prefetch(reinterpret_cast<const char*>(p + varying_count<V>) - 1);
                }
            }
            const TriangleSetup& t = draw.triangles[triangle_ids[n]];
            const Plane* planes = draw.planes.data() + static_cast<std::size_t>(triangle_ids[n]) * varying_count<V>;
            constexpr bool packed_out = decltype(packed)::value;
            rasterize_area(
                t, tile,
                [&](int bx, int by, std::uint16_t mask) {
                    detail::shade_block_lanes<V, LFS, P, packed_out, L, std::uint16_t, Trace>(fs, ctx, t, planes, bx, by, mask, local,
                                                                              trace);
                },
                [&](int x16, int y16) {
                    // Whole squares pay for float targets (measured on W1, docs/performance.md);
                    // for RGBA8 the per-block calls were faster (the flattened square's body
                    // ran out of registers), so those keep them.
                    if (packed_out && ctx.fb.color) {
                        detail::shade_square_lanes<V, LFS, P, packed_out, L>(fs, ctx, t, planes, x16, y16, local);
                        return;
                    }
                    for (int by = y16; by < y16 + 16; by += block_size)
                        for (int bx = x16; bx < x16 + 16; bx += block_size)
                            detail::shade_block_lanes<V, LFS, P, packed_out, L, std::uint16_t, Trace>(
                                fs, ctx, t, planes, bx, by, full_block_mask, local, trace);
                });
        }
    };
    // The packed instantiation exists only where it can run (eight lanes, a specialised blend
    // path): the reference lanes and the general path compile one loop, not two equal ones.
    if constexpr (std::is_same_v<L, Pack> && P != BlendPath::general) {
        if (detail::packed_output<P>(ctx)) {
            run(std::true_type{});
            stats += local;
            return;
        }
    }
    run(std::false_type{});
    stats += local;
}

}  // namespace rk
