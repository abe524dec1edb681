// The commands of `rasterkit`, one file each: every command registers its flags with CLI11
// (add_*_command) and runs after parsing (run_*). run_* throw UsageError for a usage error and
// std::runtime_error / rk::ModelError for an input or output error (tools/cli_errors.h); on
// success they print nothing unless printing is what the command is for.
#pragma once

#include "tools/camera_options.h"

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace rk::cli {

// rasterkit render — one frame or a sequence of a built-in scene or a model file.
struct RenderArgs {
    // The default shows the project: the landscape's final frame (its first), with its shadows,
    // reflection, water and particles. `--scene basic` is the plain smoke-test cube.
    std::string scene = "landscape";
    std::string frame;
    std::string model;
    CameraFlags camera;
    std::string size;  // empty = 512x512, or the glTF camera's aspect ratio at height 512
    std::vector<std::string> outputs;
    bool half = false;
    bool stats = false;
    bool stage = false;
    std::string aov;
    std::vector<std::string> set;  // --set NAME=VALUE: a built-in scene's parameters (FrameRequest::parameters)
    std::string frames;
    double fps = 24.0;
    double time = 0.0;
    int threads = 0;
    // Light and picture (models): the environment, its turn and scale; the tone curve and exposure.
    std::string env;
    std::string env_cache;  // --env-cache: a folder, or none; empty = RASTERKIT_CACHE_DIR, else the XDG one
    float env_rotation = 0.0f;
    float env_intensity = 1.0f;
    std::string tonemap;  // empty = khronos-neutral for a model, none for a built-in scene
    float exposure = 0.0f;
    std::string exr_compression;  // empty: zip
    std::string up_axis = "y";
    bool double_sided = false;                 // --double-sided
    std::optional<float> smooth_normals;       // --smooth-normals [ANGLE]: the crease angle, degrees
    bool wireframe = false;                    // --wireframe
    std::string animation;                     // --animation NAME|INDEX|none; empty = the first
    std::string background;                // empty = the renderer's dark grey
    std::optional<float> turntable_speed;  // degrees per second
    std::optional<int> turntable_frames;   // one revolution in N frames
    std::string turntable_axis;            // "x,y,z"; empty = +Y
    bool skip_existing = false;
    std::optional<int> samples;  // --samples; unset = 4 for a model, 1 for a built-in scene
    bool alpha_to_coverage = false;  // --alpha-to-coverage
    CLI::Option* scene_option = nullptr;
    CLI::Option* time_option = nullptr;
};
CLI::App* add_render_command(CLI::App& app, RenderArgs& args);
void run_render(const RenderArgs& args);

// rasterkit scenes — the built-in scenes, their cameras and named frames.
CLI::App* add_scenes_command(CLI::App& app);
void run_scenes();

// rasterkit figures --out DIR — every figure of the guide (tools/figure_list.h), as DIR/<name>.png.
struct FiguresArgs {
    std::string out_dir;
    std::string scene;         // empty = all, the model figures too
    std::string size;          // empty = every figure at its own size; else the named frames only, at this size
    std::string source = ".";  // the repository: model files and the course's images
    int threads = 0;
};
CLI::App* add_figures_command(CLI::App& app, FiguresArgs& args);
void run_figures(const FiguresArgs& args);

// rasterkit info FILE — what a model file contains and what of it rasterkit uses.
struct InfoArgs {
    std::string file;
};
CLI::App* add_info_command(CLI::App& app, InfoArgs& args);
void run_info(const InfoArgs& args);

// rasterkit bench — the benchmark workloads W0–W6, MSAA, the built-in scenes' final frames and a
// model's frame, timed, with their check values verified.
struct BenchArgs {
    int threads = 0;
    std::string only;  // comma-separated group names; empty = all
    int frames = 30;
    int warmup = 3;
    std::string model;  // --model FILE: the model group's frame; empty = that group is skipped
    std::string size;   // hidden --size WxH: the scene and model frames at this size only (tests)
};
CLI::App* add_bench_command(CLI::App& app, BenchArgs& args);
void run_bench(const BenchArgs& args);
// rasterkit explain --pixel X,Y — one pixel's history through a frame (docs/explain.md).
struct ExplainArgs {
    RenderArgs render;  // the frame: --scene/--frame/--camera or --model and the camera flags
    std::string pixel;  // X,Y in image coordinates, top-left origin
    bool json = false;
    std::string crop_out;
};
CLI::App* add_explain_command(CLI::App& app, ExplainArgs& args);
void run_explain(const ExplainArgs& args);

// rasterkit matrices --scene NAME — the matrices a scene's passes use for one camera.
struct MatricesArgs {
    std::string scene;
    std::string camera;
    std::string size = "512x512";
};
CLI::App* add_matrices_command(CLI::App& app, MatricesArgs& args);
void run_matrices(const MatricesArgs& args);

// rasterkit compare A B — the mean difference and the SSIM of two images of one size.
struct CompareArgs {
    std::string first, second;
};
CLI::App* add_compare_command(CLI::App& app, CompareArgs& args);
void run_compare(const CompareArgs& args);

}  // namespace rk::cli
