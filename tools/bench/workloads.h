// The workloads of `rasterkit bench` (docs/performance.md): W0–W4 exactly as the OpenGL
// reference benchmark draws them on llvmpipe — same geometry (bench/workload_geometry.h), the
// same states and shaders — with the reference's check values, so a fast but wrong frame fails.
//
// A workload group (W0, W1, W1_8, W2, W3, W4) makes one or more measurements; each has the
// reference's id, a frame (the clears, the draws and RenderPass::finish, as the reference's
// frame ends with glFinish) and the work per frame for the throughput columns. Its check renders
// one more frame after the timed ones and compares fragment counts and mean colours.
//
// Hook for more frame sources: a group is just a name and a function making measurements, so
// a built-in scene's final frame or a loaded model's frame is one more entry appended to
// bench_workloads()'s list (tools/bench_command.cpp), e.g. a group "scenes" whose frame calls
// Scene::render into a reused image and whose check compares with the reference frames.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace rk::bench {

struct Measurement {
    std::string id;               // the reference benchmark's id, e.g. W1_fill_blend_rgba32f
    std::function<void()> frame;  // one complete frame
    double work1 = 0.0;           // work per frame for the first throughput column, in units of 10⁶
    std::string unit1;            // e.g. "Mfrag/s"
    double work2 = 0.0;           // 0 = no second column
    std::string unit2;
    // Renders one more frame and compares it with the reference's check values: empty when
    // they match, else a one-line description of what differs.
    std::function<std::string()> check;
};

struct WorkloadGroup {
    std::string name;  // W0, W1, W1_8, W2, W3, W4 (what --only selects)
    std::function<std::vector<Measurement>(int threads)> make;
};

// W0–W4 in the reference benchmark's order.
std::vector<WorkloadGroup> bench_workloads();

}  // namespace rk::bench
