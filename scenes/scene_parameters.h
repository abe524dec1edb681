// The numbers of a scene that the course varies (its sliders: the bias, the light, the particle
// counts, the water, the camera): a frame request may set any of them by name
// (FrameRequest::parameters; `rasterkit render --set NAME=VALUE`; the web page's controls,
// docs/web.md). A request that sets none renders the frame exactly as named: each parameter's
// value defaults to what the frame itself uses.
#pragma once

#include "pipeline/camera.h"

#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace rk {

struct SceneParameter {
    std::string name;  // "bias.constant", "light.x", "camera.yaw"
    std::string description;
    float value = 0.0f;                // the frame's own value
    float min = 0.0f, max = 1.0f;      // the allowed range (a slider's)
    float step = 0.0f;                 // 0: continuous; 1: whole numbers
    std::vector<std::string> choices;  // non-empty: the value is an index into these
};

using ParameterValues = std::map<std::string, float>;

// Throws std::invalid_argument for a name `declared` does not hold, a value outside its range
// or not a multiple of its step:
//   "scene 'shadow' has no parameter 'x' (parameters: bias.mode, ...)"
void check_parameters(const ParameterValues& values, std::span<const SceneParameter> declared,
                      const std::string& scene);
// The value set for `name`, if any.
std::optional<float> parameter(const ParameterValues& values, const std::string& name);

// The camera orbit every scene with a perspective camera offers: camera.yaw and camera.pitch
// (degrees about the target: around world +y, and up or down), camera.distance (a factor on
// the distance to the target).
std::vector<SceneParameter> orbit_parameters();
// `camera` moved by the orbit parameters in `values`; the same camera when none is set or all
// are neutral (0°, 0°, 1).
Camera orbit_camera(const Camera& camera, const ParameterValues& values);

}  // namespace rk
