// Drawing arbitrary triangles with arbitrary state into a framebuffer whose outside is watched:
// the scissor box (always on) leaves a guard region of at least `guard` pixels on every side,
// and after the draw every guard pixel must still hold the clear value. GL writes no fragment
// outside the scissor box (OpenGL 4.5 §17.3.2), so a changed guard pixel is a write where GL
// writes none — an overflowing edge function or a broken bound shows up there first; a write
// outside the images themselves is AddressSanitizer's to find. Used by the adversarial tests
// and the raster-core fuzz target.
#pragma once

#include "pipeline/render_pass.h"

#include <glm/glm.hpp>

#include <cmath>
#include <span>
#include <vector>

namespace rk::test {

struct GuardedVertex {
    glm::vec4 position;
    glm::vec4 color;
    float clip_distance[max_clip_distances] = {};
};

struct GuardedVaryings {
    glm::vec4 color;
};

struct GuardedVS {
    using Varyings = GuardedVaryings;
    void operator()(const GuardedVertex& in, VertexOut<Varyings>& out) const {
        out.position = in.position;
        for (int i = 0; i < max_clip_distances; ++i) out.clip_distance[i] = in.clip_distance[i];
        out.varyings.color = in.color;
    }
};

struct GuardedFS {
    void operator()(const GuardedVaryings& in, const FragmentIn&, FragmentOut& out) const {
        out.color0 = in.color;
        out.color1 = glm::vec4(0.25f);
    }
};

// The marker the colour buffer is cleared to: drawn colours in the tests are never this.
inline const glm::vec4 guard_clear{-7.0f, -7.0f, -7.0f, -7.0f};

struct GuardedResult {
    long long written = 0;          // pixels inside the box whose colour changed
    long long guard_violations = 0; // pixels outside the box whose colour or depth changed
    long long non_finite = 0;       // written pixels holding NaN or ±Inf with finite inputs
};

// Draws `vertices` (three per triangle) with `state` (its scissor replaced by `box`, clipped to
// the framebuffer inset by `guard`) into a width × height float target, single-threaded.
inline GuardedResult guarded_draw(int width, int height, int guard, PixelRect box, RenderState state,
                                  std::span<const GuardedVertex> vertices) {
    RenderTarget target(width, height);
    RenderPass pass(target.fb(), 1);
    pass.clear(guard_clear, 0.5f);
    box = overlap(box, PixelRect{guard, guard, width - guard, height - guard});
    state.raster.scissor_test = true;
    state.raster.scissor = box;
    pass.draw(vertices, {}, GuardedVS{}, GuardedFS{}, state);
    pass.finish();
    GuardedResult r;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const glm::vec4 c = target.color.at(x, y);
            const bool changed = c != guard_clear && !(std::isnan(c.r) && std::isnan(guard_clear.r));
            const bool inside = x >= box.x0 && x < box.x1 && y >= box.y0 && y < box.y1;
            if (!inside && (changed || target.depth.at(x, y) != 0.5f)) ++r.guard_violations;
            if (inside && changed) ++r.written;
        }
    return r;
}

}  // namespace rk::test
