// glTF animation (scenes/model/model_animation.h, glTF 2.0 §3.11): the samplers' three
// interpolations against values worked out here from the spec's formulas, the posed hierarchy, and
// a sequence's frames (tests/data/animated/, written by tests/data/make_animated.py).
#include "scenes/model/model_animation.h"
#include "scenes/model/model_scene.h"

#include <doctest/doctest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

using namespace rk;

namespace {

std::string file(const char* name) { return std::string(RASTERKIT_SOURCE_DIR) + "/tests/data/animated/" + name; }

const AnimationChannel& channel_of(const Model& model, int node) {
    for (const AnimationChannel& c : model.animations.at(0).channels)
        if (c.node == node) return c;
    FAIL("no channel for node ", node);
    return model.animations.at(0).channels.front();
}

void check_vec(const glm::vec4& got, const glm::vec4& expected, float tolerance) {
    for (int c = 0; c < 4; ++c) CHECK(std::fabs(got[c] - expected[c]) <= tolerance);
}

RenderedFrame frame_at(const Model& model, double time) {
    ModelView view;
    view.view = glm::lookAt(glm::vec3(0.0f, 0.5f, 8.0f), glm::vec3(0.0f, 0.5f, 0.0f), glm::vec3(0, 1, 0));
    view.projection = glm::ortho(-4.0f, 4.0f, -3.0f, 3.0f, 1.0f, 20.0f);
    view.orthographic = true;
    ModelScene scene(model, {});
    scene.set_view(view, glm::vec3(0.0f));
    scene.set_turntable(0.0f, glm::vec3(0, 1, 0));
    FrameRequest request;
    request.width = 80;
    request.height = 60;
    request.time = time;
    return scene.render(request);
}

}  // namespace

TEST_CASE("the loader keeps the animation: channels, interpolations, duration") {
    const Model model = load_model(file("interpolation.gltf"));
    REQUIRE(model.animations.size() == 1);
    CHECK(model.animations[0].name == "interpolations");
    CHECK(model.animations[0].duration == 2.0f);
    CHECK(channel_of(model, 0).interpolation == AnimationChannel::Interpolation::step);
    CHECK(channel_of(model, 1).interpolation == AnimationChannel::Interpolation::linear);
    CHECK(channel_of(model, 2).interpolation == AnimationChannel::Interpolation::cubic_spline);
    CHECK(channel_of(model, 2).values.size() == 3 * 3 * 3);  // in-tangent, value, out-tangent per key
}

TEST_CASE("at a keyframe time every sampler gives the keyframe's value") {
    const Model model = load_model(file("interpolation.gltf"));
    check_vec(sample_channel(channel_of(model, 0), 1.0f), {-2, 1, 0, 0}, 0.0f);
    check_vec(sample_channel(channel_of(model, 1), 1.0f), {2, 0.5f, 1, 0}, 0.0f);
    check_vec(sample_channel(channel_of(model, 2), 1.0f), {2, 1, 0, 0}, 0.0f);
    // Before the first key and after the last: clamped to them (§3.11).
    check_vec(sample_channel(channel_of(model, 1), -1.0f), {1, 1, 1, 0}, 0.0f);
    check_vec(sample_channel(channel_of(model, 1), 5.0f), {1, 1, 1, 0}, 0.0f);
}

TEST_CASE("STEP holds a key until the next; LINEAR mixes the two") {
    const Model model = load_model(file("interpolation.gltf"));
    check_vec(sample_channel(channel_of(model, 0), 1.999f), {-2, 1, 0, 0}, 0.0f);
    check_vec(sample_channel(channel_of(model, 0), 0.999f), {-2, 0, 0, 0}, 0.0f);
    // A quarter of the way from (1, 1, 1) to (2, 0.5, 1).
    check_vec(sample_channel(channel_of(model, 1), 0.25f), {1.25f, 0.875f, 1, 0}, 1e-6f);
}

TEST_CASE("CUBICSPLINE: the Hermite spline of §3.11 with the keys' tangents scaled by the key interval") {
    const Model model = load_model(file("interpolation.gltf"));
    // Between key 0 (v = (2,0,0), out-tangent b = (0,3,0)) and key 1 (v = (2,1,0), in-tangent
    // a = (0,−3,0)), td = 1, at s = 0.5: h00 = 0.5, h10 = 0.125, h01 = 0.5, h11 = −0.125, so
    //   y = 0.5·0 + 0.125·3 + 0.5·1 − 0.125·(−3) = 1.25.
    check_vec(sample_channel(channel_of(model, 2), 0.5f), {2, 1.25f, 0, 0}, 1e-6f);
    // At s = 0.25: h00 = 0.84375, h10 = 0.140625, h01 = 0.15625, h11 = −0.046875:
    //   y = 0.140625·3 + 0.15625·1 − 0.046875·(−3) = 0.71875.
    check_vec(sample_channel(channel_of(model, 2), 0.25f), {2, 0.71875f, 0, 0}, 1e-6f);
}

TEST_CASE("LINEAR rotation is a slerp: half way from 90° to 180° about +Z is 135°") {
    const Model model = load_model(file("animated_triangle.gltf"));
    const glm::vec4 q = sample_channel(model.animations[0].channels[0], 0.375f);
    const float half = glm::radians(135.0f) / 2.0f;
    check_vec(q, {0, 0, std::sin(half), std::cos(half)}, 1e-6f);
    // Between 270° and 360° (w = cos 135°, cos 180°: both negative): 315°.
    const glm::vec4 r = sample_channel(model.animations[0].channels[0], 0.875f);
    const float angle = 2.0f * std::atan2(r.z, r.w);
    CHECK(std::fabs(std::remainder(angle - glm::radians(315.0f), glm::two_pi<float>())) <= 1e-5f);
}

TEST_CASE("the posed hierarchy: the instance's world matrix is the sampled T·R·S") {
    const Model model = load_model(file("interpolation.gltf"));
    const Pose pose = pose_at(model, 0, 0.5);
    REQUIRE(pose.instances.size() == 3);
    CHECK(pose.instances[0].world[3] == glm::vec4(-2, 0, 0, 1));  // STEP: still key 0
    CHECK(pose.instances[1].world[0][0] == doctest::Approx(1.5f));
    CHECK(pose.instances[2].world[3].y == doctest::Approx(1.25f));
    // Looped: t = 2.5 s shows t = 0.5 s.
    CHECK(pose_at(model, 0, 2.5).instances[2].world[3].y == doctest::Approx(1.25f));
}

TEST_CASE("a sequence's frame at a keyframe time equals the file posed at that keyframe") {
    const Model animated = load_model(file("interpolation.gltf"));
    const Model posed = load_model(file("interpolation_at_1.gltf"));
    const RenderedFrame a = frame_at(animated, 1.0), b = frame_at(posed, 0.0);
    CHECK(a.color.texels == b.color.texels);
    // And the frames of the sequence differ from one another.
    CHECK(frame_at(animated, 0.5).color.texels != a.color.texels);
    CHECK(frame_at(animated, 0.0).color.texels != a.color.texels);
}

TEST_CASE("--animation's choice: by index, by name, none") {
    const Model model = load_model(file("interpolation.gltf"));
    CHECK(find_animation(model, "") == 0);
    CHECK(find_animation(model, "interpolations") == 0);
    CHECK(find_animation(model, "0") == 0);
    CHECK(find_animation(model, "none") == -1);
    CHECK_THROWS_WITH_AS(find_animation(model, "walk"),
                         "no animation 'walk' (the file has: 0 'interpolations', or none)", std::invalid_argument);
}

TEST_CASE("CUBICSPLINE tangents are scaled by the key interval td (glTF 2.0 §3.11)") {
    // Keys at 0 s and 2 s (td = 2), both values 0; key 0's out-tangent b = (1, 0, 0), key 1's
    // in-tangent a = (0, 0, 0). At t = 1 s (s = 0.5): p = td·h10(0.5)·b = 2·0.125·1 = 0.25.
    AnimationChannel channel;
    channel.path = AnimationChannel::Path::translation;
    channel.interpolation = AnimationChannel::Interpolation::cubic_spline;
    channel.times = {0.0f, 2.0f};
    channel.values = {0, 0, 0, 0, 0, 0, 1, 0, 0,   // key 0: in-tangent, value, out-tangent
                      0, 0, 0, 0, 0, 0, 0, 0, 0};  // key 1
    check_vec(sample_channel(channel, 1.0f), {0.25f, 0, 0, 0}, 1e-7f);
}
