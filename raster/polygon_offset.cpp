#include "raster/polygon_offset.h"

#include <algorithm>
#include <cmath>

namespace rk {

float polygon_offset(const PolygonOffset& offset, float dzdx, float dzdy, float max_abs_z) {
    if (!offset.enabled) return 0.0f;
    const float m = std::max(std::fabs(dzdx), std::fabs(dzdy));
    // r = 2^(e − 23): std::ilogb gives e with |z| = 1.f · 2^e. A triangle entirely at z = 0 has
    // no exponent; its smallest meaningful step is the smallest normal float's.
    const int e = max_abs_z > 0.0f ? std::ilogb(max_abs_z) : -126;
    const float r = std::ldexp(1.0f, e - 23);
    float o = m * offset.factor + r * offset.units;
    if (offset.clamp > 0.0f) o = std::min(o, offset.clamp);
    if (offset.clamp < 0.0f) o = std::max(o, offset.clamp);
    return o;
}

}  // namespace rk
