// The wide lane path (eight fragments per Pack) against its reference instantiation (one 2×2
// quad per call): every built-in scene's every named frame, the loaded models, the benchmark
// workloads and multisample draws rendered both ways (set_reference_lanes), every channel
// compared bit for bit. Sizes that are not multiples of 4 put blocks on the framebuffer's edge,
// which the wide path hands to the reference one.
#include "pipeline/reference_lanes.h"
#include "tools/bench/particle_workload.h"
#include "tools/bench/procedural_textures.h"
#include "tools/bench/textured_terrain_workload.h"
#include "tools/bench/workload_shaders.h"
#include "pipeline/render_pass.h"
#include "scenes/model/model.h"
#include "scenes/model/model_scene.h"
#include "scenes/model/model_shaders.h"
#include "scenes/scene.h"
#include "raster/multisample_resolve.h"

#include <doctest/doctest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <cstring>
#include <functional>
#include <memory>
#include <string>

using namespace rk;
using namespace rk::bench;

namespace {

template <class T>
bool same_bits(const Image2D<T>& a, const Image2D<T>& b) {
    return a.width == b.width && a.height == b.height &&
           std::memcmp(a.texels.data(), b.texels.data(), a.texels.size() * sizeof(T)) == 0;
}

// Every counter of two passes equal (the timings aside).
bool same_counters(const PassStats& a, const PassStats& b) {
    return a.triangles_submitted == b.triangles_submitted && a.triangles_dropped == b.triangles_dropped &&
           a.triangles_culled == b.triangles_culled && a.triangles_rasterized == b.triangles_rasterized &&
           a.triangles_clipped == b.triangles_clipped && a.triangles_set_up == b.triangles_set_up &&
           a.fragments_shaded == b.fragments_shaded && a.fragments_depth_rejected == b.fragments_depth_rejected &&
           a.fragments_written == b.fragments_written && a.samples == b.samples &&
           a.draws_general_blend == b.draws_general_blend;
}

// Renders with the reference instantiation and with the wide one.
template <class F>
auto both_ways(F render) {
    auto reference = [&] {
        const ReferenceLanes on(true);
        return render();
    }();
    auto wide = [&] {
        const ReferenceLanes off(false);
        return render();
    }();
    return std::make_pair(std::move(reference), std::move(wide));
}

void check_frames_equal(const RenderedFrame& reference, const RenderedFrame& wide) {
    CHECK(same_bits(reference.color, wide.color));
    CHECK(same_bits(reference.depth, wide.depth));
    REQUIRE(reference.aovs.size() == wide.aovs.size());
    for (std::size_t i = 0; i < reference.aovs.size(); ++i) {
        INFO("AOV " << reference.aovs[i].first);
        CHECK(reference.aovs[i].first == wide.aovs[i].first);
        CHECK(same_bits(reference.aovs[i].second, wide.aovs[i].second));
    }
    CHECK(reference.total().fragments_shaded == wide.total().fragments_shaded);
    CHECK(reference.total().fragments_written == wide.total().fragments_written);
    CHECK(reference.total().fragments_depth_rejected == wide.total().fragments_depth_rejected);
    // Every draw found a fast path for its blend state: the scenes' shaders declare the states
    // they are drawn with (FS::blend_paths).
    CHECK(wide.total().draws_general_blend == 0);
}

}  // namespace

TEST_CASE("the switch selects different instantiations, and the scope restores it") {
    const auto reference = [] {
        const ReferenceLanes on(true);
        return tile_function<ColorVaryings, ColorFS>(BlendPath::replace);
    }();
    CHECK(!reference_lanes());
    const auto wide = [] {
        const ReferenceLanes off(false);
        return tile_function<ColorVaryings, ColorFS>(BlendPath::replace);
    }();
    CHECK((reference != wide));
    CHECK(!reference_lanes());
}

TEST_CASE("every built-in scene's frames: wide lanes equal the reference bit for bit") {
    for (const auto& scene : builtin_scenes()) {
        for (const NamedItem& frame : scene->frames()) {
            // Plain ints, not a structured binding: clang 14 cannot capture those in a lambda.
            for (const auto& size : {std::pair{130, 98}, std::pair{256, 256}}) {
                const int w = size.first, h = size.second;
                INFO(scene->name() << " " << frame.name << " " << w << "x" << h);
                FrameRequest request;
                request.frame = frame.name;
                request.width = w, request.height = h;
                request.threads = 2;
                const auto [reference, wide] = both_ways([&] { return scene->render(request); });
                check_frames_equal(reference, wide);
            }
        }
    }
}

TEST_CASE("built-in scenes at 4 samples per pixel (--samples 4): wide lanes equal the reference") {
    for (const char* name : {"basic", "fireplace", "shadow", "landscape"}) {
        const std::unique_ptr<Scene> scene = find_scene(name);
        REQUIRE(scene);
        for (const int threads : {1, 2}) {
            INFO(name << " threads " << threads);
            FrameRequest request;
            request.width = 130, request.height = 98;
            request.threads = threads;
            request.samples = 4;
            const auto [reference, wide] = both_ways([&] { return scene->render(request); });
            check_frames_equal(reference, wide);
            CHECK(wide.total().samples == 4);
        }
    }
}

TEST_CASE("loaded models: wide lanes equal the reference bit for bit") {
    for (const char* file : {"hierarchy.gltf", "primitives.gltf", "textured.glb", "panel.obj"}) {
        INFO(file);
        const Model model = load_model(std::string(RASTERKIT_SOURCE_DIR) + "/tests/data/models/" + file);
        ModelRenderOptions options;
        options.albedo_aov = true;
        const ModelScene scene(model, options);
        FrameRequest request;
        request.width = 130, request.height = 98;
        const auto [reference, wide] = both_ways([&] { return scene.render(request); });
        check_frames_equal(reference, wide);
    }
}

// The model's shaders are lane shaders (no per-fragment or quad adapter between them and the lanes).
static_assert(LaneShader<SurfaceShader<SurfaceOutput::shaded, false>, SurfaceVaryings>);
static_assert(LaneShader<SurfaceShader<SurfaceOutput::shaded_aovs, true>, SurfaceVaryings>);
static_assert(LaneShader<SurfaceShader<SurfaceOutput::albedo, true>, SurfaceVaryings>);
static_assert(LaneShader<GroundShader<SurfaceOutput::shaded_aovs>, GroundVaryings>);

namespace {

Model test_model(const std::string& file) {
    return load_model(std::string(RASTERKIT_SOURCE_DIR) + "/tests/data/models/" + file);
}

// features.glb (emissive, normal, occlusion, transformed and NEAREST textures) with what no test
// file has: a metallic-roughness texture on every material, a specular factor below 1, an
// unlit material, and a mirrored copy of each instance (CW front faces, flipped tangents).
Model material_variations() {
    Model model = test_model("features.glb");
    REQUIRE(!model.textures.empty());
    for (std::size_t i = 0; i < model.materials.size(); ++i) {
        Material& m = model.materials[i];
        m.metallic_roughness_texture = int(i % model.textures.size());
        m.metallic_factor = 0.8f, m.roughness_factor = 0.9f;
        m.specular_factor = 0.5f;
        m.unlit = i == 2;
    }
    const std::size_t n = model.instances.size();
    for (std::size_t i = 0; i < n; ++i) {
        MeshInstance mirrored = model.instances[i];
        mirrored.world = glm::scale(glm::mat4(1.0f), glm::vec3(-1.0f, 1.0f, 1.0f)) * mirrored.world;
        model.instances.push_back(mirrored);
    }
    return model;
}

}  // namespace

TEST_CASE("models on the stage (shadows), multisampled, with alpha to coverage, AOVs, the image light: wide equals reference") {
    struct Look {
        const char* name;
        bool stage;
        int samples;
        bool alpha_to_coverage, aovs;
        float environment;
    };
    // (Multisampled draws shade one quad at a time: only single-sample ones run the wide lanes.)
    const Look looks[] = {{"stage, one sample, AOVs", true, 1, false, true, 1.0f},
                          {"stage, 4x MSAA, alpha to coverage", true, 4, true, false, 1.0f},
                          {"4x MSAA, AOVs", false, 4, false, true, 1.0f},
                          {"one sample, no image light, AOVs", false, 1, false, true, 0.0f}};
    const std::pair<const char*, Model> models[] = {
        {"features.glb", test_model("features.glb")},  {"hierarchy.gltf (MASK, BLEND)", test_model("hierarchy.gltf")},
        {"lights.glb", test_model("lights.glb")},      {"shadows.glb", test_model("shadows.glb")},
        {"spheres.glb", test_model("spheres.glb")},    {"material variations", material_variations()}};
    // Named members rather than structured bindings: clang 14 (the sanitizer trees) cannot capture
    // a structured binding in a lambda, which INFO and both_ways use.
    for (const auto& entry : models)
        for (const Look& look : looks)
            for (int threads : {1, 2}) {
                const char* name = entry.first;
                const Model& model = entry.second;
                INFO(name << ", " << look.name << ", " << threads << " threads");
                ModelRenderOptions options;
                options.stage = look.stage;
                options.samples = look.samples;
                options.alpha_to_coverage = look.alpha_to_coverage;
                options.normal_aov = options.position_aov = options.albedo_aov = look.aovs;
                options.environment_intensity = look.environment;
                FrameRequest request;
                request.width = 98, request.height = 74;
                request.threads = threads;
                // A scene per render: its shadow maps are rendered, not taken from the other's cache.
                const auto frames = both_ways([&] { return ModelScene(model, options).render(request); });
                const RenderedFrame& reference = frames.first;
                const RenderedFrame& wide = frames.second;
                check_frames_equal(reference, wide);
                CHECK(reference.passes.size() == wide.passes.size());
                for (std::size_t i = 0; i < reference.passes.size() && i < wide.passes.size(); ++i) {
                    INFO("pass " << reference.passes[i].name);
                    CHECK(reference.passes[i].name == wide.passes[i].name);
                    CHECK(same_counters(reference.passes[i].stats, wide.passes[i].stats));
                }
            }
}

namespace {

// The benchmark's W1: 16 premultiplied quads, at any size, into RGBA32F or RGBA8.
template <class Texel, class FS = ConstantColorFS>
Image2D<Texel> render_w1(int w, int h, PassStats* stats = nullptr) {
    Image2D<Texel> image(w, h, Texel{});
    Framebuffer fb;
    if constexpr (std::is_same_v<Texel, Rgba8>)
        fb.color8 = &image;
    else
        fb.color = &image;
    RenderPass pass(fb, 2);
    const std::vector<glm::vec2> quad = w1_quad();
    RenderState state;
    state.blend.enabled = true;
    state.blend.src_factor_rgb = state.blend.src_factor_alpha = BlendFactor::one;
    state.blend.dst_factor_rgb = state.blend.dst_factor_alpha = BlendFactor::one_minus_src_alpha;
    for (int i = 0; i < 16; ++i)
        pass.draw(std::span<const glm::vec2>(quad), {}, FullScreenVS{}, FS{w1_color(i)}, state);
    pass.finish();
    if (stats) *stats = pass.stats();
    return image;
}

RenderState depth_less() {
    RenderState s;
    s.depth.test = true;
    s.depth.func = CompareFunc::less;
    return s;
}

}  // namespace

TEST_CASE("benchmark W1 (RGBA32F, RGBA8): wide lanes equal the reference") {
    for (const auto& size : {std::pair{1920, 1080}, std::pair{130, 98}}) {
        const int w = size.first, h = size.second;
        INFO(w << "x" << h);
        const auto [ref32, wide32] = both_ways([&] { return render_w1<glm::vec4>(w, h); });
        CHECK(same_bits(ref32, wide32));
        const auto [ref8, wide8] = both_ways([&] { return render_w1<Rgba8>(w, h); });
        CHECK(same_bits(ref8, wide8));
    }
}

// A shader without a fast path for its draw's blend state gives the same frame through the
// general blend unit (and the draws are counted), for both lane types and both target formats.
TEST_CASE("a draw whose shader has no path for its blend state takes the general one, with the same result") {
    for (const bool reference : {false, true}) {
        INFO("reference lanes " << reference);
        const ReferenceLanes lanes(reference);
        PassStats fast_stats, general_stats;
        const auto fast32 = render_w1<glm::vec4>(130, 98, &fast_stats);
        const auto general32 = render_w1<glm::vec4, GeneralBlendConstantColorFS>(130, 98, &general_stats);
        CHECK(same_bits(fast32, general32));
        CHECK(fast_stats.draws_general_blend == 0);
        CHECK(general_stats.draws_general_blend == 16);
        const auto fast8 = render_w1<Rgba8>(130, 98);
        const auto general8 = render_w1<Rgba8, GeneralBlendConstantColorFS>(130, 98);
        CHECK(same_bits(fast8, general8));
    }
}

TEST_CASE("benchmark W3 (colour triangles, depth LESS): wide lanes equal the reference") {
    const std::vector<ColorVertex> triangles = w3_triangles();
    const auto [reference, wide] = both_ways([&] {
        auto target = std::make_unique<RenderTarget>(frame_width, frame_height);
        RenderPass pass(target->fb(), 2);
        pass.draw(std::span<const ColorVertex>(triangles), {}, MvpColorVS{}, ColorFS{}, depth_less());
        pass.finish();
        return target;
    });
    CHECK(same_bits(reference->color, wide->color));
    CHECK(same_bits(reference->depth, wide->depth));
}

TEST_CASE("benchmark W4 (shadow pass, PCF and nearest camera passes): wide lanes equal the reference") {
    const Terrain terrain = w4_terrain();
    const auto render = [&](auto fs_template, int w, int h) {
        auto map = std::make_unique<Image2D<float>>(w4_shadow_map_size / 4, w4_shadow_map_size / 4, 1.0f);
        RenderPass light(Framebuffer{nullptr, map.get()}, 2);
        light.draw(std::span<const TerrainVertex>(terrain.vertices), std::span<const std::uint32_t>(terrain.indices),
                   LightVS{terrain.light_view_projection}, DepthOnly{}, depth_less());
        light.finish();
        auto target = std::make_unique<RenderTarget>(w, h);
        RenderPass camera(target->fb(), 2);
        decltype(fs_template) fs{map.get(), {}, terrain.light_dir};
        camera.draw(std::span<const TerrainVertex>(terrain.vertices), std::span<const std::uint32_t>(terrain.indices),
                    TerrainVS{terrain.camera_view_projection, terrain.light_view_projection}, fs, depth_less());
        camera.finish();
        return std::make_pair(std::move(map), std::move(target));
    };
    for (const auto& size : {std::pair{480, 270}, std::pair{130, 98}}) {
        const int w = size.first, h = size.second;
        INFO(w << "x" << h);
        const auto [ref_pcf, wide_pcf] =
            both_ways([&] { return render(TerrainFS<TerrainShadowSampler<Filter::linear>>{}, w, h); });
        CHECK(same_bits(*ref_pcf.first, *wide_pcf.first));
        CHECK(same_bits(ref_pcf.second->color, wide_pcf.second->color));
        CHECK(same_bits(ref_pcf.second->depth, wide_pcf.second->depth));
        const auto [ref_near, wide_near] =
            both_ways([&] { return render(TerrainFS<TerrainShadowSampler<Filter::nearest>>{}, w, h); });
        CHECK(same_bits(ref_near.second->color, wide_near.second->color));
    }
}

TEST_CASE("benchmark W5 (textured particles, premultiplied over): wide lanes equal the reference") {
    const SpriteField field = w5_sprites();
    const Texture2D<glm::vec4> puff = to_texture(puff_texture());
    for (const auto& size : {std::pair{480, 270}, std::pair{130, 98}}) {
        const int w = size.first, h = size.second;
        INFO(w << "x" << h);
        const auto [reference, wide] = both_ways([&] {
            Image2D<glm::vec4> image(w, h, glm::vec4(0.0f));
            Framebuffer fb;
            fb.color = &image;
            RenderPass pass(fb, 2);
            draw_sprites(pass, field, puff);
            pass.finish();
            CHECK(pass.stats().draws_general_blend == 0);
            return image;
        });
        CHECK(same_bits(reference, wide));
    }
}

TEST_CASE("benchmark W6 (shadow pass, textured PCF camera pass into RGBA8): wide lanes equal the reference") {
    const Terrain terrain = w6_terrain();
    const LandscapeTextures textures{to_texture(albedo_texture(Albedo::grass)), to_texture(albedo_texture(Albedo::rock)),
                                     to_texture(albedo_texture(Albedo::sand))};
    for (const auto& size : {std::pair{480, 270}, std::pair{130, 98}}) {
        const int w = size.first, h = size.second;
        INFO(w << "x" << h);
        const auto [reference, wide] = both_ways([&] {
            auto map = std::make_unique<Image2D<float>>(w4_shadow_map_size / 4, w4_shadow_map_size / 4, 1.0f);
            RenderPass light(Framebuffer{nullptr, map.get()}, 2);
            light.draw(std::span<const TerrainVertex>(terrain.vertices), std::span<const std::uint32_t>(terrain.indices),
                       LightVS{terrain.light_view_projection}, DepthOnly{}, depth_less());
            light.finish();
            auto color = std::make_unique<Image2D<Rgba8>>(w, h);
            auto depth = std::make_unique<Image2D<float>>(w, h, 1.0f);
            RenderPass camera(Framebuffer{nullptr, depth.get(), color.get()}, 2);
            camera.draw(std::span<const TerrainVertex>(terrain.vertices), std::span<const std::uint32_t>(terrain.indices),
                        LandscapeVS{{terrain.camera_view_projection, terrain.light_view_projection}},
                        LandscapeFS{map.get(), &textures, terrain.light_dir, {}, {}}, depth_less());
            camera.finish();
            return std::make_tuple(std::move(map), std::move(color), std::move(depth));
        });
        CHECK(same_bits(*std::get<0>(reference), *std::get<0>(wide)));
        CHECK(same_bits(*std::get<1>(reference), *std::get<1>(wide)));
        CHECK(same_bits(*std::get<2>(reference), *std::get<2>(wide)));
    }
}

namespace {

// Colour triangles for a multisample framebuffer: premultiplied colour with alpha from the red
// varying, the premultiplied-over path declared (or not: the general blend unit).
template <BlendPaths Paths>
struct MultisampleColorFS {
    static constexpr bool multisample = true;
    static constexpr BlendPaths blend_paths = Paths;
    template <class L>
    void operator()(const Lanes<ColorVaryings, L>& in, LaneOut<L>& out) const {
        const L a = in.v.color.x;
        out.color0 = Vec4<L>(in.v.color * a, a);
    }
};
// The same, discarding where green < 0.3: the depth test runs after the shader (per sample).
template <BlendPaths Paths>
struct MultisampleDiscardFS : MultisampleColorFS<Paths> {
    static constexpr bool may_discard = true;
    template <class L>
    void operator()(const Lanes<ColorVaryings, L>& in, LaneOut<L>& out) const {
        MultisampleColorFS<Paths>::operator()(in, out);
        out.discard(in.v.color.y < L(0.3f));
    }
};
inline constexpr BlendPaths over_path{BlendPath::replace, BlendPath::premultiplied_over};
inline constexpr BlendPaths no_over_path{BlendPath::replace};

// 300 random triangles of 2 to 60 pixels across, at random depths, with random colours.
std::vector<ColorVertex> multisample_triangles() {
    std::uint32_t s = 7;
    const auto next = [&s] {
        s = s * 1664525u + 1013904223u;
        return static_cast<float>(s >> 8) * (1.0f / 16777216.0f);
    };
    std::vector<ColorVertex> v;
    for (int t = 0; t < 300; ++t) {
        const float cx = next() * 2.2f - 1.1f, cy = next() * 2.2f - 1.1f, z = next() * 2.0f - 1.0f;
        const float r = 0.02f + 0.45f * next() * next();
        for (int k = 0; k < 3; ++k) {
            const float a = next() * 6.2831853f;
            v.push_back({{cx + r * std::cos(a), cy + r * std::sin(a), z + 0.2f * next()}, {next(), next(), next()}});
        }
    }
    return v;
}

struct MultisampleFrame {
    std::unique_ptr<Image2D<glm::vec4>> color;
    std::unique_ptr<Image2D<Rgba8>> color8;
    std::unique_ptr<Image2D<float>> depth;
    PassStats stats;
};

// The triangles into a `samples`× framebuffer (RGBA32F or RGBA8) with depth LESS, blending
// premultiplied over; alpha to coverage (and to one) when `a2c`.
template <class FS>
MultisampleFrame render_multisample(int w, int h, int samples, bool rgba8, bool a2c, int threads) {
    const std::vector<ColorVertex> triangles = multisample_triangles();
    MultisampleFrame f;
    f.depth = std::make_unique<Image2D<float>>(multisample_image(w, h, samples, 1.0f));
    Framebuffer fb;
    if (rgba8) {
        f.color8 = std::make_unique<Image2D<Rgba8>>(multisample_image(w, h, samples, Rgba8{20, 40, 60, 255}));
        fb.color8 = f.color8.get();
    } else {
        f.color = std::make_unique<Image2D<glm::vec4>>(multisample_image(w, h, samples, glm::vec4(0.1f, 0.2f, 0.3f, 1.0f)));
        fb.color = f.color.get();
    }
    fb.depth = f.depth.get();
    fb.samples = samples;
    RenderPass pass(fb, threads);
    RenderState state = depth_less();
    state.blend.enabled = true;
    state.blend.src_factor_rgb = state.blend.src_factor_alpha = BlendFactor::one;
    state.blend.dst_factor_rgb = state.blend.dst_factor_alpha = BlendFactor::one_minus_src_alpha;
    state.sample_alpha_to_coverage = state.sample_alpha_to_one = a2c;
    pass.draw(std::span<const ColorVertex>(triangles), {}, MvpColorVS{}, FS{}, state);
    pass.finish();
    f.stats = pass.stats();
    return f;
}

void check_multisample_equal(const MultisampleFrame& a, const MultisampleFrame& b) {
    if (a.color) CHECK(same_bits(*a.color, *b.color));
    if (a.color8) CHECK(same_bits(*a.color8, *b.color8));
    CHECK(same_bits(*a.depth, *b.depth));
    CHECK(a.stats.fragments_shaded == b.stats.fragments_shaded);
    CHECK(a.stats.fragments_written == b.stats.fragments_written);
    CHECK(a.stats.fragments_depth_rejected == b.stats.fragments_depth_rejected);
}

template <class Fast, class General>
void check_multisample_paths(int samples, bool rgba8, bool a2c, int threads) {
    for (const auto& size : {std::pair{130, 98}, std::pair{256, 192}}) {
        const int w = size.first, h = size.second;
        INFO(w << "x" << h << " samples " << samples << (rgba8 ? " RGBA8" : " RGBA32F") << (a2c ? " a2c" : "")
               << " threads " << threads);
        const auto [ref, wide] = both_ways([&] { return render_multisample<Fast>(w, h, samples, rgba8, a2c, threads); });
        check_multisample_equal(ref, wide);
        CHECK(wide.stats.draws_general_blend == 0);
        CHECK(wide.stats.fragments_written > 0);
        // The general blend unit, both lane types: the same bits.
        const auto [ref_general, wide_general] =
            both_ways([&] { return render_multisample<General>(w, h, samples, rgba8, a2c, threads); });
        check_multisample_equal(ref_general, wide_general);
        check_multisample_equal(wide, wide_general);
        CHECK(wide_general.stats.draws_general_blend == 1);
    }
}

}  // namespace

TEST_CASE("multisample: wide lanes equal the reference, through the blend paths and the general blend") {
    for (const int threads : {1, 2})
        for (const int samples : {2, 4, 8})
            for (const bool rgba8 : {false, true}) {
                check_multisample_paths<MultisampleColorFS<over_path>, MultisampleColorFS<no_over_path>>(
                    samples, rgba8, false, threads);
                check_multisample_paths<MultisampleDiscardFS<over_path>, MultisampleDiscardFS<no_over_path>>(
                    samples, rgba8, samples == 4, threads);
            }
}

TEST_CASE("multisample: the switch selects different instantiations of the multisample stage") {
    using FS = MultisampleColorFS<over_path>;
    const auto pick = [](bool reference, bool multisample) {
        const ReferenceLanes lanes(reference);
        return tile_function<ColorVaryings, FS>(BlendPath::premultiplied_over, multisample);
    };
    CHECK((pick(true, true) != pick(false, true)));
    CHECK((pick(false, true) != pick(false, false)));
    CHECK((pick(false, true) != tile_function<ColorVaryings, FS>(BlendPath::general, true)));
}
