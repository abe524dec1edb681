#include "pipeline/techniques/cube_shadow.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace rk {

namespace {

// A perspective light camera from `position` along unit `axis` with tan(fov/2) = tan_half.
LightMatrices perspective_light(const glm::vec3& position, const glm::vec3& axis, float tan_half, float n, float f) {
    // Any up not parallel to the axis: the map's orientation is its own business (the lookup
    // uses the same matrices).
    const glm::vec3 up = std::abs(axis.y) < 0.99f ? glm::vec3(0, 1, 0) : glm::vec3(0, 0, 1);
    LightMatrices m;
    m.view = glm::lookAt(position, position + axis, up);
    m.projection = glm::perspective(2.0f * std::atan(tan_half), 1.0f, n, f);
    m.perspective = true;
    m.near_plane = n;
    m.far_plane = f;
    return m;
}

}  // namespace

glm::vec3 cube_face_axis(int face) {
    glm::vec3 a(0.0f);
    a[face / 2] = face % 2 ? -1.0f : 1.0f;
    return a;
}

LightMatrices cube_face_matrices(const glm::vec3& position, int face, float near_plane, float far_plane, int size,
                                 float margin_texels) {
    return perspective_light(position, cube_face_axis(face), 1.0f + 2.0f * margin_texels / float(size), near_plane,
                             far_plane);
}

LightMatrices spot_shadow_matrices(const glm::vec3& position, const glm::vec3& direction, float outer_cone_angle,
                                   float near_plane, float far_plane, int size, float margin_texels) {
    const float tan_half = std::tan(outer_cone_angle) * (1.0f + 2.0f * margin_texels / float(size));
    return perspective_light(position, glm::normalize(direction), tan_half, near_plane, far_plane);
}

bool point_light_depth_range(const glm::vec3& position, const glm::vec3& centre, float radius, float range,
                             float& near_plane, float& far_plane) {
    const float d = glm::length(centre - position);
    far_plane = d + radius;
    if (range > 0.0f) far_plane = std::min(far_plane, range);
    near_plane = std::max(0.99f * (d - radius), 1e-4f * far_plane);
    return far_plane > near_plane && far_plane > 0.0f;
}

}  // namespace rk
