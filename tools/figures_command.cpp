// rasterkit figures --out DIR: every named frame of every built-in scene, from the frame's own
// camera, as DIR/<scene>-<frame>.png — the names docs/figures/ uses, so that
// `rasterkit figures --out docs/figures` remakes the guide's figures.
#include "scenes/scene.h"
#include "tools/cli_errors.h"
#include "tools/cli_options.h"
#include "tools/commands.h"
#include "tools/frame_output.h"
#include "tools/label_overlay.h"
#include "tools/progress_bar.h"

#include <filesystem>

namespace rk::cli {

namespace {

void make_folder(const std::string& dir) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec || !std::filesystem::is_directory(dir))
        throw std::runtime_error(dir + ": cannot create the folder" + (ec ? ": " + ec.message() : std::string()));
}

}  // namespace

CLI::App* add_figures_command(CLI::App& app, FiguresArgs& a) {
    CLI::App* cmd = app.add_subcommand("figures", "render every named frame of every scene to DIR/<scene>-<frame>.png");
    cmd->add_option("-o,--out", a.out_dir, "output folder (created if missing)")->required();
    cmd->add_option("--scene", a.scene, "only this scene");
    cmd->add_option("--size", a.size, "image size WIDTHxHEIGHT")->capture_default_str();
    cmd->add_option("--threads", a.threads, "worker threads (0 = one per core)")->check(CLI::Range(0, 4096));
    cmd->footer("\nExample: rasterkit figures --out docs/figures");
    return cmd;
}

void run_figures(const FiguresArgs& a) {
    const auto [width, height] = parse_size(a.size);
    std::vector<std::unique_ptr<Scene>> scenes;
    if (a.scene.empty()) {
        scenes = builtin_scenes();
    } else if (auto s = find_scene(a.scene)) {
        scenes.push_back(std::move(s));
    } else {
        throw UsageError("--scene " + a.scene + ": no such scene (see `rasterkit scenes`)");
    }
    int total = 0;
    for (const auto& s : scenes) total += static_cast<int>(s->frames().size());
    make_folder(a.out_dir);

    ProgressBar progress(total);
    int done = 0;
    for (const auto& s : scenes) {
        for (const NamedItem& f : s->frames()) {
            FrameRequest request;
            request.frame = f.name;
            request.width = width;
            request.height = height;
            request.threads = a.threads;
            const std::string path = (std::filesystem::path(a.out_dir) / (s->name() + "-" + f.name + ".png")).string();
            check_output_path(path);
            RenderedFrame frame;
            try {
                frame = s->render(request);
            } catch (const std::invalid_argument& e) {
                throw UsageError(e.what());  // e.g. a --size too small for the frame's panels
            }
            draw_labels(frame);  // the captions the scene declared for its panels
            write_frame(frame, {path}, {}, false);
            progress.update(++done, path);
        }
    }
}

}  // namespace rk::cli
