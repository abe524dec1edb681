// An axis-aligned box in world space: what a mesh or a scene occupies, for fitting a light's
// projection, framing a camera or skipping geometry outside a view.
#pragma once

#include <glm/glm.hpp>

namespace rk {

struct Bounds {
    glm::vec3 lo{0.0f}, hi{0.0f};
};

}  // namespace rk
