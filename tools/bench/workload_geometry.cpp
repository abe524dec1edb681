#include "tools/bench/workload_geometry.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace rk::bench {

glm::vec4 w1_color(int i) {
    const float a = 0.3f + 0.4f * static_cast<float>(i) / 15.0f;
    const float r = static_cast<float>((i * 5) % 16) / 15.0f;
    const float g = static_cast<float>((i * 11) % 16) / 15.0f;
    const float b = static_cast<float>((i * 3 + 7) % 16) / 15.0f;
    return glm::vec4(r * a, g * a, b * a, a);
}

std::vector<glm::vec2> w1_quad() { return {{-1, -1}, {1, -1}, {1, 1}, {-1, -1}, {1, 1}, {-1, 1}}; }

IndexedMesh w2_grid() {
    constexpr int nx = 1000, ny = 500;
    IndexedMesh m;
    m.vertices.reserve(static_cast<std::size_t>(nx + 1) * (ny + 1));
    for (int j = 0; j <= ny; ++j)
        for (int i = 0; i <= nx; ++i) {
            const float x = -1.0f + 2.0f * static_cast<float>(i) / nx, y = -1.0f + 2.0f * static_cast<float>(j) / ny;
            const float u = static_cast<float>(i) / nx, w = static_cast<float>(j) / ny;
            m.vertices.push_back({{x, y, 0.25f * (x + y)}, {u, w, 1.0f - u}});
        }
    m.indices.reserve(static_cast<std::size_t>(nx) * ny * 6);
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            const std::uint32_t v00 = j * (nx + 1) + i, v10 = v00 + 1, v01 = v00 + (nx + 1), v11 = v01 + 1;
            m.indices.insert(m.indices.end(), {v00, v10, v11, v00, v11, v01});
        }
    return m;
}

std::vector<ColorVertex> w3_triangles() {
    constexpr int count = 100000;
    constexpr float area = 20.0f;
    // Equilateral triangle: area = (3√3/4) R², so R = √(4·area / (3√3)).
    const float radius = std::sqrt(4.0f * area / (3.0f * std::sqrt(3.0f)));
    constexpr float two_pi = 6.28318530717958647692f;
    std::uint32_t s = 1;
    const auto next = [&s] {
        s = s * 1664525u + 1013904223u;
        return static_cast<float>(s >> 8) * (1.0f / 16777216.0f);
    };
    std::vector<ColorVertex> v;
    v.reserve(3 * count);
    for (int t = 0; t < count; ++t) {
        const float cx = next() * 2.0f - 1.0f, cy = next() * 2.0f - 1.0f, z = next() * 2.0f - 1.0f;
        const float theta = next() * two_pi;
        for (int k = 0; k < 3; ++k) {
            const float angle = theta + static_cast<float>(k) * (two_pi / 3.0f);
            const float px = radius * std::cos(angle), py = radius * std::sin(angle);  // pixels
            const float r = next(), g = next(), b = next();
            v.push_back({{cx + px * (2.0f / frame_width), cy + py * (2.0f / frame_height), z}, {r, g, b}});
        }
    }
    return v;
}

Terrain w4_terrain() {
    constexpr int n = 256;
    Terrain t;
    t.vertices.reserve(static_cast<std::size_t>(n + 1) * (n + 1));
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            const float x = -1.0f + 2.0f * static_cast<float>(i) / n, z = -1.0f + 2.0f * static_cast<float>(j) / n;
            const float y = 0.1f * std::sin(5.0f * x) * std::cos(5.0f * z);
            const float dydx = 0.5f * std::cos(5.0f * x) * std::cos(5.0f * z);
            const float dydz = -0.5f * std::sin(5.0f * x) * std::sin(5.0f * z);
            t.vertices.push_back({{x, y, z}, glm::normalize(glm::vec3(-dydx, 1.0f, -dydz))});
        }
    t.indices.reserve(static_cast<std::size_t>(n) * n * 6);
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const std::uint32_t v00 = j * (n + 1) + i, v10 = v00 + 1, v01 = v00 + (n + 1), v11 = v01 + 1;
            t.indices.insert(t.indices.end(), {v00, v01, v11, v00, v11, v10});
        }
    t.light_dir = glm::normalize(glm::vec3(1.0f, 0.4f, 0.3f));
    t.light_view_projection = glm::ortho(-1.25f, 1.25f, -0.5f, 0.5f, 1.5f, 4.5f) *
                              glm::lookAt(3.0f * t.light_dir, glm::vec3(0.0f), glm::vec3(0, 1, 0));
    t.camera_view_projection =
        glm::perspective(glm::radians(50.0f), float(frame_width) / frame_height, 0.1f, 10.0f) *
        glm::lookAt(glm::vec3(0.0f, 1.0f, 0.5f), glm::vec3(0.0f, 0.0f, -0.2f), glm::vec3(0, 1, 0));
    return t;
}

}  // namespace rk::bench
