// rasterkit explain: one pixel's history through a frame (docs/explain.md).
#include "tools/output/image_output.h"
#include "tools/output/whole_files.h"
#include "scenes/image_files/file_extension.h"
#include "tools/cli_errors.h"
#include "tools/cli_options.h"
#include "tools/commands.h"
#include "tools/frame_source.h"
#include "tools/pixel_history.h"

#include <nlohmann/json.hpp>

#include <iostream>

namespace rk::cli {

namespace {

const char* const explain_footer = R"(
Prints what happened at one pixel of a frame: every pass it depends on (shadow map, reflection
map, camera passes), every draw and primitive that covers the pixel's centre (clipped, culled,
depth-tested, discarded, shaded, blended), the lookups its fragments made into other passes, and
the colour before and after each blend. --pixel is in image coordinates, top-left origin as the
PNG shows. --json prints the same as JSON (schema in docs/explain.md).

Examples:
  rasterkit explain --scene shadow --frame acne --pixel 256,400
  rasterkit explain --scene landscape --frame final --pixel 300,420 --json
  rasterkit explain --scene landscape --frame reflection-oblique --pixel 256,300 --crop-out crop.png
  rasterkit explain --model bunny.obj --samples 1 --pixel 256,256)";

std::pair<int, int> parse_pixel(const std::string& text) {
    int x = 0, y = 0;
    char comma = 0, rest = 0;
    if (std::sscanf(text.c_str(), "%d %c %d %c", &x, &comma, &y, &rest) != 3 || comma != ',')
        throw UsageError("--pixel " + text + ": expected X,Y in image coordinates, e.g. 256,128");
    return {x, y};
}

}  // namespace

CLI::App* add_explain_command(CLI::App& app, ExplainArgs& a) {
    CLI::App* cmd = app.add_subcommand("explain", "one pixel's history through a frame (pixel history)");
    cmd->footer(explain_footer);
    RenderArgs& r = a.render;
    r.scene_option = cmd->add_option("--scene", r.scene, "built-in scene (default landscape; see `rasterkit scenes`)")
                         ->type_name("NAME")
                         ->group("Input");
    cmd->add_option("--frame", r.frame, "named frame of the scene (default: its first)")->type_name("NAME")->group("Input");
    cmd->add_option("--model", r.model, "model file: .gltf, .glb or .obj")->type_name("FILE")->group("Input");
    cmd->add_flag("--stage", r.stage, "models: add a ground plane, a sun and its shadows")->group("Input");
    cmd->add_option("--up-axis", r.up_axis, "models: the file's up axis, y or z")->type_name("AXIS")->group("Input");
    r.camera.add_to(*cmd);
    cmd->add_option("--size", r.size, "image size WIDTHxHEIGHT (default 512x512)")->type_name("WxH")->group("Output");
    cmd->add_option("--samples", r.samples, "models: samples per pixel (default 4); multisample passes are not traced")
        ->type_name("N")
        ->group("Output");
    cmd->add_option("--time", r.time, "time in seconds of the frame (default 0)")->type_name("SECONDS")->group("Input");
    cmd->add_option("--env", r.env, "models: the environment (equirectangular .hdr/.exr)")->type_name("FILE")->group("Input");
    cmd->add_option("--threads", r.threads, "worker threads (default 0 = one per core)")
        ->type_name("N")
        ->check(CLI::Range(0, 4096))
        ->group("Other");
    cmd->add_option("--pixel", a.pixel, "the pixel X,Y in image coordinates (top-left origin)")
        ->type_name("X,Y")
        ->required()
        ->group("Explain");
    cmd->add_flag("--json", a.json, "print the history as JSON (docs/explain.md)")->group("Explain");
    cmd->add_option("--crop-out", a.crop_out, "write a PNG of the 33x33 pixels around it, magnified 8 times, the pixel outlined")
        ->type_name("FILE")
        ->group("Explain");
    return cmd;
}

void run_explain(const ExplainArgs& a) {
    const RenderArgs& r = a.render;
    const bool is_model = !r.model.empty();
    if (is_model && !r.frame.empty())
        throw UsageError("--frame " + r.frame + ": named frames belong to built-in scenes; a model has none");
    if (!is_model && r.stage) throw UsageError("--stage applies to --model (a built-in scene has its own set)");
    if (!is_model && r.samples && *r.samples != 1)
        throw UsageError("--samples applies to --model (built-in scenes render one sample per pixel)");
    if (r.samples && !(*r.samples == 1 || *r.samples == 2 || *r.samples == 4 || *r.samples == 8))
        throw UsageError("--samples " + std::to_string(*r.samples) + ": expected 1, 2, 4 or 8 samples per pixel");
    if (!a.crop_out.empty() && !has_extension(a.crop_out, ".png"))
        throw UsageError("--crop-out " + a.crop_out + ": the crop is a .png file");
    const auto [px, py] = parse_pixel(a.pixel);
    int width = default_height, height = default_height;
    if (!r.size.empty()) std::tie(width, height) = parse_size(r.size);
    if (!is_model) check_pixel_in_frame(px, py, width, height);  // before anything is rendered
    if (!a.crop_out.empty()) checked_destination(a.crop_out);
    std::string source_name = is_model ? "model " + r.model : "scene " + r.scene;
    if (!is_model) source_name += ", frame " + (r.frame.empty() ? std::string("(first)") : r.frame);
    if (!r.camera.camera.empty()) source_name += ", camera " + r.camera.camera;
    const auto render = [&]() {
        int w = width, h = height;
        const FrameSource source = is_model ? model_source(r, {}, w, h) : scene_source(r, {}, w, h);
        FrameRequest request = source.request;
        request.time = r.time;
        try {
            return source.scene->render(request);
        } catch (const std::invalid_argument& e) {
            throw UsageError(e.what());
        }
    };
    if (is_model) {  // a model's size may come from its camera: known once it is loaded
        int w = width, h = height;
        (void)model_source(r, {}, w, h);
        width = w, height = h;
    }
    const PixelHistory h = explain_pixel(render, source_name, width, height, px, py);
    if (!a.crop_out.empty()) write_crop(h, a.crop_out);
    if (a.json)
        std::cout << history_json(h).dump(1) << "\n";
    else
        std::cout << history_text(h);
}

}  // namespace rk::cli
