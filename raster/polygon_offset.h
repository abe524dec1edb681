// Polygon offset (OpenGL 4.5 §14.6.5 "Depth Offset"): a per-triangle constant added to every
// fragment's window depth, so that a surface drawn twice (decals, shadow casters in the light's
// depth pass) can be pushed behind or in front of itself without z-fighting.
#pragma once

namespace rk {

// glPolygonOffset(factor, units) + glPolygonOffsetClamp(clamp).
struct PolygonOffset {
    bool enabled = false;  // GL_POLYGON_OFFSET_FILL
    float factor = 0.0f;
    float units = 0.0f;
    float clamp = 0.0f;    // 0 = no clamp
};

// The offset o of one triangle (§14.6.5):
//     o = m · factor + r · units,   m = max(|∂z_w/∂x_w|, |∂z_w/∂y_w|)
// For a floating-point depth buffer r = 2^(e − 23), e the exponent of the largest |z_w| of
// the triangle (23 = mantissa bits of float). With a clamp c > 0 the result is min(o, c);
// with c < 0, max(o, c). Triangle setup (raster/setup.cpp) is the only caller in the pipeline.
float polygon_offset(const PolygonOffset& offset, float dzdx, float dzdy, float max_abs_z);

}  // namespace rk
