// The guide's figures are what the code renders. `rasterkit figures` (the executable, one
// process, every figure at its own size) must make exactly the PNGs committed in docs/figures/,
// no more and no fewer, and each one's decoded pixels must equal the committed file's exactly:
// every figure is an 8-bit PNG, lossless, so there is no tolerance. A change that alters a figure
// fails here until the figures are remade with `rasterkit figures --out docs/figures`.
#include "scenes/image_files/texture_decoding.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>
#include <sys/wait.h>

namespace fs = std::filesystem;

namespace {

std::set<std::string> png_names(const fs::path& dir) {
    std::set<std::string> names;
    for (const fs::directory_entry& e : fs::directory_iterator(dir))
        if (e.path().extension() == ".png") names.insert(e.path().filename().string());
    return names;
}

rk::DecodedImage decoded(const fs::path& file) {
    rk::DecodedImage image;
    std::string error;
    INFO(file.string(), ": ", error);
    REQUIRE(rk::read_image_file_rgba8(file.string(), image, error));
    return image;
}

}  // namespace

TEST_CASE("docs/figures holds exactly what `rasterkit figures` renders, pixel for pixel") {
    const fs::path source = RASTERKIT_SOURCE_DIR;
    const fs::path committed = source / "docs" / "figures";
    const fs::path made = fs::path(RASTERKIT_BINARY_DIR) / "test_figures_out";
    fs::remove_all(made);
    const std::string command = std::string("\"") + RASTERKIT_EXE + "\" figures --out \"" + made.string() +
                                "\" --source \"" + source.string() + "\"";
    const int status = std::system(command.c_str());
    REQUIRE(WIFEXITED(status));
    REQUIRE(WEXITSTATUS(status) == 0);

    const std::set<std::string> made_names = png_names(made), committed_names = png_names(committed);
    for (const std::string& n : committed_names) CHECK_MESSAGE(made_names.count(n), "not made by figures: " << n);
    for (const std::string& n : made_names) CHECK_MESSAGE(committed_names.count(n), "not in docs/figures: " << n);
    CHECK(made_names.size() >= 50);  // every scene frame and the model figures (54 when written)

    for (const std::string& n : committed_names) {
        if (!made_names.count(n)) continue;
        const rk::DecodedImage a = decoded(committed / n), b = decoded(made / n);
        INFO("docs/figures/", n, ": committed ", a.width, "x", a.height, ", rendered ", b.width, "x", b.height);
        REQUIRE(a.width == b.width);
        REQUIRE(a.height == b.height);
        std::size_t differing = 0;
        int largest = 0;
        for (std::size_t i = 0; i < a.rgba8.size(); i += 4) {
            int d = 0;
            for (std::size_t c = 0; c < 4; ++c) d = std::max(d, std::abs(int(a.rgba8[i + c]) - int(b.rgba8[i + c])));
            differing += d > 0;
            largest = std::max(largest, d);
        }
        INFO(differing, " pixels differ, by up to ", largest, " of 255");
        CHECK(differing == 0);
    }
    fs::remove_all(made);
}
