// What the landscape keeps from one frame to the next of the same size: the render targets, the
// render passes over them (their thread pools, record storage and bins) and the scratch vectors
// the meshes and billboards are built in. Every pass still renders anew each frame — only the
// memory is kept, so a sequence of frames allocates and page-faults it once instead of once per
// frame (at 512² that was about 160 MB of fresh memory per frame, docs/landscape.md).
//
// A pass's framebuffer is fixed when the pass is made, so the camera view has one pass per set of
// attachments: with the extra draw buffers that feed the EXR channels (path lengths, the water's
// inputs) and without them, for a caller that reads no AOVs.
#pragma once

#include "pipeline/render_pass.h"
#include "pipeline/techniques/shadow_pass.h"
#include "raster/multisample_resolve.h"
#include "scenes/landscape/terrain_patches.h"
#include "scenes/particles.h"

#include <glm/glm.hpp>

#include <memory>
#include <vector>

namespace rk {

// A shadow caster's position, as the light pass reads it.
struct CasterVertex {
    glm::vec3 position;
};

struct LandscapeTargets {
    // What the targets were made for: a request with another size or thread count gets new ones.
    int width = 0, height = 0, threads = 0, shadow_size = 0;
    int samples = 1;  // of the camera's view (FrameRequest::samples); the other passes have one

    LandscapeTargets(int w, int h, int thread_count, int shadow_map_size, int sample_count)
        : width(w),
          height(h),
          threads(thread_count),
          shadow_size(shadow_map_size),
          samples(sample_count),
          reflection(w, h),
          reflection_depth(w, h),
          color(multisample_image(w, h, sample_count, glm::vec4(0.0f))),
          depth(multisample_image(w, h, sample_count, 0.0f)) {
        shadow.depth = Image2D<float>(shadow_map_size, shadow_map_size, 1.0f);
    }
    bool fits(int w, int h, int thread_count, int shadow_map_size, int sample_count) const {
        return w == width && h == height && thread_count == threads && shadow_map_size == shadow_size &&
               sample_count == samples;
    }
    // A framebuffer of the camera's view over colour and depth.
    Framebuffer camera_framebuffer() {
        Framebuffer fb{&color, &depth};
        fb.samples = samples;
        return fb;
    }

    // Pass 1: the sun's shadow map (its light matrices are set each frame).
    ShadowMap shadow;
    std::unique_ptr<ShadowPass> shadow_pass;  // over `shadow`, made by the first frame
    TerrainMesh shadow_mesh;
    std::vector<CasterVertex> caster_positions;

    // Pass 2: the reflection map.
    Image2D<glm::vec4> reflection;
    Image2D<float> reflection_depth;
    std::unique_ptr<RenderPass> reflection_pass;
    TerrainMesh reflection_mesh;

    // Passes 3–5: the camera's view and the extra draw buffers of its EXR channels, `samples`
    // values per pixel (raster/framebuffer.h), resolved into the frame by the scene.
    Image2D<glm::vec4> color;
    Image2D<float> depth;
    Image2D<glm::vec4> path, water_add, water_mul;  // made by the first frame that asks for AOVs
    std::unique_ptr<RenderPass> terrain_pass[2], water_pass[2];  // [1]: with the extra draw buffers
    std::unique_ptr<RenderPass> overlay_pass;                    // rocket, sky and trail
    TerrainMesh camera_mesh;

    // The trail's particles and billboards (both views).
    std::vector<Particle> particles;
    ParticleBuffers particle_buffers;

    // The extra draw buffers, made on first use: a caller that reads no AOVs never pays for them
    // (at 1920×1080 they are 100 MB).
    void make_aov_buffers() {
        if (!path.empty()) return;
        path = multisample_image(width, height, samples, glm::vec4(0.0f));
        water_add = multisample_image(width, height, samples, glm::vec4(0.0f));
        water_mul = multisample_image(width, height, samples, glm::vec4(0.0f));
    }

    // The pass over `fb` in `slot`, made on first use.
    RenderPass& pass(std::unique_ptr<RenderPass>& slot, const Framebuffer& fb) {
        if (!slot) slot = std::make_unique<RenderPass>(fb, threads);
        slot->reset_stats();
        return *slot;
    }
};

}  // namespace rk
