#include "pipeline/techniques/cube_shadow.h"

#include <algorithm>
#include <cmath>

namespace rk {

glm::vec3 cube_face_axis(int face) {
    glm::vec3 a(0.0f);
    a[face / 2] = face % 2 ? -1.0f : 1.0f;
    return a;
}

LightMatrices cube_face_matrices(const glm::vec3& position, int face, float near_plane, float far_plane, int size,
                                 float margin_texels) {
    const glm::vec3 axis = cube_face_axis(face);
    const float tan_half = 1.0f + 2.0f * margin_texels / float(size);
    return spot_light_matrices(position, axis, light_up(axis), 2.0f * std::atan(tan_half), near_plane, far_plane);
}

float spot_map_fov(float outer_cone_angle, int size, float margin_texels) {
    return 2.0f * std::atan(std::tan(outer_cone_angle) * (1.0f + 2.0f * margin_texels / float(size)));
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
