// The similarity `rasterkit compare` prints (tools/image_similarity.h), against values computed
// by hand from the definitions: the mean difference of two flat images is the difference of
// their values; SSIM is 1 for an image and itself, the luminance term alone for two flat images
// (no variance: the structure term is C2/C2 = 1), and negative for an image and its negative.
#include "tools/image_similarity.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <stdexcept>

namespace {

rk::DecodedImage flat(int w, int h, std::uint8_t v) {
    rk::DecodedImage im;
    im.width = w;
    im.height = h;
    im.rgba8.assign(std::size_t(w) * std::size_t(h) * 4, v);
    return im;
}

rk::DecodedImage noise(int w, int h, unsigned seed) {
    rk::DecodedImage im = flat(w, h, 0);
    std::mt19937 rng(seed);
    for (std::size_t i = 0; i < im.rgba8.size(); ++i) im.rgba8[i] = i % 4 == 3 ? 255 : std::uint8_t(rng() % 256);
    return im;
}

}  // namespace

TEST_CASE("an image and itself: no difference, SSIM 1") {
    const rk::DecodedImage a = noise(40, 30, 1);
    const rk::cli::Similarity s = rk::cli::image_similarity(a, a);
    CHECK(s.mean_difference == 0.0);
    CHECK(s.ssim == doctest::Approx(1.0).epsilon(1e-12));
}

TEST_CASE("two flat images: the difference of their values, SSIM's luminance term") {
    const rk::cli::Similarity s = rk::cli::image_similarity(flat(32, 32, 100), flat(32, 32, 110));
    CHECK(s.mean_difference == doctest::Approx(10.0));
    const double c1 = (0.01 * 255) * (0.01 * 255);
    CHECK(s.ssim == doctest::Approx((2.0 * 100 * 110 + c1) / (100.0 * 100 + 110.0 * 110 + c1)).epsilon(1e-9));
}

TEST_CASE("an image and its negative: SSIM below 0; a noisier copy: between") {
    const rk::DecodedImage a = noise(48, 48, 2);
    rk::DecodedImage negative = a, noisier = a;
    for (std::size_t i = 0; i < a.rgba8.size(); ++i)
        if (i % 4 != 3) negative.rgba8[i] = std::uint8_t(255 - a.rgba8[i]);
    std::mt19937 rng(3);
    for (std::size_t i = 0; i < a.rgba8.size(); ++i)
        if (i % 4 != 3) noisier.rgba8[i] = std::uint8_t(std::clamp(int(a.rgba8[i]) + int(rng() % 41) - 20, 0, 255));
    CHECK(rk::cli::image_similarity(a, negative).ssim < 0.0);
    const double s = rk::cli::image_similarity(a, noisier).ssim;
    CHECK(s > 0.5);
    CHECK(s < 0.999);
}

TEST_CASE("images of different sizes, or smaller than the window, are refused") {
    CHECK_THROWS_AS(rk::cli::image_similarity(flat(20, 20, 0), flat(20, 21, 0)), std::invalid_argument);
    CHECK_THROWS_AS(rk::cli::image_similarity(flat(10, 10, 0), flat(10, 10, 0)), std::invalid_argument);
}
