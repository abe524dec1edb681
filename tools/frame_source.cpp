#include "tools/frame_source.h"

#include "scenes/model/model.h"
#include "scenes/model/model_adjustments.h"
#include "scenes/model/model_animation.h"
#include "scenes/model/model_environment.h"
#include "scenes/model/model_scene.h"
#include "tools/cli_errors.h"
#include "tools/environment_cache.h"
#include "tools/cli_options.h"
#include "tools/frame_output.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>

namespace rk::cli {

namespace {

std::string aov_list_text() {
    std::string s;
    for (const std::string& n : standard_aov_names()) s += (s.empty() ? "" : ", ") + n;
    return s + ", all";
}

double elapsed_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

FrameSource model_source(const RenderArgs& a, const std::vector<std::string>& aovs, int& width, int& height,
                         const EnvironmentFile* environment) {
    for (const std::string& name : aovs)
        if (name != "all" &&
            std::find(standard_aov_names().begin(), standard_aov_names().end(), name) == standard_aov_names().end())
            throw UsageError("--aov " + name + ": a model has no such AOV (it has: " + aov_list_text() + ")");
    const auto start = std::chrono::steady_clock::now();
    Model model = load_model(a.model);
    if (a.up_axis == "z") turn_z_up_to_y_up(model);
    if (a.double_sided) make_double_sided(model);
    if (a.smooth_normals) smooth_normals(model, *a.smooth_normals);
    const int gltf_camera = find_model_camera(model, a.camera.camera);
    if (a.size.empty()) {
        // The file's camera knows its picture's shape: keep it (at the default height).
        const float aspect = gltf_camera >= 0 ? model.cameras[std::size_t(gltf_camera)].aspect : 0.0f;
        height = default_height;
        width = aspect > 0.0f ? std::clamp(static_cast<int>(std::lround(default_height * aspect)), 1, max_image_size)
                              : default_height;
    }
    const auto has = [&](const char* n) {
        return std::find(aovs.begin(), aovs.end(), n) != aovs.end() ||
               std::find(aovs.begin(), aovs.end(), "all") != aovs.end();
    };
    FrameSource source;
    ModelRenderOptions options;
    if (!a.env.empty() || a.env_intensity > 0.0f) {
        // --env's file or the studio: decoded and prefiltered, or read from the cache
        // (tools/environment_cache.h), here so that its time is its own row of --stats.
        const auto prefilter_start = std::chrono::steady_clock::now();
        const std::string folder = environment_cache_folder(a.env_cache);
        CachedEnvironment cached =
            a.env.empty() ? prefiltered_studio(folder)
                          : prefiltered_environment(environment ? *environment : open_environment(a.env), folder);
        source.environment = std::make_unique<pbr::PrefilteredEnvironment>(std::move(cached.environment));
        options.environment = source.environment.get();
        source.environment_ms = elapsed_since(prefilter_start);
        source.environment_cached = cached.hit;
        if (!cached.warning.empty()) std::cerr << "rasterkit: warning: " << cached.warning << "\n";
    }
    options.environment_intensity = a.env_intensity;
    options.environment_rotation_degrees = a.env_rotation;
    if (!a.background.empty()) {
        // Rendered transparent; the output lays the (display-referred) background under it
        // after the tone curve (OutputOptions::background, tools/frame_output.h).
        options.background = glm::vec3(0.0f);
        options.background_alpha = 0.0f;
    }
    options.stage = a.stage;
    options.samples = a.samples.value_or(default_model_samples);
    options.alpha_to_coverage = a.alpha_to_coverage;
    options.normal_aov = has("normal");
    options.position_aov = has("position");
    options.albedo_aov = has("albedo");
    auto scene = std::make_unique<ModelScene>(model, options, a.wireframe);
    try {
        scene->set_animation(find_animation(model, a.animation));
    } catch (const std::invalid_argument& e) {
        throw UsageError("--animation " + a.animation + ": " + e.what());
    }
    source.load_ms = elapsed_since(start) - source.environment_ms;

    const BoundingSphere sphere = scene->renderer().bounds();
    const float reach = a.stage ? scene->renderer().stage_reach() : sphere.radius;
    Camera used;
    const ModelView view = model_view(a.camera, model, gltf_camera, sphere, reach, float(width) / float(height), &used);
    // After the flags were found usable, so that a usage error stays the only line on stderr.
    for (const std::string& w : model.warnings)
        std::cerr << "rasterkit: warning: " << detail::one_line(a.model + ": " + w, 2000) << "\n";
    if (a.camera.print_camera) {
        std::cout << (gltf_camera >= 0 ? "--camera " + std::to_string(gltf_camera) : camera_flags_text(used)) << "\n";
        check_standard_output();  // before rendering: the camera was asked for
    }
    // Orbit about what the camera looks at: the --target, else the model's centre.
    const glm::vec3 pivot = a.camera.target.empty() ? sphere.centre : parse_vec3("--target", a.camera.target);
    scene->set_view(view, pivot);
    // The turntable: the default speed unless a camera was given or an animation plays (then
    // none), or as the flags say.
    const bool camera_given = gltf_camera >= 0 || !a.camera.eye.empty() || a.camera.any_orbit();
    float speed = camera_given || scene->animation() >= 0 ? 0.0f : model_orbit_degrees_per_second;
    if (a.turntable_speed) speed = *a.turntable_speed;
    if (a.turntable_frames) speed = float(360.0 * a.fps / *a.turntable_frames);
    glm::vec3 axis(0.0f, 1.0f, 0.0f);
    if (!a.turntable_axis.empty()) {
        axis = parse_vec3("--turntable-axis", a.turntable_axis);
        if (!(glm::length(axis) > 0.0f)) throw UsageError("--turntable-axis must not be 0,0,0");
        axis = glm::normalize(axis);
    }
    scene->set_turntable(speed, axis);
    source.scene = std::move(scene);
    source.request.width = width;
    source.request.height = height;
    source.request.threads = a.threads;
    return source;
}

FrameSource scene_source(const RenderArgs& a, const std::vector<std::string>& aovs, int width, int height) {
    FrameSource source;
    source.scene = find_scene(a.scene);
    if (!source.scene) {
        std::string names;
        for (const std::string& n : builtin_scene_names()) names += (names.empty() ? "" : ", ") + n;
        throw UsageError("--scene " + a.scene + ": no such scene (scenes: " + names + ")");
    }
    FrameRequest& request = source.request;
    request.frame = a.frame;
    request.camera = a.camera.camera;
    if (a.camera.any_look_at()) request.custom_camera = scene_camera(a.camera);
    request.width = width;
    request.height = height;
    request.threads = a.threads;
    request.aovs = !aovs.empty();  // without --aov no file holds one (an EXR holds colour and Z)
    for (const std::string& item : a.set) {
        const std::size_t eq = item.find('=');
        float value = 0.0f;
        if (eq == std::string::npos || eq == 0 || !parse_float(item.substr(eq + 1), value))
            throw UsageError("--set " + item + ": expected NAME=NUMBER, e.g. bias.constant=0");
        request.parameters[item.substr(0, eq)] = value;
    }
    request.samples = a.samples.value_or(1);
    return source;
}

}  // namespace rk::cli
