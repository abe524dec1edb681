// The "landscape" scene: the course's last exercise task (sheet 07, task 3) — a procedural
// terrain around a lake, planar water reflection with the three ways of clipping the reflection
// map at the water plane, Beer's-law absorption under water, dual-source water blending, sky, and
// a rocket with a smoke/fire trail (docs/landscape.md). One frame is five passes:
//   1 shadow map from the sun            (pipeline/techniques/shadow_pass.h)
//   2 reflection map                     the scene from the camera mirrored at the water plane
//   3 terrain with absorption            colour × e^(−σ_t·(d_eye + d_sun))
//   4 water                              (ONE, SRC1_COLOR): add = R·reflected, mul = (1 − R)·T_surface
//   5 rocket, sky, trail                 the trail in one premultiplied-alpha draw
#pragma once

#include "pipeline/camera.h"
#include "scenes/landscape/heightfield.h"
#include "scenes/scene.h"

#include <glm/glm.hpp>

#include <memory>
#include <string>
#include <vector>

namespace rk {

// How the reflection pass keeps what lies behind the mirror out of the reflection map.
enum class ReflectionClip : std::uint8_t {
    none,     // not at all: the terrain under the water shows in the reflection (wrong, for the figure)
    discard,  // fragment shader: discard when dot((world, 1), water_plane) < 0
    oblique,  // the projection's near plane is the water plane (Lengyel): clipped before shading
};

// The scene's numbers (docs/landscape.md lists where each comes from).
struct LandscapeSetup {
    HeightfieldParams field;
    float water_height = 30.0f;
    glm::vec3 sun_direction = glm::normalize(glm::vec3(-0.5f, -0.8f, 0.9f));  // propagation
    Camera camera;                                                            // the sheet's
    int shadow_map_size = 2048;
};
LandscapeSetup landscape_setup();

// The matrices of one camera's reflection pass.
struct ReflectionMatrices {
    glm::mat4 view{1.0f}, projection{1.0f};  // V, P of the camera
    glm::vec4 world_plane{0.0f};             // the water plane, oriented towards the camera (the kept side)
    glm::mat4 mirror{1.0f};                  // R = translate(0, 2h, 0)·scale(1, −1, 1)
    glm::mat4 view_reflected{1.0f};          // V·R
    glm::vec4 view_plane{0.0f};              // the kept plane in the mirrored camera's view space
    glm::mat4 projection_oblique{1.0f};      // P with its near plane = view_plane
    glm::mat4 rvp_to_tex{1.0f};              // T(½)·S(½)·P_oblique·V_reflected
};
ReflectionMatrices reflection_matrices(const Camera& camera, float aspect, float water_height);

std::unique_ptr<Scene> make_landscape_scene();

}  // namespace rk
