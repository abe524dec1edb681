// What `rasterkit render` renders its frames from — a built-in scene or a model file behind the
// one Scene interface — made from the render command's flags. `rasterkit bench` makes its model
// frames through the same function, so it times exactly the frame `render --model` draws.
#pragma once

#include "pipeline/techniques/pbr/environment.h"
#include "scenes/model/model_environment.h"
#include "scenes/scene.h"
#include "tools/commands.h"

#include <memory>
#include <string>
#include <vector>

namespace rk::cli {

inline constexpr int default_height = 512;       // --size's default height (and width)
inline constexpr int default_model_samples = 4;  // --samples of a model render

// The scene and the request each frame starts from (its time is set per frame).
struct FrameSource {
    std::unique_ptr<pbr::PrefilteredEnvironment> environment;  // --env, prefiltered; outlives the scene
    std::unique_ptr<Scene> scene;
    FrameRequest request;
    double load_ms = 0.0;         // reading and preparing the model (the prefilter not included)
    double environment_ms = 0.0;  // prefiltering the environment (--env's or the studio's), once
    bool environment_cached = false;  // it was read from the cache folder instead
};

// The model file a.model as a ModelScene: loaded and prepared once, rendered per frame from the
// chosen view, orbiting with time. Without a.size, width and height become the file camera's
// shape at the default height. Throws UsageError for flags that do not fit the model and
// rk::ModelError for a file that cannot be read. `environment` is the --env file opened already
// (render opens it first, to count it in the memory check); null: a.env is opened here.
FrameSource model_source(const RenderArgs& a, const std::vector<std::string>& aovs, int& width, int& height,
                         const EnvironmentFile* environment = nullptr);

// The built-in scene a.scene. Throws UsageError for an unknown scene or camera flags.
FrameSource scene_source(const RenderArgs& a, const std::vector<std::string>& aovs, int width, int height);

}  // namespace rk::cli
