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

struct RenderedFrame {
    Image2D<glm::vec4> color;  // linear, premultiplied
    Image2D<float> depth;      // the raw depth buffer (window z, cleared to 1)
    std::vector<std::pair<std::string, Image2D<float>>> aovs;  // extra named channels
    PassStats stats;
};

struct NamedItem {
    std::string name;
    std::string description;
};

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
};

std::vector<std::unique_ptr<Scene>> builtin_scenes();
// nullptr when there is no scene of that name.
std::unique_ptr<Scene> find_scene(const std::string& name);

}  // namespace rk
