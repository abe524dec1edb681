#include "scenes/landscape/heightfield.h"

#include "scenes/noise.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <thread>

namespace rk {

// Heterogeneous fBm ("heterogeneous terrain", Musgrave): octave k adds
//   Δ_k = gain^k · n_k(p · lacunarity^k) · v_{k−1}
// to the running value v (v_0 = n_0), i.e. each octave's detail is scaled by the height built so
// far. Low ground (v small) stays smooth — beaches and lake beds — and high ground gets rough,
// as real mountains do; plain fBm would be equally rough everywhere. n is value noise in [0, 1];
// every octave has its own seed and a shifted lattice so their grid lines do not coincide.
float terrain_noise(const HeightfieldParams& params, glm::vec2 xz) {
    glm::vec2 p = xz / params.base_period;
    float v = noise::value_noise(p, params.seed);
    float amplitude = 1.0f;
    for (int k = 1; k < params.octaves; ++k) {
        p = p * params.lacunarity + glm::vec2(17.31f, -9.77f);
        amplitude *= params.gain;
        v += amplitude * noise::value_noise(p, params.seed + 7919u * static_cast<std::uint32_t>(k)) * v;
    }
    return v;
}

namespace {

// The noise value to height: v ≈ 0.2 .. 2 is spread so that about half of the ground lies under
// the water at 0.3 · scale and the rest rises in steepening hills (the power > 1 flattens the low
// ground and sharpens peaks). The lowest ground is 0.18 · scale: shallow lakes whose bottom shows
// through the water, as in the course's figure: below the water line x = 0.3 the ground is
// lifted linearly, 0.18 + 0.4·x (continuous at 0.3), so lake beds lie 0 .. 12 units deep.
float shape_height(float v, float lift) {
    const float s = std::max(v - 0.25f, 0.0f) / 1.15f;
    const float x = std::max(s * std::sqrt(s) * 1.25f + lift, 0.0f);
    return x >= 0.3f ? x : 0.18f + 0.4f * x;
}

// The noise value at world (x, z) as a height: shaped, plus the landmarks.
float height_from_noise(const HeightfieldParams& params, glm::vec2 xz, float noise_value) {
    float lift = 0.0f;  // the landmarks, in units of the height scale
    for (const Landmark& l : params.landmarks) {
        const glm::vec2 d = xz - l.centre;
        lift += l.lift / params.height_scale * std::exp(-std::sqrt(glm::dot(d, d)) / l.radius);
    }
    return params.height_scale * shape_height(noise_value, lift);
}

// The noise of terrain_noise for a whole grid, row by row, with the same float operations in the
// same order (so the heights are bit-identical to terrain_noise at every sample) but without
// recomputing what a row shares. Octave k's lattice coordinate p_k = p_{k−1}·lacunarity + offset
// acts on x and z separately, so p_k.x depends only on the column i and p_k.y only on the row j:
// both are tabulated once. Along one row the value noise's cell row iy and weight w_y are then
// fixed per octave, and the lattice values it needs lie on the two lattice lines iy and iy + 1:
// they are hashed once per row (about 2 × 1,700 values for 9 octaves over 2560 columns) instead
// of four times per sample and octave (92,000 per row).
class GridNoise {
public:
    explicit GridNoise(const HeightfieldParams& params) : params_(params), octaves_(std::max(params.octaves, 1)) {
        const int nx = params.size_x;
        amplitude_.resize(std::size_t(octaves_));
        seed_.resize(std::size_t(octaves_));
        column_.resize(std::size_t(octaves_) * std::size_t(nx));
        first_cell_.resize(std::size_t(octaves_));
        line_length_.resize(std::size_t(octaves_));
        float amplitude = 1.0f;
        for (int k = 0; k < octaves_; ++k) {
            if (k > 0) amplitude *= params.gain;
            amplitude_[std::size_t(k)] = amplitude;
            seed_[std::size_t(k)] = k == 0 ? params.seed : params.seed + 7919u * static_cast<std::uint32_t>(k);
        }
        for (int i = 0; i < nx; ++i) {
            float x = (params.origin.x + float(i)) / params.base_period;
            for (int k = 0; k < octaves_; ++k) {
                if (k > 0) x = x * params.lacunarity + 17.31f;
                const float cell = std::floor(x);
                const float f = x - cell;
                Column& c = column_[std::size_t(k) * std::size_t(nx) + std::size_t(i)];
                c.cell = static_cast<std::int32_t>(cell);
                c.w = f * f * (3.0f - 2.0f * f);
                c.one_minus_w = 1.0f - c.w;
            }
        }
        // x grows with i, so octave k's cells run from column 0's to column nx − 1's (+ 1).
        std::size_t offset = 0;
        for (int k = 0; k < octaves_; ++k) {
            const std::int32_t lo = column_[std::size_t(k) * std::size_t(nx)].cell;
            const std::int32_t hi = column_[std::size_t(k) * std::size_t(nx) + std::size_t(nx - 1)].cell;
            first_cell_[std::size_t(k)] = lo;
            line_length_[std::size_t(k)] = std::size_t(hi - lo) + 2;
            line_offset_.push_back(offset);
            offset += line_length_[std::size_t(k)];
        }
        line_values_ = offset;
    }

    // Lattice values of row j's two lattice lines, for every octave: `lines` holds 2 ×
    // line_values() floats (line iy of all octaves, then line iy + 1).
    std::size_t line_values() const { return line_values_; }

    // The noise value of every sample of row j into `out` (size_x floats); `lines` is scratch.
    void row(int j, std::vector<float>& lines, float* out) const {
        lines.resize(2 * line_values_);
        float wy[32], one_minus_wy[32];
        float z = (params_.origin.y + float(j)) / params_.base_period;
        for (int k = 0; k < octaves_; ++k) {
            if (k > 0) z = z * params_.lacunarity + -9.77f;
            const float cell = std::floor(z);
            const float f = z - cell;
            const std::size_t kk = std::size_t(k);
            wy[kk] = f * f * (3.0f - 2.0f * f);
            one_minus_wy[kk] = 1.0f - wy[kk];
            const auto iy = static_cast<std::uint32_t>(static_cast<std::int32_t>(cell));
            float* l0 = lines.data() + line_offset_[kk];
            float* l1 = l0 + line_values_;
            for (std::size_t c = 0; c < line_length_[kk]; ++c) {
                const auto ix = static_cast<std::uint32_t>(first_cell_[kk] + static_cast<std::int32_t>(c));
                l0[c] = noise::hash01(seed_[kk], ix, iy);
                l1[c] = noise::hash01(seed_[kk], ix, iy + 1u);
            }
        }
        const int nx = params_.size_x;
        for (int i = 0; i < nx; ++i) {
            float v = 0.0f;
            for (int k = 0; k < octaves_; ++k) {
                const std::size_t kk = std::size_t(k);
                const Column& c = column_[kk * std::size_t(nx) + std::size_t(i)];
                const float* l0 = lines.data() + line_offset_[kk] + std::size_t(c.cell - first_cell_[kk]);
                const float* l1 = l0 + line_values_;
                // value_noise: x first along both lines, then y (noise.cpp, same order).
                const float bottom = l0[0] * c.one_minus_w + l0[1] * c.w;
                const float top = l1[0] * c.one_minus_w + l1[1] * c.w;
                const float n = bottom * one_minus_wy[kk] + top * wy[kk];
                v = k == 0 ? n : v + amplitude_[kk] * n * v;
            }
            out[i] = v;
        }
    }

private:
    struct Column {
        std::int32_t cell;  // floor(p_k.x)
        float w, one_minus_w;
    };
    const HeightfieldParams& params_;
    int octaves_;
    std::vector<float> amplitude_;
    std::vector<std::uint32_t> seed_;
    std::vector<Column> column_;  // [octave][column]
    std::vector<std::int32_t> first_cell_;
    std::vector<std::size_t> line_length_, line_offset_;
    std::size_t line_values_ = 0;
};

}  // namespace

Heightfield::Heightfield(const HeightfieldParams& params) : params_(params) {
    if (params_.octaves > 32) throw std::invalid_argument("a height field has at most 32 octaves");
    const std::size_t nx = static_cast<std::size_t>(params.size_x), nz = static_cast<std::size_t>(params.size_z);
    heights_.resize(nx * nz);
    const GridNoise noise(params_);
    // Rows are independent: the workers take alternate rows (deterministic for any count).
    const auto fill = [&](int first, int step) {
        std::vector<float> lines, values(nx);
        for (int j = first; j < params_.size_z; j += step) {
            noise.row(j, lines, values.data());
            for (int i = 0; i < params_.size_x; ++i)
                heights_[static_cast<std::size_t>(j) * nx + static_cast<std::size_t>(i)] =
                    height_from_noise(params_, world_xz(float(i), float(j)), values[std::size_t(i)]);
        }
    };
    const int workers = std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, 16);
    std::vector<std::thread> others;
    for (int w = 1; w < workers; ++w) others.emplace_back(fill, w, workers);
    fill(0, workers);
    for (std::thread& t : others) t.join();
}

float terrain_height(const HeightfieldParams& params, glm::vec2 xz) {
    return height_from_noise(params, xz, terrain_noise(params, xz));
}

float Heightfield::height(float x, float z) const {
    const glm::vec2 g = glm::vec2(x, z) - params_.origin;
    const int i = static_cast<int>(std::floor(g.x)), j = static_cast<int>(std::floor(g.y));
    const float fx = g.x - float(i), fz = g.y - float(j);
    const float h0 = at(i, j) * (1.0f - fx) + at(i + 1, j) * fx;
    const float h1 = at(i, j + 1) * (1.0f - fx) + at(i + 1, j + 1) * fx;
    return h0 * (1.0f - fz) + h1 * fz;
}

glm::vec2 Heightfield::range(int i0, int j0, int i1, int j1) const {
    glm::vec2 r(at(i0, j0));
    for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) {
            const float h = at(i, j);
            r.x = std::min(r.x, h);
            r.y = std::max(r.y, h);
        }
    return r;
}

Bounds Heightfield::bounds() const {
    const glm::vec2 r = range(0, 0, params_.size_x - 1, params_.size_z - 1);
    const glm::vec2 lo = params_.origin, hi = world_xz(float(params_.size_x - 1), float(params_.size_z - 1));
    return {{lo.x, r.x, lo.y}, {hi.x, r.y, hi.y}};
}

}  // namespace rk
