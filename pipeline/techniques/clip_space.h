// Transformations in clip space (slide "Transformationen im Clip Space"). A clip-space point
// (a', b', d', d) is turned into NDC by the division by its w = d (GL 4.5 §13.6). A matrix that adds
// u·d to the x coordinate therefore *translates* in NDC, and one that multiplies x by s *scales* in
// NDC, both for every w — so these act on the image whatever the depth, and they can be multiplied
// onto a projection matrix before the division:
//     translation:  (a' + u·d, b' + v·d, d', d) / d = (a'/d + u, b'/d + v, d'/d, 1)
//     scaling:      (s·a',     t·b',     d', d) / d = (s·a'/d,   t·b'/d,   d'/d, 1)
// homogeneous_texture_space() in texture_space.h is clip_space_translation(½, ½)·clip_space_scale(½, ½).
#pragma once

#include <glm/glm.hpp>

namespace rk {

// x' = x + t.x·w, y' = y + t.y·w; z, w unchanged: an NDC translation by t.
inline glm::mat4 clip_space_translation(const glm::vec2& t) {
    glm::mat4 m(1.0f);  // glm is column-major: m[column][row]
    m[3][0] = t.x;
    m[3][1] = t.y;
    return m;
}

// x' = s.x·x, y' = s.y·y; z, w unchanged: an NDC scaling by s about the image centre.
inline glm::mat4 clip_space_scale(const glm::vec2& s) {
    glm::mat4 m(1.0f);
    m[0][0] = s.x;
    m[1][1] = s.y;
    return m;
}

}  // namespace rk
