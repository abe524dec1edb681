#include "tools/bench/textured_terrain_workload.h"

#include "tools/bench/procedural_textures.h"
#include "tools/bench/two_pass_measurements.h"
#include "tools/bench/workload_checks.h"
#include "pipeline/render_pass.h"

#include <algorithm>
#include <cmath>
#include <memory>

namespace rk::bench {

namespace {

constexpr int vertices_per_side = 512;
constexpr float spacing = 0.5f;

// h0 = Σ a sin(kx·x + kz·z + ph) over six waves; high ground steepened: y = h0 + C·max(h0 − H0, 0)².
struct Wave {
    double a, kx, kz, ph;
};
constexpr Wave waves[6] = {
    {6.0, 0.03277, 0.02294, 0.7},  {4.0, -0.02394, 0.06578, 2.1},  {2.5, -0.1316, -0.04788, 4.0},
    {1.1, 0.08893, -0.2443, 1.3},  {0.45, -0.4713, 0.2198, 5.6},   {0.25, -0.3762, -1.0337, 0.4},
};
constexpr double mountain_base = 2.0, mountain_steepening = 0.06;

// Height and normal at (x, z), in double, rounded to float at the end.
TerrainVertex terrain_vertex(float x, float z) {
    double h = 0.0, hx = 0.0, hz = 0.0;
    for (const Wave& w : waves) {
        const double phase = w.kx * x + w.kz * z + w.ph;
        h += w.a * std::sin(phase);
        hx += w.a * w.kx * std::cos(phase);
        hz += w.a * w.kz * std::cos(phase);
    }
    const double e = std::max(h - mountain_base, 0.0);
    h += mountain_steepening * e * e;
    hx *= 1.0 + 2.0 * mountain_steepening * e;
    hz *= 1.0 + 2.0 * mountain_steepening * e;
    const double l = std::sqrt(hx * hx + 1.0 + hz * hz);
    return {{x, static_cast<float>(h), z},
            {static_cast<float>(-hx / l), static_cast<float>(1.0 / l), static_cast<float>(-hz / l)}};
}

// The light's and the camera's view-projection as the reference has them in float32 (its own
// lookAt, ortho, perspective and a left-to-right matrix product; glm's round differently, by up to
// 3e-5 of the light's depth offset). The light's is ortho(l, r, b, t, n, f) · lookAt(400 L, 0, +y)
// with the box the bounds, in the light's view, of the terrain's bounding box (x, z = ±127.75,
// heights −A .. A + C (A − H0)², A = Σ a): l, r, b, t = min/max of x and y, n = −max z, f = −min z.
// The camera's is perspective(40°, 1920/1080, 1, 400) · lookAt((0, 45, −120), (0, 0, −62), +y).
glm::mat4 from_rows(const float (&rows)[4][4]) {
    glm::mat4 m;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) m[c][r] = rows[r][c];
    return m;
}
constexpr float light_rows[4][4] = {{0.00186375913f, 0.0f, 0.00596402958f, 0.0f},
                                    {0.004891566f, 0.00954534858f, -0.00152861432f, -0.0433234833f},
                                    {0.0056095114f, -0.00315534999f, -0.00175297225f, 0.0143208504f},
                                    {0.0f, 0.0f, 0.0f, 1.0f}};
constexpr float camera_rows[4][4] = {{-1.54545593f, 0.0f, 0.0f, 0.0f},
                                     {0.0f, 2.17074108f, 1.68419564f, 104.420128f},
                                     {0.0f, -0.616069794f, 0.794045508f, 121.003593f},
                                     {0.0f, -0.612997115f, 0.790085196f, 122.395096f}};

}  // namespace

Terrain w6_terrain() {
    constexpr int n = vertices_per_side;
    Terrain t;
    t.vertices.reserve(std::size_t(n) * n);
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
            t.vertices.push_back(terrain_vertex((float(i) - 255.5f) * spacing, (float(j) - 255.5f) * spacing));
    t.indices.reserve(std::size_t(n - 1) * (n - 1) * 6);
    for (int j = 0; j < n - 1; ++j)
        for (int i = 0; i < n - 1; ++i) {
            const std::uint32_t v00 = j * n + i, v10 = v00 + 1, v01 = v00 + n, v11 = v01 + 1;
            t.indices.insert(t.indices.end(), {v00, v01, v11, v00, v11, v10});
        }
    t.light_dir = glm::normalize(glm::vec3(-0.8f, 0.45f, 0.25f));
    t.light_view_projection = from_rows(light_rows);
    t.camera_view_projection = from_rows(camera_rows);
    return t;
}

std::vector<Measurement> w6_measurements(int threads) {
    // The reference's counts. rasterkit rasterizes 2 camera fragments more (2,135,176; the same
    // count on every run: coverage does not depend on timing), and the same 2,073,621 pass depth.
    static constexpr std::uint64_t shadow_passing = 2306136, camera_rasterized = 2135174, camera_passing = 2073621;
    static constexpr std::uint64_t rasterized_tolerance = 2;
    // llvmpipe filters RGBA8 textures in 8-bit fixed point and takes λ from a piecewise-linear
    // log2 (up to 0.043 low); rasterkit filters in float with the exact log2, as GL states it. That
    // moves the camera image's mean by up to 1.9e-5 from llvmpipe's unrounded mean (0.2511323,
    // 0.3070926, 0.1599874): rasterkit gets (0.2511204, 0.3070740, 0.1599681). Allowed beyond the
    // printed digits' half unit: 2e-5.
    static constexpr double filtering_tolerance = 2e-5;
    auto terrain = std::make_shared<Terrain>(w6_terrain());
    const MipChain8 grass = albedo_texture(Albedo::grass), rock = albedo_texture(Albedo::rock),
                    sand = albedo_texture(Albedo::sand);
    auto textures = std::make_shared<LandscapeTextures>(LandscapeTextures{to_texture(grass), to_texture(rock), to_texture(sand)});
    auto map = std::make_shared<Image2D<float>>(w4_shadow_map_size, w4_shadow_map_size, 1.0f);
    auto color = std::make_shared<Image2D<Rgba8>>(frame_width, frame_height);
    auto depth = std::make_shared<Image2D<float>>(frame_width, frame_height, 1.0f);
    auto light_pass = std::make_shared<RenderPass>(Framebuffer{nullptr, map.get()}, threads);
    auto camera_pass = std::make_shared<RenderPass>(Framebuffer{nullptr, depth.get(), color.get()}, threads);
    const double triangles = double(terrain->indices.size() / 3);
    const std::span<const TerrainVertex> vertices(terrain->vertices);
    const std::span<const std::uint32_t> indices(terrain->indices);

    const auto shadow_frame = [light_pass, terrain, vertices, indices] {
        light_pass->clear_depth(1.0f);
        light_pass->draw(vertices, indices, LightVS{terrain->light_view_projection}, DepthOnly{}, depth_less());
        light_pass->finish();
    };
    const LandscapeFS fs{map.get(), textures.get(), terrain->light_dir, {}, {}};
    const auto camera_frame = [camera_pass, terrain, textures, vertices, indices, fs] {
        camera_pass->clear(glm::vec4(0.0f), 1.0f);
        camera_pass->draw(vertices, indices,
                          LandscapeVS{{terrain->camera_view_projection, terrain->light_view_projection}}, fs,
                          depth_less());
        camera_pass->finish();
    };
    // As W4's: the depth-only light pass counts only the fragments it rejects, so its check is the
    // map's mean depth.
    const auto check_map = [map, shadow_frame] {
        shadow_frame();
        return check_depth_mean("shadow map", *map, 0.737471);
    };
    const auto check_camera = [camera_pass, color, depth, camera_frame, checksums = glm::uvec3(fnv1a(grass), fnv1a(rock), fnv1a(sand))] {
        const PassStats s = frame_stats(*camera_pass, camera_frame);
        return first_failure({check_checksum("grass", checksums[0], 0xd1488941u),
                              check_checksum("rock", checksums[1], 0xb6ebb2a1u),
                              check_checksum("sand", checksums[2], 0x46756e85u),
                              check_count("camera fragments rasterized", s.fragments_shaded + s.fragments_depth_rejected,
                                          camera_rasterized, rasterized_tolerance),
                              check_count("camera fragments passing depth", s.fragments_shaded, camera_passing),
                              check_mean("camera colour", mean_of(*color), {0.25113, 0.30709, 0.15999, 1.00000},
                                         filtering_tolerance),
                              check_depth_mean("camera", *depth, 0.989684)});
    };
    return two_pass_measurements({"W6_terrain_both", "W6_terrain_shadow_pass", "W6_terrain_camera_pass", shadow_frame,
                                  camera_frame, check_map, check_camera, triangles, double(shadow_passing),
                                  double(camera_rasterized)});
}

}  // namespace rk::bench
