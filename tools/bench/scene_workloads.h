// The scene frames of `rasterkit bench`: the final frame of every built-in scene, rendered anew
// each frame through Scene::render (every pass, no AOVs), at 512×512 and 1920×1080. One group per
// scene, named after it, all of family "scenes" (so `--only scenes` or `--only landscape`); ids
// S_<scene>_<frame>_<size>, e.g. S_landscape_final_512, S_landscape_final_1080.
//
// Check: before the warm-up the same request is rendered once by the readable reference path on
// one thread; after the timed frames the last timed frame must equal it bit for bit
// (tools/bench/frame_comparison.h). Throughput: fragments shaded and triangles submitted per second,
// summed over the frame's passes.
#pragma once

#include "tools/bench/workloads.h"
#include "scenes/scene.h"

#include <memory>
#include <span>
#include <string>
#include <vector>

namespace rk::bench {

// A frame size of the scene and model frames and the id suffix naming it.
struct FrameSize {
    int width = 0, height = 0;
    std::string tag;  // "512", "1080", or "WxH" for another size
};
// 512×512 ("512") and 1920×1080 ("1080").
std::vector<FrameSize> standard_frame_sizes();
// One size named "WxH" (the hidden `bench --size`, for tests).
FrameSize custom_frame_size(int width, int height);

// Which named frame of each built-in scene the benchmark times.
struct FinalFrame {
    const char* scene;
    const char* frame;
};
std::span<const FinalFrame> final_frames();
// The final frame of `scene`: its row in final_frames(), else (a scene added without a row) its
// first frame.
std::string final_frame_of(const Scene& scene);

// A measurement of scene->render(request) on `threads` threads, checked against the reference
// path as above. `extra_check`, when given, also inspects the last timed frame (empty = fine).
Measurement scene_frame_measurement(std::string id, std::shared_ptr<const Scene> scene, FrameRequest request,
                                    int threads, std::function<std::string(const RenderedFrame&)> extra_check = {});

// One group per built-in scene (builtin_scene_names() order), each measuring its final frame
// at every size in `sizes`. A group constructs its scene only when it runs.
std::vector<WorkloadGroup> scene_workload_groups(const std::vector<FrameSize>& sizes);

}  // namespace rk::bench
