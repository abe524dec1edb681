// Lookups into another pass — a shadow map compared, a reflection map fetched — as the one fragment
// that `rasterkit explain` follows made them (docs/explain.md).
//
// The traced fragment stage (pipeline/pixel_trace.h) shades with the reference lanes (rk::Quad) and
// sets this thread's LookupTrace around the shader call of the quad that holds the traced pixel;
// the Quad instantiations of the samplers that read other passes' images report the traced lane's
// lookup to it. The samplers' Pack instantiations, the path every normal frame runs, have no such
// call: the hook is compiled only into the reference lanes (an `if constexpr` on the lane type).
// A per-fragment shader (one float fragment at a time) reports its lookups when it has a member
// `traced(in, frag, out)`, the same body with the recording lookup (shadow_visibility_traced):
// the Quad adapter calls it for a traced lane (pipeline/shader_adapters.h).
#pragma once

#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace rk {

// One texel a lookup read: its coordinates (i, j) (row j counted from the bottom, as Image2D
// stores it), its weight in the filter, its value and, for a depth comparison, the 0/1 result.
struct TexelRead {
    glm::ivec2 texel{0};
    float weight = 0.0f;
    glm::vec4 value{0.0f};  // a depth texel in .x
    float passed = -1.0f;   // comparison result (1 lit, 0 shadowed); −1 for a plain fetch
    bool border = false;    // outside the level: the border value was read
};

struct LookupEvent {
    int lane = 0;              // the lane of the quad that made it
    std::string kind;          // "shadow" (a depth comparison) or "fetch" (filtered colour)
    std::string filter;        // "NEAREST", "LINEAR", "PCF NxN"
    const void* image = nullptr;  // the image read (the pass's attachment)
    int width = 0, height = 0;
    glm::vec2 st{0.0f};        // normalized texture coordinates
    float d_ref = 0.0f;        // the reference depth (shadow)
    std::vector<TexelRead> texels;
    glm::vec4 result{0.0f};    // what the shader got back (shadow: visibility in .x)
};

struct LookupTrace {
    unsigned lanes = 0;  // bit i: lane i of the quad is a traced fragment
    int current = -1;    // a per-fragment shader's lane, while the adapter runs its traced call
    std::vector<LookupEvent> events;
};

// This thread's trace, or null (always null outside a traced draw's traced quad).
inline LookupTrace*& active_lookup_trace() {
    thread_local LookupTrace* trace = nullptr;
    return trace;
}

}  // namespace rk
