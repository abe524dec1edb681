// Shadow bias (slides "Shadow Bias"): the ways to keep a lit surface from shadowing itself.
//
// Why surfaces shadow themselves ("shadow acne"): the shadow map stores one depth per texel,
// taken at the texel's centre, but a texel covers a patch of the receiver. Where the receiver is
// tilted against the light, the points of that patch lie up to half a texel's worth of slope in
// front of and behind the stored depth, so about half of them fail D_ref ≤ D_t — a moiré of
// false shadow. Float rounding adds to it even on surfaces facing the light. Every remedy moves
// the comparison so that the receiver lands in front of its own stored depth:
//   constant      D_ref − b; b in window depth [0, 1] (the course: b = 0.003). Too little: acne
//                 where the slope is steep; too much: shadows detach from their casters
//                 ("peter-panning") because casters close to a receiver no longer occlude it.
//   slope-scaled  D_ref − max(k·(1 − N·L), b_min): more bias where the light grazes the surface
//                 (the depth slope is largest there), little where it faces the light.
//   grazing-scaled  D_ref − b·(1 + s·(1 − N·L)): the constant b where the light faces the
//                 surface, growing to (1 + s)·b where it grazes it (the landscape's terrain,
//                 whose slopes range from flat lake shores to cliffs).
//   polygon offset  in the light pass: glPolygonOffset(factor, units) pushes every stored depth
//                 back by factor·max|∂z/∂x, ∂z/∂y| + units·r (GL 4.5 §14.6.5, raster/depth.h) —
//                 the rasterizer's own slope, exactly per caster triangle.
//   normal offset  look the receiver up at p + k·w_texel·N, moved along its normal by k texel
//                 widths w_texel (at p's distance): it leaves its own texel's depth error
//                 sideways instead of in depth, so contact shadows stay attached.
// They can be combined; the scene's frames show each on its own.
#pragma once

#include "raster/depth.h"
#include "raster/pack.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace rk {

enum class DepthBias : std::uint8_t { none, constant, slope_scaled, grazing_scaled };

struct ShadowBias {
    DepthBias depth = DepthBias::constant;
    float constant = 0.003f;            // b (window depth), the course's shadow_bias
    float slope_scale = 0.0f;           // k of max(k·(1 − N·L), b_min) (window depth)
    float slope_min = 0.0f;             // b_min
    float grazing_scale = 0.0f;         // s of b·(1 + s·(1 − N·L)) (dimensionless)
    PolygonOffset polygon_offset;       // for the light pass (pipeline/techniques/shadow_pass.h)
    float normal_offset_texels = 0.0f;  // k of p + k·w_texel·N; 0 = off
};

// The depth bias subtracted from the receiver's reference depth D_ref before the comparison
// (the course adds it to the stored depth instead, docs/course.md: D_ref ≤ D_t + b is the same test):
//     none: 0,   constant: b,   slope-scaled: max(k·(1 − N·L), b_min),
//     grazing-scaled: b·(1 + s·(1 − N·L))
// n_dot_l is clamped to [0, 1] (a surface facing away is unlit anyway). One function for one
// fragment (L = float) and for lanes (raster/pack.h): the same operations per lane.
template <class L>
L shadow_bias(const ShadowBias& b, L n_dot_l) {
    // std::clamp(x, 0, 1) = min(max(x, 0), 1), NaN and −0 included.
    const auto unit = [](L x) { return min(max(x, L(0.0f)), L(1.0f)); };
    switch (b.depth) {
        case DepthBias::none:
            return L(0.0f);
        case DepthBias::constant:
            return L(b.constant);
        case DepthBias::slope_scaled:
            return max(L(b.slope_scale) * (L(1.0f) - unit(n_dot_l)), L(b.slope_min));
        case DepthBias::grazing_scaled:
            return L(b.constant) * (L(1.0f) + L(b.grazing_scale) * (L(1.0f) - unit(n_dot_l)));
    }
    return L(0.0f);
}

// The point the shadow map is looked up at: p + k·w_texel·N (normal offset), or p when k = 0.
// texel_world_size is w_texel, the width of one shadow-map texel at p (shadow_texel_world_size
// in pipeline/techniques/shadow_pass.h).
inline glm::vec3 normal_offset_position(const ShadowBias& b, const glm::vec3& p, const glm::vec3& n,
                                        float texel_world_size) {
    if (b.normal_offset_texels == 0.0f) return p;
    return p + (b.normal_offset_texels * texel_world_size) * n;
}

// A depth bias b given in window depth of an orthographic map, for a perspective map (a spot
// light's or a cube face's). An orthographic map's window depth is linear, z_w = (z_v − n)/(f − n),
// so b there moves the receiver by Δz_v = b·(f − n) in view depth. A perspective map's window
// depth z_w = f/(f − n)·(1 − n/z_v) is hyperbolic, dz_w/dz_v = f·n/((f − n)·z_v²): the same view
// depth shift Δz_v = b·(f − n) at the receiver's view depth z_v is, to first order,
//     b_perspective = b·f·n / z_v²
// (a constant b in perspective window depth would mean a shift growing with z_v², from nothing
// near the light to peter-panning far away).
inline float perspective_depth_bias(float b, float near_plane, float far_plane, float z_view) {
    return b * far_plane * near_plane / (z_view * z_view);
}

// A depth bias in view depth (world units) from the texel's own slope, for maps whose depth range
// f − n is small next to their texels (the shadow maps of point and spot lights, fitted tightly
// around the casters, where a bias given as a fraction of f − n is too little): a receiver tilted
// by θ against the light spans w·tan θ of depth across one texel of width w, and the PCF taps and
// the texel centre reach one texel further, so
//     Δz_v = w·(½ + min(tan θ, t_max)),   tan θ = √(1 − (N·L)²)/(N·L)
// with tan θ capped at t_max (near grazing incidence the normal offset does the rest, and the
// light there is ~ N·L, nearly nothing). Convert to window depth with view_depth_bias_to_window.
inline float texel_slope_bias(float texel_world_size, float n_dot_l, float tan_max = 4.0f) {
    const float c = std::clamp(n_dot_l, 0.0f, 1.0f);
    const float tan_theta = c > 0.0f ? std::sqrt(1.0f - c * c) / c : tan_max;
    return texel_world_size * (0.5f + std::min(tan_theta, tan_max));
}

// A view-depth shift Δz_v at view depth z_v as a window-depth bias of a perspective map, by the
// derivative of z_w = f/(f − n)·(1 − n/z_v):  Δz_w = Δz_v·f·n/((f − n)·z_v²).
inline float view_depth_bias_to_window(float dz_view, float near_plane, float far_plane, float z_view) {
    return dz_view * far_plane * near_plane / ((far_plane - near_plane) * z_view * z_view);
}

// The window-depth bias of a receiver at view depth z_v in a perspective map (a spot light's or a
// cube face's, fitted around the casters): the larger of b's rule converted for perspective
// (perspective_depth_bias) and the texel's own slope (texel_slope_bias, texel width w_texel at p).
inline float perspective_shadow_bias(const ShadowBias& b, float n_dot_l, float texel_world_size, float near_plane,
                                     float far_plane, float z_view) {
    return std::max(perspective_depth_bias(shadow_bias(b, n_dot_l), near_plane, far_plane, z_view),
                    view_depth_bias_to_window(texel_slope_bias(texel_world_size, n_dot_l), near_plane, far_plane,
                                              z_view));
}

}  // namespace rk
