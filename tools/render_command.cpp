// rasterkit render: one frame or a sequence, of a built-in scene or a model file.
#include "tools/output/image_output.h"
#include "scenes/image_files/file_extension.h"
#include "scenes/image_files/oiio_module.h"
#include "scenes/model/model.h"
#include "scenes/model/model_environment.h"
#include "scenes/model/model_scene.h"
#include "raster/sample_pattern.h"
#include "scenes/scene.h"
#include "tools/cli_errors.h"
#include "tools/cli_options.h"
#include "tools/commands.h"
#include "tools/frame_output.h"
#include "tools/frame_source.h"
#include "tools/memory_budget.h"
#include "tools/progress_bar.h"
#include "tools/stats_report.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <cmath>
#include <memory>
#include <optional>
#include <set>
#include <iostream>

namespace rk::cli {

namespace {

const char* const render_footer = R"(
Input: a built-in scene (default: landscape, its final frame; see `rasterkit scenes`) or --model FILE
(.gltf, .glb, .obj).
Output: each --out is .png, .jpg or .tif (sRGB 8-bit; models tone-mapped, --tonemap), .exr (linear
float RGBA + Z, the raw depth buffer) or .hdr (linear). Models are lit by a built-in studio (--env)
and their KHR_lights_punctual lights.
A model is framed from its bounds unless --camera or --eye/--target place the camera; flags not
given keep the automatic camera's values. Sequences: --frames A-B with '#' in --out for the frame
number (padded to the number of #s); time = frame / fps; models turn 30 degrees per second unless
a camera is given (--turntable-* set it).

Examples:
  rasterkit render --out landscape.png
  rasterkit render --scene basic --out basic.png
  rasterkit render --scene shadow --frame pcf --size 1024x1024 --out pcf.png
  rasterkit render --model helmet.glb --stage --out helmet.png --aov normal,depth
  rasterkit render --model scene.gltf --camera 0 --out view.exr --aov depth
  rasterkit render --model bunny.obj --eye 0,1,3 --target 0,0.5,0 --fov 35 --out bunny.png
  rasterkit render --model bunny.obj --frames 1-48 --out frames/bunny_####.png
  rasterkit render --model helmet.glb --env studio.hdr --env-rotation 90 --tonemap agx --out helmet.png
  rasterkit render --model part.obj --up-axis z --azimuth 45 --elevation 30 --zoom 1.5 --out part.png
  rasterkit render --model helmet.glb --samples 8 --out helmet.png
  rasterkit render --model helmet.glb --background none --out helmet.png --out helmet.exr
  rasterkit render --model helmet.glb --turntable-frames 96 --frames 1-96x4 --skip-existing --out t/h_####.jpg)";

void check_flag_combinations(const RenderArgs& a, bool is_model) {
    if (is_model && !a.frame.empty())
        throw UsageError("--frame " + a.frame + ": named frames belong to built-in scenes; a model has none");
    if (!is_model && a.stage) throw UsageError("--stage applies to --model (a built-in scene has its own set)");
    if (!a.camera.camera.empty() && (a.camera.any_look_at() || a.camera.any_orbit()))
        throw UsageError("--camera " + a.camera.camera +
                         " cannot be combined with --eye/--target/--up/--fov/--near/--far or the orbit flags");
    if (!is_model) {
        const char* model_only = a.camera.any_orbit()    ? "--azimuth/--elevation/--distance/--zoom"
                                 : a.camera.print_camera ? "--print-camera"
                                 : a.up_axis != "y"      ? "--up-axis"
                                 : a.double_sided        ? "--double-sided"
                                 : a.smooth_normals      ? "--smooth-normals"
                                 : a.wireframe           ? "--wireframe"
                                 : !a.animation.empty()  ? "--animation"
                                 : !a.background.empty() ? "--background"
                                 : a.turntable_speed || a.turntable_frames || !a.turntable_axis.empty()
                                     ? "--turntable-*"
                                     : nullptr;
        if (model_only)
            throw UsageError(std::string(model_only) + " applies to --model (a built-in scene has its own)");
    }
    if (a.samples && !samples_supported(*a.samples))
        throw UsageError("--samples " + std::to_string(*a.samples) + ": expected 1, 2, 4 or 8 samples per pixel");
    if (a.alpha_to_coverage && !is_model)
        throw UsageError("--alpha-to-coverage applies to --model (its MASK materials)");
    if (a.alpha_to_coverage && a.samples.value_or(default_model_samples) == 1)
        throw UsageError("--alpha-to-coverage needs --samples 2, 4 or 8 (one sample has nothing to cover)");
    if (a.turntable_speed && a.turntable_frames)
        throw UsageError("--turntable-speed and --turntable-frames exclude each other (both set the speed)");
    if (a.turntable_speed && !std::isfinite(*a.turntable_speed))
        throw UsageError("--turntable-speed must be a finite number of degrees per second");
    if (a.turntable_frames && *a.turntable_frames < 1) throw UsageError("--turntable-frames must be at least 1");
    if (!a.frames.empty() && a.time_option && a.time_option->count())
        throw UsageError("--time and --frames exclude each other (a sequence's time is frame / fps)");
    if (!(a.fps > 0.0) || !std::isfinite(a.fps)) throw UsageError("--fps must be a positive number");
    if (!std::isfinite(a.time)) throw UsageError("--time must be a finite number of seconds");
    const bool any_exr =
        std::any_of(a.outputs.begin(), a.outputs.end(), [](const std::string& p) { return has_extension(p, ".exr"); });
    if (a.half && !any_exr) throw UsageError("--half applies to .exr output only (PNG is always 8-bit)");
    if (!a.exr_compression.empty() && !any_exr)
        throw UsageError("--exr-compression applies to .exr output only (the other formats have their own)");
    if (!is_model && (!a.env.empty() || a.env_rotation != 0.0f || a.env_intensity != 1.0f))
        throw UsageError(
            "--env, --env-rotation and --env-intensity light a --model (a built-in scene has its own lights)");
    if (!std::isfinite(a.env_rotation)) throw UsageError("--env-rotation must be a finite number of degrees");
    if (!(a.env_intensity >= 0.0f) || !std::isfinite(a.env_intensity))
        throw UsageError("--env-intensity must be a finite number >= 0");
    if (!std::isfinite(a.exposure)) throw UsageError("--exposure must be a finite number of stops");
    for (const std::string& out : a.outputs) {
        // Only the extension here (a usage error); the folders are checked once the flags are
        // known to make sense (an output error).
        if (!is_output_extension(out)) check_output_path(out);  // throws
        if (!a.frames.empty() && !has_frame_pattern(out))
            throw UsageError("--out " + out + ": a sequence needs '#' for the frame number, e.g. frames/f_####.png");
        if (!a.background.empty() && parse_background(a.background).a < 1.0f && has_extension(out, ".jpg"))
            throw UsageError("--out " + out +
                             ": JPEG has no alpha for a transparent --background (use .png, .tif or .exr)");
        if (a.frames.empty() && has_frame_pattern(out))
            throw UsageError("--out " + out +
                             ": '#' is a frame-number pattern; give --frames A-B to render a sequence");
    }
}

RenderedFrame render_at(const FrameSource& source, double time) {
    FrameRequest request = source.request;
    request.time = time;
    try {
        return source.scene->render(request);
    } catch (const std::invalid_argument& e) {
        throw UsageError(e.what());  // an unknown frame or camera name
    }
}

pbr::ToneMap tone_map_named(const std::string& name) {
    if (name == "none") return pbr::ToneMap::none;
    if (name == "khronos-neutral") return pbr::ToneMap::khronos_neutral;
    if (name == "aces") return pbr::ToneMap::aces;
    if (name == "agx") return pbr::ToneMap::agx;
    throw UsageError("--tonemap " + name + ": no such tone curve (none, khronos-neutral, aces, agx)");
}

double elapsed_ms(std::chrono::steady_clock::time_point since) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - since).count();
}

// --skip-existing: a frame is complete when every file it writes exists — its main outputs and,
// next to each that is not an EXR, its AOV files. Which AOV files a frame writes is known exactly
// once one frame has been written (`suffixes`, from aov_suffixes_of); before that from --aov
// (planned_files names one file per AOV, and a multi-channel AOV that is written as one file per
// channel then never counts as present: the frame is rendered), and with --aov all not at all.
bool frame_complete(const std::vector<std::string>& paths, const std::vector<std::string>& aovs,
                    const std::optional<std::vector<std::string>>& suffixes) {
    std::vector<std::string> files;
    if (suffixes) {
        for (const std::string& p : paths) {
            files.push_back(p);
            if (!has_extension(p, ".exr"))
                for (const std::string& s : *suffixes) files.push_back(aov_png_path(p, s));
        }
    } else if (std::find(aovs.begin(), aovs.end(), "all") != aovs.end()) {
        return false;
    } else {
        files = planned_files(paths, aovs);
    }
    return std::all_of(files.begin(), files.end(), [](const std::string& f) {
        std::error_code ec;
        return std::filesystem::exists(f, ec);
    });
}

// The AOV suffixes of a written frame: "f.depth.png" next to "f.png" is "depth".
std::vector<std::string> aov_suffixes_of(const std::vector<std::string>& paths,
                                         const std::vector<std::string>& written) {
    std::vector<std::string> suffixes;
    const auto main =
        std::find_if(paths.begin(), paths.end(), [](const std::string& p) { return !has_extension(p, ".exr"); });
    if (main == paths.end()) return suffixes;
    const std::string ext = std::filesystem::path(*main).extension().string();
    const std::string stem = std::filesystem::path(*main).replace_extension().string() + ".";
    for (const std::string& f : written)
        if (std::find(paths.begin(), paths.end(), f) == paths.end() && f.size() > stem.size() + ext.size() &&
            f.compare(0, stem.size(), stem) == 0 && f.compare(f.size() - ext.size(), ext.size(), ext) == 0)
            suffixes.push_back(f.substr(stem.size(), f.size() - stem.size() - ext.size()));
    return suffixes;
}

// The OpenImageIO module, when an output or --env needs it, is loaded before anything is
// rendered: a module that cannot be loaded (or not mapped, under a memory limit) costs no
// render, and the memory check that follows sees what it maps.
void load_oiio_module_first(const RenderArgs& a, bool is_model) {
    std::vector<std::pair<std::string, std::string>> users;  // (file, what it needs the module for)
    for (const std::string& p : a.outputs)
        if (needs_oiio_module(p))
            users.emplace_back(p, has_extension(p, ".exr") ? "writing EXR"
                                                            : "writing " + std::filesystem::path(p).extension().string());
    if (is_model && !a.env.empty())
        users.emplace_back(a.env, "reading " + std::filesystem::path(a.env).extension().string());
    if (users.empty()) return;
    check_module_fits(users.front().first, users.front().second, address_space_left());
    oiio_module(users.front().first, users.front().second);
}

// What the frame (and the environment's decoding) needs, against what the process may still get.
void check_memory(const RenderArgs& a, bool is_model, const std::vector<std::string>& aovs, int width, int height,
                  const EnvironmentFile* environment) {
    const bool all = std::find(aovs.begin(), aovs.end(), "all") != aovs.end();
    const int aov_channels = all ? 10 : 3 * static_cast<int>(aovs.size());
    const bool exr = std::any_of(a.outputs.begin(), a.outputs.end(),
                                 [](const std::string& p) { return has_extension(p, ".exr"); });
    // Multisampling adds the pass's images of `samples` values per pixel: colour, depth and
    // the three RGBA32F draw buffers of the model's AOVs (16 + 4 + 48 B per sample; a scene's
    // camera pass has at most as many).
    const int samples = a.samples.value_or(is_model ? default_model_samples : 1);
    const std::uint64_t ms_bytes =
        samples > 1 ? std::uint64_t(width) * std::uint64_t(height) * std::uint64_t(samples) *
                          (20u + (aov_channels > 0 ? 48u : 0u))
                    : 0u;
    std::string what = std::to_string(width) + "x" + std::to_string(height);
    if (environment)
        what += " with --env " + a.env + " (" + std::to_string(environment->header.width) + "x" +
                std::to_string(environment->header.height) + ")";
    check_fits(what,
               frame_bytes(width, height, aov_channels, exr) + ms_bytes +
                   (environment ? environment->decoding_bytes() : 0u),
               available_bytes());
}

}  // namespace

CLI::App* add_render_command(CLI::App& app, RenderArgs& a) {
    CLI::App* cmd = app.add_subcommand("render", "render a frame or a sequence of a built-in scene or a model file");
    cmd->footer(render_footer);
    a.scene_option = cmd->add_option("--scene", a.scene, "built-in scene (default landscape; see `rasterkit scenes`)")
                         ->type_name("NAME")
                         ->group("Input");
    cmd->add_option("--frame", a.frame, "named frame of the scene (default: its first)")
        ->type_name("NAME")
        ->group("Input");
    CLI::Option* model = cmd->add_option("--model", a.model, "model file to render: .gltf, .glb or .obj")
                             ->type_name("FILE")
                             ->group("Input");
    model->excludes(a.scene_option);
    cmd->add_option("--set", a.set,
                    "built-in scenes: set a parameter of the frame, e.g. bias.constant=0 or clip=0\n"
                    "(the web page's controls; docs/web.md lists them); repeatable")
        ->type_name("NAME=VALUE")
        ->excludes(model)
        ->group("Input");
    cmd->add_flag("--stage", a.stage, "models: add a ground plane, a sun and its shadows")->group("Input");
    cmd->add_flag("--double-sided", a.double_sided,
                  "models: light both sides of every material (no back-face culling), for files that need it")
        ->group("Input");
    cmd->add_option("--smooth-normals", a.smooth_normals,
                    "models: smooth vertex normals for meshes without any (default: flat, as glTF\n"
                    "requires); edges sharper than ANGLE degrees stay sharp (default 60)")
        ->type_name("[ANGLE]")
        ->expected(0, 1)
        ->default_str("60")
        ->check(CLI::Range(0.0f, 180.0f))
        ->group("Input");
    cmd->add_flag("--wireframe", a.wireframe,
                  "models: draw the triangles' edges as lines instead of filling them (GL's\n"
                  "polygon mode LINE; culled faces' edges are left out)")
        ->group("Input");
    cmd->add_option("--animation", a.animation,
                    "models: the glTF animation a sequence plays, by name or index, or none\n"
                    "(default: the file's first; frame time t shows its pose at t, looped)")
        ->type_name("NAME|INDEX")
        ->group("Input");
    cmd->add_option("--up-axis", a.up_axis, "models: the file's up axis, y (glTF) or z (OBJ/CAD files; turned to +Y)")
        ->type_name("y|z")
        ->check(CLI::IsMember({"y", "z"}))
        ->group("Input");
    cmd->add_option("--background", a.background,
                    "models: background R,G,B[,A] (0..1, display-referred: laid under the frame\n"
                    "after the tone curve, so 1,1,1 is white, 255; EXR gets the same values,\n"
                    "linear, under the unmapped frame) or none (transparent: PNG RGBA, EXR alpha\n"
                    "= coverage)")
        ->type_name("RGB[A]|none")
        ->group("Output");
    a.camera.add_to(*cmd);
    cmd->add_option("-o,--out", a.outputs, "output file(s): .png, .jpg, .tif (sRGB 8-bit), .exr (linear float + Z) or .hdr; repeatable")
        ->type_name("FILE")
        ->required()
        ->group("Output");
    cmd->add_option("--size", a.size, "image size WIDTHxHEIGHT (default 512x512)")->type_name("WxH")->group("Output");
    cmd->add_option("--aov", a.aov,
                    "extra outputs: depth, normal, position, albedo, a scene's own, or all\n"
                    "(EXR: extra channels; PNG, JPEG, TIFF, HDR: one file each in that format,\n"
                    "e.g. out.depth.png; normal and position cannot go to HDR)")
        ->type_name("LIST")
        ->group("Output");
    cmd->add_flag("--half", a.half, "EXR colour and AOVs as half floats (Z stays float)")->group("Output");
    cmd->add_option("--exr-compression", a.exr_compression, "EXR compression: zip (default), piz, dwaa, none")
        ->type_name("KIND")
        ->check(CLI::IsMember({"zip", "piz", "dwaa", "none"}))
        ->group("Output");
    cmd->add_option("--tonemap", a.tonemap,
                    "tone curve of PNG/JPEG/TIFF output: none, khronos-neutral (models' default), aces, agx;\n"
                    "EXR and HDR stay linear")
        ->type_name("CURVE")
        ->group("Output");
    cmd->add_option("--exposure", a.exposure, "exposure in stops before the tone curve (PNG/JPEG/TIFF; default 0)")
        ->type_name("EV")
        ->group("Output");
    cmd->add_option("--env", a.env,
                    "models: equirectangular environment (.hdr, .exr) lighting the model\n"
                    "(default: a built-in neutral studio)")
        ->type_name("FILE")
        ->group("Light");
    cmd->add_option("--env-cache", a.env_cache,
                    "models: the folder keeping the prefiltered environment between runs, or none\n"
                    "(default: $RASTERKIT_CACHE_DIR, else $XDG_CACHE_HOME/rasterkit, else ~/.cache/rasterkit)")
        ->type_name("DIR|none")
        ->group("Light");
    cmd->add_option("--env-rotation", a.env_rotation, "models: turn the environment about +Y (default 0)")
        ->type_name("DEG")
        ->group("Light");
    cmd->add_option("--env-intensity", a.env_intensity, "models: scale the environment's light; 0 = none (default 1)")
        ->type_name("F")
        ->group("Light");
    cmd->add_option("--frames", a.frames,
                    "render a sequence: A-B (inclusive), A-BxSTEP, or a list 1,5,9; --out needs a #### pattern")
        ->type_name("LIST")
        ->group("Sequence");
    cmd->add_option("--fps", a.fps, "frames per second of a sequence: frame n is at time n / fps (default 24)")
        ->type_name("FPS")
        ->group("Sequence");
    cmd->add_flag("--skip-existing", a.skip_existing,
                  "sequences: a frame whose files all exist (AOV files included) is not rendered again")
        ->group("Sequence");
    cmd->add_option("--turntable-speed", a.turntable_speed,
                    "models: degrees per second the camera turns in a sequence (default 30; 0 when a camera is given)")
        ->type_name("DEG")
        ->group("Sequence");
    cmd->add_option("--turntable-frames", a.turntable_frames, "models: one full turn in N frames (at --fps)")
        ->type_name("N")
        ->group("Sequence");
    cmd->add_option("--turntable-axis", a.turntable_axis, "models: the axis the turntable turns about (default 0,1,0)")
        ->type_name("X,Y,Z")
        ->group("Sequence");
    a.time_option = cmd->add_option("--time", a.time, "time in seconds of a single frame (default 0)")
                        ->type_name("SECONDS")
                        ->group("Sequence");
    cmd->add_flag("--stats", a.stats, "print each pass's triangle and fragment counts and times to stderr")
        ->group("Other");
    cmd->add_option("--samples", a.samples,
                    "multisample anti-aliasing of the camera pass: 1, 2, 4 or 8 samples per pixel (default 4 for "
                    "--model, 1 for a built-in scene: its figures)")
        ->type_name("N")
        ->group("Output");
    cmd->add_flag("--alpha-to-coverage", a.alpha_to_coverage,
                  "models: MASK materials (cut-outs such as leaves) anti-aliased by alpha to coverage instead of cut "
                  "at each pixel centre (needs --samples > 1)")
        ->group("Output");
    cmd->add_option("--threads", a.threads, "worker threads (default 0 = one per core); output is the same for any")
        ->type_name("N")
        ->check(CLI::Range(0, 4096))
        ->group("Other");
    return cmd;
}

void run_render(const RenderArgs& a) {
    const bool is_model = !a.model.empty();
    check_flag_combinations(a, is_model);
    const std::vector<std::string> aovs = split_list(a.aov);
    OutputOptions output;
    output.tone_map = tone_map_named(a.tonemap.empty() ? (is_model ? "khronos-neutral" : "none") : a.tonemap);
    output.exposure_ev = a.exposure;
    output.exr.compression = a.exr_compression.empty() ? "zip" : a.exr_compression;
    output.exr.date_time = source_date_epoch_time();
    output.straight_alpha = !a.background.empty() && parse_background(a.background).a < 1.0f;
    if (!a.background.empty() && parse_background(a.background).a > 0.0f) output.background = parse_background(a.background);

    int width = default_height, height = default_height;
    if (!a.size.empty()) std::tie(width, height) = parse_size(a.size);
    const std::vector<int> frames = a.frames.empty() ? std::vector<int>{0} : parse_frame_list(a.frames);
    const auto paths_of = [&](int frame) {
        std::vector<std::string> paths;
        for (const std::string& out : a.outputs)
            paths.push_back(a.frames.empty() ? out : expand_frame_pattern(out, frame));
        return paths;
    };
    // A missing output folder is found before the model is even loaded.
    for (const std::string& p : paths_of(frames.front())) check_output_path(p);
    // Every frame's files, before the first frame renders: f_#.png and f_##.png name one file
    // only from frame 10 on, and frame 11's x#.png is frame 1's x1#.png.
    {
        std::vector<std::string> files;
        for (const int n : frames)
            for (std::string& f : planned_files(paths_of(n), aovs)) files.push_back(std::move(f));
        check_distinct_files(files);
    }
    load_oiio_module_first(a, is_model);
    // The environment's header, before it is decoded: its size counts in the memory check.
    std::optional<EnvironmentFile> environment;
    if (is_model && !a.env.empty()) environment = open_environment(a.env);

    // Before loading or allocating anything: a frame that cannot fit is refused, not killed.
    check_memory(a, is_model, aovs, width, height, environment ? &*environment : nullptr);
    const FrameSource source = is_model ? model_source(a, aovs, width, height, environment ? &*environment : nullptr)
                                        : scene_source(a, aovs, width, height);
    environment.reset();  // decoded and prefiltered: the file's bytes are not needed any more

    ProgressBar progress(int(frames.size()));
    std::optional<std::vector<std::string>> aov_suffixes;  // learnt from the first frame written
    std::set<std::string> warned;                          // each frame warning once per run
    for (std::size_t k = 0; k < frames.size(); ++k) {
        const int n = frames[k];
        const std::vector<std::string> paths = paths_of(n);
        if (a.skip_existing && frame_complete(paths, aovs, aov_suffixes)) {
            progress.update(int(k) + 1, paths.front() + " (exists, skipped)");
            continue;
        }
        for (const std::string& p : paths) check_output_path(p);
        const double time = a.frames.empty() ? a.time : n / a.fps;
        StepTimes times;
        times.load_ms = k == 0 ? source.load_ms : 0.0;
        times.environment_ms = k == 0 ? source.environment_ms : 0.0;
        times.environment_cached = source.environment_cached;
        auto start = std::chrono::steady_clock::now();
        const RenderedFrame frame = render_at(source, time);
        times.render_ms = elapsed_ms(start);
        for (const std::string& w : frame.warnings)
            if (warned.insert(w).second) std::cerr << "rasterkit: warning: " << detail::one_line(w, 2000) << "\n";
        start = std::chrono::steady_clock::now();
        const std::vector<std::string> written = write_frame(frame, paths, aovs, a.half, output);
        if (!aov_suffixes) aov_suffixes = aov_suffixes_of(paths, written);
        times.write_ms = elapsed_ms(start);
        if (a.stats) {
            std::string title = paths.front() + " (" + std::to_string(width) + "x" + std::to_string(height);
            if (!a.frames.empty()) title += ", frame " + std::to_string(n) + ", t = " + format_number(time) + " s";
            print_stats(title + ")", frame.passes, times);
        }
        progress.update(int(k) + 1, paths.front());
    }
}

}  // namespace rk::cli
