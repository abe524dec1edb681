// A render pass: a sequence of draw calls into one framebuffer, rendered tile by tile.
//
//   RenderPass pass(fb);
//   pass.clear(glm::vec4(0), 1.0f);
//   pass.draw(vertices, indices, vertex_shader, fragment_shader, state);   // geometry + binning
//   ...
//   pass.finish();   // every tile runs its triangles, draw by draw, in submission order
//
// draw() runs the geometry stage at once (vertex shading, clipping, setup, binning into 64×64
// tiles), on all the pass's workers, in batches whose bins are merged in submission order
// (pipeline/geometry_stage.h); finish() runs the fragment stage tile by tile. A tile is owned by
// one worker thread at a time and processes its triangles in submission order, so the output
// is bit-identical for any thread count. The framebuffer is complete only after finish(); a
// pass can then record and finish the next frame, reusing its storage.
//
// A clear, like a draw, takes effect in finish(): each tile fills its own rectangle just before
// its first draw, while the rectangle is in the cache (as llvmpipe clears per tile), instead of a
// separate pass over the whole attachment that the tiles then read back from memory. The texels
// written are the same, so the frame is too.
#pragma once

#include "pipeline/binning.h"
#include "pipeline/depth_only_stage.h"
#include "pipeline/fragment_stage.h"
#include "pipeline/geometry_stage.h"
#include "pipeline/multisample_stage.h"
#include "pipeline/pixel_trace.h"
#include "pipeline/render_state.h"
#include "pipeline/shader.h"
#include "pipeline/stats.h"
#include "pipeline/thread_pool.h"
#include "pipeline/tile_function.h"
#include "raster/framebuffer.h"

#include <chrono>
#include <cstdint>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <typeinfo>
#include <vector>

namespace rk {

class RenderPass {
public:
    // threads = 0: one worker per hardware thread.
    explicit RenderPass(Framebuffer fb, int threads = 0);
    ~RenderPass() = default;  // draws recorded but never finished are dropped, not rendered
    RenderPass(const RenderPass&) = delete;
    RenderPass& operator=(const RenderPass&) = delete;

    // glClear of the whole colour and/or depth attachment (draws recorded before it are
    // finished first, so order is kept; the clear itself is applied by the next finish()).
    void clear(const glm::vec4& color, float depth = 1.0f);
    void clear_color(const glm::vec4& color);
    void clear_depth(float depth);

    // Records one draw call: triangles from `indices` (three per triangle; empty = vertices
    // 0,1,2, 3,4,5, ...). Throws std::out_of_range for an index past the vertices.
    template <class Vertex, class VS, class FS>
    void draw(std::span<const Vertex> vertices, std::span<const std::uint32_t> indices, const VS& vs,
              const FS& fs, const RenderState& state);

    // Renders everything recorded so far into the framebuffer.
    void finish();

    const PassStats& stats() const { return stats_; }
    // Zeroes the counters: a pass kept from frame to frame reports each frame's on its own.
    void reset_stats() { stats_ = PassStats{}; }
    const Framebuffer& framebuffer() const { return fb_; }

private:
    // draw() while a pixel trace is active and this framebuffer has a target's size
    // (pipeline/pixel_trace.h): the traced geometry and fragment stages.
    template <class Vertex, class VS, class FS>
    void draw_traced(PixelTrace& trace, std::span<const Vertex> vertices, std::span<const std::uint32_t> indices,
                     const VS& vs, const FS& fs, const RenderState& state);
    static std::string shader_label(const char* mangled);
    void end_trace();  // finish(): the traced pass's pixels after it
    RenderState resolve(const RenderState& state) const;
    void record(std::unique_ptr<BinnedDraw> draw);
    // A draw record with its vectors' storage kept from an earlier frame: a pass that renders
    // frame after frame (as a GL context does) allocates and page-faults its bins only once.
    std::unique_ptr<BinnedDraw> take_spare_draw();
    static void release(BinnedDraw& d);  // empties a draw record, keeping its storage
    // The clear values waiting for the next finish(), already in the attachments' formats.
    struct PendingClear {
        bool color = false, depth = false;
        glm::vec4 color_value{0.0f};
        Rgba8 color8_value{};
        float depth_value = 1.0f;
    };
    void clear_rect(const PixelRect& rect);  // the pending clear inside one tile
    void apply_pending_clear();              // the pending clear of the whole framebuffer

    Framebuffer fb_;
    ThreadPool pool_;
    TileGrid grid_;
    GeometryScratch scratch_;
    std::vector<std::unique_ptr<BinnedDraw>> draws_;
    std::vector<std::unique_ptr<BinnedDraw>> spare_;
    PendingClear pending_;
    PassStats stats_;
    int trace_pass_ = -1;  // this pass's number in the active pixel trace until finish(), or −1
    int trace_draws_ = 0;
};

template <class Vertex, class VS, class FS>
void RenderPass::draw(std::span<const Vertex> vertices, std::span<const std::uint32_t> indices, const VS& vs,
                      const FS& fs, const RenderState& state) {
    using V = typename VS::Varyings;
    if (fb_.samples == 1)  // one read per draw call: the normal path has no check per fragment
        if (PixelTrace* trace = active_pixel_trace().load(std::memory_order_relaxed)) [[unlikely]]
            if (!trace->targets_of(fb_).empty()) return draw_traced(*trace, vertices, indices, vs, fs, state);
    const auto start = std::chrono::steady_clock::now();
    std::unique_ptr<BinnedDraw> d = take_spare_draw();
    d->state = resolve(state);
    d->varying_count = varying_count<V>;
    d->fragment_shader = std::make_shared<const FS>(fs);
    stats_.samples = std::max(stats_.samples, std::uint32_t(fb_.samples));
    // One fragment stage per blend path, lane type and sample count (pipeline/tile_function.h),
    // picked here once for the whole draw. The multisample stage is compiled only for the
    // shaders that declare it.
    if constexpr (!multisample_shader<FS>())
        if (fb_.samples > 1)
            throw std::logic_error("RenderPass::draw: a multisample framebuffer needs a fragment shader that declares "
                                   "`static constexpr bool multisample = true` (pipeline/shader.h)");
    const BlendPath path = fb_.color || fb_.color8 ? classify_blend(d->state.blend) : BlendPath::general;
    d->rasterize_tile = tile_function<V, FS>(path, fb_.samples > 1);
    if (!specialised_blend_paths<FS>().contains(path)) ++stats_.draws_general_blend;
    if constexpr (std::is_same_v<FS, DepthOnly>)  // a light pass: whole 4×4 blocks in one register
        if (fb_.samples == 1)
            if (const BinnedDraw::TileFunction f = depth_only_tile_function()) d->rasterize_tile = f;
    run_geometry_stage(vertices, indices, vs, d->state, draw_region(d->state, fb_.width(), fb_.height()), grid_,
                       !std::is_same_v<FS, DepthOnly>, pool_, scratch_, *d, stats_);
    stats_.geometry_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    record(std::move(d));
}

template <class Vertex, class VS, class FS>
void RenderPass::draw_traced(PixelTrace& trace, std::span<const Vertex> vertices,
                             std::span<const std::uint32_t> indices, const VS& vs, const FS& fs,
                             const RenderState& state) {
    using V = typename VS::Varyings;
    std::unique_ptr<BinnedDraw> d = take_spare_draw();
    d->state = resolve(state);
    d->varying_count = varying_count<V>;
    d->fragment_shader = std::make_shared<const FS>(fs);
    if (trace_pass_ < 0) {
        trace_pass_ = trace.begin_pass(fb_);
        trace_draws_ = 0;
    }
    auto t = std::make_shared<DrawTrace>();
    t->trace = &trace;
    t->pass = trace_pass_;
    t->draw = trace_draws_++;
    t->targets = trace.targets_of(fb_);
    for (int k : t->targets) t->pixels.emplace_back(trace.targets()[std::size_t(k)].x, trace.targets()[std::size_t(k)].y);
    trace.begin_draw(t->pass, shader_label(typeid(FS).name()), d->state, std::is_same_v<FS, DepthOnly>,
                     varying_count<V>);
    d->trace = t;
    // The reference lanes and the general blend unit: the normal path's bits, one loop for all states.
    d->rasterize_tile = &rasterize_tile<V, FS, BlendPath::general, Quad, FragmentTracer>;
    run_geometry_stage<Vertex, VS, GeometryTracer>(vertices, indices, vs, d->state,
                                                   draw_region(d->state, fb_.width(), fb_.height()), grid_,
                                                   !std::is_same_v<FS, DepthOnly>, pool_, scratch_, *d, stats_);
    record(std::move(d));
}

}  // namespace rk
