#include "pipeline/techniques/shadow_pass.h"

#include "pipeline/camera.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace rk {

LightMatrices spot_light_matrices(const glm::vec3& position, const glm::vec3& direction, const glm::vec3& up,
                                  float fov_radians, float near_plane, float far_plane) {
    LightMatrices m;
    m.view = glm::lookAt(position, position + direction, up);
    m.projection = perspective(fov_radians, 1.0f, near_plane, far_plane);
    m.perspective = true;
    m.near_plane = near_plane;
    m.far_plane = far_plane;
    return m;
}

LightMatrices directional_light_matrices(const glm::vec3& direction, const Bounds& scene) {
    const glm::vec3 d = glm::normalize(direction);
    const glm::vec3 centre = 0.5f * (scene.lo + scene.hi);
    const float radius = 0.5f * glm::length(scene.hi - scene.lo);
    // Any up that is not parallel to the rays; the fit below does not depend on the distance.
    const glm::vec3 up = std::abs(d.y) < 0.99f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
    LightMatrices m;
    m.view = glm::lookAt(centre - (radius + 1.0f) * d, centre, up);
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    for (int i = 0; i < 8; ++i) {
        const glm::vec3 corner((i & 1) ? scene.hi.x : scene.lo.x, (i & 2) ? scene.hi.y : scene.lo.y,
                               (i & 4) ? scene.hi.z : scene.lo.z);
        const glm::vec3 v = glm::vec3(m.view * glm::vec4(corner, 1.0f));
        lo = glm::min(lo, v);
        hi = glm::max(hi, v);
    }
    // The view looks down −z: the nearest corner has the largest z. A small margin keeps the
    // box's own faces off the near and far planes (where clipping would cut them).
    const float margin = 1e-3f * (hi.z - lo.z) + 1e-4f;
    m.near_plane = -hi.z - margin;
    m.far_plane = -lo.z + margin;
    m.projection = glm::ortho(lo.x, hi.x, lo.y, hi.y, m.near_plane, m.far_plane);
    m.perspective = false;
    return m;
}

ShadowMap make_shadow_map(int size, const LightMatrices& light) {
    ShadowMap map;
    map.depth = Image2D<float>(size, size, 1.0f);
    map.light = light;
    return map;
}

float shadow_texel_world_size(const ShadowMap& map, const glm::vec3& p) {
    const float texel_at_unit = 2.0f / (map.light.projection[0][0] * static_cast<float>(map.depth.width));
    if (!map.light.perspective) return texel_at_unit;
    const float z_view = -(map.light.view * glm::vec4(p, 1.0f)).z;
    return texel_at_unit * std::max(z_view, 0.0f);
}

float linear_light_depth(const LightMatrices& light, float window_depth) {
    if (!light.perspective) return window_depth;
    const float n = light.near_plane, f = light.far_plane;
    const float z_ndc = 2.0f * window_depth - 1.0f;
    const float z_view = f * (2.0f * n / (f + n - z_ndc * (f - n)));
    return (z_view - n) / (f - n);
}

ShadowPass::ShadowPass(ShadowMap& map, const PolygonOffset& polygon_offset, CullFace cull, int threads)
    : map_(map), pass_(Framebuffer{nullptr, &map.depth}, threads) {
    state_.depth.test = true;
    state_.depth.func = CompareFunc::less;
    state_.raster.cull = cull;
    state_.raster.polygon_offset = polygon_offset;
    pass_.clear_depth(1.0f);
}

}  // namespace rk
