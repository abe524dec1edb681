#include "raster/multisample_resolve.h"

namespace rk {

namespace {

void check_sizes(int ms_width, int ms_height, int samples, int width, int height) {
    if (width * samples != ms_width || height != ms_height)
        throw std::invalid_argument("resolve target size differs from the multisample image");
}

// The mean of n values: summed in sample order, times 1/n (exact: n is a power of two).
template <class Decode>
glm::vec4 mean(int n, Decode decode) {
    glm::vec4 sum = decode(0);
    for (int s = 1; s < n; ++s) sum += decode(s);
    return sum * (1.0f / float(n));
}

}  // namespace

void resolve_box(const Image2D<glm::vec4>& ms, int samples, Image2D<glm::vec4>& out) {
    check_sizes(ms.width, ms.height, samples, out.width, out.height);
    for (int y = 0; y < out.height; ++y) {
        const glm::vec4* src = ms.row(y);
        glm::vec4* dst = out.row(y);
        for (int x = 0; x < out.width; ++x) {
            const glm::vec4* p = src + x * samples;
            dst[x] = mean(samples, [&](int s) { return p[s]; });
        }
    }
}

void resolve_box(const Image2D<Rgba8>& ms, int samples, bool srgb, Image2D<Rgba8>& out) {
    check_sizes(ms.width, ms.height, samples, out.width, out.height);
    for (int y = 0; y < out.height; ++y) {
        const Rgba8* src = ms.row(y);
        Rgba8* dst = out.row(y);
        for (int x = 0; x < out.width; ++x) {
            const Rgba8* p = src + x * samples;
            if (srgb)
                dst[x] = linear_to_srgb8_alpha8(mean(samples, [&](int s) { return srgb8_alpha8_to_linear(p[s]); }));
            else
                dst[x] = vec4_to_rgba8(mean(samples, [&](int s) { return rgba8_to_vec4(p[s]); }));
        }
    }
}

}  // namespace rk
