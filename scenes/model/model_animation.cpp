#include "scenes/model/model_animation.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rk {

namespace {

glm::vec4 key_value(const AnimationChannel& channel, std::size_t key, std::size_t slot) {
    const std::size_t n = std::size_t(channel.components());
    const std::size_t per_key = channel.interpolation == AnimationChannel::Interpolation::cubic_spline ? 3 : 1;
    const float* v = channel.values.data() + (key * per_key + slot) * n;
    return glm::vec4(v[0], v[1], v[2], n == 4 ? v[3] : 0.0f);
}

// glTF 2.0 §3.11's slerp: along the shorter arc, linear where the two are (nearly) equal.
glm::vec4 slerp(glm::vec4 a, glm::vec4 b, float s) {
    float d = glm::dot(a, b);
    if (d < 0.0f) {
        b = -b;
        d = -d;
    }
    if (d > 0.9995f) return glm::normalize(glm::mix(a, b, s));
    const float angle = std::acos(d);
    return (std::sin((1.0f - s) * angle) * a + std::sin(s * angle) * b) / std::sin(angle);
}

}  // namespace

glm::vec4 sample_channel(const AnimationChannel& channel, float t) {
    const std::vector<float>& times = channel.times;
    const bool cubic = channel.interpolation == AnimationChannel::Interpolation::cubic_spline;
    const std::size_t value_slot = cubic ? 1 : 0;
    if (t <= times.front()) return key_value(channel, 0, value_slot);
    if (t >= times.back()) return key_value(channel, times.size() - 1, value_slot);
    const std::size_t k = std::size_t(std::upper_bound(times.begin(), times.end(), t) - times.begin()) - 1;
    const float td = times[k + 1] - times[k];
    const float s = (t - times[k]) / td;
    const bool rotation = channel.path == AnimationChannel::Path::rotation;
    switch (channel.interpolation) {
        case AnimationChannel::Interpolation::step:
            return key_value(channel, k, 0);
        case AnimationChannel::Interpolation::linear: {
            const glm::vec4 a = key_value(channel, k, 0), b = key_value(channel, k + 1, 0);
            return rotation ? slerp(a, b, s) : glm::mix(a, b, s);
        }
        case AnimationChannel::Interpolation::cubic_spline: {
            const float s2 = s * s, s3 = s2 * s;
            const glm::vec4 p = (2 * s3 - 3 * s2 + 1) * key_value(channel, k, 1) +
                                td * (s3 - 2 * s2 + s) * key_value(channel, k, 2) +
                                (-2 * s3 + 3 * s2) * key_value(channel, k + 1, 1) +
                                td * (s3 - s2) * key_value(channel, k + 1, 0);
            return rotation ? glm::normalize(p) : p;
        }
    }
    return key_value(channel, k, 0);
}

Pose pose_at(const Model& model, int animation, double t) {
    std::vector<ModelNode> nodes = model.nodes;
    if (animation >= 0 && std::size_t(animation) < model.animations.size()) {
        const Animation& a = model.animations[std::size_t(animation)];
        const double local = a.duration > 0.0f ? std::fmod(t, double(a.duration)) : 0.0;
        const float time = float(local < 0.0 ? local + a.duration : local);
        for (const AnimationChannel& channel : a.channels) {
            ModelNode& node = nodes[std::size_t(channel.node)];
            const glm::vec4 v = sample_channel(channel, time);
            switch (channel.path) {
                case AnimationChannel::Path::translation:
                    node.translation = glm::vec3(v);
                    break;
                case AnimationChannel::Path::rotation:
                    node.rotation = glm::quat(v.w, v.x, v.y, v.z);
                    break;
                case AnimationChannel::Path::scale:
                    node.scale = glm::vec3(v);
                    break;
            }
        }
    }
    // The loader's walk (depth-first, children in order), so the instances keep their order.
    Pose pose;
    struct Pending {
        int node;
        glm::mat4 parent_world;
    };
    std::vector<Pending> stack;
    for (auto it = model.roots.rbegin(); it != model.roots.rend(); ++it) stack.push_back({*it, glm::mat4(1.0f)});
    while (!stack.empty()) {
        const Pending item = stack.back();
        stack.pop_back();
        const ModelNode& node = nodes[std::size_t(item.node)];
        const glm::mat4 local = node.has_matrix ? node.matrix
                                                : glm::translate(glm::mat4(1.0f), node.translation) *
                                                      glm::mat4_cast(node.rotation) *
                                                      glm::scale(glm::mat4(1.0f), node.scale);
        const glm::mat4 world = item.parent_world * local;
        for (int mesh : node.meshes) pose.instances.push_back({mesh, world});
        for (int mesh : node.line_meshes) pose.line_instances.push_back({mesh, world});
        for (auto it = node.children.rbegin(); it != node.children.rend(); ++it) stack.push_back({*it, world});
    }
    return pose;
}

int find_animation(const Model& model, const std::string& choice) {
    if (model.animations.empty() || choice == "none") return -1;
    if (choice.empty()) return 0;
    for (std::size_t a = 0; a < model.animations.size(); ++a)
        if (model.animations[a].name == choice) return int(a);
    if (!choice.empty() && std::all_of(choice.begin(), choice.end(), [](char c) { return c >= '0' && c <= '9'; }) &&
        choice.size() < 9 && std::size_t(std::stoi(choice)) < model.animations.size())
        return std::stoi(choice);
    std::string list;
    for (std::size_t a = 0; a < model.animations.size(); ++a)
        list += (a ? ", " : "") + std::to_string(a) + " '" + model.animations[a].name + "'";
    throw std::invalid_argument("no animation '" + choice + "' (the file has: " + list + ", or none)");
}

}  // namespace rk
