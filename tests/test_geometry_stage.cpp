// The parallel geometry stage: batches on all workers, bins merged in submission order.
//   - a draw of many batches (with clipped triangles that overflow their batch's records) gives
//     the same frame and counters for 1, 2, 3 and 7 threads;
//   - merged bins list every tile's triangles in submission order, whatever order the batches
//     were filled in;
//   - the tile-level reject drops only tiles without a covered pixel, and drops some;
//   - a bad index is reported for the first bad triangle in submission order.
#include "pipeline/render_pass.h"
#include "random_draws.h"

#include "color_triangles.h"

#include <doctest/doctest.h>

#include <random>

using namespace rk;
using namespace rk::test;
using rk::test::random_vec;

namespace {

// Triangles around the view volume: about half of them cross a clip plane (x, y in [-2.5, 2.5]
// against −w ≤ x, y ≤ w with w in [0.5, 1.5]; z too), so clipping makes several pieces of many.
std::vector<Vtx> scattered_triangles(int triangles, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> centre(-1.5f, 1.5f), offset(-1.0f, 1.0f), w(0.5f, 1.5f), c(0.0f, 1.0f);
    std::vector<Vtx> v;
    for (int t = 0; t < triangles; ++t) {
        const glm::vec3 m = random_vec<3>(centre, rng) * glm::vec3(1.0f, 1.0f, 0.8f);
        const glm::vec4 col(random_vec<3>(c, rng), 0.5f);
        for (int k = 0; k < 3; ++k) {
            const float wk = w(rng);
            const glm::vec3 p = m + random_vec<3>(offset, rng) * 0.6f;
            v.push_back({glm::vec4(p * wk, wk), col});
        }
    }
    return v;
}

struct Frame {
    RenderTarget target{160, 136};  // 3 × 3 tiles, the last row and column partial
    PassStats stats;
};

Frame render(const std::vector<Vtx>& v, int threads) {
    Frame f;
    RenderPass pass(f.target.fb(), threads);
    pass.clear(glm::vec4(0), 1.0f);
    RenderState s;
    s.depth.test = true;
    s.blend = blend_alpha();  // order-dependent: a triangle out of order changes the frame
    s.raster.cull = CullFace::back;
    pass.draw(std::span<const Vtx>(v), {}, PassVS{}, OpaqueFS{}, s);
    pass.finish();
    f.stats = pass.stats();
    return f;
}

}  // namespace

TEST_CASE("a draw of many batches gives the same frame and counters for 1, 2, 3 and 7 threads") {
    // 6 batches of batch_triangles, the last one partial.
    const auto scene = scattered_triangles(int(5 * batch_triangles + 777), 7);
    const Frame one = render(scene, 1);
    // The case must exercise what it claims: clipping made more pieces than some batch had
    // records for (a batch's clipped triangles outnumber its culled and rejected ones).
    CHECK(one.stats.triangles_clipped > one.stats.triangles_submitted / 3);
    CHECK(one.stats.triangles_rasterized > 0);
    // Every submitted triangle is counted once: dropped, culled or rasterized (clipped ones too).
    CHECK(one.stats.triangles_dropped > 0);
    CHECK(one.stats.triangles_culled > 0);
    CHECK(one.stats.triangles_submitted ==
          one.stats.triangles_dropped + one.stats.triangles_culled + one.stats.triangles_rasterized);
    CHECK(one.stats.triangles_set_up >= one.stats.triangles_rasterized);
    MESSAGE("submitted " << one.stats.triangles_submitted << ", clipped " << one.stats.triangles_clipped
                         << ", rasterized " << one.stats.triangles_rasterized << ", culled "
                         << one.stats.triangles_culled);
    for (int threads : {2, 3, 7}) {
        CAPTURE(threads);
        const Frame other = render(scene, threads);
        CHECK(other.target.color.texels == one.target.color.texels);
        CHECK(other.target.depth.texels == one.target.depth.texels);
        CHECK(other.stats.triangles_rasterized == one.stats.triangles_rasterized);
        CHECK(other.stats.triangles_clipped == one.stats.triangles_clipped);
        CHECK(other.stats.triangles_culled == one.stats.triangles_culled);
        CHECK(other.stats.triangles_dropped == one.stats.triangles_dropped);
        CHECK(other.stats.triangles_set_up == one.stats.triangles_set_up);
        CHECK(other.stats.fragments_shaded == one.stats.fragments_shaded);
        CHECK(other.stats.fragments_written == one.stats.fragments_written);
    }
}

TEST_CASE("clipped pieces past a batch's records are drawn (the spill)") {
    // Every triangle covers the view volume's square but its top right corner (cut off by
    // x + y = 1.8): clipped to a pentagon, drawn as three pieces, so a full batch has three
    // times more pieces than records.
    std::vector<Vtx> v;
    for (std::size_t t = 0; t < batch_triangles; ++t) {
        const float z = -0.9f + 1.8f * float(t) / float(batch_triangles);  // front to back
        const glm::vec4 col(float(t % 3) / 2, float(t % 5) / 4, 1.0f, 1.0f);
        v.push_back({{-3.0f, -3.0f, z, 1.0f}, col});
        v.push_back({{3.0f, -1.2f, z, 1.0f}, col});
        v.push_back({{-1.2f, 3.0f, z, 1.0f}, col});
    }
    const Frame one = render(v, 1), two = render(v, 2);
    CHECK(one.stats.triangles_clipped == batch_triangles);
    CHECK(one.stats.triangles_set_up == 3 * batch_triangles);  // the pieces
    CHECK(one.stats.triangles_rasterized == batch_triangles);  // the triangles they came from
    CHECK(two.target.color.texels == one.target.color.texels);
    // The nearest triangle (the first) covers the whole frame but the top right corner,
    // whose centre is outside it: drawn in its colour, blended once over black.
    CHECK(one.target.color.at(5, 5) == glm::vec4(0.0f, 0.0f, 1.0f, 1.0f));
    CHECK(one.target.color.at(159, 135) == glm::vec4(0.0f));
}

TEST_CASE("merged bins keep submission order within every tile") {
    const TileGrid grid{3, 2};
    std::vector<BatchBins> bins(3);
    // Batch b has 4 records from 4·b; batch 1 also spills two triangles to records 12 and 13.
    for (std::size_t b = 0; b < bins.size(); ++b) {
        bins[b].reset(grid.count());
        bins[b].first_slot = std::uint32_t(4 * b);
        bins[b].slots = 4;
        bins[b].spill_first = 12;
    }
    const auto add = [&](std::size_t b, std::uint32_t tile, std::uint32_t local) {
        ++bins[b].tile_count[tile];
        bins[b].entries.push_back({tile, local});
    };
    add(0, 0, 0), add(0, 5, 1), add(0, 0, 3);
    add(1, 5, 0), add(1, 0, 4), add(1, 0, 5), add(1, 2, 5);
    add(2, 0, 2), add(2, 5, 3);
    BinnedDraw draw;
    merge_bins(bins, grid, draw);
    for (std::size_t b : {2u, 0u, 1u}) fill_bins(bins[b], draw);  // any order
    const auto tile = [&](std::size_t t) {
        return std::vector<std::uint32_t>(draw.tile_triangles.data() + draw.tile_begin[t],
                                          draw.tile_triangles.data() + draw.tile_begin[t + 1]);
    };
    CHECK(tile(0) == std::vector<std::uint32_t>{0, 3, 12, 13, 10});
    CHECK(tile(1).empty());
    CHECK(tile(2) == std::vector<std::uint32_t>{13});
    CHECK(tile(5) == std::vector<std::uint32_t>{1, 4, 11});
    CHECK(draw.tile_begin[grid.count()] == 9);
}

TEST_CASE("the tile-level reject drops only tiles with no covered pixel") {
    // Thin slivers across a 512×512 frame (8 × 8 tiles): their bounds touch many tiles they miss.
    const TileGrid grid{8, 8};
    const PixelRect region{0, 0, 512, 512};
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(0.0f, 512.0f), d(-6.0f, 6.0f);
    std::size_t bounds_tiles = 0, binned = 0;
    for (int n = 0; n < 300; ++n) {
        const float x0 = u(rng), y0 = u(rng), x1 = u(rng), y1 = u(rng);
        const WindowVertex v[3] = {{x0, y0, 0.5f, 1.0f}, {x1, y1, 0.5f, 1.0f}, {x1 + d(rng), y1 + d(rng), 0.5f, 1.0f}};
        TriangleSetup t;
        if (!setup_triangle(v, RasterState{}, region, t)) continue;
        BatchBins bins;
        bins.reset(grid.count());
        bin_triangle(t, 0, grid, bins);
        std::vector<bool> listed(grid.count(), false);
        for (const auto& e : bins.entries) listed[e.tile] = true;
        for (int ty = t.bounds.y0 / 64; ty <= (t.bounds.y1 - 1) / 64; ++ty)
            for (int tx = t.bounds.x0 / 64; tx <= (t.bounds.x1 - 1) / 64; ++tx) {
                ++bounds_tiles;
                bool covered = false;
                rasterize_area(t, PixelRect{tx * 64, ty * 64, tx * 64 + 64, ty * 64 + 64},
                               [&](int, int, std::uint16_t) { covered = true; });
                const bool is_listed = listed[std::size_t(ty * 8 + tx)];
                if (covered) CHECK(is_listed);
                binned += is_listed;
            }
    }
    MESSAGE("tiles in bounds " << bounds_tiles << ", binned " << binned);
    CHECK(binned < bounds_tiles * 3 / 4);  // slivers: most bounding-box tiles are rejected
}

TEST_CASE("a bad index names the first bad triangle in submission order") {
    const auto scene = scattered_triangles(int(3 * batch_triangles), 11);
    std::vector<std::uint32_t> indices(scene.size());
    for (std::size_t i = 0; i < indices.size(); ++i) indices[i] = std::uint32_t(i);
    indices[3 * (2 * batch_triangles + 5) + 1] = 1'000'000;  // in the third batch
    indices[3 * (batch_triangles + 9) + 2] = 999'999;        // in the second: reported
    for (int threads : {1, 2, 3}) {
        RenderTarget rt(64, 64);
        RenderPass pass(rt.fb(), threads);
        CHECK_THROWS_WITH_AS(pass.draw(std::span<const Vtx>(scene), std::span<const std::uint32_t>(indices),
                                       PassVS{}, OpaqueFS{}, RenderState{}),
                             ("index 999999 of triangle " + std::to_string(batch_triangles + 9) + " is past the " +
                              std::to_string(scene.size()) + " vertices")
                                 .c_str(),
                             std::out_of_range);
    }
}
