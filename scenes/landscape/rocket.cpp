#include "scenes/landscape/rocket.h"

#include "scenes/noise.h"

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace rk {

glm::vec3 RocketFlight::at(float u) const {
    // B(u) = (1 − u)²·nozzle + 2u(1 − u)·bend + u²·launch.
    const float a = 1.0f - u;
    return a * a * nozzle + 2.0f * u * a * bend + u * u * launch;
}

glm::vec3 RocketFlight::heading() const { return glm::normalize(nozzle - bend); }  // −B′(0) ∝ nozzle − bend

TriangleMesh make_rocket(const RocketFlight& flight) {
    const float l = flight.length, r = 0.09f * l;
    TriangleMesh m = make_cylinder(r, 0.62f * l, 24);
    // Nose: a sphere stretched along +y into an ogive-like ellipsoid on top of the body.
    m.append(transformed(make_sphere(1.0f, 24, 12),
                         glm::scale(glm::translate(glm::mat4(1.0f), {0, 0.62f * l, 0}), {r, 0.38f * l, r})));
    // Three fins at the tail, 120° apart.
    for (int k = 0; k < 3; ++k) {
        const glm::mat4 turn = glm::rotate(glm::mat4(1.0f), glm::two_pi<float>() * float(k) / 3.0f, {0, 1, 0});
        m.append(transformed(make_box({r * 0.5f, 0.0f, -0.02f * l}, {r * 2.6f, 0.22f * l, 0.02f * l}), turn));
    }
    // +y onto the heading, nozzle (the body's base) at flight.nozzle.
    const glm::vec3 y(0.0f, 1.0f, 0.0f), h = flight.heading();
    const glm::vec3 axis = glm::cross(y, h);
    const float angle = std::acos(std::clamp(glm::dot(y, h), -1.0f, 1.0f));
    glm::mat4 place = glm::translate(glm::mat4(1.0f), flight.nozzle);
    if (glm::length(axis) > 1e-6f) place = glm::rotate(place, angle, glm::normalize(axis));
    return transformed(m, place);
}

std::vector<Particle> rocket_trail(const RocketFlight& flight, int count, double time, std::uint32_t seed) {
    std::vector<Particle> out;
    out.reserve(static_cast<std::size_t>(count));
    const glm::vec3 h = flight.heading();
    const glm::vec3 side = glm::normalize(glm::cross(h, glm::vec3(0.3f, 0.0f, 1.0f)));
    const glm::vec3 side2 = glm::cross(h, side);
    for (int k = 0; k < count; ++k) {
        const auto id = static_cast<std::uint32_t>(k);
        const auto rnd = [&](std::uint32_t c) { return noise::hash01(seed, id, c); };
        // Spread along the path, denser at the nozzle; time moves every puff towards the launch
        // site (the rocket leaves its exhaust behind), wrapping round.
        const float base = std::fmod((float(k) + rnd(0)) / float(count) + 0.02f * float(time), 1.0f);
        const float u = base * base;
        // The column widens as it ages: puffs drift off the path by up to their own size.
        const float size = 2.5f + 34.0f * std::pow(u, 0.6f);
        const float spread = size * (0.25f + 0.45f * u);
        const float a = glm::two_pi<float>() * rnd(1), d = std::sqrt(rnd(2));
        Particle p;
        p.position = flight.at(u) + spread * d * (std::cos(a) * side + std::sin(a) * side2) +
                     glm::vec3(0.0f, -14.0f * u * u, 0.0f);  // soot sinks a little
        p.size = size * (0.8f + 0.4f * rnd(3));
        p.angle = glm::two_pi<float>() * rnd(4);
        // Burning gas within the first fifth of the path, then soot.
        const float cool = std::clamp((u - 0.02f) / 0.22f, 0.0f, 1.0f);
        p.heat = 1.0f - cool * cool * (3.0f - 2.0f * cool);
        p.alpha = (0.55f + 0.3f * rnd(5)) * (1.0f - 0.55f * u) * std::min(1.0f, 0.3f + 4.0f * u + p.heat);
        p.shade = 0.7f + 0.6f * rnd(6);
        p.variant = static_cast<float>(static_cast<int>(rnd(7) * 4.0f) & 3);
        p.id = id;
        out.push_back(p);
    }
    return out;
}

}  // namespace rk
