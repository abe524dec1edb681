// The guide's figures (docs/figures/<name>.png) and how each is made, for `rasterkit figures`:
// every named frame of every built-in scene, plus the figures that are not one named frame —
// a frame from another camera, model renders, a frame beside the course's result image, and
// crops of renders magnified side by side.
#pragma once

#include "scenes/scene.h"
#include "tools/figure_composition.h"

#include <memory>
#include <string>
#include <vector>

namespace rk::cli {

// A figure's size when it has no size of its own.
inline constexpr int default_figure_side = 512;

// A named frame of a built-in scene, with the captions it declares.
struct FrameFigure {
    std::string frame;
    std::string camera;  // empty = the frame's own
    int width = default_figure_side, height = default_figure_side;
};

// What `rasterkit render --model <source>/<model> ARGS --out FILE` writes.
struct ModelRender {
    std::string model;              // relative to the repository
    std::vector<std::string> args;  // every other flag of `render`
};

// A crop of a model render, magnified.
struct CropPanel {
    ModelRender render;
    PixelRect rect;
};

struct Figure {
    enum class Kind {
        frame,         // `frame` of `scene`
        model,         // `model`
        beside_course, // `frame` of `scene` (captioned "rasterkit") left of `course_image`
        crops,         // `crops`, each magnified by `magnification`, left to right
    };
    std::string name;   // the file is <name>.png
    std::string scene;  // the built-in scene it shows; empty for the model figures
    Kind kind = Kind::frame;
    FrameFigure frame;
    ModelRender model;
    std::string course_image;  // relative to the repository
    std::vector<CropPanel> crops;
    int magnification = 1;
};

// Every figure of `scenes`, in the order `figures` makes them: their named frames in the order
// of `scenes`, then their other figures, then (with `with_models`) the model figures.
std::vector<Figure> guide_figures(const std::vector<std::unique_ptr<Scene>>& scenes, bool with_models);

}  // namespace rk::cli
