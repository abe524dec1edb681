#include "tools/bench/scene_workloads.h"

#include "tools/bench/frame_comparison.h"
#include "pipeline/reference_lanes.h"

#include <array>
#include <stdexcept>

namespace rk::bench {

namespace {

// What "final" means per scene: the frame that shows everything the scene is for, every pass
// it has (`rasterkit scenes` describes them).
//   basic      its only frame: the lit cube on the ground (depth test, culling, clipping).
//   fireplace  the three fires of the course's result image: particles in all three blend modes.
//   shadow     the course's result image: light pass into the shadow map, then the lit, shadowed
//              camera view with the constant bias.
//   landscape  the sheet's final figure: reflection map with oblique clipping, terrain with
//              absorption, water, sky, rocket and trail.
//   raster-stages has no final frame (one diagram per rasterizer stage): "tiles", the one that
//              draws the most (3586 triangles, 479,470 fragments at 512², against 268 to 2656
//              triangles of the other four).
constexpr std::array final_frame_table{
    FinalFrame{"basic", "default"},   FinalFrame{"fireplace", "default"},   FinalFrame{"shadow", "shadows"},
    FinalFrame{"landscape", "final"}, FinalFrame{"raster-stages", "tiles"},
};

// The counters that must not depend on the path or the thread count.
std::string compare_counts(const PassStats& reference, const PassStats& frame) {
    const auto differs = [](const char* what, std::uint64_t got, std::uint64_t want) {
        return std::string(what) + " " + std::to_string(got) + ", reference " + std::to_string(want);
    };
    if (frame.triangles_rasterized != reference.triangles_rasterized)
        return differs("triangles rasterized", frame.triangles_rasterized, reference.triangles_rasterized);
    if (frame.fragments_shaded != reference.fragments_shaded)
        return differs("fragments shaded", frame.fragments_shaded, reference.fragments_shaded);
    if (frame.fragments_written != reference.fragments_written)
        return differs("fragments written", frame.fragments_written, reference.fragments_written);
    return {};
}

}  // namespace

std::vector<FrameSize> standard_frame_sizes() { return {{512, 512, "512"}, {1920, 1080, "1080"}}; }

FrameSize custom_frame_size(int width, int height) {
    return {width, height, std::to_string(width) + "x" + std::to_string(height)};
}

std::span<const FinalFrame> final_frames() { return final_frame_table; }

std::string final_frame_of(const Scene& scene) {
    const std::string name = scene.name();
    for (const FinalFrame& f : final_frame_table)
        if (name == f.scene) return f.frame;
    const std::vector<NamedItem> frames = scene.frames();
    return frames.empty() ? std::string() : frames.front().name;
}

Measurement scene_frame_measurement(std::string id, std::shared_ptr<const Scene> scene, FrameRequest request,
                                    int threads, std::function<std::string(const RenderedFrame&)> extra_check) {
    struct State {
        std::shared_ptr<const Scene> scene;
        FrameRequest request;
        RenderedFrame reference, last;
    };
    auto state = std::make_shared<State>();
    state->scene = std::move(scene);
    request.threads = threads;
    request.aovs = false;
    state->request = std::move(request);

    Measurement m;
    m.id = std::move(id);
    m.unit1 = "Mfrag/s";
    m.unit2 = "Mtri/s";
    m.prepare = [state](Measurement& self) {
        FrameRequest one = state->request;
        one.threads = 1;
        {
            ReferenceLanes reference_path;
            state->reference = state->scene->render(one);
        }
        const PassStats total = state->reference.total();
        self.work1 = double(total.fragments_shaded) / 1e6;
        self.work2 = double(total.triangles_submitted) / 1e6;
    };
    // Rendered anew each frame; the previous frame's images are freed when it is replaced.
    m.frame = [state] { state->last = state->scene->render(state->request); };
    m.check = [state, extra_check] {
        std::string result;
        if (state->reference.color.empty())
            result = "no reference frame (prepare did not run)";
        else if (state->last.color.empty())
            result = "no timed frame";
        else
            result = compare_frames(state->reference, state->last);
        if (result.empty()) result = compare_counts(state->reference.total(), state->last.total());
        if (result.empty() && extra_check) result = extra_check(state->last);
        state->reference = {};  // the images are not needed any more
        state->last = {};
        return result;
    };
    return m;
}

std::vector<WorkloadGroup> scene_workload_groups(const std::vector<FrameSize>& sizes) {
    std::vector<WorkloadGroup> groups;
    for (const std::string& name : builtin_scene_names())
        groups.push_back({name,
                          [name, sizes](int threads) {
                              std::shared_ptr<const Scene> scene = find_scene(name);
                              if (!scene) throw std::logic_error("bench: built-in scene '" + name + "' not found");
                              const std::string frame = final_frame_of(*scene);
                              std::vector<Measurement> out;
                              for (const FrameSize& size : sizes) {
                                  FrameRequest request;
                                  request.frame = frame;
                                  request.width = size.width;
                                  request.height = size.height;
                                  out.push_back(scene_frame_measurement("S_" + name + "_" + frame + "_" + size.tag,
                                                                        scene, request, threads));
                              }
                              return out;
                          },
                          "scenes"});
    return groups;
}

}  // namespace rk::bench
