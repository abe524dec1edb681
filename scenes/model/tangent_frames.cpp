#include "scenes/model/tangent_frames.h"

#include <algorithm>
#include <cmath>

namespace rk {

glm::vec3 any_perpendicular(glm::vec3 n) {
    // Cross with the axis least aligned with n: never parallel, so never zero.
    // (A zero n — a zero normal in the file — has every vector perpendicular: +X.)
    const glm::vec3 a = std::abs(n.x) < 0.577f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    const glm::vec3 c = glm::cross(a, n);
    const float len = glm::length(c);
    return len > 1e-20f ? c / len : glm::vec3(1, 0, 0);
}

namespace {

glm::vec3 project_normalised(glm::vec3 v, glm::vec3 n) {
    const glm::vec3 p = v - n * glm::dot(n, v);
    const float len = glm::length(p);
    return len > 1e-20f ? p / len : glm::vec3(0.0f);
}

// The angle at corner a of triangle (a, b, c).
float corner_angle(glm::vec3 a, glm::vec3 b, glm::vec3 c) {
    const glm::vec3 u = b - a, v = c - a;
    const float lu = glm::length(u), lv = glm::length(v);
    if (!(lu > 0.0f) || !(lv > 0.0f)) return 0.0f;
    return std::acos(std::clamp(glm::dot(u, v) / (lu * lv), -1.0f, 1.0f));
}

}  // namespace

std::vector<glm::vec4> generate_tangents(std::span<const glm::vec3> positions, std::span<const glm::vec3> normals,
                                         std::span<const glm::vec2> texcoords, std::span<const std::uint32_t> indices) {
    const std::size_t n = positions.size();
    std::vector<glm::vec3> tangent_sum(n, glm::vec3(0.0f)), bitangent_sum(n, glm::vec3(0.0f));
    for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
        const std::uint32_t i[3] = {indices[t], indices[t + 1], indices[t + 2]};
        const glm::vec3 e1 = positions[i[1]] - positions[i[0]], e2 = positions[i[2]] - positions[i[0]];
        // v up the image: (u, −v) (a constant offset does not change the differences).
        const glm::vec2 flip(1.0f, -1.0f);
        const glm::vec2 d1 = flip * (texcoords[i[1]] - texcoords[i[0]]),
                        d2 = flip * (texcoords[i[2]] - texcoords[i[0]]);
        const float det = d1.x * d2.y - d2.x * d1.y;
        if (!(std::abs(det) > 1e-30f)) continue;
        const glm::vec3 tangent = (d2.y * e1 - d1.y * e2) / det;
        const glm::vec3 bitangent = (-d2.x * e1 + d1.x * e2) / det;
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t v = i[k];
            const float w = corner_angle(positions[v], positions[i[(k + 1) % 3]], positions[i[(k + 2) % 3]]);
            tangent_sum[v] += w * project_normalised(tangent, normals[v]);
            bitangent_sum[v] += w * project_normalised(bitangent, normals[v]);
        }
    }
    std::vector<glm::vec4> out(n);
    for (std::size_t v = 0; v < n; ++v) {
        const glm::vec3 normal = normals[v];
        glm::vec3 t = project_normalised(tangent_sum[v], normal);
        if (t == glm::vec3(0.0f)) t = any_perpendicular(normal);
        const float sign = glm::dot(glm::cross(normal, t), bitangent_sum[v]) < 0.0f ? -1.0f : 1.0f;
        out[v] = glm::vec4(t, sign);
    }
    return out;
}

}  // namespace rk
