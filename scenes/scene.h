// Built-in scenes: each renders named frames (the figures of the course's slides) from named
// cameras. The command line and the figure generator only see this interface.
#pragma once

#include "pipeline/camera.h"
#include "pipeline/stats.h"
#include "raster/image.h"
#include "scenes/scene_parameters.h"

#include <glm/glm.hpp>

#include <initializer_list>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace rk {

struct FrameRequest {
    std::string frame;                    // one of Scene::frames(); empty = the first
    std::string camera;                   // one of Scene::cameras(); empty = the first
    std::optional<Camera> custom_camera;  // overrides `camera` when set
    int width = 512, height = 512;
    double time = 0.0;  // seconds, for animated scenes
    int threads = 0;    // 0 = all hardware threads
    // Whether the caller reads RenderedFrame::aovs. When false a scene may leave them out (and
    // skip the draw buffers that only feed them); colour, depth and the passes stay the same.
    bool aovs = true;
    // Values for the scene's parameters (Scene::parameters; scenes/scene_parameters.h), by name;
    // those not given keep the frame's own.
    ParameterValues parameters;
    // Samples per pixel of the camera pass (`--samples`): 1, or 2, 4 or 8 for a multisampled
    // camera pass resolved into the frame (scenes/sampled_attachment.h). Every scene's figures
    // are its 1-sample frames; a scene that cannot multisample a frame throws
    // std::invalid_argument saying why.
    int samples = 1;
};

// One pass's counters, for --stats.
struct PassReport {
    std::string name;
    PassStats stats;
};

// A caption a frame asks for, e.g. the name of each panel of a side-by-side figure. The scene
// only declares it; `rasterkit figures` draws it over the colour image (tools/label_overlay.h).
struct FrameLabel {
    std::string text;      // UTF-8
    int x = 0, y = 0;      // top-left corner of the text, in pixels of the written image (y down)
    int size = 12;         // line height in pixels
};

struct RenderedFrame {
    Image2D<glm::vec4> color;                                  // linear, premultiplied
    Image2D<float> depth;                                      // the raw depth buffer (window z, cleared to 1)
    std::vector<std::pair<std::string, Image2D<float>>> aovs;  // extra named channels
    std::vector<FrameLabel> labels;  // captions for `rasterkit figures`; not part of the pixels
    std::vector<PassReport> passes;                            // in the order they ran
    std::vector<std::string> warnings;  // one line each: what the frame could not show, and why
    // The camera's world → view and world → clip (projection·view) matrices, when the scene
    // gives them (models do): the EXR standard attributes worldToCamera and worldToNDC.
    std::optional<glm::mat4> world_to_camera, world_to_ndc;

    // The sum over the passes.
    PassStats total() const {
        PassStats sum;
        for (const PassReport& p : passes) sum += p.stats;
        return sum;
    }
};

struct NamedItem {
    std::string name;
    std::string description;
};

// A scene's camera in its table of cameras.
struct NamedCamera {
    const char* name;
    const char* description;
    Camera camera;
};
std::vector<NamedItem> camera_items(std::span<const NamedCamera> cameras);

// The items of a scene's frame table whose rows name their default camera (name, description,
// camera): "description [camera NAME]".
template <class FrameRow>
std::vector<NamedItem> frame_items(std::span<const FrameRow> rows) {
    std::vector<NamedItem> items;
    for (const FrameRow& f : rows) items.push_back({f.name, std::string(f.description) + " [camera " + f.camera + "]"});
    return items;
}

// A matrix or a vector (a plane, a point) a scene uses for a camera, for `rasterkit matrices`.
struct NamedMatrix {
    std::string name;
    std::string description;
    glm::mat4 matrix{1.0f};
    bool is_vector = false;  // then only `vector` is meaningful
    glm::vec4 vector{0.0f};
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
    // The matrices the scene's passes use for the request's camera and size; empty for a scene
    // that has none worth showing. Throws std::invalid_argument like render().
    virtual std::vector<NamedMatrix> matrices(const FrameRequest&) const { return {}; }
    // What a request may vary for `frame` (the course's sliders), each with the frame's own
    // value; render() throws std::invalid_argument for any other name or a value out of range.
    // Throws std::invalid_argument for an unknown frame, like render().
    virtual std::vector<SceneParameter> parameters(const std::string& frame) const;
};

// Appends components 0, 1, … of `image` as the float AOVs names[0], names[1], … (at most four).
inline void add_channel_aovs(RenderedFrame& frame, const Image2D<glm::vec4>& image,
                             std::initializer_list<const char*> names) {
    int c = 0;
    for (const char* name : names) {
        Image2D<float> channel(image.width, image.height);
        for (std::size_t i = 0; i < image.texels.size(); ++i) channel.texels[i] = image.texels[i][c];
        frame.aovs.emplace_back(name, std::move(channel));
        ++c;
    }
}

// The index in `items` of the one called `name`, 0 for an empty name: how every scene looks up
// its frames and cameras. Throws std::invalid_argument naming the scene and the choices:
//   "scene 'basic' has no camera 'x' (cameras: default, low)"
std::size_t find_named(std::span<const NamedItem> items, const std::string& name, const char* kind,
                       const std::string& scene);

// Every built-in scene, constructed (each builds its assets: use find_scene for one).
std::vector<std::unique_ptr<Scene>> builtin_scenes();
// The built-in scenes' names, in builtin_scenes()' order, without constructing any.
std::vector<std::string> builtin_scene_names();
// The scene of that name, the only one constructed; nullptr when there is none.
std::unique_ptr<Scene> find_scene(const std::string& name);

}  // namespace rk
