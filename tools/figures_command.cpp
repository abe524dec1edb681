// rasterkit figures --out DIR: every figure of the guide (tools/figure_list.h) as DIR/<name>.png,
// so that `rasterkit figures --out docs/figures` remakes all of docs/figures/: each named frame
// of each built-in scene from the frame's own camera with its captions, the figures from other
// cameras, the model renders, the frames beside the course's result images and the magnified
// crops. Model files and the course's images are read from the repository (--source).
#include "scenes/scene.h"
#include "tools/cli_errors.h"
#include "tools/cli_options.h"
#include "tools/command_line.h"
#include "tools/commands.h"
#include "tools/figure_composition.h"
#include "tools/figure_list.h"
#include "tools/frame_output.h"
#include "tools/label_overlay.h"
#include "tools/progress_bar.h"

#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>
#include <unistd.h>

namespace rk::cli {

namespace {

namespace fs = std::filesystem;

void make_folder(const std::string& dir) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec || !fs::is_directory(dir))
        throw std::runtime_error(dir + ": cannot create the folder" + (ec ? ": " + ec.message() : std::string()));
}

// A folder of its own in the system's temporary folder for the renders a composed figure is made
// from, removed when done (so the output folder only ever receives whole figures).
class ScratchFolder {
public:
    ScratchFolder() {
        std::error_code ec;
        const fs::path inside = fs::temp_directory_path(ec);
        std::string pattern = (inside / "rasterkit-figures-XXXXXX").string();
        if (ec || !::mkdtemp(pattern.data()))
            throw std::runtime_error(inside.string() + ": cannot create a temporary folder");
        path_ = pattern;
    }
    ~ScratchFolder() {
        std::error_code ec;
        fs::remove_all(path_, ec);
    }
    ScratchFolder(const ScratchFolder&) = delete;
    ScratchFolder& operator=(const ScratchFolder&) = delete;
    std::string file(const std::string& name) const { return (fs::path(path_) / name).string(); }

private:
    std::string path_;
};

// `rasterkit render --model <source>/<model> ARGS --out path`, run as the render command runs it.
void render_model(const ModelRender& r, const FiguresArgs& a, const std::string& path) {
    std::vector<std::string> words{"rasterkit", "render", "--model", (fs::path(a.source) / r.model).string()};
    words.insert(words.end(), r.args.begin(), r.args.end());
    for (const std::string& w : {std::string("--threads"), std::to_string(a.threads), std::string("--out"), path})
        words.push_back(w);
    std::vector<const char*> argv;
    for (const std::string& w : words) argv.push_back(w.c_str());
    CommandLine cl;
    std::ostringstream out, err;
    if (parse_command_line(cl, int(argv.size()), argv.data(), out, err))
        throw std::logic_error("a figure's render flags do not parse: " + err.str());
    run_render(cl.render_args);
}

RenderedFrame render_frame(const Scene& scene, const FrameFigure& f, int threads) {
    FrameRequest request;
    request.frame = f.frame;
    request.camera = f.camera;
    request.width = f.width;
    request.height = f.height;
    request.threads = threads;
    request.aovs = false;
    try {
        RenderedFrame frame = scene.render(request);
        draw_labels(frame);  // the captions the scene declared for its panels
        return frame;
    } catch (const std::invalid_argument& e) {
        throw UsageError(e.what());  // e.g. a --size too small for the frame's panels
    }
}

// The files a figure reads from the repository (--source).
std::vector<std::string> inputs_of(const Figure& f, const std::string& source) {
    std::vector<std::string> files;
    if (f.kind == Figure::Kind::model) files.push_back(f.model.model);
    if (f.kind == Figure::Kind::beside_course) files.push_back(f.course_image);
    for (const CropPanel& c : f.crops) files.push_back(c.render.model);
    for (std::string& file : files) file = (fs::path(source) / file).string();
    return files;
}

// The caption of each half of a figure beside the course's result.
std::vector<FrameLabel> beside_course_labels(int left_width) {
    return {{"rasterkit", 10, 10, 20}, {"the course's result", left_width + 10, 10, 20}};
}

}  // namespace

CLI::App* add_figures_command(CLI::App& app, FiguresArgs& a) {
    CLI::App* cmd = app.add_subcommand("figures", "render every figure of the guide to DIR/<name>.png (docs/figures)");
    cmd->add_option("-o,--out", a.out_dir, "output folder (created if missing)")->required();
    cmd->add_option("--scene", a.scene, "only this scene's figures (no model figures)");
    cmd->add_option("--size", a.size,
                    "only the scenes' named frames, each at WIDTHxHEIGHT (default: every figure at its own size)");
    cmd->add_option("--source", a.source, "the repository, where the model files and the course's images are")
        ->capture_default_str();
    cmd->add_option("--threads", a.threads, "worker threads (0 = one per core)")->check(CLI::Range(0, 4096));
    cmd->footer("\nExample: rasterkit figures --out docs/figures");
    return cmd;
}

void run_figures(const FiguresArgs& a) {
    std::optional<std::pair<int, int>> size;
    if (!a.size.empty()) size = parse_size(a.size);
    std::vector<std::unique_ptr<Scene>> scenes;
    if (a.scene.empty()) {
        scenes = builtin_scenes();
    } else if (auto s = find_scene(a.scene)) {
        scenes.push_back(std::move(s));
    } else {
        throw UsageError("--scene " + a.scene + ": no such scene (see `rasterkit scenes`)");
    }
    std::map<std::string, const Scene*> scene_named;
    for (const auto& s : scenes) scene_named[s->name()] = s.get();

    std::vector<Figure> figures = guide_figures(scenes, a.scene.empty() && !size);
    if (size) {  // the named frames only, at that size
        std::erase_if(figures, [](const Figure& f) { return f.kind != Figure::Kind::frame || !f.frame.camera.empty(); });
        for (Figure& f : figures) std::tie(f.frame.width, f.frame.height) = *size;
    }
    // Every input and output first: a missing file stops the run before any figure is written.
    for (const Figure& f : figures)
        for (const std::string& file : inputs_of(f, a.source))
            if (!fs::is_regular_file(file))
                throw std::runtime_error(file + ": no such file (figures reads the repository's files: run it from "
                                         "the repository, or give --source)");
    make_folder(a.out_dir);
    for (const Figure& f : figures) check_output_path((fs::path(a.out_dir) / (f.name + ".png")).string());

    ProgressBar progress(int(figures.size()));
    int done = 0;
    for (const Figure& f : figures) {
        const std::string path = (fs::path(a.out_dir) / (f.name + ".png")).string();
        switch (f.kind) {
        case Figure::Kind::frame:
            write_frame(render_frame(*scene_named.at(f.scene), f.frame, a.threads), {path}, {}, false);
            break;
        case Figure::Kind::model:
            render_model(f.model, a, path);
            break;
        case Figure::Kind::beside_course: {
            const std::string course = (fs::path(a.source) / f.course_image).string();
            RenderedFrame left = render_frame(*scene_named.at(f.scene), f.frame, a.threads);
            const Image2D<glm::vec4> halves[] = {std::move(left.color), read_image_linear(course)};
            RenderedFrame both;
            both.color = side_by_side(halves);
            both.labels = beside_course_labels(halves[0].width);
            draw_labels(both);
            write_frame(both, {path}, {}, false);
            break;
        }
        case Figure::Kind::crops: {
            const ScratchFolder scratch;
            std::vector<Image2D<glm::vec4>> panels;
            for (const CropPanel& c : f.crops) {
                const std::string render = scratch.file(std::to_string(panels.size()) + ".png");
                render_model(c.render, a, render);
                panels.push_back(magnify(crop(read_image_linear(render), c.rect), f.magnification));
            }
            RenderedFrame row;
            row.color = side_by_side(panels);
            write_frame(row, {path}, {}, false);
            break;
        }
        }
        progress.update(++done, path);
    }
}

}  // namespace rk::cli
