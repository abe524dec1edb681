#include "tools/image_similarity.h"

#include <array>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

namespace rk::cli {

namespace {

constexpr int radius = 5;  // the 11×11 window
using Kernel = std::array<double, 2 * radius + 1>;

Kernel gaussian_window() {
    Kernel k{};
    double sum = 0.0;
    for (int i = -radius; i <= radius; ++i) sum += k[std::size_t(i + radius)] = std::exp(-(i * i) / (2.0 * 1.5 * 1.5));
    for (double& v : k) v /= sum;
    return k;
}

std::vector<double> luma(const DecodedImage& im) {
    std::vector<double> y(std::size_t(im.width) * std::size_t(im.height));
    for (std::size_t i = 0; i < y.size(); ++i)
        y[i] = 0.299 * im.rgba8[4 * i] + 0.587 * im.rgba8[4 * i + 1] + 0.114 * im.rgba8[4 * i + 2];
    return y;
}

// The separable Gaussian mean of `v` over each window that lies inside the image: an image of
// (width − 2r) × (height − 2r) values.
std::vector<double> window_means(const std::vector<double>& v, int width, int height, const Kernel& k) {
    const int w = width - 2 * radius, h = height - 2 * radius;
    std::vector<double> rows(std::size_t(w) * std::size_t(height)), out(std::size_t(w) * std::size_t(h));
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < w; ++x) {
            double s = 0.0;
            for (int i = 0; i <= 2 * radius; ++i) s += k[std::size_t(i)] * v[std::size_t(y) * std::size_t(width) + std::size_t(x + i)];
            rows[std::size_t(y) * std::size_t(w) + std::size_t(x)] = s;
        }
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            double s = 0.0;
            for (int i = 0; i <= 2 * radius; ++i) s += k[std::size_t(i)] * rows[std::size_t(y + i) * std::size_t(w) + std::size_t(x)];
            out[std::size_t(y) * std::size_t(w) + std::size_t(x)] = s;
        }
    return out;
}

}  // namespace

Similarity image_similarity(const DecodedImage& a, const DecodedImage& b) {
    if (a.width != b.width || a.height != b.height)
        throw std::invalid_argument("the images differ in size (" + std::to_string(a.width) + "x" +
                                    std::to_string(a.height) + " and " + std::to_string(b.width) + "x" +
                                    std::to_string(b.height) + ")");
    if (a.width < 2 * radius + 1 || a.height < 2 * radius + 1)
        throw std::invalid_argument("the images are smaller than SSIM's 11x11 window");
    Similarity s;
    double total = 0.0;
    const std::size_t pixels = std::size_t(a.width) * std::size_t(a.height);
    for (std::size_t i = 0; i < pixels; ++i)
        for (std::size_t c = 0; c < 3; ++c) total += std::abs(int(a.rgba8[4 * i + c]) - int(b.rgba8[4 * i + c]));
    s.mean_difference = total / double(3 * pixels);

    const Kernel k = gaussian_window();
    const std::vector<double> x = luma(a), y = luma(b);
    std::vector<double> xx(pixels), yy(pixels), xy(pixels);
    for (std::size_t i = 0; i < pixels; ++i) {
        xx[i] = x[i] * x[i];
        yy[i] = y[i] * y[i];
        xy[i] = x[i] * y[i];
    }
    const auto mean = [&](const std::vector<double>& v) { return window_means(v, a.width, a.height, k); };
    const std::vector<double> mx = mean(x), my = mean(y), mxx = mean(xx), myy = mean(yy), mxy = mean(xy);
    const double c1 = (0.01 * 255.0) * (0.01 * 255.0), c2 = (0.03 * 255.0) * (0.03 * 255.0);
    double sum = 0.0;
    for (std::size_t i = 0; i < mx.size(); ++i) {
        const double vx = mxx[i] - mx[i] * mx[i], vy = myy[i] - my[i] * my[i], cxy = mxy[i] - mx[i] * my[i];
        sum += (2.0 * mx[i] * my[i] + c1) * (2.0 * cxy + c2) / ((mx[i] * mx[i] + my[i] * my[i] + c1) * (vx + vy + c2));
    }
    s.ssim = sum / double(mx.size());
    return s;
}

}  // namespace rk::cli
