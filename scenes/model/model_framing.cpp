#include "scenes/model/model_framing.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace rk {

glm::vec3 ModelView::eye() const { return glm::vec3(glm::inverse(view)[3]); }

glm::vec3 ModelView::forward() const {
    return glm::normalize(glm::vec3(glm::inverse(view) * glm::vec4(0.0f, 0.0f, -1.0f, 0.0f)));
}

ModelView look_at_view(const Camera& camera, float aspect) { return {camera.view(), camera.projection(aspect), false}; }

ModelView gltf_camera_view(const ModelCamera& camera, float aspect) {
    ModelView v;
    v.view = camera.view_matrix();
    if (camera.perspective) {
        v.projection = camera.zfar > 0.0f ? glm::perspective(camera.yfov_radians, aspect, camera.znear, camera.zfar)
                                          : glm::infinitePerspective(camera.yfov_radians, aspect, camera.znear);
    } else {
        // glTF 2.0 §3.10.3: xmag and ymag are half the width and height of the view volume.
        // Like the perspective case, the image's aspect wins: ymag is kept, xmag follows.
        const float ymag = camera.ymag, xmag = camera.ymag * aspect;
        v.projection = glm::ortho(-xmag, xmag, -ymag, ymag, camera.znear, camera.zfar);
        v.orthographic = true;
    }
    return v;
}

BoundingSphere bounding_sphere(const Model& model) {
    BoundingSphere s;
    s.centre = 0.5f * (model.bounds_min + model.bounds_max);
    const float r = 0.5f * glm::length(model.bounds_max - model.bounds_min);
    s.radius = r > 0.0f && std::isfinite(r) ? r : 1.0f;
    return s;
}

Camera framing_camera(const glm::vec3& lo, const glm::vec3& hi, float aspect, float fov_y_degrees) {
    Camera c;
    c.fov_y_degrees = fov_y_degrees;
    c.up = {0.0f, 1.0f, 0.0f};
    const glm::vec3 centre = 0.5f * (lo + hi);
    const glm::vec3 back = glm::normalize(framing_direction);
    const glm::vec3 right = glm::normalize(glm::cross(c.up, back));
    const glm::vec3 up = glm::cross(back, right);
    const float tan_y = std::tan(glm::radians(fov_y_degrees) * 0.5f), tan_x = tan_y * aspect;
    float distance = 0.0f;
    for (int k = 0; k < 8; ++k) {
        const glm::vec3 q = glm::vec3(k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z) - centre;
        const float lateral = std::max(std::abs(glm::dot(q, right)) / tan_x, std::abs(glm::dot(q, up)) / tan_y);
        distance = std::max(distance, glm::dot(q, back) + lateral / framing_fill);
    }
    BoundingSphere sphere;
    sphere.centre = centre;
    const float r = 0.5f * glm::length(hi - lo);
    if (!(distance > 0.0f) || !std::isfinite(distance) || !(r > 0.0f)) {
        distance = 1.0f / std::sin(std::atan(std::min(tan_y, tan_x))) / framing_fill;  // a sphere of radius 1
    } else {
        sphere.radius = r;
    }
    c.target = centre;
    c.eye = centre + back * distance;
    fit_depth_range(c, sphere, sphere.radius);
    return c;
}

void fit_depth_range(Camera& camera, const BoundingSphere& sphere, float reach) {
    const float d = glm::length(camera.eye - sphere.centre);
    camera.far_plane = (d + reach) * 1.01f;
    camera.near_plane = std::max(d - reach, reach * 1e-3f) * 0.99f;
}

ModelView orbit(const ModelView& view, const glm::vec3& pivot, float angle_radians, const glm::vec3& axis) {
    ModelView v = view;
    const glm::mat4 turn = glm::translate(glm::mat4(1.0f), pivot) * glm::rotate(glm::mat4(1.0f), -angle_radians, axis) *
                           glm::translate(glm::mat4(1.0f), -pivot);
    v.view = view.view * turn;
    return v;
}

void turn_z_up_to_y_up(Model& model) {
    const glm::mat4 r = glm::rotate(glm::mat4(1.0f), glm::radians(-90.0f), glm::vec3(1.0f, 0.0f, 0.0f));
    for (MeshInstance& i : model.instances) i.world = r * i.world;
    for (ModelCamera& c : model.cameras) c.world = r * c.world;
    for (ModelLight& l : model.lights) {
        l.position = glm::vec3(r * glm::vec4(l.position, 1.0f));
        l.direction = glm::vec3(r * glm::vec4(l.direction, 0.0f));
    }
    model.update_bounds();
}

}  // namespace rk
