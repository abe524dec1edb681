// The landscape's height field: a grid of heights, one sample per world unit, generated from
// value-noise fBm (sheet 07 task 3, "Vertex Displacement"). The terrain's vertices are grid
// points displaced along +y by the stored height; their normals come from the four direct
// neighbours in the grid (the vectors p and q of the exercise's figure connecting them).
#pragma once

#include "pipeline/bounds.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace rk {

// A peak added to the noise (negative: a hollow): height += lift · e^(−r/radius), r the
// horizontal distance from centre. The scene uses two to put the course figure's big rock
// and the low ground in front of its camera where the figure has them; the noise does the rest.
struct Landmark {
    glm::vec2 centre{0.0f};
    float radius = 100.0f;
    float lift = 0.0f;
};

struct HeightfieldParams {
    int size_x = 2560, size_z = 2560;      // samples along x and z (1 world unit apart)
    glm::vec2 origin{-1000.0f, -1500.0f};  // world (x, z) of sample (0, 0)
    float height_scale = 100.0f;           // world height of a noise value of 1
    float lacunarity = 2.01f;              // frequency ratio of successive octaves
    float gain = 0.5f;                     // amplitude ratio of successive octaves
    int octaves = 9;
    float base_period = 420.0f;  // world units per lattice cell of the first octave
    std::uint32_t seed = 499;
    std::vector<Landmark> landmarks;
};

class Heightfield {
public:
    explicit Heightfield(const HeightfieldParams& params);

    const HeightfieldParams& params() const { return params_; }
    int size_x() const { return params_.size_x; }
    int size_z() const { return params_.size_z; }

    // The world height of sample (i, j), clamped to the grid (GL's CLAMP_TO_EDGE, as the
    // exercise's height texture is sampled).
    float at(int i, int j) const {
        i = std::clamp(i, 0, params_.size_x - 1);
        j = std::clamp(j, 0, params_.size_z - 1);
        return heights_[static_cast<std::size_t>(j) * static_cast<std::size_t>(params_.size_x) +
                        static_cast<std::size_t>(i)];
    }
    // World (x, z) of sample (i, j).
    glm::vec2 world_xz(float i, float j) const { return params_.origin + glm::vec2(i, j); }

    // The grid normal at sample (i, j). With the neighbours' heights h(i±1, j), h(i, j±1) and a
    // spacing of 1, the vectors joining them are p = (2, h(i+1,j) − h(i−1,j), 0) along x and
    // q = (0, h(i,j+1) − h(i,j−1), 2) along z; the normal is perpendicular to both:
    //   n ∝ q × p = (−2·Δx h, 4, −2·Δz h) ∝ (−Δx h, 2, −Δz h)
    // (pointing up, +y). At the border the clamped neighbours give one-sided differences.
    glm::vec3 normal(int i, int j) const {
        const float dx = at(i + 1, j) - at(i - 1, j);
        const float dz = at(i, j + 1) - at(i, j - 1);
        return glm::normalize(glm::vec3(-dx, 2.0f, -dz));
    }

    // Bilinear height at world (x, z) (clamped at the border).
    float height(float x, float z) const;

    // The lowest and highest height in the samples [i0, i1] × [j0, j1].
    glm::vec2 range(int i0, int j0, int i1, int j1) const;

    Bounds bounds() const;

private:
    HeightfieldParams params_;
    std::vector<float> heights_;
};

// The noise value (in about [0, 1]) the height field stores, at world (x, z): a heterogeneous
// fBm (see heightfield.cpp). Exposed for the tests.
float terrain_noise(const HeightfieldParams& params, glm::vec2 xz);
// The height the field stores at world (x, z), computed for that one point (the grid is built
// row by row, faster, with the same float operations: the tests compare the two).
float terrain_height(const HeightfieldParams& params, glm::vec2 xz);

}  // namespace rk
