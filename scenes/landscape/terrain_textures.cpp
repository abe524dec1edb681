#include "scenes/landscape/terrain_textures.h"

#include "scenes/noise.h"

#include <cmath>

namespace rk {

namespace {

// Value noise that tiles with period `period` lattice cells: the lattice coordinates are wrapped
// before hashing, so the texture repeats seamlessly under Wrap::repeat.
float tiled_noise(glm::vec2 p, int period, std::uint32_t seed) {
    const glm::vec2 cell = glm::floor(p);
    const glm::vec2 f = p - cell;
    const glm::vec2 w = f * f * (3.0f - 2.0f * f);
    const auto wrap = [&](float c, int d) {
        const int v = (static_cast<int>(c) + d) % period;
        return static_cast<std::uint32_t>(v < 0 ? v + period : v);
    };
    const auto lattice = [&](int dx, int dy) { return noise::hash01(seed, wrap(cell.x, dx), wrap(cell.y, dy)); };
    const float bottom = lattice(0, 0) * (1.0f - w.x) + lattice(1, 0) * w.x;
    const float top = lattice(0, 1) * (1.0f - w.x) + lattice(1, 1) * w.x;
    return bottom * (1.0f - w.y) + top * w.y;
}

// Tiling fBm over [0, 1)²: octave k has 2^k · base cells per side.
float tiled_fbm(glm::vec2 st, int base, int octaves, std::uint32_t seed) {
    float sum = 0.0f, amplitude = 0.5f, norm = 0.0f;
    int cells = base;
    for (int k = 0; k < octaves; ++k) {
        sum += amplitude * tiled_noise(st * float(cells), cells, seed + 101u * static_cast<std::uint32_t>(k));
        norm += amplitude;
        cells *= 2;
        amplitude *= 0.5f;
    }
    return sum / norm;
}

float smooth01(float e0, float e1, float x) {
    const float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
    return t * t * (3.0f - 2.0f * t);
}

template <class F>
Texture2D<glm::vec4> bake(int size, F texel) {
    Image2D<glm::vec4> img(size, size);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x)
            img.at(x, y) = texel(glm::vec2((float(x) + 0.5f) / float(size), (float(y) + 0.5f) / float(size)));
    Texture2D<glm::vec4> t;
    t.levels.push_back(std::move(img));
    generate_mipmaps(t);
    return t;
}

}  // namespace

TerrainTextures make_terrain_textures(int size) {
    TerrainTextures t;
    // Grass: dark and yellowish greens in blotches, with brown earth showing through. Linear RGB,
    // picked against the course's figure (its grass is about sRGB (80, 110, 35)).
    t.grass = bake(size, [](glm::vec2 st) {
        const float blotch = tiled_fbm(st, 4, 5, 11u);
        const float fine = tiled_fbm(st, 32, 3, 12u);
        const glm::vec3 dark(0.035f, 0.075f, 0.012f), light(0.11f, 0.17f, 0.025f), earth(0.10f, 0.075f, 0.03f);
        glm::vec3 c = glm::mix(dark, light, smooth01(0.3f, 0.7f, blotch));
        c = glm::mix(c, earth, 0.6f * smooth01(0.62f, 0.8f, tiled_fbm(st, 8, 4, 13u)));
        return glm::vec4(c * (0.75f + 0.5f * fine), 1.0f);
    });
    // Rock: light grey with darker bands (strata: the noise is stretched along one axis).
    t.rock = bake(size, [](glm::vec2 st) {
        const float bands = tiled_fbm(glm::vec2(st.x, st.y), 4, 6, 21u);
        const float grain = tiled_fbm(st, 16, 4, 22u);
        const float v = 0.08f + 0.42f * smooth01(0.3f, 0.7f, bands) * (0.5f + 1.0f * grain);
        return glm::vec4(v * glm::vec3(1.0f, 0.98f, 0.93f), 1.0f);
    });
    // Sand: warm ochre with fine grain.
    t.sand = bake(size, [](glm::vec2 st) {
        const float g = tiled_fbm(st, 16, 4, 31u);
        return glm::vec4(glm::vec3(0.62f, 0.36f, 0.11f) * (0.8f + 0.4f * g), 1.0f);
    });
    // Waves: the normal of the height field w(s, t) = fBm, n ∝ (−∂w/∂s, −∂w/∂t, 1/k) by central
    // differences over one texel.
    t.waves = bake(size, [size](glm::vec2 st) {
        const float e = 1.0f / float(size);
        const auto w = [](glm::vec2 p) { return tiled_fbm(p, 8, 3, 41u); };
        const float ds = (w(st + glm::vec2(e, 0)) - w(st - glm::vec2(e, 0))) / (2.0f * e);
        const float dt = (w(st + glm::vec2(0, e)) - w(st - glm::vec2(0, e))) / (2.0f * e);
        return glm::vec4(glm::normalize(glm::vec3(-ds, -dt, 40.0f)), 1.0f);
    });
    return t;
}

}  // namespace rk
