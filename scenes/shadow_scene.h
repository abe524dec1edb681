// The "shadow" scene: the course's shadow-mapping scene (the exercise's first task and its figure) re-created
// with the project's own procedural geometry — an 80×80 slab, a torus standing up, a cylinder
// (r = 1, h = 6) and a sphere where the course has Blender's monkey head — lit by the course's
// spot light, with the light's frustum drawn as a wire box whose near face shows the
// linearised shadow map. Its frames are the figures of the slides "Shadow Mapping" and
// "Shadow Bias" (docs/shadow-mapping.md).
#pragma once

#include "pipeline/camera.h"
#include "pipeline/techniques/shadow_bias.h"
#include "pipeline/techniques/spot_light.h"
#include "raster/shadow_sampler.h"
#include "scenes/meshes.h"
#include "scenes/scene.h"

#include <memory>
#include <vector>

namespace rk {

// What the scene is made of — shared with the tests, which render the same scene through
// OpenGL and compare.
struct ShadowSceneSetup {
    SpotLight light;                    // the course's spot light (docs/shadow-mapping.md)
    Camera camera;                      // the course's view
    std::vector<TriangleMesh> objects;  // world space: slab, torus, cylinder, sphere
    float albedo = 0.8f;                // grey; 0.8 matches the figure's brightness
    int shadow_map_size = 1024;         // 1024², 32-bit float depth
    ShadowSampler sampler;              // NEAREST, CLAMP_TO_BORDER, border 1, LEQUAL
    ShadowBias bias;                    // constant 0.003 in window depth
};
ShadowSceneSetup shadow_scene_setup();

std::unique_ptr<Scene> make_shadow_scene();

}  // namespace rk
