// How a model file is looked at: the view and projection of a frame, made from a look-at camera
// (the command line's --eye/--target/...), from a camera the glTF file defines, or framed
// automatically around the model's bounds — and the orbit that turns it in a frame sequence.
#pragma once

#include "pipeline/camera.h"
#include "scenes/model/model.h"

#include <glm/glm.hpp>

namespace rk {

// A frame's camera as matrices: look-at cameras, glTF perspective (finite or infinite far) and
// orthographic cameras all end up here.
struct ModelView {
    glm::mat4 view{1.0f};
    glm::mat4 projection{1.0f};
    bool orthographic = false;

    // The camera's position and viewing direction in world space (the view matrix's inverse
    // maps the view-space origin and −Z there).
    glm::vec3 eye() const;
    glm::vec3 forward() const;
};

// glm::lookAt and glm::perspective with aspect = width / height (rk::Camera's own matrices).
ModelView look_at_view(const Camera& camera, float aspect);

// A glTF camera (glTF 2.0 §3.10.3): perspective with yfov, znear and zfar (infinite when the
// file has none: glm::infinitePerspective), or orthographic with xmag, ymag. The file's
// aspectRatio is not used: the image's aspect is, keeping the vertical field of view, so the
// picture is neither stretched nor cropped (the spec leaves a mismatch to the client).
ModelView gltf_camera_view(const ModelCamera& camera, float aspect);

// The sphere around the model's axis-aligned bounds (radius 1 for a model of no extent, so
// that framing still has a scale).
struct BoundingSphere {
    glm::vec3 centre{0.0f};
    float radius = 1.0f;
};
BoundingSphere bounding_sphere(const Model& model);

// The direction from the target to the eye of the automatic camera: in front (+Z, where glTF
// models face), to the right and above — a three-quarter view that shows depth.
inline constexpr glm::vec3 framing_direction{0.55f, 0.45f, 1.0f};

// How much of the frame the framed model's projected bounding box may fill: its corners reach at
// most this fraction of the way from the centre to each edge (a margin of 5 % of the half-frame).
inline constexpr float framing_fill = 0.95f;

// A camera that shows the whole axis-aligned box [lo, hi]: looking at its centre from
// framing_direction, at the nearest distance where all eight corners project inside both fields
// of view with the margin. In the camera's frame (right R, up U, backward B = the unit framing
// direction) a corner at q from the centre is at depth d − q·B, and it is inside when
// |q·R| ≤ fill·(d − q·B)·tan(½ fov_x) and |q·U| ≤ fill·(d − q·B)·tan(½ fov_y), so
//   d = max over the corners of  q·B + max(|q·R| / tan(½ fov_x), |q·U| / tan(½ fov_y)) / fill
// (closed form: the corner that sets d touches the margin, in x or in y). A box of no extent is
// framed as a sphere of radius 1. Near and far as fit_depth_range around the box's sphere.
Camera framing_camera(const glm::vec3& lo, const glm::vec3& hi, float aspect, float fov_y_degrees);

// Near and far planes that hold everything within `reach` of the sphere's centre as seen from
// camera.eye, as tight as possible (depth precision): far = (d + reach)·1.01 and
// near = max(d − reach, reach·10⁻³)·0.99, with d the eye's distance to the centre.
void fit_depth_range(Camera& camera, const BoundingSphere& sphere, float reach);

// Sequences orbit the camera about the vertical axis through `pivot`:
//   camera' = T(p)·R_y(a)·T(−p)·camera   ⇒   view' = view·T(p)·R_y(−a)·T(−p)
// which works for any ModelView (look-at, glTF, orthographic) alike.
// (About `axis`, unit, instead of +Y: R_axis(a) in place of R_y(a).)
ModelView orbit(const ModelView& view, const glm::vec3& pivot, float angle_radians,
                const glm::vec3& axis = glm::vec3(0.0f, 1.0f, 0.0f));

// How fast a model's sequence turns by default: one revolution in 12 s (288 frames at 24 fps).
inline constexpr float model_orbit_degrees_per_second = 30.0f;

// --up-axis z: a file whose up is +Z (the OBJ and CAD convention) turned to glTF's +Y up by
// R_x(−90°): (x, y, z) → (x, z, −y), applied to the instances, cameras and lights; the bounds
// are recomputed.
void turn_z_up_to_y_up(Model& model);

}  // namespace rk
