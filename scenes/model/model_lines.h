// The points and lines of a model: glTF primitives of mode POINTS, LINES, LINE_LOOP and
// LINE_STRIP, and with --wireframe the edges of its triangles (GL's polygon mode LINE), drawn
// over a rendered frame by GL 4.5's point and line rules (raster/line_raster.h: size 1, width 1,
// the diamond-exit rule), with the depth test LESS against the frame's depth buffer and depth
// writes.
//
// Colour: unlit, the material's baseColorFactor × COLOR_0 (interpolated perspective-correctly
// along a line, as GL interpolates varyings, §14.5.1), written opaque. Depth: window z
// interpolated linearly in t (§14.5.1). Lines are not multisampled: under MSAA they are drawn on
// the resolved frame against sample 0's depth.
//
// Wireframe: the frame is cleared to the background first (the filled triangles are not drawn);
// each triangle's three edges are drawn unless face culling removes the triangle (a one-sided
// material seen from behind, glTF 2.0 §3.9.5), as GL culls before the polygon mode applies.
#pragma once

#include "scenes/model/model.h"
#include "scenes/scene.h"

#include <glm/glm.hpp>

#include <vector>

namespace rk {

class ModelLines {
public:
    ModelLines(const Model& model, bool wireframe);

    // The instances to draw (an animation's pose: model_animation.h), in the model's order.
    void set_instances(std::vector<MeshInstance> triangle_instances, std::vector<MeshInstance> line_instances);
    // Whether draw() has anything to do.
    bool active() const { return wireframe_ || !line_instances_.empty(); }

    // `background` is the premultiplied colour a wireframe frame is cleared to.
    void draw(RenderedFrame& frame, const glm::mat4& view_projection, const glm::vec4& background) const;

private:
    struct Segments {
        std::vector<glm::vec3> positions;
        std::vector<glm::vec4> colors;       // per vertex, linear: base colour factor × COLOR_0
        std::vector<std::uint32_t> indices;  // pairs, or single points
        bool points = false;
        bool one_sided = false;  // wireframe of a one-sided material: culled triangles' edges skipped
    };
    void draw_mesh(RenderedFrame& frame, const Segments& mesh, const glm::mat4& clip_from_object) const;

    bool wireframe_;
    std::vector<Segments> lines_;      // one per Model::line_meshes
    std::vector<Segments> triangles_;  // one per Model::meshes (wireframe only): indices in threes
    std::vector<MeshInstance> triangle_instances_, line_instances_;
};

}  // namespace rk
