// Image-based lighting from an equirectangular environment, prefiltered once (the split-sum
// approximation of glTF viewers; glTF 2.0 Appendix B gives the BRDF it approximates, pbr/brdf.h).
//
// Layout of the environment (equirectangular, +Y up as in glTF): a direction d maps to
//     s = ½ + atan2(d.x, −d.z)/(2π),   t = ½ + asin(d.y)/π
// so −Z (the default glTF camera's view direction) is the image centre and t = 1 (the top row,
// last in GL's bottom-up order) is +Y. Texture2D<vec4> with wrap repeat in s, clamp in t.
//
// What is prefiltered (prefilter_environment):
//   * Diffuse irradiance E(n) = ∫ L(l) max(n·l, 0) dω_l as spherical harmonics of order 2 (9
//     coefficients per channel; Ramamoorthi & Hanrahan 2001): L_lm = Σ L·Y_lm·Δω over 4×4 cells per
//     texel with the exact solid angle of each cell, Δω = Δφ (cos θ₀ − cos θ₁) — so a constant L
//     projects to L_00 = 2√π L exactly — and E(n) = Σ Â_l L_lm Y_lm(n), Â₀ = π, Â₁ = 2π/3, Â₂ = π/4.
//     A white Lambert surface (f = 1/π) then reflects E/π; for constant L that is L.
//   * Specular: a chain of levels, level i for roughness r_i = i/(levels − 1) at half the previous
//     resolution, each texel the GGX-weighted average of L around its direction R with the usual
//     n = v = R assumption: Σ L(l_k)(n·l_k) / Σ (n·l_k) over half vectors h_k drawn from D(h)(n·h)
//     (Hammersley points, deterministic). Level 0 (roughness 0, a mirror) is the environment itself.
//     Shading reads it with textureLod at lod = roughness·(levels − 1), trilinear between levels.
//   * The split-sum table (brdf_lut): for (n·v, roughness) on a 32×32 grid of cell centres,
//     ∫ F D V (n·l) dω_l = F0·A + B, since F = F0 (1 − s) + s with s = (1 − v·h)⁵. Sampling l by
//     GGX half vectors (pdf D (n·h)/(4 v·h) in l) cancels D:
//         A = E_k[(1 − s_k) w_k],  B = E_k[s_k w_k],  w = V·4 (n·l)(v·h)/(n·h)
//     with V the height-correlated visibility of brdf.h (512 Hammersley samples per cell).
//
// How the model renderer would use these: build one `PrefilteredEnvironment` at start-up
// (prefilter_environment of the `--env` file, or of studio_environment() by default, after
// `--env-rotation`), then per fragment `ibl_radiance(env, m, n, v)` adds the image light to the
// punctual lights' sum, scaled by `--env-intensity`. Approximations (state them in docs/): the
// split sum, n = v = R for the prefilter, and the dielectric's diffuse weighted by 1 − (0.04 A + B).
#pragma once

#include "pipeline/techniques/pbr/brdf.h"
#include "raster/image.h"
#include "raster/texture.h"

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace rk::pbr {

inline constexpr int brdf_lut_size = 32;

struct PrefilteredEnvironment {
    std::array<glm::vec3, 9> irradiance_sh{};  // L_lm, order 0..2, index l² + l + m
    Texture2D<glm::vec4> specular;             // level i: roughness i/(levels − 1)
    Image2D<glm::vec2> brdf_lut;               // x: n·v, y: roughness (cell centres); (A, B)
    // Per level of `specular`: the mean of its first row (−Y, the nadir) and of its last (+Y, the
    // zenith), the value at the pole where that ring of texels closes (prefiltered_radiance).
    std::vector<std::array<glm::vec4, 2>> poles;
};

// The prefiltered radiance towards the unit direction r at level of detail `lod`: GL's textureLod
// (trilinear, repeat in s, clamp in t), except within half a texel row of a pole. There the
// clamped row would hold each texel's own value up to the pole, a fan of wedges meeting at it
// (the zenith pinch of reflections); instead each level blends linearly from its edge row's
// centre to the mean of that row at the pole, so every direction at the pole gets one value and
// a small circle around it varies smoothly. Across the s seam the repeat wrap joins the ends.
glm::vec3 prefiltered_radiance(const PrefilteredEnvironment& env, glm::vec3 r, float lod);

glm::vec2 equirect_st(glm::vec3 d);
glm::vec3 equirect_direction(glm::vec2 st);

// The real spherical harmonics Y_lm(d) for l ≤ 2 (unit d), index l² + l + m.
std::array<float, 9> sh_basis(glm::vec3 d);

std::array<glm::vec3, 9> project_sh(const Image2D<glm::vec4>& env);
glm::vec3 sh_irradiance(const std::array<glm::vec3, 9>& sh, glm::vec3 n);

// The i-th of n Hammersley points (i/n, radical inverse of i in base 2).
glm::vec2 hammersley(unsigned i, unsigned n);

Image2D<glm::vec2> compute_brdf_lut(int size = brdf_lut_size, int samples = 512);
glm::vec2 brdf_lut_lookup(const Image2D<glm::vec2>& lut, float n_dot_v, float roughness);

// Throws std::invalid_argument for an empty environment or levels < 1.
PrefilteredEnvironment prefilter_environment(const Image2D<glm::vec4>& env, int levels = 6, int samples = 128);

// The version of prefilter_environment's result: results are kept between processes
// (tools/environment_cache.h), keyed by it. Bump it with any change to what this file
// computes (the prefilter, the SH projection, the split-sum table), or old results are used.
inline constexpr int prefilter_version = 1;

// How many times prefilter_environment has run in this process (tests count them).
std::uint64_t prefilter_runs();

// A neutral studio: sky-to-ground gradient (0.25 ground, 0.6 horizon, 0.9 zenith), a soft key light
// (peak 12) up and to the left behind the default camera, so it lights a model's front, and a fill
// (peak 2) low on the right.
Image2D<glm::vec4> studio_environment(int width = 256, int height = 128);

// studio_environment() prefiltered, once per process (on first use; thread-safe): the image
// light of a model rendered without --env.
const PrefilteredEnvironment& default_studio_environment();

// Split-sum shading: c_diff E(n)/π·(1 − s·(0.04 A + B))·(1 − metallic)
//                    + prefiltered(R, roughness)·(F0 A + F90 B),
// s the specular factor, F0 = mix(0.04·s, c, metallic), F90 = mix(s, 1, metallic) (s = 1: glTF).
glm::vec3 ibl_radiance(const PrefilteredEnvironment& env, const MetallicRoughness& m, glm::vec3 n, glm::vec3 v);

}  // namespace rk::pbr
