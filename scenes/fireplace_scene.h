// The "fireplace" scene: the course's blending exercise ("Blending", figure 1b) and the figures of the
// slides' blend modes.
//
// Three log piles at x = −15, 0, 15 on a dark ground, each with a particle effect drawn with a
// different blend state (the exercise's three cases):
//   left    smoke, alpha blending        glBlendFunc(SRC_ALPHA, ONE_MINUS_SRC_ALPHA)  (smoke, a)
//   middle  fire, additive blending      glBlendFunc(ONE, ONE)                        (fire·a, a)
//   right   smoke and fire in ONE draw,  glBlendFunc(ONE, ONE_MINUS_SRC_ALPHA)
//           premultiplied alpha          mix((smoke·a, a), (fire·a, 0), heat)
// Frames: "default" (the figure), "particle-layer" (the particles alone as one premultiplied
// layer) and one "panels-*" figure per blend mode of the slides (source colour | destination
// colour | source alpha | final colour).
#pragma once

#include "pipeline/camera.h"
#include "raster/blend.h"
#include "scenes/particles.h"
#include "scenes/scene.h"

#include <array>
#include <memory>
#include <vector>

namespace rk {

std::unique_ptr<Scene> make_fireplace_scene();

// ---- The pieces of the default frame, for tests and for reuse ------------------------------------

struct FireplacePile {
    const char* name;   // "smoke", "fire", "smoke+fire"
    glm::vec3 base;     // centre of the fire bed
    float yaw_degrees;  // rotation of the log pile about +y
    int smoke_count;    // particles of each kind (the exercise's sliders: 256 smoke, 1024 fire)
    int fire_count;
    ParticleOutput output;  // what the fragment shader writes …
    BlendState blend;       // … and how the blend unit combines it
};

// Left, middle, right — in draw order.
std::array<FireplacePile, 3> fireplace_piles();

// The figure's camera: in front of the three piles, slightly above them.
Camera fireplace_camera();

// The smoke colour (linear) every pile uses.
inline constexpr glm::vec3 fireplace_smoke_color{0.075f, 0.075f, 0.08f};

// The pile's particles at time t, smoke then fire, unsorted. Every pile uses the same two seeds,
// so the right pile's smoke is the left pile's and its fire the middle pile's: the three
// effects differ only in how they are blended.
std::vector<Particle> fireplace_particles(const FireplacePile& pile, double t);

}  // namespace rk
