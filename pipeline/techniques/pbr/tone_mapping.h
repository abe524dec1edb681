// Exposure and tone mapping: from the renderer's linear scene-referred radiance to linear
// display-referred values in [0, 1], which the PNG writer then encodes with the sRGB transfer
// function. An EXR output stays linear and unmapped: applying (or not) exposure and tone mapping
// is the caller's decision per output format, none of these functions is applied implicitly.
//
// Exposure in EV (stops): scale = 2^EV, applied before the curve (EV 0 leaves the colour as is).
//
// Khronos PBR Neutral (KhronosGroup/ToneMapping, "PBR Neutral Specification"), F90 = 0.04,
// K_s = 0.8 − F90 (start of the highlight compression), K_d = 0.15 (desaturation speed):
//     x = min(R, G, B);   f = x − x²/(4 F90) for x ≤ 2 F90, else F90
//       (removes the 0.04 Fresnel floor a dielectric adds; C¹ at x = 2 F90)
//     p = max(c − f);     below the knee (p ≤ K_s) the result is c − f: base colours under a white
//                         light of illuminance π come out as themselves, a straight line
//     p_n = 1 − (1 − K_s)²/(p + 1 − 2K_s)  (compresses p ∈ [K_s, ∞) into [K_s, 1), C¹ at K_s)
//     g = 1/(K_d (p − p_n) + 1)
//     c_out = (c − f)·(p_n/p)·g + p_n·(1 − g)   (scaled to the new peak, blended towards grey
//                                               as the compression grows)
//
// ACES: the fit of the ACES RRT + ODT (sRGB, 100 nits) by Stephen Hill (MJP's BakingLab
// "ACESFitted"), which the glTF Sample Viewer offers as "ACES Hill" (without its /0.6 exposure
// boost): an input matrix (sRGB → the fit's working space, rows summing to 1 so grey stays grey),
// the rational curve (v(v + 0.0245786) − 0.000090537)/(v(0.983729 v + 0.4329510) + 0.238081),
// an output matrix back, clamped to [0, 1].
//
// AgX: Troy Sobotka's AgX base (no "look"), in the widely used fit by Benjamin Wrensch: an inset
// matrix, log2 encoding over [−12.47393, 4.026069] stops around 1 (0.18 lands at 10/16.5),
// a sixth-order polynomial for AgX's sigmoid (display-encoded), the outset matrix, and the
// display encoding undone by the 2.2 power to return linear light.
#pragma once

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace rk::pbr {

enum class ToneMap : std::uint8_t { none, khronos_neutral, aces, agx };

inline float exposure_scale(float ev) { return std::exp2(ev); }

inline glm::vec3 tone_map_khronos_neutral(glm::vec3 c) {
    constexpr float f90 = 0.04f, ks = 0.8f - f90, kd = 0.15f;
    const float x = std::min(c.r, std::min(c.g, c.b));
    const float f = x <= 2.0f * f90 ? x - x * x / (4.0f * f90) : f90;
    c -= f;
    const float p = std::max(c.r, std::max(c.g, c.b));
    if (p <= ks) return c;
    const float pn = 1.0f - (1.0f - ks) * (1.0f - ks) / (p + 1.0f - 2.0f * ks);
    const float g = 1.0f / (kd * (p - pn) + 1.0f);
    return c * (pn / p * g) + glm::vec3(pn * (1.0f - g));
}

inline glm::vec3 tone_map_aces_hill(glm::vec3 c) {
    // glm::mat3 takes columns; the fit's matrices are given by rows, hence the transposed layout.
    const glm::mat3 input(0.59719f, 0.07600f, 0.02840f, 0.35458f, 0.90834f, 0.13383f, 0.04823f, 0.01566f, 0.83777f);
    const glm::mat3 output(1.60475f, -0.10208f, -0.00327f, -0.53108f, 1.10813f, -0.07276f, -0.07367f, -0.00605f,
                           1.07602f);
    const glm::vec3 v = input * c;
    const glm::vec3 a = v * (v + 0.0245786f) - 0.000090537f;
    const glm::vec3 b = v * (0.983729f * v + 0.4329510f) + 0.238081f;
    return glm::clamp(output * (a / b), 0.0f, 1.0f);
}

inline constexpr float agx_min_ev = -12.47393f;
inline constexpr float agx_max_ev = 4.026069f;

// AgX's sigmoid on the log-encoded value x ∈ [0, 1] (display-encoded output).
inline float agx_curve(float x) {
    const float x2 = x * x, x4 = x2 * x2;
    return 15.5f * x4 * x2 - 40.14f * x4 * x + 31.96f * x4 - 6.868f * x2 * x + 0.4298f * x2 + 0.1191f * x - 0.00232f;
}

inline glm::vec3 tone_map_agx(glm::vec3 c) {
    // Columns (glm::mat3's order). The rows of the fit's matrices sum to 1 only within 1.4e-4 (inset)
    // and 1.7e-4 (outset), so grey leaves AgX tinted by up to 5e-4 relative. The polynomial rises
    // monotonically to 0.99858 at x = 1, but once a channel sits at the log clamp the outset's negative
    // cross terms let its still-rising neighbours pull it down: a saturated colour's luminance can
    // fall by ~1e-4 near white.
    const glm::mat3 inset(0.842479062253094f, 0.0423282422610123f, 0.0423756549057051f, 0.0784335999999992f,
                          0.878468636469772f, 0.0784336f, 0.0792237451477643f, 0.0791661274605434f, 0.879142973793104f);
    const glm::mat3 outset(1.19687900512017f, -0.0528968517574562f, -0.0529716355144438f, -0.0980208811401368f,
                           1.15190312990417f, -0.0980434501171241f, -0.0990297440797205f, -0.0989611768448433f,
                           1.15107367264116f);
    glm::vec3 v = inset * c;
    for (int i = 0; i < 3; ++i) {
        const float ev = std::clamp(std::log2(std::max(v[i], 1e-10f)), agx_min_ev, agx_max_ev);
        v[i] = agx_curve((ev - agx_min_ev) / (agx_max_ev - agx_min_ev));
    }
    v = glm::clamp(outset * v, 0.0f, 1.0f);
    return glm::pow(v, glm::vec3(2.2f));
}

// Exposure, then the chosen curve. ToneMap::none clamps nothing: the caller's 8-bit writer clamps.
inline glm::vec3 tone_map(ToneMap op, glm::vec3 linear, float exposure_ev) {
    const glm::vec3 c = glm::max(linear * exposure_scale(exposure_ev), glm::vec3(0.0f));
    switch (op) {
        case ToneMap::khronos_neutral:
            return tone_map_khronos_neutral(c);
        case ToneMap::aces:
            return tone_map_aces_hill(c);
        case ToneMap::agx:
            return tone_map_agx(c);
        case ToneMap::none:
            break;
    }
    return c;
}

}  // namespace rk::pbr
