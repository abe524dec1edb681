// The prefiltered environment: once per process (every frame of a sequence shares it), and kept
// between processes in the cache folder (tools/environment_cache.h) — a hit gives the
// same floats and the same frame as a prefilter; a corrupt, truncated or foreign cache file is
// ignored and the result computed again; a cache that cannot be written is a warning.
#include "tools/environment_cache.h"
#include "tools/rasterkit_main.h"

#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

using namespace rk;
using namespace rk::cli;
namespace fs = std::filesystem;

namespace {

const std::string env_path = std::string(RASTERKIT_SOURCE_DIR) + "/tests/fuzz/corpus/env/grad16.hdr";
const std::string model_path = std::string(RASTERKIT_SOURCE_DIR) + "/tests/data/models/spheres.glb";

fs::path fresh_dir(const std::string& name) {
    const fs::path dir = fs::path(RASTERKIT_BINARY_DIR) / "environment_cache" / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

std::vector<std::uint8_t> bytes_of(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

void write_bytes(const fs::path& path, const std::vector<std::uint8_t>& bytes) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}

int rasterkit(std::vector<std::string> args) {
    args.insert(args.begin(), "rasterkit");
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    return rk::cli::rasterkit_main(int(argv.size()), argv.data());
}

// The render every case compares: spheres under grad16.hdr, as EXR (floats, fixed date).
int render(const fs::path& cache, const fs::path& out, const std::string& frames = "") {
    std::vector<std::string> args = {"render",      "--model", model_path,   "--env",   env_path, "--size",
                                     "48x32",       "--samples", "1",        "--env-cache", cache.string(),
                                     "--out",       out.string()};
    if (!frames.empty()) {
        args.push_back("--frames");
        args.push_back(frames);
    }
    return rasterkit(args);
}

const EnvironmentFile& environment() {
    static const EnvironmentFile file = open_environment(env_path);
    return file;
}

}  // namespace

TEST_CASE("a sequence of frames prefilters its environment once") {
    ::setenv("SOURCE_DATE_EPOCH", "0", 1);
    const fs::path dir = fresh_dir("sequence");
    const std::uint64_t before = pbr::prefilter_runs();
    REQUIRE(render("none", dir / "f_#.exr", "0-3") == 0);
    for (int n = 0; n < 4; ++n) CHECK(fs::exists(dir / ("f_" + std::to_string(n) + ".exr")));
    CHECK(pbr::prefilter_runs() - before == 1);
}

TEST_CASE("the cache folder: the environment key, where it lives, none") {
    const std::string name = environment_cache_name(environment());
    CHECK(name.size() == 4 + 32 + 6);
    CHECK(name.rfind("env-", 0) == 0);
    // Every setting is part of the key; the file's bytes too.
    PrefilterSettings other;
    other.samples = 64;
    CHECK(environment_cache_name(environment(), other) != name);
    other = {};
    other.levels = 5;
    CHECK(environment_cache_name(environment(), other) != name);
    other = {};
    other.max_width = 512;
    CHECK(environment_cache_name(environment(), other) != name);
    EnvironmentFile changed = environment();
    changed.bytes.back() ^= 1;
    CHECK(environment_cache_name(changed) != name);

    CHECK(environment_cache_folder("/x/y") == "/x/y");
    CHECK(environment_cache_folder("none") == "");
    ::setenv("RASTERKIT_CACHE_DIR", "/from/variable", 1);
    ::setenv("XDG_CACHE_HOME", "/xdg", 1);
    CHECK(environment_cache_folder("") == "/from/variable");
    CHECK(environment_cache_folder("/flag") == "/flag");
    ::setenv("RASTERKIT_CACHE_DIR", "none", 1);
    CHECK(environment_cache_folder("") == "");
    ::unsetenv("RASTERKIT_CACHE_DIR");
    CHECK(environment_cache_folder("") == "/xdg/rasterkit");
    ::unsetenv("XDG_CACHE_HOME");
    ::setenv("HOME", "/home/someone", 1);
    CHECK(environment_cache_folder("") == "/home/someone/.cache/rasterkit");
}

TEST_CASE("a cache hit gives the prefilter's very floats, and the same frame") {
    ::setenv("SOURCE_DATE_EPOCH", "0", 1);
    const fs::path dir = fresh_dir("hit");
    const fs::path cache = dir / "cache";  // created on first use
    const std::string name = environment_cache_name(environment());

    const std::uint64_t before = pbr::prefilter_runs();
    const CachedEnvironment cold = prefiltered_environment(environment(), cache.string());
    CHECK_FALSE(cold.hit);
    CHECK(cold.warning.empty());
    CHECK(pbr::prefilter_runs() - before == 1);
    REQUIRE(fs::exists(cache / name));
    // Nothing but the cache file: its temporary was renamed.
    CHECK(std::distance(fs::directory_iterator(cache), fs::directory_iterator()) == 1);

    const CachedEnvironment warm = prefiltered_environment(environment(), cache.string());
    CHECK(warm.hit);
    CHECK(pbr::prefilter_runs() - before == 1);
    CHECK(encode_prefiltered(warm.environment, name) == encode_prefiltered(cold.environment, name));
    // And what a process without the cache computes.
    const CachedEnvironment none = prefiltered_environment(environment(), "");
    CHECK(encode_prefiltered(none.environment, name) == encode_prefiltered(cold.environment, name));

    const fs::path frames = dir / "frames";
    fs::create_directories(frames);
    REQUIRE(render("none", frames / "uncached.exr") == 0);
    REQUIRE(render(cache, frames / "warm.exr") == 0);
    CHECK(pbr::prefilter_runs() - before == 3);  // cold, none and the uncached render; not the warm one
    CHECK(bytes_of(frames / "warm.exr") == bytes_of(frames / "uncached.exr"));
}

TEST_CASE("a corrupt, truncated or foreign cache file is ignored, computed again and replaced") {
    ::setenv("SOURCE_DATE_EPOCH", "0", 1);
    const fs::path dir = fresh_dir("corrupt");
    const fs::path cache = dir / "cache";
    const std::string name = environment_cache_name(environment());
    const CachedEnvironment cold = prefiltered_environment(environment(), cache.string());
    const std::vector<std::uint8_t> good = bytes_of(cache / name);
    REQUIRE(good.size() > 100);
    REQUIRE(decode_prefiltered(good, name));
    // The header the fuzz target wraps its inputs in is encode_prefiltered's.
    CHECK(cache_file_bytes({good.begin() + 50, good.end()}, name) == good);
    REQUIRE(render("none", dir / "uncached.exr") == 0);

    struct Case {
        const char* what;
        std::vector<std::uint8_t> bytes;
    };
    std::vector<Case> cases;
    cases.push_back({"empty", {}});
    cases.push_back({"garbage", std::vector<std::uint8_t>(good.size(), 0xA5)});
    cases.push_back({"truncated to its header", {good.begin(), good.begin() + 50}});
    cases.push_back({"truncated by one byte", {good.begin(), good.end() - 1}});
    std::vector<std::uint8_t> longer = good;
    longer.push_back(0);
    cases.push_back({"one byte too long", longer});
    std::vector<std::uint8_t> version = good;
    version[6] ^= 0x7F;  // the format version after the 6-byte magic
    cases.push_back({"another format version", version});
    std::vector<std::uint8_t> magic = good;
    magic[0] = 'X';
    cases.push_back({"another magic", magic});
    std::vector<std::uint8_t> flipped = good;
    flipped[good.size() / 2] ^= 0x10;  // a texel's bit: only the payload's hash sees it
    cases.push_back({"a flipped bit in the payload", flipped});
    std::vector<std::uint8_t> size = good;
    size[6 + 4 + 16] ^= 0x01;  // the payload size
    cases.push_back({"a wrong payload size", size});

    for (const Case& c : cases) {
        CAPTURE(c.what);
        CHECK_FALSE(decode_prefiltered(c.bytes, name));
        write_bytes(cache / name, c.bytes);
        const std::uint64_t before = pbr::prefilter_runs();
        const CachedEnvironment again = prefiltered_environment(environment(), cache.string());
        CHECK_FALSE(again.hit);
        CHECK(again.warning.empty());
        CHECK(pbr::prefilter_runs() - before == 1);
        CHECK(encode_prefiltered(again.environment, name) == good);
        CHECK(bytes_of(cache / name) == good);  // replaced by a valid file

        // The command line too: no error, the frame a render without a cache draws.
        write_bytes(cache / name, c.bytes);
        REQUIRE(render(cache, dir / "recomputed.exr") == 0);
        CHECK(bytes_of(dir / "recomputed.exr") == bytes_of(dir / "uncached.exr"));
        CHECK(bytes_of(cache / name) == good);
    }
    // Another key's valid file under this name is not this environment's.
    PrefilterSettings other;
    other.samples = 16;
    CHECK_FALSE(decode_prefiltered(good, environment_cache_name(environment(), other)));
}

TEST_CASE("a cache folder that cannot be made or written is a warning, never a failure") {
    ::setenv("SOURCE_DATE_EPOCH", "0", 1);
    const fs::path dir = fresh_dir("unwritable");
    write_bytes(dir / "a-file", {1, 2, 3});
    const CachedEnvironment under_file = prefiltered_environment(environment(), (dir / "a-file" / "cache").string());
    CHECK_FALSE(under_file.hit);
    CHECK(under_file.warning.find("environment cache: ") == 0);
    CHECK(under_file.warning.find('\n') == std::string::npos);
    const CachedEnvironment none = prefiltered_environment(environment(), "");
    CHECK(encode_prefiltered(under_file.environment, "k") == encode_prefiltered(none.environment, "k"));

    // The cache file's name taken by a folder: the result is computed, the folder stays.
    const fs::path cache = dir / "cache";
    fs::create_directories(cache / environment_cache_name(environment()));
    const CachedEnvironment blocked = prefiltered_environment(environment(), cache.string());
    CHECK_FALSE(blocked.hit);
    CHECK_FALSE(blocked.warning.empty());
    CHECK(fs::is_directory(cache / environment_cache_name(environment())));

    REQUIRE(render("none", dir / "uncached.exr") == 0);
    REQUIRE(render(dir / "a-file" / "cache", dir / "warned.exr") == 0);
    CHECK(bytes_of(dir / "warned.exr") == bytes_of(dir / "uncached.exr"));
}

TEST_CASE("the built-in studio is cached too, as the floats default_studio_environment() holds") {
    const fs::path cache = fresh_dir("studio");
    const std::string name = studio_cache_name();
    CHECK(name != environment_cache_name(environment()));
    const CachedEnvironment cold = prefiltered_studio(cache.string());
    CHECK_FALSE(cold.hit);
    REQUIRE(fs::exists(cache / name));
    const std::uint64_t before = pbr::prefilter_runs();
    const CachedEnvironment warm = prefiltered_studio(cache.string());
    CHECK(warm.hit);
    CHECK(pbr::prefilter_runs() == before);
    const std::vector<std::uint8_t> studio = encode_prefiltered(pbr::default_studio_environment(), name);
    CHECK(encode_prefiltered(cold.environment, name) == studio);
    CHECK(encode_prefiltered(warm.environment, name) == studio);
}
