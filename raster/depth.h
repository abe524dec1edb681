// Depth: the depth test and write (OpenGL 4.5 §17.3.5 "Depth Buffer Test"). The depth buffer
// is 32-bit float (GL_DEPTH_COMPONENT32F), cleared to 1. Depth clamping to the depth range
// (§13.6) happens where window depth is interpolated (pipeline/fragment_stage.h); polygon
// offset has its own file (raster/polygon_offset.h).
#pragma once

#include "raster/pack.h"
#include "raster/polygon_offset.h"

#include <cstdint>

namespace rk {

// glDepthFunc: the fragment passes when `incoming <op> stored`.
enum class CompareFunc : std::uint8_t { never, less, equal, lequal, greater, notequal, gequal, always };

struct DepthState {
    bool test = false;               // GL_DEPTH_TEST
    CompareFunc func = CompareFunc::less;
    bool write = true;               // glDepthMask
};

// One comparison for one fragment (L = float), for a 2×2 quad (L = Quad) and for eight lanes at once
// (L = Pack, raster/pack.h: each operator is the float comparison per lane, NaN included).
template <class L>
[[gnu::always_inline]] inline Mask<L> depth_compare(CompareFunc f, L incoming, L stored) {
    switch (f) {
        case CompareFunc::never: return mask_from_bits<L>(0);
        case CompareFunc::less: return incoming < stored;
        case CompareFunc::equal: return incoming == stored;
        case CompareFunc::lequal: return incoming <= stored;
        case CompareFunc::greater: return incoming > stored;
        case CompareFunc::notequal: return incoming != stored;
        case CompareFunc::gequal: return incoming >= stored;
        case CompareFunc::always: return mask_from_bits<L>(~0u);
    }
    return mask_from_bits<L>(0);
}

// The depth test of one fragment at depth z against the stored value, and the depth write
// when it passes and glDepthMask is on (§17.3.5: a failing fragment is discarded and leaves
// the depth buffer alone). Both the early test (before shading) and the late test (after a
// shader that may discard or write gl_FragDepth) are this function.
inline bool depth_test_and_write(CompareFunc f, bool write, float z, float& stored) {
    if (!depth_compare(f, z, stored)) return false;
    if (write) stored = z;
    return true;
}

}  // namespace rk
