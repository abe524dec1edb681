// The model group of `rasterkit bench --model FILE`: the frame `rasterkit render --model FILE`
// draws (the same loading, framing and defaults: 4 samples per pixel, the built-in studio light,
// no stage), at each benchmark size, timed and checked like the scene frames
// (tools/bench/scene_workloads.h). Ids M_<file stem>_<size>, e.g. M_features_512.
#pragma once

#include "tools/bench/scene_workloads.h"

#include <string>
#include <vector>

namespace rk::cli {

// Loads and prepares the model now, once per size (the framing depends on the aspect ratio),
// so that a missing or broken file fails before anything is timed: rk::ModelError (or
// UsageError) with a one-line message, as `render --model` gives.
bench::WorkloadGroup model_workload_group(const std::string& path, const std::vector<bench::FrameSize>& sizes);

}  // namespace rk::cli
