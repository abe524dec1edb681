// The command line's output rules (tools/frame_output.*, tools/cli_options.*): which files a
// frame becomes, how AOV channels group, frame-number patterns and flag values — and that a
// frame whose files cannot all be written leaves none of them behind.
#include "tools/cli_errors.h"
#include "tools/cli_options.h"
#include "tools/frame_output.h"
#include "tools/memory_budget.h"

#include <doctest/doctest.h>

#include <filesystem>

using namespace rk;
using namespace rk::cli;
namespace fs = std::filesystem;

namespace {

fs::path fresh_dir(const std::string& name) {
    const fs::path dir = fs::path(RASTERKIT_BINARY_DIR) / "cli_output" / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

std::vector<std::string> listing(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

// A 4×2 frame with the model renderer's AOV channels and a scene-style mask.
RenderedFrame small_frame() {
    RenderedFrame f;
    f.color = Image2D<glm::vec4>(4, 2, glm::vec4(0.5f, 0.25f, 0.125f, 1.0f));
    f.depth = Image2D<float>(4, 2, 1.0f);
    f.depth.at(1, 1) = 0.25f;
    for (const char* c : {"N.X", "N.Y", "N.Z", "P.X", "P.Y", "P.Z", "albedo.R", "albedo.G", "albedo.B", "shadow.mask"})
        f.aovs.emplace_back(c, Image2D<float>(4, 2, 0.5f));
    return f;
}

}  // namespace

TEST_CASE("AOV names of channels, and what a frame offers") {
    CHECK(aov_of_channel("N.X") == "normal");
    CHECK(aov_of_channel("P.Z") == "position");
    CHECK(aov_of_channel("albedo.G") == "albedo");
    CHECK(aov_of_channel("shadow.mask") == "shadow");
    CHECK(aov_of_channel("light.depth") == "light");
    CHECK(aov_of_channel("coverage") == "coverage");
    CHECK(available_aovs(small_frame()) == std::vector<std::string>{"depth", "normal", "position", "albedo", "shadow"});
    CHECK(aov_png_path("out/f_0001.png", "depth") == "out/f_0001.depth.png");
    CHECK(aov_png_path("f.PNG", "normal") == "f.normal.PNG");
}

TEST_CASE("a frame with AOVs: the PNG gets one file per AOV, the EXR one channel each") {
    const fs::path dir = fresh_dir("aovs");
    const auto written =
        write_frame(small_frame(), {(dir / "f.png").string(), (dir / "f.exr").string()}, {"all"}, false);
    CHECK(written.size() == 7);
    CHECK(listing(dir) == std::vector<std::string>{"f.albedo.png", "f.depth.png", "f.exr", "f.normal.png", "f.png",
                                                   "f.position.png", "f.shadow.png"});
}

TEST_CASE("an AOV the frame lacks is a usage error, and nothing is written") {
    const fs::path dir = fresh_dir("missing_aov");
    CHECK_THROWS_AS(write_frame(small_frame(), {(dir / "f.png").string()}, {"depth", "lit"}, false), UsageError);
    CHECK(listing(dir).empty());
}

TEST_CASE("when the second file of a frame fails, the first is not left behind either") {
    const fs::path dir = fresh_dir("partial");
    // The PNG and its AOV files are written (under temporary names) before the EXR fails.
    CHECK_THROWS_AS(write_frame(small_frame(), {(dir / "f.png").string(), (dir / "missing" / "f.exr").string()},
                                {"depth", "normal"}, false),
                    std::runtime_error);
    CHECK(listing(dir).empty());  // no f.png, no f.depth.png, no temporaries
    // A destination that is a folder fails before anything is renamed.
    fs::create_directories(dir / "f.exr");
    CHECK_THROWS_AS(write_frame(small_frame(), {(dir / "f.png").string(), (dir / "f.exr").string()}, {}, false),
                    std::runtime_error);
    CHECK(listing(dir) == std::vector<std::string>{"f.exr"});
}

TEST_CASE("output paths are checked before rendering: extension (usage) and folder (I/O)") {
    const fs::path dir = fresh_dir("check");
    CHECK_NOTHROW(check_output_path((dir / "a.png").string()));
    CHECK_NOTHROW(check_output_path((dir / "a.EXR").string()));
    for (const char* name : {"a.tif", "a.TIFF", "a.jpg", "a.jpeg", "a.hdr"})
        CHECK_NOTHROW(check_output_path((dir / name).string()));
    CHECK_THROWS_AS(check_output_path((dir / "a.bmp").string()), UsageError);
    CHECK_THROWS_WITH_AS(check_output_path((dir / "no" / "a.png").string()), doctest::Contains("does not exist"),
                         std::runtime_error);
    CHECK_THROWS_WITH_AS(check_output_path(dir.string() + "/"), doctest::Contains("no file extension"), UsageError);
}

TEST_CASE("--frames lists: N, A-B, A-BxSTEP, comma-separated, in order, without duplicates") {
    CHECK(parse_frame_list("1-10x2") == std::vector<int>{1, 3, 5, 7, 9});
    CHECK(parse_frame_list("1,5,9") == std::vector<int>{1, 5, 9});
    CHECK(parse_frame_list("3-5,1,4") == std::vector<int>{3, 4, 5, 1});
    CHECK(parse_frame_list("7") == std::vector<int>{7});
    CHECK(parse_frame_list("0-4x10") == std::vector<int>{0});
    for (const char* bad : {"", "1,", ",1", "1-10x0", "1-10x", "5-2", "1x2x3", "a", "1-10x-1"})
        CHECK_THROWS_AS(parse_frame_list(bad), UsageError);
    CHECK_THROWS_WITH_AS(parse_frame_list("0-2000000"), doctest::Contains("more than 1000000 frames"), UsageError);
}

TEST_CASE("--background R,G,B[,A] or none") {
    CHECK(parse_background("1,0.5,0") == glm::vec4(1.0f, 0.5f, 0.0f, 1.0f));
    CHECK(parse_background("0.2, 0.2, 0.2, 0.5") == glm::vec4(0.2f, 0.2f, 0.2f, 0.5f));
    CHECK(parse_background("none") == glm::vec4(0.0f));
    for (const char* bad : {"", "1,1", "1,1,1,1,1", "2,0,0", "-1,0,0", "a,b,c", "1,1,1,"})
        CHECK_THROWS_AS(parse_background(bad), UsageError);
}

TEST_CASE("display-referred outputs get exposure and tone curve on the straight colour; the defaults change nothing") {
    Image2D<glm::vec4> c(2, 1);
    c.at(0, 0) = glm::vec4(0.5f, 0.25f, 1.0f, 1.0f);
    c.at(1, 0) = glm::vec4(0.25f, 0.125f, 0.5f, 0.5f);  // premultiplied: straight (0.5, 0.25, 1), a = 0.5
    CHECK(display_colour(c, {}).texels == c.texels);
    OutputOptions o;
    o.exposure_ev = 1.0f;  // ×2, no curve
    const Image2D<glm::vec4> d = display_colour(c, o);
    CHECK(d.at(0, 0) == glm::vec4(1.0f, 0.5f, 2.0f, 1.0f));
    CHECK(d.at(1, 0) == glm::vec4(0.5f, 0.25f, 1.0f, 0.5f));
    o.tone_map = pbr::ToneMap::aces;
    const Image2D<glm::vec4> t = display_colour(c, o);
    const glm::vec3 mapped = pbr::tone_map_aces_hill(glm::vec3(1.0f, 0.5f, 2.0f));
    CHECK(glm::vec3(t.at(0, 0)) == mapped);
    CHECK(glm::vec3(t.at(1, 0)) == mapped * 0.5f);  // the same straight colour, premultiplied again
    CHECK(is_display_referred("a.png"));
    CHECK(is_display_referred("a.jpg"));
    CHECK_FALSE(is_display_referred("a.exr"));
    CHECK_FALSE(is_display_referred("a.hdr"));
}

TEST_CASE("frame-number patterns") {
    CHECK(has_frame_pattern("out/f_####.png"));
    CHECK_FALSE(has_frame_pattern("out/f.png"));
    CHECK(expand_frame_pattern("out/f_####.png", 7) == "out/f_0007.png");
    CHECK(expand_frame_pattern("f_#.exr", 123) == "f_123.exr");        // never cut
    CHECK(expand_frame_pattern("##/f_###.png", 5) == "05/f_005.png");  // every run
}

TEST_CASE("flag values") {
    CHECK(parse_size("640x480") == std::pair{640, 480});
    CHECK(parse_size("16384X1") == std::pair{16384, 1});
    for (const char* bad : {"0x10", "10x0", "-1x5", "16385x2", "10", "x10", "10x", "10x10x", " 10x10", "1e3x2"})
        CHECK_THROWS_AS(parse_size(bad), UsageError);
    CHECK(parse_vec3("--eye", "1, -2.5,3e1") == glm::vec3(1, -2.5f, 30));
    for (const char* bad : {"1,2", "1,2,3,4", "a,b,c", "1,,3", "1,2,inf", "nan,0,0", ""})
        CHECK_THROWS_AS(parse_vec3("--eye", bad), UsageError);
    CHECK(parse_frame_range("1-48").first == 1);
    CHECK(parse_frame_range("1-48").count() == 48);
    CHECK(parse_frame_range("7").count() == 1);
    for (const char* bad : {"5-2", "-1-3", "a-b", "1-", "", "1--2"})
        CHECK_THROWS_AS(parse_frame_range(bad), UsageError);
    CHECK(split_list("depth, normal,,depth ,albedo") == std::vector<std::string>{"depth", "normal", "albedo"});
}

TEST_CASE("two outputs naming one file are refused before anything is written") {
    const fs::path dir = fresh_dir("clash");
    const std::string png = (dir / "y.png").string(), depth_png = (dir / "y.depth.png").string();
    // The example of the bug: --out d/y.png --aov depth --out d/y.depth.png.
    CHECK(planned_files({png, depth_png}, {"depth"}) ==
          std::vector<std::string>{png, depth_png, depth_png, (dir / "y.depth.depth.png").string()});
    CHECK_THROWS_WITH_AS(check_distinct_files(planned_files({png, depth_png}, {"depth"})),
                         doctest::Contains("y.depth.png: two outputs would write the same file"), UsageError);
    CHECK_THROWS_AS(write_frame(small_frame(), {png, depth_png}, {"depth"}, false), UsageError);
    CHECK(listing(dir).empty());
    // "all" is expanded at write time, and still refused before writing.
    CHECK_THROWS_AS(write_frame(small_frame(), {png, (dir / "y.normal.png").string()}, {"all"}, false), UsageError);
    CHECK(listing(dir).empty());
    // Spelled differently, one file: "./" parts and a symbolic link to it.
    CHECK_THROWS_AS(check_distinct_files({png, (dir / "." / "y.png").string()}), UsageError);
    fs::create_symlink("y.png", dir / "link.png");
    CHECK_THROWS_WITH_AS(check_distinct_files({png, (dir / "link.png").string()}), doctest::Contains("also written as"),
                         UsageError);
    CHECK_NOTHROW(check_distinct_files({png, (dir / "y.exr").string()}));
}

TEST_CASE("a PNG frame's files are renamed once, with no temporary left") {
    const fs::path dir = fresh_dir("once");
    const auto written = write_frame(small_frame(), {(dir / "f.png").string()}, {"depth"}, false);
    CHECK(written.size() == 2);
    CHECK(listing(dir) == std::vector<std::string>{"f.depth.png", "f.png"});
}

TEST_CASE("a frame that does not fit in memory is refused with the size it needs") {
    // 16384² PNG: (16 + 4 + 2·3) B per pixel · 2^28 pixels + 64 MiB = 6.6 GiB.
    const std::uint64_t need = frame_bytes(16384, 16384, 0, false);
    CHECK(need == 26ull * 16384 * 16384 + (64ull << 20));
    CHECK_THROWS_WITH_AS(check_fits("16384x16384", need, 4ull << 30),
                         "--size 16384x16384: the frame needs about 6.6 GiB of memory, but only 4.0 GiB are available",
                         std::runtime_error);
    CHECK_NOTHROW(check_fits("16384x16384", need, need));
    CHECK_NOTHROW(check_fits("16384x16384", need, 0));  // unknown: no check
    CHECK(available_bytes() > 0);
}
