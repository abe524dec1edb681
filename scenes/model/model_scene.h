// A loaded model file as one more Scene: the command line renders it through the same interface
// as the built-in scenes, with the same per-pass statistics. Its one frame is the model; its one
// camera is the view it was given (framed automatically, a glTF camera, or look-at flags), which
// orbits the pivot with time (scenes/model/model_framing.h). A request's custom look-at camera
// replaces that view.
#pragma once

#include "scenes/model/model.h"
#include "scenes/model/model_framing.h"
#include "scenes/model/model_lines.h"
#include "scenes/model/model_renderer.h"
#include "scenes/scene.h"

#include <glm/glm.hpp>

#include <mutex>

namespace rk {

class ModelScene : public Scene {
public:
    // Prepares the model's draws once (ModelRenderer). The view starts as the automatic framing
    // for a square image; set_view() replaces it. options.threads is taken from each request.
    // With `wireframe`, the triangles are drawn as their edges (scenes/model/model_lines.h).
    ModelScene(const Model& model, const ModelRenderOptions& options, bool wireframe = false);

    void set_view(const ModelView& view, const glm::vec3& pivot);
    // The turntable of a sequence: degrees per second (0 = none) about `axis` (unit) through the pivot.
    void set_turntable(float degrees_per_second, const glm::vec3& axis);
    // The animation a sequence plays (an index into Model::animations, -1 = none; the default is
    // the file's first): each frame shows its pose at the frame's time (model_animation.h).
    void set_animation(int animation) { animation_ = animation; }
    int animation() const { return animation_; }
    const ModelRenderer& renderer() const { return renderer_; }

    std::string name() const override { return "model"; }
    std::string description() const override { return path_; }
    std::vector<NamedItem> frames() const override;
    std::vector<NamedItem> cameras() const override;
    RenderedFrame render(const FrameRequest& request) const override;

private:
    std::string path_;
    // Posed per frame when an animation plays: render() is const for the Scene interface, and
    // one frame at a time sets the pose (the mutex).
    mutable ModelRenderer renderer_;
    mutable ModelLines lines_;
    mutable std::mutex pose_mutex_;
    Model hierarchy_;  // the model's nodes, roots and animations only
    int animation_ = -1;
    ModelRenderOptions options_;
    ModelView view_;
    glm::vec3 pivot_{0.0f};
    float turntable_speed_ = model_orbit_degrees_per_second;
    glm::vec3 turntable_axis_{0.0f, 1.0f, 0.0f};
};

}  // namespace rk
