// Built-in scenes: each renders named frames (the figures of the course's slides) from named
// cameras. The command line and the figure generator only see this interface.
#pragma once

#include "pipeline/camera.h"
#include "pipeline/stats.h"
#include "raster/image.h"

#include <glm/glm.hpp>

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace rk {

struct FrameRequest {
    std::string frame;             // one of Scene::frames(); empty = the first
    std::string camera;            // one of Scene::cameras(); empty = the first
    std::optional<Camera> custom_camera;  // overrides `camera` when set
    int width = 512, height = 512;
    double time = 0.0;             // seconds, for animated scenes
    int threads = 0;               // 0 = all hardware threads
};

// A caption a frame asks for, e.g. the name of each panel of a side-by-side figure. The scene
// only declares it; `rasterkit figures` draws it over the colour image (tools/label_overlay.h).
struct FrameLabel {
    std::string text;      // UTF-8
    int x = 0, y = 0;      // top-left corner of the text, in pixels of the written image (y down)
    int size = 12;         // line height in pixels
};

struct RenderedFrame {
    Image2D<glm::vec4> color;  // linear, premultiplied
    Image2D<float> depth;      // the raw depth buffer (window z, cleared to 1)
    std::vector<std::pair<std::string, Image2D<float>>> aovs;  // extra named channels
    std::vector<FrameLabel> labels;  // captions for `rasterkit figures`; not part of the pixels
    PassStats stats;
};

struct NamedItem {
    std::string name;
    std::string description;
};

class Scene {
public:
    virtual ~Scene() = default;
    virtual std::string name() const = 0;
    virtual std::string description() const = 0;
    virtual std::vector<NamedItem> frames() const = 0;
    virtual std::vector<NamedItem> cameras() const = 0;
    // Throws std::invalid_argument for an unknown frame or camera name.
    virtual RenderedFrame render(const FrameRequest& request) const = 0;
};

std::vector<std::unique_ptr<Scene>> builtin_scenes();
// nullptr when there is no scene of that name.
std::unique_ptr<Scene> find_scene(const std::string& name);

}  // namespace rk
