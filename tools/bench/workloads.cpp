#include "tools/bench/workloads.h"

#include "tools/bench/particle_workload.h"
#include "tools/bench/textured_terrain_workload.h"
#include "tools/bench/two_pass_measurements.h"
#include "tools/bench/workload_checks.h"
#include "tools/bench/workload_geometry.h"
#include "tools/bench/workload_shaders.h"
#include "pipeline/render_pass.h"

#include <cmath>
#include <cstdio>
#include <memory>

namespace rk::bench {

namespace {

constexpr int W = frame_width, H = frame_height;
constexpr double pixels = double(W) * H;

// An RGBA8 target may end one step of 1/255 away from llvmpipe's: rasterkit blends fixed-point
// targets exactly as GL's equations say (in float, then rounded once to the nearest byte), while
// llvmpipe blends in 8-bit arithmetic that can round differently. Observed on W1_8: red 159/255
// against llvmpipe's 158/255, green, blue and alpha equal; allowed: one step, no margin.
constexpr double unorm8_step = 1.0 / 255.0;

// ---- W0: clear only.
std::vector<Measurement> make_w0(int threads) {
    auto target = std::make_shared<RenderTarget>(W, H);
    auto pass = std::make_shared<RenderPass>(target->fb(), threads);
    Measurement m;
    m.id = "W0_clear_rgba32f_d32f";
    m.frame = [pass] {
        pass->clear(glm::vec4(0.0f), 1.0f);
        pass->finish();
    };
    m.work1 = pixels / 1e6;
    m.unit1 = "Mpix/s";
    m.check = [target, f = m.frame] {
        f();
        const double depth = mean_of(target->depth).x;
        return first_failure({check_mean("colour", mean_of(target->color), glm::dvec4(0.0)),
                              depth == 1.0 ? std::string() : "depth mean " + std::to_string(depth) + ", not 1"});
    };
    return {m};
}

// ---- W1: 16 full-screen premultiplied quads, dst = src + dst·(1 − src.a).


template <class Texel, class FS = ConstantColorFS>
std::vector<Measurement> make_w1(int threads, const char* id, glm::dvec4 want_mean) {
    auto image = std::make_shared<Image2D<Texel>>(W, H);
    Framebuffer fb;
    if constexpr (std::is_same_v<Texel, Rgba8>)
        fb.color8 = image.get();
    else
        fb.color = image.get();
    auto pass = std::make_shared<RenderPass>(fb, threads);
    auto quad = std::make_shared<std::vector<glm::vec2>>(w1_quad());
    const RenderState state = premultiplied_over();
    Measurement m;
    m.id = id;
    m.frame = [pass, quad, state] {
        pass->clear_color(glm::vec4(0.0f));
        for (int i = 0; i < 16; ++i)
            pass->draw(std::span<const glm::vec2>(*quad), {}, FullScreenVS{}, FS{w1_color(i)}, state);
        pass->finish();
    };
    m.work1 = 16.0 * pixels / 1e6;
    m.unit1 = "Mfrag/s";
    m.check = [pass, image, f = m.frame, want_mean] {
        const PassStats s = frame_stats(*pass, f);
        return first_failure(
            {check_count("fragments", s.fragments_shaded, 16ull * W * H),
             check_count("draws through the general blend", s.draws_general_blend,
                         std::is_same_v<FS, ConstantColorFS> ? 0u : 16u),
             check_mean("colour", mean_of(*image), want_mean, std::is_same_v<Texel, Rgba8> ? unorm8_step : 0.0)});
    };
    return {m};
}

// ---- W2 and W3: identity-MVP colour triangles, depth LESS with writes.


std::vector<Measurement> make_triangles(int threads, const char* id, std::shared_ptr<IndexedMesh> mesh,
                                        double triangles, std::uint64_t want_passing, std::uint64_t want_rasterized,
                                        glm::dvec4 want_mean) {
    auto target = std::make_shared<RenderTarget>(W, H);
    auto pass = std::make_shared<RenderPass>(target->fb(), threads);
    Measurement m;
    m.id = id;
    m.frame = [pass, mesh] {
        pass->clear(glm::vec4(0.0f), 1.0f);
        pass->draw(std::span<const ColorVertex>(mesh->vertices), std::span<const std::uint32_t>(mesh->indices),
                   MvpColorVS{}, ColorFS{}, depth_less());
        pass->finish();
    };
    m.work1 = triangles / 1e6;
    m.unit1 = "Mtri/s";
    m.work2 = double(want_rasterized) / 1e6;
    m.unit2 = "Mfrag/s";
    m.check = [pass, target, f = m.frame, want_passing, want_rasterized, want_mean] {
        // Early depth: every rasterized fragment is either rejected before shading or shaded.
        const PassStats s = frame_stats(*pass, f);
        return first_failure(
            {check_count("fragments rasterized", s.fragments_shaded + s.fragments_depth_rejected, want_rasterized),
             check_count("fragments passing depth", s.fragments_shaded, want_passing),
             check_mean("colour", mean_of(target->color), want_mean)});
    };
    return {m};
}

// ---- W4: shadow pass into a 2048² depth texture, then the lit, shadowed camera pass.


std::vector<Measurement> make_w4(int threads) {
    auto terrain = std::make_shared<Terrain>(w4_terrain());
    auto map = std::make_shared<Image2D<float>>(w4_shadow_map_size, w4_shadow_map_size, 1.0f);
    auto target = std::make_shared<RenderTarget>(W, H);
    auto light_pass = std::make_shared<RenderPass>(Framebuffer{nullptr, map.get()}, threads);
    auto camera_pass = std::make_shared<RenderPass>(target->fb(), threads);
    const double triangles = double(terrain->indices.size() / 3);
    static constexpr std::uint64_t camera_fragments = 1774909;

    const auto shadow_frame = [light_pass, terrain] {
        light_pass->clear_depth(1.0f);
        light_pass->draw(std::span<const TerrainVertex>(terrain->vertices),
                         std::span<const std::uint32_t>(terrain->indices), LightVS{terrain->light_view_projection},
                         DepthOnly{}, depth_less());
        light_pass->finish();
    };
    std::vector<Measurement> out;
    const char* names[2] = {"pcf2x2", "nearest"};
    const glm::dvec4 want_means[2] = {{0.21789, 0.27732, 0.15847, 0.85596}, {0.21793, 0.27736, 0.15849, 0.85596}};
    const auto add = [&](int f, const auto& fs) {
        const auto camera_frame = [camera_pass, terrain, fs] {
            camera_pass->clear(glm::vec4(0.0f), 1.0f);
            camera_pass->draw(
                std::span<const TerrainVertex>(terrain->vertices), std::span<const std::uint32_t>(terrain->indices),
                TerrainVS{terrain->camera_view_projection, terrain->light_view_projection}, fs, depth_less());
            camera_pass->finish();
        };
        const auto check_camera = [camera_pass, target, camera_frame, want = want_means[f]] {
            const PassStats s = frame_stats(*camera_pass, camera_frame);
            return first_failure({check_count("camera fragments", s.fragments_shaded, camera_fragments),
                                  check_count("camera fragments rejected by depth", s.fragments_depth_rejected, 0),
                                  check_mean("camera colour", mean_of(target->color), want)});
        };
        const auto check_map = [map, shadow_frame] {
            shadow_frame();
            return check_depth_mean("shadow map", *map, 0.726615);
        };
        const std::string base = std::string("W4_") + names[f];
        for (Measurement& m : two_pass_measurements({base + "_both", f == 0 ? "W4_shadow_pass" : "W4_shadow_pass_rep",
                                                     base + "_camera_pass", shadow_frame, camera_frame, check_map,
                                                     check_camera, triangles, 2331645.0, double(camera_fragments)}))
            out.push_back(std::move(m));
    };
    add(0, TerrainFS<TerrainShadowSampler<Filter::linear>>{map.get(), {}, terrain->light_dir});
    add(1, TerrainFS<TerrainShadowSampler<Filter::nearest>>{map.get(), {}, terrain->light_dir});
    return out;
}

}  // namespace

std::vector<WorkloadGroup> bench_workloads() {
    return {
        {"W0", make_w0},
        {"W1",
         [](int t) {
             return make_w1<glm::vec4>(t, "W1_fill_blend_rgba32f", {0.62120, 0.44546, 0.28124, 0.99999});
         }},
        {"W1_8",
         [](int t) {
             return make_w1<Rgba8>(t, "W1_fill_blend_rgba8", {0.61961, 0.44706, 0.28235, 1.00000});
         }},
        {"W1_general",
         [](int t) {
             return make_w1<glm::vec4, GeneralBlendConstantColorFS>(t, "W1_general_blend_rgba32f",
                                                                    {0.62120, 0.44546, 0.28124, 0.99999});
         }},
        {"W2",
         [](int t) {
             return make_triangles(t, "W2_tri_grid_1M", std::make_shared<IndexedMesh>(w2_grid()), 1e6, 2073600, 2073600,
                                   {0.5, 0.5, 0.5, 1.0});
         }},
        {"W3",
         [](int t) {
             auto mesh = std::make_shared<IndexedMesh>();
             mesh->vertices = w3_triangles();
             return make_triangles(t, "W3_tri_random_100k", mesh, 1e5, 1602588, 1996648,
                                   {0.30923, 0.30914, 0.30888, 0.61813});
         }},
        {"W4", make_w4},
        {"W5", w5_measurements},
        {"W6", w6_measurements},
    };
}

}  // namespace rk::bench
