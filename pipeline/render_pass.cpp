#include "pipeline/render_pass.h"

#include "pipeline/binning.h"
#include "raster/coverage.h"

#include <algorithm>
#include <atomic>
#include <thread>

namespace rk {

RenderPass::RenderPass(Framebuffer fb, int threads) : fb_(fb) {
    fb_.validate();
    threads_ = threads > 0 ? threads : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
    tiles_x_ = (fb_.width() + tile_size - 1) / tile_size;
    tiles_y_ = (fb_.height() + tile_size - 1) / tile_size;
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
    return s;
}

void RenderPass::record(std::unique_ptr<BinnedDraw> draw) {
    if (!draw->triangles.empty()) draws_.push_back(std::move(draw));
}

std::unique_ptr<BinnedDraw> RenderPass::take_spare_draw() {
    if (spare_.empty()) return std::make_unique<BinnedDraw>();
    std::unique_ptr<BinnedDraw> d = std::move(spare_.back());
    spare_.pop_back();
    return d;
}

void RenderPass::clear(const glm::vec4& color, float depth) {
    clear_color(color);
    clear_depth(depth);
}

void RenderPass::clear_color(const glm::vec4& color) {
    finish();
    if (fb_.color) fb_.color->fill(color);
    // Fixed-point targets store the clamped, rounded value; sRGB targets encode it (§17.4.3 / §17.3.7).
    if (fb_.color8) fb_.color8->fill(fb_.srgb8 ? linear_to_srgb8_alpha8(color) : vec4_to_rgba8(color));
}

void RenderPass::clear_depth(float depth) {
    finish();
    if (fb_.depth) fb_.depth->fill(std::clamp(depth, 0.0f, 1.0f));
}

void RenderPass::finish() {
    if (draws_.empty()) return;
    const auto start = std::chrono::steady_clock::now();
    const int tiles = tiles_x_ * tiles_y_;
    std::atomic<int> next{0};
    const int workers = std::min(threads_, tiles);
    std::vector<PassStats> worker_stats(static_cast<std::size_t>(workers));

    // Workers take whole tiles from a shared counter; inside a tile, draws and their
    // triangles run in submission order.
    const auto work = [&](PassStats& result) {
        PassStats stats;  // on this worker's stack: no cache line shared with another worker
        for (int t; (t = next.fetch_add(1, std::memory_order_relaxed)) < tiles;) {
            const int tx = t % tiles_x_, ty = t / tiles_x_;
            const PixelRect rect{tx * tile_size, ty * tile_size, std::min((tx + 1) * tile_size, fb_.width()),
                                 std::min((ty + 1) * tile_size, fb_.height())};
            for (const auto& d : draws_) {
                const std::uint32_t b = d->tile_begin[t], e = d->tile_begin[t + 1];
                if (b != e) d->rasterize_tile(*d, fb_, rect, d->tile_triangles.data() + b, e - b, stats);
            }
        }
        result = stats;
    };
    if (workers == 1) {
        work(worker_stats[0]);
    } else {
        std::vector<std::thread> pool;
        for (int i = 1; i < workers; ++i) pool.emplace_back(work, std::ref(worker_stats[i]));
        work(worker_stats[0]);
        for (auto& th : pool) th.join();
    }
    for (const PassStats& s : worker_stats) stats_ += s;
    for (auto& d : draws_) {
        d->triangles.clear();  // keeps the capacity for the next frame
        d->planes.clear();
        d->tile_triangles.clear();
        d->fragment_shader.reset();
        spare_.push_back(std::move(d));
    }
    draws_.clear();
    stats_.raster_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace rk
