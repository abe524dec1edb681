#include "scenes/scene_parameters.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rk {

void check_parameters(const ParameterValues& values, std::span<const SceneParameter> declared,
                      const std::string& scene) {
    for (const auto& entry : values) {
        const std::string& name = entry.first;
        const float value = entry.second;
        const auto p =
            std::find_if(declared.begin(), declared.end(), [&](const SceneParameter& d) { return d.name == name; });
        if (p == declared.end()) {
            std::string list;
            for (const SceneParameter& d : declared) list += (list.empty() ? "" : ", ") + d.name;
            throw std::invalid_argument("scene '" + scene + "' has no parameter '" + name +
                                        "' (parameters: " + (list.empty() ? "none" : list) + ")");
        }
        const float max = p->choices.empty() ? p->max : static_cast<float>(p->choices.size() - 1);
        const float min = p->choices.empty() ? p->min : 0.0f;
        const float step = p->choices.empty() ? p->step : 1.0f;
        if (!(value >= min && value <= max))
            throw std::invalid_argument("parameter '" + name + "' must be in [" + std::to_string(min) + ", " +
                                        std::to_string(max) + "]");
        if (step > 0.0f && std::fmod(value - min, step) != 0.0f)
            throw std::invalid_argument("parameter '" + name + "' must be a multiple of " + std::to_string(step));
    }
}

std::optional<float> parameter(const ParameterValues& values, const std::string& name) {
    const auto it = values.find(name);
    if (it == values.end()) return std::nullopt;
    return it->second;
}

std::vector<SceneParameter> orbit_parameters() {
    return {
        {"camera.yaw", "orbit: degrees around the target about world +y", 0.0f, -180.0f, 180.0f, 0.0f, {}},
        {"camera.pitch", "orbit: degrees up (+) or down (-) about the target", 0.0f, -80.0f, 80.0f, 0.0f, {}},
        {"camera.distance", "orbit: the distance to the target, as a factor", 1.0f, 0.25f, 4.0f, 0.0f, {}},
    };
}

Camera orbit_camera(const Camera& camera, const ParameterValues& values) {
    const std::optional<float> yaw = parameter(values, "camera.yaw"), pitch = parameter(values, "camera.pitch"),
                               distance = parameter(values, "camera.distance");
    // The neutral values keep the camera as it is (recomputing its eye would round differently).
    if (yaw.value_or(0.0f) == 0.0f && pitch.value_or(0.0f) == 0.0f && distance.value_or(1.0f) == 1.0f) return camera;
    // Spherical coordinates of the eye about the target (+y up): radius, azimuth, elevation.
    const glm::vec3 d = camera.eye - camera.target;
    const float r = glm::length(d);
    const float azimuth = std::atan2(d.x, d.z) + glm::radians(yaw.value_or(0.0f));
    const float elevation = std::clamp(std::asin(std::clamp(d.y / r, -1.0f, 1.0f)) + glm::radians(pitch.value_or(0.0f)),
                                       glm::radians(-89.0f), glm::radians(89.0f));
    const float rr = r * distance.value_or(1.0f);
    Camera c = camera;
    c.eye = camera.target + rr * glm::vec3(std::cos(elevation) * std::sin(azimuth), std::sin(elevation),
                                           std::cos(elevation) * std::cos(azimuth));
    c.up = {0.0f, 1.0f, 0.0f};
    return c;
}

}  // namespace rk
