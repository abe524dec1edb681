#include "tools/figure_list.h"

namespace rk::cli {

namespace {

Figure make_figure(std::string name, std::string scene, Figure::Kind kind) {
    Figure f;
    f.name = std::move(name);
    f.scene = std::move(scene);
    f.kind = kind;
    return f;
}

// The model files of tests/data/models (tests/data/make_pbr_models.py writes them).
std::string model_file(const char* name) { return std::string("tests/data/models/") + name; }

// The sizes of named frames that are not 512x512: the fireplace's slide panels are a row of four.
FrameFigure frame_figure(const std::string& scene, const std::string& frame) {
    FrameFigure f{frame, "", default_figure_side, default_figure_side};
    if (scene == "fireplace" && frame.rfind("panels-", 0) == 0) {
        f.width = 1024;
        f.height = 256;
    }
    return f;
}

// The figures of `scene` that are not one of its named frames.
std::vector<Figure> other_figures(const std::string& scene) {
    std::vector<Figure> out;
    const auto beside_course = [&](const char* name, const char* frame, const char* image) {
        Figure f = make_figure(name, scene, Figure::Kind::beside_course);
        f.frame = frame_figure(scene, frame);
        f.course_image = std::string("tests/data/course/") + image;
        out.push_back(std::move(f));
    };
    if (scene == "shadow") {
        // The acne frame from the course's camera (the frame's own camera is the close-up).
        Figure f = make_figure("shadow-acne-sheet", scene, Figure::Kind::frame);
        f.frame.frame = "acne";
        f.frame.camera = "sheet";
        out.push_back(std::move(f));
    } else if (scene == "landscape") {
        beside_course("landscape-side-by-side", "final", "figure-1c-landscape.png");
        beside_course("landscape-absorption-side-by-side", "absorption", "figure-5b-absorption.png");
        beside_course("landscape-water-side-by-side", "water", "figure-5c-reflection-fresnel.png");
    }
    return out;
}

Figure model_figure(const char* name, const char* model, std::vector<std::string> args) {
    Figure f = make_figure(name, "", Figure::Kind::model);
    f.model = {model_file(model), std::move(args)};
    return f;
}

std::vector<Figure> model_figures() {
    std::vector<Figure> out{
        model_figure("model-spheres", "spheres.glb", {"--size", "512x384"}),
        model_figure("model-stage", "spheres.glb", {"--stage", "--size", "512x384"}),
        model_figure("model-features", "features.glb", {"--size", "768x192"}),
        model_figure("model-lights", "lights.glb", {"--env-intensity", "0", "--size", "512x384"}),
        model_figure("model-shadows", "shadows.glb", {"--stage", "--env-intensity", "0", "--size", "640x480"}),
    };
    for (const char* curve : {"none", "khronos-neutral", "aces", "agx"})
        out.push_back(model_figure((std::string("model-tonemap-") + curve).c_str(), "spheres.glb",
                                   {"--tonemap", curve, "--size", "256x192"}));
    // One sample and four side by side: the same 64x48 corner of spheres.glb at 256x256,
    // magnified 4x without filtering.
    Figure msaa = make_figure("model-msaa-1x-4x", "", Figure::Kind::crops);
    const PixelRect corner{40, 16, 64, 48};
    msaa.crops = {{{model_file("spheres.glb"), {"--size", "256x256", "--samples", "1"}}, corner},
                  {{model_file("spheres.glb"), {"--size", "256x256"}}, corner}};
    msaa.magnification = 4;
    out.push_back(std::move(msaa));
    return out;
}

}  // namespace

std::vector<Figure> guide_figures(const std::vector<std::unique_ptr<Scene>>& scenes, bool with_models) {
    std::vector<Figure> out;
    for (const auto& s : scenes)
        for (const NamedItem& f : s->frames()) {
            Figure figure = make_figure(s->name() + "-" + f.name, s->name(), Figure::Kind::frame);
            figure.frame = frame_figure(s->name(), f.name);
            out.push_back(std::move(figure));
        }
    for (const auto& s : scenes)
        for (Figure& f : other_figures(s->name())) out.push_back(std::move(f));
    if (with_models)
        for (Figure& f : model_figures()) out.push_back(std::move(f));
    return out;
}

}  // namespace rk::cli
