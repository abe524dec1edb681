// The scene and model frames of `rasterkit bench` (tools/bench/scene_workloads.h): the bit-for-bit
// comparison that makes a fast wrong frame fail (tools/bench/frame_comparison.h), the measurement that
// applies it to a scene, and the table of each built-in scene's final frame. And the data of the
// workloads W5 and W6 against the reference benchmark's: texture checksums, particle and mesh
// counts, matrices (their check values: tests/cli/bench_frames.sh).
#include "tools/bench/frame_comparison.h"
#include "tools/bench/particle_workload.h"
#include "tools/bench/procedural_textures.h"
#include "tools/bench/scene_workloads.h"
#include "tools/bench/textured_terrain_workload.h"
#include "pipeline/fragment_stage.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>

using namespace rk;
using namespace rk::bench;

namespace {

RenderedFrame gradient_frame(int w, int h) {
    RenderedFrame f;
    f.color = Image2D<glm::vec4>(w, h);
    f.depth = Image2D<float>(w, h, 1.0f);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            f.color.at(x, y) = glm::vec4(float(x) / float(w), float(y) / float(h), 0.25f, 1.0f);
            f.depth.at(x, y) = 0.5f + 0.001f * float(x + y);
        }
    return f;
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// A scene whose frame differs by one unit in the last place at pixel (3, 2) unless the reference
// lanes are on: what a wrong fast path looks like to the benchmark.
class DriftingScene : public Scene {
public:
    explicit DriftingScene(bool drift) : drift_(drift) {}
    std::string name() const override { return "drifting"; }
    std::string description() const override { return "test scene"; }
    std::vector<NamedItem> frames() const override { return {{"only", "the frame"}}; }
    std::vector<NamedItem> cameras() const override { return {{"fixed", "the camera"}}; }
    RenderedFrame render(const FrameRequest& r) const override {
        RenderedFrame f = gradient_frame(r.width, r.height);
        if (drift_ && !reference_lanes()) f.color.at(3, 2).g = std::nextafter(f.color.at(3, 2).g, 1.0f);
        PassStats s;
        s.fragments_shaded = std::uint64_t(r.width) * std::uint64_t(r.height);
        s.triangles_submitted = 2;
        f.passes.push_back({"colour", s});
        return f;
    }

private:
    bool drift_;
};

std::string run_measurement(Measurement m, int frames) {
    REQUIRE(m.prepare);
    m.prepare(m);
    for (int i = 0; i < frames; ++i) m.frame();
    return m.check();
}

}  // namespace

TEST_CASE("equal frames compare equal") { CHECK(compare_frames(gradient_frame(9, 7), gradient_frame(9, 7)).empty()); }

TEST_CASE("one colour channel one unit in the last place off is reported with its pixel") {
    const RenderedFrame reference = gradient_frame(9, 7);
    RenderedFrame frame = reference;
    frame.color.at(4, 5).b = std::nextafter(0.25f, 1.0f);
    const std::string d = compare_frames(reference, frame);
    INFO(d);
    CHECK(contains(d, "colour: 1 of 63 pixels differ, the first at (4, 5)"));
    CHECK(contains(d, "0.25000003, 1), reference (0.444444448, 0.714285731, 0.25, 1)"));  // printed exactly
    CHECK(!contains(d, "depth"));
}

TEST_CASE("depth differences are counted and the first in row order (bottom row first) is named") {
    const RenderedFrame reference = gradient_frame(9, 7);
    RenderedFrame frame = reference;
    frame.depth.at(8, 1) = 0.0f;
    frame.depth.at(2, 6) = 0.0f;
    frame.depth.at(0, 3) = 0.0f;
    const std::string d = compare_frames(reference, frame);
    INFO(d);
    CHECK(contains(d, "depth: 3 of 63 pixels differ, the first at (8, 1)"));
    CHECK(!contains(d, "colour"));
}

TEST_CASE("the comparison is of bits: -0 differs from +0, the same NaN is equal") {
    RenderedFrame reference = gradient_frame(4, 4);
    reference.color.at(0, 0).a = std::nanf("");
    RenderedFrame frame = reference;
    CHECK(compare_frames(reference, frame).empty());
    reference.color.at(1, 1).r = 0.0f;
    frame.color.at(1, 1).r = -0.0f;
    CHECK(contains(compare_frames(reference, frame), "colour: 1 of 16 pixels differ, the first at (1, 1)"));
}

TEST_CASE("frames of different sizes differ") {
    const std::string d = compare_frames(gradient_frame(8, 8), gradient_frame(8, 4));
    CHECK(contains(d, "colour: 8x4, reference 8x8"));
    CHECK(contains(d, "depth: 8x4, reference 8x8"));
}

TEST_CASE("a scene frame measurement fails when the fast path's frame differs from the reference's") {
    FrameRequest request;
    request.width = 16, request.height = 8;
    const std::string drift = run_measurement(
        scene_frame_measurement("S_drifting_only_16x8", std::make_shared<DriftingScene>(true), request, 2), 2);
    INFO(drift);
    CHECK(contains(drift, "colour: 1 of 128 pixels differ, the first at (3, 2)"));
    CHECK(!reference_lanes());  // restored after the reference frame

    Measurement same = scene_frame_measurement("S_steady", std::make_shared<DriftingScene>(false), request, 2);
    CHECK(run_measurement(same, 1).empty());
}

TEST_CASE("a scene frame measurement takes its throughput from the reference frame's counters") {
    FrameRequest request;
    request.width = 20, request.height = 10;
    Measurement m = scene_frame_measurement("S_steady", std::make_shared<DriftingScene>(false), request, 2);
    m.prepare(m);
    CHECK(m.work1 == 200.0 / 1e6);  // 20 × 10 fragments shaded, in millions
    CHECK(m.work2 == 2.0 / 1e6);    // two triangles
    CHECK(m.unit1 == "Mfrag/s");
    CHECK(m.unit2 == "Mtri/s");
}

TEST_CASE("a scene frame measurement without a timed frame fails its check") {
    FrameRequest request;
    request.width = request.height = 4;
    CHECK(contains(run_measurement(scene_frame_measurement("S", std::make_shared<DriftingScene>(false), request, 1), 0),
                   "no timed frame"));
}

TEST_CASE("every built-in scene has one final frame, and it is one of the scene's frames") {
    const std::vector<std::string> names = builtin_scene_names();
    for (const FinalFrame& f : final_frames()) {
        CAPTURE(f.scene);
        CHECK(std::count(names.begin(), names.end(), std::string(f.scene)) == 1);
        CHECK(std::count_if(final_frames().begin(), final_frames().end(),
                            [&](const FinalFrame& g) { return std::string(g.scene) == f.scene; }) == 1);
    }
    for (const std::string& name : names) {
        CAPTURE(name);
        const auto scene = find_scene(name);
        REQUIRE(scene);
        CHECK(std::any_of(final_frames().begin(), final_frames().end(),
                          [&](const FinalFrame& f) { return name == f.scene; }));
        const std::string frame = final_frame_of(*scene);
        const std::vector<NamedItem> frames = scene->frames();
        CHECK(std::any_of(frames.begin(), frames.end(), [&](const NamedItem& i) { return i.name == frame; }));
    }
}

TEST_CASE("a scene without a row in the table is timed at its first frame") {
    CHECK(final_frame_of(DriftingScene(false)) == "only");
}

TEST_CASE("the scene groups: one per built-in scene, of family scenes, ids naming scene, frame and size") {
    const auto groups = scene_workload_groups({custom_frame_size(8, 6)});
    REQUIRE(groups.size() == builtin_scene_names().size());
    for (std::size_t i = 0; i < groups.size(); ++i) {
        CHECK(groups[i].name == builtin_scene_names()[i]);
        CHECK(groups[i].family == "scenes");
    }
    const auto basic = std::find_if(groups.begin(), groups.end(), [](const auto& g) { return g.name == "basic"; });
    REQUIRE(basic != groups.end());
    const std::vector<Measurement> ms = basic->make(2);
    REQUIRE(ms.size() == 1);
    CHECK(ms[0].id == "S_basic_default_8x6");
    const std::vector<FrameSize> standard = standard_frame_sizes();
    REQUIRE(standard.size() == 2);
    CHECK((standard[0].width == 512 && standard[0].height == 512 && standard[0].tag == "512"));
    CHECK((standard[1].width == 1920 && standard[1].height == 1080 && standard[1].tag == "1080"));
}

TEST_CASE("W5 and W6 textures: the reference's bytes (FNV-1a over levels 0..8)") {
    CHECK(fnv1a(puff_texture()) == 0xc8368dc3u);
    CHECK(fnv1a(albedo_texture(Albedo::grass)) == 0xd1488941u);
    CHECK(fnv1a(albedo_texture(Albedo::rock)) == 0xb6ebb2a1u);
    CHECK(fnv1a(albedo_texture(Albedo::sand)) == 0x46756e85u);
    const MipChain8 puff = puff_texture();
    REQUIRE(puff.levels.size() == 9);
    CHECK(puff.levels[8].size() == 4);
    // The integer box filter rounds half up: (a + b + c + d + 2) >> 2.
    MipChain8 chain;
    chain.levels.push_back(std::vector<std::uint8_t>(256 * 256 * 4, 0));
    chain.levels[0][0] = chain.levels[0][4] = 1;  // texels (0, 0) and (1, 0), red: sum 2 -> 1
    chain.levels[0][1] = 1;                       // texel (0, 0), green: sum 1 -> 0
    build_box_mips(chain);
    CHECK(chain.levels[1][0] == 1);
    CHECK(chain.levels[1][1] == 0);
    // As RGBA32F: byte / 255.
    const Texture2D<glm::vec4> tex = to_texture(chain);
    CHECK(tex.levels.size() == 9);
    CHECK(tex.levels[0].at(0, 0) == glm::vec4(1.0f / 255.0f, 1.0f / 255.0f, 0.0f, 0.0f));
}

namespace {

// Equal to the reference's printed float32 entries (9 significant digits: exact).
void check_matrix(const glm::mat4& m, const float (&rows)[4][4]) {
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) {
            CAPTURE(r);
            CAPTURE(c);
            CHECK(m[c][r] == rows[r][c]);
        }
}

}  // namespace

TEST_CASE("W5 particles: 4096 sprites drawn back to front, 873 sparks, the reference's camera") {
    const SpriteField f = w5_sprites();
    CHECK(f.vertices.size() == 4 * 4096);
    CHECK(f.indices.size() == 6 * 4096);
    CHECK(f.sparks == 873);
    for (std::size_t p = 1; p < 4096; ++p) CHECK(f.vertices[4 * p - 4].center.z <= f.vertices[4 * p].center.z);
    const float projection[4][4] = {
        {1.20628512f, 0, 0, 0}, {0, 2.14450693f, 0, 0}, {0, 0, -1.002002f, -0.2002002f}, {0, 0, -1, 0}};
    check_matrix(f.projection, projection);
    const float view[4][4] = {{1, 0, 0, 0}, {0, 1, 0, -1.79999995f}, {0, 0, 1, -6}, {0, 0, 0, 1}};
    check_matrix(f.view, view);
}

TEST_CASE("W6 terrain: 522,242 triangles, heights -13.73 to 20.87, the reference's sun, light and camera") {
    const Terrain t = w6_terrain();
    CHECK(t.vertices.size() == 512 * 512);
    CHECK(t.indices.size() == 1566726);
    float lo = 1e30f, hi = -1e30f;
    for (const TerrainVertex& v : t.vertices) lo = std::min(lo, v.position.y), hi = std::max(hi, v.position.y);
    CHECK(lo == doctest::Approx(-13.73).epsilon(0.0005));
    CHECK(hi == doctest::Approx(20.87).epsilon(0.0005));
    CHECK(t.light_dir.x == doctest::Approx(-0.840941370).epsilon(1e-7));
    CHECK(t.light_dir.y == doctest::Approx(0.473029494).epsilon(1e-7));
    CHECK(t.light_dir.z == doctest::Approx(0.262794167).epsilon(1e-7));
    // The light's box is fitted to the terrain's bounding box (x, z = ±127.75, heights −14.3 ..
    // 23.3774): every corner lands in the clip volume, and the box touches each of its six faces.
    glm::vec3 clip_lo(1e30f), clip_hi(-1e30f);
    for (int c = 0; c < 8; ++c) {
        const glm::vec4 p = t.light_view_projection * glm::vec4((c & 1) ? 127.75f : -127.75f,
                                                               (c & 2) ? 23.3774f : -14.3f, (c & 4) ? 127.75f : -127.75f, 1.0f);
        clip_lo = glm::min(clip_lo, glm::vec3(p)), clip_hi = glm::max(clip_hi, glm::vec3(p));
    }
    for (int k = 0; k < 3; ++k) {
        CAPTURE(k);
        CHECK(clip_lo[k] == doctest::Approx(-1.0).epsilon(1e-5));
        CHECK(clip_hi[k] == doctest::Approx(1.0).epsilon(1e-5));
    }
    // The camera sees the terrain from above at (0, 45, −120): its eye maps to w = 0.
    const glm::vec4 eye = t.camera_view_projection * glm::vec4(0.0f, 45.0f, -120.0f, 1.0f);
    CHECK(std::fabs(eye.w) < 1e-4f);
}
