#include "raster/shadow_sampler.h"

namespace rk {

namespace {

// The n × n NEAREST taps of PCF one texel apart, centred on (s, t) (like GLSL textureOffset, which
// adds the offset in texels before wrapping: §8.14.2 with offsets u += δu), row by row.
template <class F>
void for_each_pcf_tap(const Image2D<float>& map, glm::vec3 str, int n, F&& f) {
    const float du = 1.0f / static_cast<float>(map.width), dv = 1.0f / static_cast<float>(map.height);
    const float half = 0.5f * static_cast<float>(n - 1);
    for (int j = 0; j < n; ++j) {
        const float t = str.y + (static_cast<float>(j) - half) * dv;
        for (int i = 0; i < n; ++i) f(glm::vec2(str.x + (static_cast<float>(i) - half) * du, t));
    }
}

}  // namespace

float shadow_pcf(const Image2D<float>& map, const ShadowSampler& s, glm::vec3 str, int n) {
    ShadowSampler tap = s;
    if (n <= 1) {
        tap.filter = Filter::nearest;
        return texture_shadow(map, tap, str);
    }
    if (n == 2) {
        tap.filter = Filter::linear;
        return texture_shadow(map, tap, str);
    }
    tap.filter = Filter::nearest;
    float passed = 0.0f;
    for_each_pcf_tap(map, str, n, [&](glm::vec2 st) { passed += texture_shadow(map, tap, glm::vec3(st, str.z)); });
    return passed / static_cast<float>(n * n);
}

std::vector<TexelRead> shadow_taps(const Image2D<float>& map, const ShadowSampler& s, glm::vec3 str, int n) {
    const glm::ivec2 size{map.width, map.height};
    std::vector<TexelRead> taps;
    const auto add = [&](glm::ivec2 ij, float weight) {
        TexelRead t;
        t.texel = ij;
        t.weight = weight;
        t.border = ij.x < 0 || ij.y < 0 || ij.x >= map.width || ij.y >= map.height;
        t.value.x = fetch_texel(map, ij, s.border_depth);
        t.passed = shadow_compare(s.compare_func, str.z, t.value.x);
        taps.push_back(t);
    };
    if (n == 2) {
        const BilinearFootprint f = bilinear_footprint(size, s.wrap_s, s.wrap_t, glm::vec2(str));
        for (int k = 0; k < 4; ++k) add(f.texel[k], f.weight[k]);
    } else if (n <= 1) {
        add(nearest_texel(size, s.wrap_s, s.wrap_t, glm::vec2(str)), 1.0f);
    } else {
        const float weight = 1.0f / static_cast<float>(n * n);
        for_each_pcf_tap(map, str, n,
                         [&](glm::vec2 st) { add(nearest_texel(size, s.wrap_s, s.wrap_t, st), weight); });
    }
    return taps;
}

}  // namespace rk
