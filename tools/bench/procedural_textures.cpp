#include "tools/bench/procedural_textures.h"

#include "scenes/noise.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace rk::bench {

float hash_f01(std::uint32_t key) { return static_cast<float>(noise::hash_u32(key) >> 8) * (1.0f / 16777216.0f); }

float value_noise(float u, float v, int period, std::uint32_t seed) {
    const float fu = std::floor(u), fv = std::floor(v);
    const int iu = static_cast<int>(fu), iv = static_cast<int>(fv);
    const float fx = u - fu, fy = v - fv;
    const float sx = fx * fx * (3.0f - 2.0f * fx), sy = fy * fy * (3.0f - 2.0f * fy);
    const int mask = period - 1;
    const int x0 = iu & mask, x1 = (iu + 1) & mask, y0 = iv & mask, y1 = (iv + 1) & mask;
    const auto lattice = [base = seed * 65536u](int x, int y) {
        return hash_f01(base + static_cast<std::uint32_t>(y * 256 + x));
    };
    const float a = lattice(x0, y0), b = lattice(x1, y0), c = lattice(x0, y1), d = lattice(x1, y1);
    const float ab = a + (b - a) * sx, cd = c + (d - c) * sx;
    return ab + (cd - ab) * sy;
}

float fbm_texel(int x, int y, const std::vector<Octave>& octaves) {
    float n = 0.0f;
    for (const Octave& o : octaves) {
        const float scale = static_cast<float>(o.period) / 256.0f;
        const float u = (static_cast<float>(x) + 0.5f) * scale, v = (static_cast<float>(y) + 0.5f) * scale;
        n = n + o.amplitude * value_noise(u, v, o.period, o.seed);
    }
    return n;
}

namespace {

// Clamped to [0, 1], then ⌊255 v + ½⌋.
std::uint8_t unorm8(float v) {
    v = std::min(1.0f, std::max(0.0f, v));
    return static_cast<std::uint8_t>(static_cast<int>(v * 255.0f + 0.5f));
}

constexpr int tex_size = MipChain8::procedural_texture_size;

// A chain whose level 0 has texel (x, y) = texel(x, y), with its box-filtered levels.
template <class F>
MipChain8 make_chain(F texel) {
    std::vector<std::uint8_t> level0(std::size_t(tex_size) * tex_size * 4);
    for (int y = 0; y < tex_size; ++y)
        for (int x = 0; x < tex_size; ++x) {
            const auto rgba = texel(x, y);
            std::copy(rgba.begin(), rgba.end(), level0.begin() + (std::ptrdiff_t(y) * tex_size + x) * 4);
        }
    MipChain8 chain;
    chain.levels.push_back(std::move(level0));
    build_box_mips(chain);
    return chain;
}

}  // namespace

void build_box_mips(MipChain8& chain) {
    for (std::size_t l = chain.levels.size(); l < std::size_t(MipChain8::level_count); ++l) {
        const int src_size = chain.size(l - 1), size = chain.size(l);
        const std::vector<std::uint8_t>& s = chain.levels[l - 1];
        std::vector<std::uint8_t> d(std::size_t(size) * size * 4);
        const auto at = [&](int x, int y, int c) { return int(s[(std::size_t(y) * src_size + x) * 4 + c]); };
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x)
                for (int c = 0; c < 4; ++c) {
                    const int sum = at(2 * x, 2 * y, c) + at(2 * x + 1, 2 * y, c) + at(2 * x, 2 * y + 1, c) +
                                    at(2 * x + 1, 2 * y + 1, c);
                    d[(std::size_t(y) * size + x) * 4 + c] = static_cast<std::uint8_t>((sum + 2) >> 2);
                }
        chain.levels.push_back(std::move(d));
    }
}

std::uint32_t fnv1a(const MipChain8& chain) {
    std::uint32_t h = 2166136261u;
    for (const std::vector<std::uint8_t>& level : chain.levels)
        for (const std::uint8_t b : level) {
            h ^= b;
            h *= 16777619u;
        }
    return h;
}

Texture2D<glm::vec4> to_texture(const MipChain8& chain) {
    Texture2D<glm::vec4> tex;
    for (std::size_t l = 0; l < chain.levels.size(); ++l) {
        const int size = chain.size(l);
        Image2D<glm::vec4> level(size, size);
        const std::vector<std::uint8_t>& b = chain.levels[l];
        for (std::size_t i = 0; i < level.texels.size(); ++i)
            level.texels[i] = glm::vec4(b[4 * i], b[4 * i + 1], b[4 * i + 2], b[4 * i + 3]) / 255.0f;
        tex.levels.push_back(std::move(level));
    }
    return tex;
}

MipChain8 puff_texture() {
    const std::vector<Octave> octaves = {{4, 0.5f, 1}, {8, 0.3f, 2}, {16, 0.2f, 3}};
    return make_chain([&](int x, int y) {
        const float px = (static_cast<float>(x) + 0.5f) / 128.0f - 1.0f;
        const float py = (static_cast<float>(y) + 0.5f) / 128.0f - 1.0f;
        const float r2 = px * px + py * py;
        const float fall = r2 < 1.0f ? (1.0f - r2) * (1.0f - r2) : 0.0f;
        const float n = fbm_texel(x, y, octaves);
        const float a = fall * (0.3f + 0.7f * n);
        const std::uint8_t l = unorm8(a * (0.7f + 0.3f * n));
        return std::array<std::uint8_t, 4>{l, l, l, unorm8(a)};
    });
}

MipChain8 albedo_texture(Albedo which) {
    struct Spec {
        glm::vec3 base;
        float lo, span;
        std::vector<Octave> octaves;
    };
    static const Spec specs[3] = {
        {{0.22f, 0.38f, 0.10f}, 0.55f, 0.90f, {{8, 0.40f, 11}, {16, 0.30f, 12}, {32, 0.20f, 13}, {64, 0.10f, 14}}},
        {{0.46f, 0.43f, 0.40f}, 0.45f, 1.10f, {{4, 0.40f, 21}, {8, 0.30f, 22}, {32, 0.20f, 23}, {128, 0.10f, 24}}},
        {{0.80f, 0.72f, 0.52f}, 0.80f, 0.35f, {{16, 0.50f, 31}, {32, 0.20f, 32}, {64, 0.20f, 33}, {128, 0.10f, 34}}},
    };
    const Spec& s = specs[static_cast<int>(which)];
    return make_chain([&](int x, int y) {
        const float f = s.lo + s.span * fbm_texel(x, y, s.octaves);
        return std::array<std::uint8_t, 4>{unorm8(s.base.r * f), unorm8(s.base.g * f), unorm8(s.base.b * f), 255};
    });
}

}  // namespace rk::bench
