#include "pipeline/render_pass.h"

#include "pipeline/binning.h"
#include "pipeline/fill_band.h"
#include "raster/coverage.h"

#include <algorithm>
#include <cxxabi.h>
#include <cstdlib>

namespace rk {

RenderPass::RenderPass(Framebuffer fb, int threads) : fb_(fb), pool_(threads) {
    fb_.validate();
    grid_.tiles_x = (fb_.width() + tile_size - 1) / tile_size;
    grid_.tiles_y = (fb_.height() + tile_size - 1) / tile_size;
}

RenderState RenderPass::resolve(const RenderState& state) const {
    RenderState s = state;
    Viewport& vp = s.raster.viewport;
    if (vp.width <= 0 || vp.height <= 0) {
        vp.x = 0;
        vp.y = 0;
        vp.width = fb_.width();
        vp.height = fb_.height();
    }
    // glDepthRange clamps its arguments to [0, 1] (§13.8.1).
    vp.depth_near = std::clamp(vp.depth_near, 0.0f, 1.0f);
    vp.depth_far = std::clamp(vp.depth_far, 0.0f, 1.0f);
    s.raster.samples = fb_.samples;  // rasterization follows the framebuffer (§14.3.1)
    return s;
}

void RenderPass::record(std::unique_ptr<BinnedDraw> draw) {
    if (draw->triangle_count > 0) {
        draws_.push_back(std::move(draw));
        return;
    }
    release(*draw);
    spare_.push_back(std::move(draw));
}

std::unique_ptr<BinnedDraw> RenderPass::take_spare_draw() {
    if (spare_.empty()) return std::make_unique<BinnedDraw>();
    std::unique_ptr<BinnedDraw> d = std::move(spare_.back());
    spare_.pop_back();
    return d;
}

namespace {

// Image2D::fill on all of the pass's workers, in bands of one tile row: a 1920×1080 RGBA32F
// target is 33 MB, which one thread alone writes in about as long as the pass's whole front end
// takes on a small scene. Each band is the same std::fill, so the image is the same.
template <class T>
void fill_parallel(ThreadPool& pool, Image2D<T>& image, const T& value) {
    const int bands = (image.height + tile_size - 1) / tile_size;
    pool.run(bands, [&](int b, int) {
        const int y0 = b * tile_size, y1 = std::min(image.height, y0 + tile_size);
        std::fill(image.row(y0), image.row(y0) + std::size_t(y1 - y0) * std::size_t(image.width), value);
    });
}

}  // namespace

void RenderPass::clear(const glm::vec4& color, float depth) {
    clear_color(color);
    clear_depth(depth);
}

void RenderPass::clear_color(const glm::vec4& color) {
    if (!draws_.empty()) finish();
    pending_.color = fb_.color || fb_.color8;
    pending_.color_value = color;
    // Fixed-point targets store the clamped, rounded value; sRGB targets encode it (§17.4.3 / §17.3.7).
    pending_.color8_value = fb_.srgb8 ? linear_to_srgb8_alpha8(color) : vec4_to_rgba8(color);
}

void RenderPass::clear_depth(float depth) {
    if (!draws_.empty()) finish();
    pending_.depth = fb_.depth != nullptr;
    pending_.depth_value = std::clamp(depth, 0.0f, 1.0f);
}

namespace {

// Fills the pixels [x0, x1) × [y0, y1) of an attachment; a multisample attachment holds
// `samples` texels per pixel side by side in its rows (raster/framebuffer.h).
template <class T>
void fill_rect(Image2D<T>& image, const PixelRect& r, int samples, const T& value) {
    for (int y = r.y0; y < r.y1; ++y) std::fill(image.row(y) + r.x0 * samples, image.row(y) + r.x1 * samples, value);
}

}  // namespace

void RenderPass::clear_rect(const PixelRect& rect) {
    if (pending_.color) {
        if (fb_.color) fill_rect(*fb_.color, rect, fb_.samples, pending_.color_value);
        if (fb_.color8) fill_rect(*fb_.color8, rect, fb_.samples, pending_.color8_value);
    }
    if (pending_.depth) fill_rect(*fb_.depth, rect, fb_.samples, pending_.depth_value);
}

void RenderPass::apply_pending_clear() {
    if (pending_.color) {
        if (fb_.color) fill_parallel(pool_, *fb_.color, pending_.color_value);
        if (fb_.color8) fill_parallel(pool_, *fb_.color8, pending_.color8_value);
    }
    if (pending_.depth) fill_parallel(pool_, *fb_.depth, pending_.depth_value);
    pending_ = PendingClear{};
}

void RenderPass::end_trace() {
    if (trace_pass_ < 0) return;
    if (PixelTrace* trace = active_pixel_trace().load()) trace->end_pass(trace_pass_, fb_);
    trace_pass_ = -1;
}

std::string RenderPass::shader_label(const char* mangled) {
    int status = 0;
    char* name = abi::__cxa_demangle(mangled, nullptr, nullptr, &status);
    std::string label = status == 0 && name ? name : mangled;
    std::free(name);
    for (const std::string noise : {"(anonymous namespace)::", "rk::"})
        for (std::size_t at; (at = label.find(noise)) != std::string::npos;) label.erase(at, noise.size());
    return label;
}

void RenderPass::release(BinnedDraw& d) {
    d.triangles.clear();  // keeps the capacity for the next frame
    d.planes.clear();
    d.triangle_count = 0;
    d.tile_triangles.clear();
    d.fragment_shader.reset();
    d.trace.reset();
}

void RenderPass::finish() {
    if (draws_.empty()) {  // nothing to draw: a pending clear in one pass over each attachment
        apply_pending_clear();
        end_trace();
        return;
    }
    const auto start = std::chrono::steady_clock::now();
    const int tiles = static_cast<int>(grid_.count());
    // One counter set per worker, each on its own cache lines.
    struct alignas(64) WorkerStats {
        PassStats stats;
    };
    std::vector<WorkerStats> worker_stats(static_cast<std::size_t>(pool_.size()));

    // Workers take whole tiles; inside a tile, draws and their triangles run in submission order.
    pool_.run(tiles, [&](int t, int worker) {
        const int tx = t % grid_.tiles_x, ty = t / grid_.tiles_x;
        const PixelRect rect{tx * tile_size, ty * tile_size, std::min((tx + 1) * tile_size, fb_.width()),
                             std::min((ty + 1) * tile_size, fb_.height())};
        PassStats stats;  // on this worker's stack while the tile runs
        // A fill-bound tile (a few large triangles, e.g. full-screen layers) runs in bands: every
        // draw over one band before the next band (fill_band.h says why and when).
        std::size_t triangles = 0;
        for (const auto& d : draws_) triangles += d->tile_begin[std::size_t(t) + 1] - d->tile_begin[std::size_t(t)];
        const int band = fill_band_rows(triangles);
        clear_rect(rect);
        for (int y0 = rect.y0; y0 < rect.y1; y0 += band) {
            const PixelRect part{rect.x0, y0, rect.x1, std::min(y0 + band, rect.y1)};
            for (const auto& d : draws_) {
                const std::uint32_t b = d->tile_begin[std::size_t(t)], e = d->tile_begin[std::size_t(t) + 1];
                if (b != e) d->rasterize_tile(*d, fb_, part, d->tile_triangles.data() + b, e - b, stats);
            }
        }
        worker_stats[std::size_t(worker)].stats += stats;
    });
    pending_ = PendingClear{};
    end_trace();
    for (const WorkerStats& s : worker_stats) stats_ += s.stats;
    // Back to front: take_spare_draw pops the last, so the next frame's first draw gets this
    // frame's first draw's storage, and each draw's records keep the capacity that draw needs.
    for (auto it = draws_.rbegin(); it != draws_.rend(); ++it) {
        release(**it);
        spare_.push_back(std::move(*it));
    }
    draws_.clear();
    stats_.raster_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace rk
