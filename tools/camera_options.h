// The camera flags of `rasterkit render`:
//   --eye x,y,z --target x,y,z --up x,y,z --fov DEGREES --near N --far F
// with OpenGL's conventions (glm::lookAt, glm::perspective with a vertical field of view and
// aspect = width / height), or --camera NAME|INDEX for a camera of the glTF file (or a named
// camera of a built-in scene). A model without any of them is framed from its bounds; for a
// model, flags that are not given take the automatic camera's values.
#pragma once

#include "pipeline/camera.h"
#include "scenes/model/model.h"
#include "scenes/model/model_framing.h"

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

namespace rk::cli {

struct CameraFlags {
    std::string eye, target, up;  // "x,y,z"; empty = not given
    std::optional<float> fov, near_plane, far_plane;
    std::string camera;  // --camera: a model's camera name or index, or a scene's camera
    // The orbit camera of a model: degrees about the up axis from +Z towards +X, degrees above
    // the horizon, the distance from the target, or a zoom factor on the framing's distance.
    std::optional<float> azimuth, elevation, distance, zoom;
    bool print_camera = false;  // --print-camera: the flags that reproduce the camera, on stdout

    void add_to(CLI::App& command);
    bool any_look_at() const;  // any of --eye … --far given
    bool any_orbit() const;    // any of --azimuth … --zoom given
};

// The automatic camera's direction as orbit angles (framing_direction: azimuth 28.8°, elevation 21.5°).
float default_azimuth_degrees();
float default_elevation_degrees();

// The flags that reproduce `view` (a look-at camera): --eye … --far, one line.
std::string camera_flags_text(const Camera& camera);

// Which camera of the model --camera names: a camera's name, else its index. -1 when
// --camera was not given; a UsageError listing the cameras when there is no such camera.
int find_model_camera(const Model& model, const std::string& name_or_index);

// The view a model is rendered from: its glTF camera `gltf_camera` (≥ 0), or a look-at camera
// from the flags with the automatic framing filling in what is not given. `reach` is how far
// from the centre the scene extends (the stage's ground reaches further than the model).
// Throws UsageError for an invalid camera (GL conventions: see rk::Camera::problem).
// With --print-camera (or `printed` non-null) the look-at camera used is stored in *printed.
ModelView model_view(const CameraFlags& flags, const Model& model, int gltf_camera, const BoundingSphere& sphere,
                     float reach, float aspect, Camera* printed = nullptr);

// The look-at camera of a built-in scene from the flags (--eye and --target are required: a
// scene's own cameras are fixed; the others default to rk::Camera's). Throws UsageError.
Camera scene_camera(const CameraFlags& flags);

}  // namespace rk::cli
