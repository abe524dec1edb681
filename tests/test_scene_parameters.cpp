// The scenes' parameters (scenes/scene_parameters.h: the web page's controls and `rasterkit
// render --set`): each frame's listed values are its own (setting all of them renders the frame
// bit for bit), the slides' comparisons come out of the controls (bias 0 is the acne frame,
// clipping "none" the unclipped one), and bad names and values are refused.
#include "scenes/scene.h"

#include <doctest/doctest.h>

#include <cstring>
#include <stdexcept>
#include <string>

using namespace rk;

namespace {

bool same_colour(const RenderedFrame& a, const RenderedFrame& b) {
    return a.color.width == b.color.width && a.color.height == b.color.height &&
           std::memcmp(a.color.texels.data(), b.color.texels.data(), a.color.texels.size() * sizeof(glm::vec4)) == 0;
}

FrameRequest small(const std::string& frame) {
    FrameRequest r;
    r.frame = frame;
    r.width = 96;
    r.height = 48;
    r.threads = 2;
    r.aovs = false;
    return r;
}

}  // namespace

TEST_CASE("every frame's listed parameter values render that frame bit for bit") {
    for (const auto& scene : builtin_scenes()) {
        for (const NamedItem& frame : scene->frames()) {
            CAPTURE(scene->name());
            CAPTURE(frame.name);
            FrameRequest own = small(frame.name);
            for (const SceneParameter& p : scene->parameters(frame.name)) own.parameters[p.name] = p.value;
            CHECK(same_colour(scene->render(small(frame.name)), scene->render(own)));
        }
    }
}

TEST_CASE("the shadow scene's bias slider at 0 is the acne frame; clipping 'none' is the unclipped landscape") {
    const auto shadow = find_scene("shadow");
    FrameRequest zero = small("bias");
    zero.parameters["bias.constant"] = 0.0f;
    CHECK(same_colour(shadow->render(zero), shadow->render(small("acne"))));
    CHECK_FALSE(same_colour(shadow->render(small("bias")), shadow->render(small("acne"))));

    const auto landscape = find_scene("landscape");
    FrameRequest none = small("final");
    none.camera = "grazing";
    none.parameters["clip"] = 0.0f;
    CHECK(same_colour(landscape->render(none), landscape->render(small("final-unclipped"))));
}

TEST_CASE("a moved control changes the frame") {
    const auto changes = [](const char* scene, const char* parameter, float value) {
        const auto s = find_scene(scene);
        FrameRequest moved = small("default");
        moved.parameters[parameter] = value;
        return !same_colour(s->render(moved), s->render(small("default")));
    };
    CHECK(changes("fireplace", "particles.fire", 10.0f));
    CHECK(changes("basic", "camera.yaw", 40.0f));
}

TEST_CASE("unknown parameters, values out of range and off their step are refused") {
    const auto shadow = find_scene("shadow");
    FrameRequest r = small("shadows");
    r.parameters["bias.amount"] = 0.0f;
    CHECK_THROWS_WITH_AS(shadow->render(r),
                         doctest::Contains("scene 'shadow' has no parameter 'bias.amount' (parameters: bias.mode,"),
                         std::invalid_argument);
    r.parameters = {{"pcf", 9.0f}};
    CHECK_THROWS_WITH_AS(shadow->render(r), doctest::Contains("parameter 'pcf' must be in [1"), std::invalid_argument);
    r.parameters = {{"pcf", 2.5f}};
    CHECK_THROWS_WITH_AS(shadow->render(r), doctest::Contains("multiple of 1"), std::invalid_argument);
    r.parameters = {{"bias.mode", 5.0f}};
    CHECK_THROWS_AS(shadow->render(r), std::invalid_argument);
    const auto stages = find_scene("raster-stages");
    FrameRequest s = small("tiles");
    s.parameters["camera.yaw"] = 10.0f;
    CHECK_THROWS_WITH_AS(stages->render(s), doctest::Contains("(parameters: none)"), std::invalid_argument);
    // The directional frame has no spot light to move.
    r.frame = "directional";
    r.parameters = {{"light.x", 1.0f}};
    CHECK_THROWS_AS(shadow->render(r), std::invalid_argument);
}
