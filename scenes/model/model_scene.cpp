#include "scenes/model/model_scene.h"

#include "scenes/model/model_animation.h"

#include <glm/gtc/matrix_transform.hpp>

namespace rk {

namespace {
const NamedItem model_frame{"model", "the model file's scene"};
const NamedItem model_camera{"view", "the camera the model was opened with, orbiting with time"};
}  // namespace

ModelScene::ModelScene(const Model& model, const ModelRenderOptions& options, bool wireframe)
    : path_(model.path), renderer_(model), lines_(model, wireframe), options_(options) {
    hierarchy_.nodes = model.nodes;
    hierarchy_.roots = model.roots;
    hierarchy_.animations = model.animations;
    animation_ = model.animations.empty() ? -1 : 0;
    Camera camera = framing_camera(model.bounds_min, model.bounds_max, 1.0f, 45.0f);
    fit_depth_range(camera, renderer_.bounds(), options.stage ? renderer_.stage_reach() : renderer_.bounds().radius);
    view_ = look_at_view(camera, 1.0f);
    pivot_ = renderer_.bounds().centre;
}

void ModelScene::set_view(const ModelView& view, const glm::vec3& pivot) {
    view_ = view;
    pivot_ = pivot;
}

void ModelScene::set_turntable(float degrees_per_second, const glm::vec3& axis) {
    turntable_speed_ = degrees_per_second;
    turntable_axis_ = axis;
}

std::vector<NamedItem> ModelScene::frames() const { return {model_frame}; }
std::vector<NamedItem> ModelScene::cameras() const { return {model_camera}; }

RenderedFrame ModelScene::render(const FrameRequest& request) const {
    find_named(std::span<const NamedItem>(&model_frame, 1), request.frame, "frame", name());
    find_named(std::span<const NamedItem>(&model_camera, 1), request.camera, "camera", name());
    const ModelView view = request.custom_camera
                               ? look_at_view(*request.custom_camera, float(request.width) / float(request.height))
                               : view_;
    ModelRenderOptions options = options_;
    options.threads = request.threads;
    const float angle = glm::radians(turntable_speed_ * static_cast<float>(request.time));
    const std::lock_guard<std::mutex> lock(pose_mutex_);
    if (animation_ >= 0) {
        Pose pose = pose_at(hierarchy_, animation_, request.time);
        lines_.set_instances(pose.instances, std::move(pose.line_instances));
        renderer_.set_instances(std::move(pose.instances));
    }
    RenderedFrame frame =
        renderer_.render(orbit(view, pivot_, angle, turntable_axis_), request.width, request.height, options);
    if (lines_.active() && frame.world_to_ndc)
        lines_.draw(frame, *frame.world_to_ndc,
                    glm::vec4(options.background * options.background_alpha, options.background_alpha));
    return frame;
}

}  // namespace rk
