// The rocket and its trail: a small mesh of the project's own (body, nose, three fins) and the
// exhaust as billboard particles along its flight path — hot fire at the nozzle cooling into a
// widening column of soot towards the launch site — drawn in ONE premultiplied-alpha draw with
// the fireplace's particle code (scenes/particles.h): fire writes (fire·a, 0), smoke (smoke·a, a).
#pragma once

#include "scenes/meshes.h"
#include "scenes/particles.h"

#include <glm/glm.hpp>

#include <vector>

namespace rk {

// The flight path: a quadratic Bézier from the launch site (on the ground) through `bend` to the
// rocket's nozzle.
struct RocketFlight {
    glm::vec3 launch{0.0f};
    glm::vec3 bend{0.0f, 100.0f, 0.0f};
    glm::vec3 nozzle{0.0f, 200.0f, 0.0f};
    float length = 14.0f;  // of the rocket, nozzle to nose tip

    // Point of the path at u ∈ [0, 1] (0 = nozzle, 1 = launch site) and the flight direction at
    // the nozzle (the Bézier's tangent there, unit).
    glm::vec3 at(float u) const;
    glm::vec3 heading() const;
};

// The rocket in world space: built along +y and turned onto heading() with its nozzle at `nozzle`.
TriangleMesh make_rocket(const RocketFlight& flight);

// The trail's particles (unsorted). time shifts the puffs along the path (seconds).
std::vector<Particle> rocket_trail(const RocketFlight& flight, int count, double time, std::uint32_t seed);

// The trail's smoke colour (linear; × each puff's shade).
inline constexpr glm::vec3 rocket_smoke_color{0.045f, 0.04f, 0.04f};

}  // namespace rk
