// rasterkit compare A B: how alike two images of one size are — the mean absolute difference of
// their 8-bit sRGB values and their structural similarity (SSIM, tools/image_similarity.h). The
// guide measures the scenes' frames against the course's result images with it (docs/landscape.md).
#include "scenes/image_files/texture_decoding.h"
#include "tools/commands.h"
#include "tools/image_similarity.h"

#include <cstdio>
#include <stdexcept>

namespace rk::cli {

namespace {

DecodedImage read_rgba8(const std::string& path) {
    DecodedImage image;
    std::string error;
    if (!read_image_file_rgba8(path, image, error)) throw std::runtime_error(path + ": " + error);
    return image;
}

}  // namespace

CLI::App* add_compare_command(CLI::App& app, CompareArgs& a) {
    CLI::App* cmd = app.add_subcommand("compare", "print the mean difference and the SSIM of two images of one size");
    cmd->add_option("first", a.first, "an image file (PNG, JPEG, ...)")->required();
    cmd->add_option("second", a.second, "an image file of the same size")->required();
    cmd->footer("\nExample: rasterkit compare out/landscape.png tests/data/course/figure-1c-landscape.png");
    return cmd;
}

void run_compare(const CompareArgs& a) {
    const DecodedImage first = read_rgba8(a.first), second = read_rgba8(a.second);
    Similarity s;
    try {
        s = image_similarity(first, second);
    } catch (const std::invalid_argument& e) {
        throw std::runtime_error(a.first + ", " + a.second + ": " + e.what());
    }
    std::printf("mean difference %.2f of 255, SSIM %.4f\n", s.mean_difference, s.ssim);
}

}  // namespace rk::cli
