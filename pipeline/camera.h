// A perspective camera with OpenGL's conventions: glm::lookAt (right-handed, looking down −Z)
// and glm::perspective's matrix (GL clip volume, vertical field of view, aspect = width / height).
#pragma once

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <stdexcept>
#include <string>

namespace rk {

// tan(x) for float x as the float nearest the exact value, for practically every x: the tangent
// in double, rounded once. The C libraries' tanf differ: glibc's and musl's (the WebAssembly
// build's, docs/web.md) disagree on 15 % of the floats in [1/16, π/2), and for 30° (a 60° field
// of view) glibc's is one ulp above the nearest float (0x1.279a76p-1 against 0x1.279a74p-1).
// The double tangents are within an ulp of double, so both libraries round them to the same float.
inline float tan_rounded(float x) { return static_cast<float>(std::tan(static_cast<double>(x))); }

// glm::perspective (right-handed, GL clip volume −w ≤ z ≤ w) with tan_rounded for the half angle,
// so that the projection is the same in every build.
inline glm::mat4 perspective(float fov_y_radians, float aspect, float near_plane, float far_plane) {
    const float tan_half = tan_rounded(fov_y_radians / 2.0f);
    glm::mat4 m(0.0f);
    m[0][0] = 1.0f / (aspect * tan_half);
    m[1][1] = 1.0f / tan_half;
    m[2][2] = -(far_plane + near_plane) / (far_plane - near_plane);
    m[2][3] = -1.0f;
    m[3][2] = -(2.0f * far_plane * near_plane) / (far_plane - near_plane);
    return m;
}

struct Camera {
    glm::vec3 eye{0.0f, 0.0f, 5.0f};
    glm::vec3 target{0.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    float fov_y_degrees = 45.0f;
    float near_plane = 0.1f;
    float far_plane = 100.0f;

    glm::mat4 view() const { return glm::lookAt(eye, target, up); }
    glm::mat4 projection(float aspect) const {
        return perspective(glm::radians(fov_y_degrees), aspect, near_plane, far_plane);
    }

    // Empty when usable, otherwise what is wrong with it (for a usage error).
    std::string problem() const {
        const glm::vec3 dir = target - eye;
        if (!(glm::dot(dir, dir) > 0.0f)) return "eye and target are the same point";
        if (!(glm::length(glm::cross(glm::normalize(dir), up)) > 1e-6f)) return "up is parallel to the view direction";
        if (!(near_plane > 0.0f)) return "near must be > 0";
        if (!(far_plane > near_plane)) return "far must be greater than near";
        if (!(fov_y_degrees > 0.0f && fov_y_degrees < 180.0f)) return "fov must be in (0, 180) degrees";
        return {};
    }
};

}  // namespace rk
