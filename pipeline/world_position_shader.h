// The vertex shaders of surfaces whose vertices are already in world space (no model matrix):
//   WorldPositionVertexShader      gl_Position = VP·(p, 1), varying world = p — for a fragment
//                                  shader that needs only the world position (a floor, the water);
//   ShadowReceiverVertexShader     the same, plus the normal and the homogeneous shadow-map
//                                  coordinate q = world_to_shadow·(p, 1), not divided: the division
//                                  happens per fragment (pipeline/techniques/texture_space.h).
// Varyings are smooth (perspective-correct).
#pragma once

#include "pipeline/shader.h"

#include <glm/glm.hpp>

namespace rk {

struct WorldPositionVertex {
    glm::vec3 position;  // world space
};

// Templates over the float type, so that lane shaders read them as lanes (pipeline/shader.h).
template <class L>
struct WorldPositionVaryingsOf {
    Vec3<L> world;
};
using WorldPositionVaryings = WorldPositionVaryingsOf<float>;

struct WorldPositionVertexShader {
    using Varyings = WorldPositionVaryings;
    glm::mat4 view_projection;
    void operator()(const WorldPositionVertex& in, VertexOut<Varyings>& out) const {
        out.position = view_projection * glm::vec4(in.position, 1.0f);
        out.varyings.world = in.position;
    }
};

template <class L>
struct ShadowReceiverVaryingsOf {
    Vec3<L> world;         // world position
    Vec3<L> normal;        // world normal (interpolated; normalise in the fragment shader)
    Vec4<L> shadow_coord;  // T(½)S(½)·P_light·V_light·p (ShadowMap::world_to_texture)
};
using ShadowReceiverVaryings = ShadowReceiverVaryingsOf<float>;

// Vertex: any type with glm::vec3 `position` and `normal` in world space.
template <class Vertex>
struct ShadowReceiverVertexShader {
    using Varyings = ShadowReceiverVaryings;
    glm::mat4 view_projection;
    glm::mat4 world_to_shadow;
    void operator()(const Vertex& in, VertexOut<Varyings>& out) const {
        const glm::vec4 p(in.position, 1.0f);
        out.position = view_projection * p;
        out.varyings.world = in.position;
        out.varyings.normal = in.normal;
        out.varyings.shadow_coord = world_to_shadow * p;
    }
};

}  // namespace rk
