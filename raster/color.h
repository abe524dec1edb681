// Colour encodings: 8-bit unsigned normalized (unorm8) and sRGB, exactly as OpenGL 4.5 defines
// the conversions, so that an RGBA8 or SRGB8_ALPHA8 target and an 8-bit texture file hold the
// values a GL implementation would hold.
//
//   unorm8 -> float   §2.3.5.1   f = c / 255
//   float -> unorm8   §2.3.5.2   c = round(clamp(f, 0, 1) · 255)
//   sRGB -> linear    §8.24      (texture decode; also the destination of blending, §17.3.6)
//   linear -> sRGB    §17.3.7    (framebuffer encode)
// Alpha is never sRGB-encoded: only R, G and B are converted.
#pragma once

#include <glm/glm.hpp>

#include <cmath>
#include <array>
#include <cstdint>

namespace rk {

// One RGBA8 (GL_RGBA8 or GL_SRGB8_ALPHA8) texel or pixel, in memory order R, G, B, A.
struct Rgba8 {
    std::uint8_t r = 0, g = 0, b = 0, a = 0;
    friend bool operator==(const Rgba8&, const Rgba8&) = default;
};

// GL 4.5 §2.3.5.1: f = c / (2^b − 1).
// Read from a table of the 256 quotients (computed at compile time with the same float division),
// so the hot blend loops do no division.
namespace detail {
inline constexpr auto unorm8_table = [] {
    std::array<float, 256> t{};
    for (int c = 0; c < 256; ++c) t[static_cast<std::size_t>(c)] = static_cast<float>(c) / 255.0f;
    return t;
}();
}  // namespace detail
[[gnu::always_inline]] inline float unorm8_to_float(std::uint8_t c) { return detail::unorm8_table[c]; }

// GL 4.5 §2.3.5.2: f is clamped to [0, 1], then c = convert_float_uint(f · (2^b − 1)), "rounding
// to nearest preferred". Ties (f · 255 exactly k + ½) round to even (GL allows either
// neighbour). NaN converts to 0.
[[gnu::always_inline]] inline std::uint8_t float_to_unorm8(float f) {
    if (!(f > 0.0f)) return 0;  // also NaN
    if (f >= 1.0f) return 255;
    // Round to nearest, ties to even, without a call to lrint (which g++ does not inline without
    // -fno-math-errno): for 0 ≤ x < 2²² adding and subtracting 1.5·2²³ leaves x rounded to an
    // integer in the current rounding mode (round-to-nearest-even by default, as lrint uses),
    // because the sum's last mantissa bit has weight 1. tests/test_blend.cpp compares with lrint.
    constexpr float round_magic = 0x1.8p23f;
    const float x = f * 255.0f;
    return static_cast<std::uint8_t>(static_cast<int>((x + round_magic) - round_magic));
}

// GL 4.5 §8.24 (sRGB texture colour conversion), applied to R, G, B:
//   cl = cs / 12.92                       if cs ≤ 0.04045
//   cl = ((cs + 0.055) / 1.055)^2.4       if cs > 0.04045
inline float srgb_to_linear(float cs) {
    if (cs <= 0.04045f) return cs / 12.92f;
    return std::pow((cs + 0.055f) / 1.055f, 2.4f);
}

// GL 4.5 §17.3.7 (sRGB conversion of fragment colours), applied to R, G, B:
//   cs = 0                              if cl ≤ 0 (and NaN)
//   cs = 12.92 · cl                     if 0 < cl < 0.0031308
//   cs = 1.055 · cl^0.41666 − 0.055     if 0.0031308 ≤ cl < 1
//   cs = 1                              if cl ≥ 1
// The exponent is the spec's literal 0.41666 (≈ 1/2.4).
inline float linear_to_srgb(float cl) {
    if (!(cl > 0.0f)) return 0.0f;
    if (cl < 0.0031308f) return 12.92f * cl;
    if (cl < 1.0f) return 1.055f * std::pow(cl, 0.41666f) - 0.055f;
    return 1.0f;
}

// The sRGB decode of an 8-bit value, srgb_to_linear(c / 255), from a 256-entry table computed in
// double precision (so it is the correctly rounded float of the formula). This is the decode of
// SRGB8_ALPHA8 destinations in blending and of sRGB texture files.
float srgb8_to_linear(std::uint8_t c);

// Linear float -> sRGB 8-bit: float_to_unorm8(linear_to_srgb(cl)).
inline std::uint8_t linear_to_srgb8(float cl) { return float_to_unorm8(linear_to_srgb(cl)); }

// Whole pixels. The sRGB variants convert R, G, B and keep alpha linear (§8.24, §17.3.7).
[[gnu::always_inline]] inline glm::vec4 rgba8_to_vec4(Rgba8 c) {
    return {unorm8_to_float(c.r), unorm8_to_float(c.g), unorm8_to_float(c.b), unorm8_to_float(c.a)};
}
[[gnu::always_inline]] inline Rgba8 vec4_to_rgba8(glm::vec4 v) {
    return {float_to_unorm8(v.r), float_to_unorm8(v.g), float_to_unorm8(v.b), float_to_unorm8(v.a)};
}
inline glm::vec4 srgb8_alpha8_to_linear(Rgba8 c) {
    return {srgb8_to_linear(c.r), srgb8_to_linear(c.g), srgb8_to_linear(c.b), unorm8_to_float(c.a)};
}
inline Rgba8 linear_to_srgb8_alpha8(glm::vec4 v) {
    return {linear_to_srgb8(v.r), linear_to_srgb8(v.g), linear_to_srgb8(v.b), float_to_unorm8(v.a)};
}

}  // namespace rk
