// The automatic camera of a model (scenes/model/model_framing.h): the projected bounding box, all
// eight corners, fits both fields of view with the margin and touches it in one axis.
#include "scenes/model/model_framing.h"

#include <doctest/doctest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <string>

using namespace rk;

namespace {

struct Extent {
    float x = 0.0f, y = 0.0f;  // the largest |NDC x| and |NDC y| over the corners
    bool in_front = true;      // every corner has w > 0
};

Extent projected(const glm::mat4& view_projection, const glm::vec3& lo, const glm::vec3& hi) {
    Extent e;
    for (int k = 0; k < 8; ++k) {
        const glm::vec4 p = view_projection * glm::vec4(k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z, 1.0f);
        if (!(p.w > 0.0f)) e.in_front = false;
        e.x = std::max(e.x, std::abs(p.x / p.w));
        e.y = std::max(e.y, std::abs(p.y / p.w));
    }
    return e;
}

}  // namespace

TEST_CASE("framing: the projected box fits both fields of view and touches the margin in one axis") {
    struct Box {
        glm::vec3 lo, hi;
        std::string what;
    };
    const Box boxes[] = {
        {{-2.0f, 0.0f, -1.0f}, {2.0f, 1.2f, 1.0f}, "wide and low, like an engine"},
        {{-0.2f, 0.0f, -0.2f}, {0.2f, 3.0f, 0.2f}, "tall and thin"},
        {{9.0f, -5.0f, 2.0f}, {11.0f, -3.0f, 4.0f}, "a cube away from the origin"},
        {{-1.0f, -1.0f, 0.0f}, {1.0f, 1.0f, 0.0f}, "a flat square"},
    };
    for (const Box& b : boxes)
        for (const float aspect : {16.0f / 9.0f, 1.0f, 9.0f / 16.0f}) {
            CAPTURE(b.what);
            CAPTURE(aspect);
            const Camera c = framing_camera(b.lo, b.hi, aspect, 45.0f);
            const ModelView v = look_at_view(c, aspect);
            const Extent e = projected(v.projection * v.view, b.lo, b.hi);
            CHECK(e.in_front);
            // Inside the margin (float rounding: 1e-5), and touching it in x or y (1e-4).
            CHECK(e.x <= framing_fill + 1e-5f);
            CHECK(e.y <= framing_fill + 1e-5f);
            CHECK(std::max(e.x, e.y) >= framing_fill - 1e-4f);
            // Between near and far.
            for (int k = 0; k < 8; ++k) {
                const glm::vec4 p = v.view * glm::vec4(k & 1 ? b.hi.x : b.lo.x, k & 2 ? b.hi.y : b.lo.y,
                                                       k & 4 ? b.hi.z : b.lo.z, 1.0f);
                CHECK(-p.z > c.near_plane);
                CHECK(-p.z < c.far_plane);
            }
            // The sphere framing this replaces (r / sin(½·min fov)·1.05) left the box much smaller.
            const float r = 0.5f * glm::length(b.hi - b.lo);
            const float half_y = glm::radians(22.5f), half_x = std::atan(std::tan(half_y) * aspect);
            Camera old = c;
            old.eye = c.target + glm::normalize(framing_direction) * (r / std::sin(std::min(half_y, half_x)) * 1.05f);
            const Extent o = projected(old.projection(aspect) * old.view(), b.lo, b.hi);
            MESSAGE(b.what << " at aspect " << aspect << ": extent " << e.x << " x " << e.y << " (sphere framing "
                           << o.x << " x " << o.y << ")");
            CHECK(std::max(e.x, e.y) > std::max(o.x, o.y));
        }
}

TEST_CASE("framing: a model of no extent is framed as a unit sphere") {
    const Camera c = framing_camera(glm::vec3(1.0f), glm::vec3(1.0f), 1.0f, 45.0f);
    CHECK(c.target == glm::vec3(1.0f));
    CHECK(glm::length(c.eye - c.target) == doctest::Approx(1.0f / std::sin(glm::radians(22.5f)) / framing_fill));
    CHECK(c.near_plane > 0.0f);
    CHECK(c.far_plane > c.near_plane);
}
