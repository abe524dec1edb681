// Sample positions of a multisample framebuffer (OpenGL 4.5 §14.3.1 "Multisampling").
//
// GL leaves the positions to the implementation (glGetMultisamplefv(GL_SAMPLE_POSITION) reports
// them). rasterkit uses the standard pattern that Direct3D defines for 2, 4 and 8 samples and
// Vulkan adopted as its "standard sample locations" — the table llvmpipe uses for 4 samples,
// which tests/test_multisample.cpp reads back from it. The positions lie on a 1/16-pixel grid:
// here (sx, sy) in sixteenths of a pixel from the pixel's corner at (x, y), so sample s of pixel
// (x, y) sits at (x + sx/16, y + sy/16) in window coordinates. The tables are written with y
// growing from the first row of the framebuffer, as D3D/Vulkan and llvmpipe write them; rasterkit
// stores row 0 first as GL does, so y here is GL's window y.
//
// On the 1/256-pixel fixed-point grid of triangle setup (raster/setup.h) a sample is at
// (256 x + 16 sx, 256 y + 16 sy), i.e. (16 sx − 128, 16 sy − 128) from the pixel centre where the
// single-sample edge functions are evaluated: every position is exact, and the fill rule's
// tie-break (raster/fill_rule.h) applies per sample unchanged.
#pragma once

#include <array>
#include <cstdint>

namespace rk {

inline constexpr int max_samples = 8;

struct SamplePosition {
    std::int8_t sx, sy;  // sixteenths of a pixel from the pixel's lower-left corner, 1..15
    // Offset from the pixel centre in 1/256-pixel units (the edge functions' grid).
    constexpr int fixed_x() const { return 16 * sx - 128; }
    constexpr int fixed_y() const { return 16 * sy - 128; }
    // Offset from the pixel centre in pixels (exact in float: a multiple of 1/16).
    constexpr float offset_x() const { return float(sx - 8) / 16.0f; }
    constexpr float offset_y() const { return float(sy - 8) / 16.0f; }
};

struct SamplePattern {
    int count = 1;
    std::array<SamplePosition, max_samples> at{};
};

// The pattern for `samples` ∈ {1, 2, 4, 8}; 1 is the pixel centre. Other counts are not valid
// (samples_supported) and give the single-sample pattern.
constexpr bool samples_supported(int samples) { return samples == 1 || samples == 2 || samples == 4 || samples == 8; }

constexpr SamplePattern sample_pattern(int samples) {
    switch (samples) {
        case 2: return {2, {{{12, 12}, {4, 4}}}};
        case 4: return {4, {{{6, 2}, {14, 6}, {2, 10}, {10, 14}}}};
        case 8: return {8, {{{9, 5}, {7, 11}, {13, 9}, {5, 3}, {3, 13}, {1, 7}, {11, 15}, {15, 1}}}};
        default: return {1, {{{8, 8}}}};
    }
}

}  // namespace rk
