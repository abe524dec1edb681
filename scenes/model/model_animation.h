// glTF animations (glTF 2.0 §3.11) evaluated at a time: each channel's sampler gives its node's
// translation, rotation or scale; the hierarchy is walked again (world = parent · T·R·S) into the
// instances the renderer draws.
//
// Sampling, with t_k ≤ t < t_k+1, td = t_k+1 − t_k and s = (t − t_k) / td:
//   before the first key: the first value; after the last: the last value (§3.11);
//   STEP:   v_k;
//   LINEAR: (1 − s)·v_k + s·v_k+1; rotations by slerp along the shorter arc (§3.11's
//           "Interpolation" appendix: a = acos|q_k·q_k+1|, the sign of the dot product flips q_k+1);
//   CUBICSPLINE (keys hold in-tangent a, value v, out-tangent b): the cubic Hermite spline
//           p(s) = (2s³ − 3s² + 1)·v_k + td·(s³ − 2s² + s)·b_k + (−2s³ + 3s²)·v_k+1 + td·(s³ − s²)·a_k+1,
//           normalized for rotations.
// A sequence plays an animation in a loop: frame time t shows the pose at t modulo its duration.
#pragma once

#include "scenes/model/model.h"

#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace rk {

// The channel's value at time t (seconds): xyz for translation and scale, a unit quaternion's
// x, y, z, w for rotation.
glm::vec4 sample_channel(const AnimationChannel& channel, float t);

// The instances (Model::instances' order) and line instances of the model posed by `animation`
// at time t, looped over its duration.
struct Pose {
    std::vector<MeshInstance> instances;
    std::vector<MeshInstance> line_instances;
};
Pose pose_at(const Model& model, int animation, double t);

// The animation that `choice` names: an index, a name, or "" for the first. -1 for "none" or a
// model without animations; throws std::invalid_argument "no animation 'x' (the file has: ...)".
int find_animation(const Model& model, const std::string& choice);

}  // namespace rk
