// The workloads of `rasterkit bench` (docs/performance.md): W0–W6 exactly as the OpenGL
// reference benchmark draws them on llvmpipe — same geometry (tools/bench/workload_geometry.h; W5 and
// W6: tools/bench/particle_workload.h, tools/bench/textured_terrain_workload.h), the same states and shaders —
// with the reference's check values, so a fast but wrong frame fails.
//
// A workload group (W0, W1, W1_8, W2, W3, W4, W5, W6) makes one or more measurements; each has the
// reference's id, a frame (the clears, the draws and RenderPass::finish, as the reference's
// frame ends with glFinish) and the work per frame for the throughput columns. Its check renders
// one more frame after the timed ones and compares fragment counts and mean colours.
//
// More frame sources are more groups: the final frame of every built-in scene
// (tools/bench/scene_workloads.h, a group per scene, together selected as "scenes") and a loaded model's
// frame (tools/bench/bench_model.h, group "model"). Their check is stricter: the frame must equal the
// readable reference path's bit for bit (tools/bench/frame_comparison.h).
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
    // Compares a frame with the reference's check values — one more frame rendered after the
    // timed ones (W0–W6), or the last timed frame (scenes, model): empty when they match, else a
    // one-line description of what differs.
    std::function<std::string()> check;
    // Optional, run once before the warm-up frames, untimed: e.g. renders the reference frame the
    // check compares with, and sets work1/work2 from its counters.
    std::function<void(Measurement&)> prepare;
};

struct WorkloadGroup {
    std::string name;  // W0, W1, W1_8, W2, W3, W4, W5, W6, MSAA, a scene's name, model (what --only selects)
    std::function<std::vector<Measurement>(int threads)> make;
    std::string family = {};  // another name --only selects it by, shared by several groups: "scenes"
};

// W0–W6 in the reference benchmark's order.
std::vector<WorkloadGroup> bench_workloads();

}  // namespace rk::bench
