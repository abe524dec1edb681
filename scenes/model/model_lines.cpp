#include "scenes/model/model_lines.h"

#include "raster/line_raster.h"

namespace rk {

namespace {

glm::vec4 base_color(const Model& model, int material) {
    return material >= 0 && std::size_t(material) < model.materials.size()
               ? model.materials[std::size_t(material)].base_color_factor
               : glm::vec4(1.0f);  // glTF 2.0 §3.9.6: the default material is white
}

template <class MeshType>
std::vector<glm::vec4> vertex_colors(const Model& model, const MeshType& mesh) {
    const glm::vec4 factor = base_color(model, mesh.material);
    std::vector<glm::vec4> out(mesh.positions.size(), factor);
    for (std::size_t i = 0; i < mesh.colors.size() && i < out.size(); ++i) out[i] = factor * mesh.colors[i];
    return out;
}

struct ClipVertex {
    glm::vec4 clip;
    glm::vec4 color;
};

// Window coordinates of a clip-space position in a width × height viewport at the origin, depth
// range [0, 1] (GL 4.5 §13.6.1).
glm::vec3 window_of(const glm::vec4& clip, int width, int height) {
    const glm::vec3 ndc = glm::vec3(clip) / clip.w;
    return {(ndc.x + 1.0f) * 0.5f * float(width), (ndc.y + 1.0f) * 0.5f * float(height), ndc.z * 0.5f + 0.5f};
}

void write_fragment(RenderedFrame& frame, int x, int y, float z, const glm::vec4& color) {
    float& depth = frame.depth.at(x, y);
    if (!(z < depth)) return;  // GL_LESS
    depth = z;
    frame.color.at(x, y) = glm::vec4(glm::vec3(color), 1.0f);
}

void draw_segment(RenderedFrame& frame, ClipVertex a, ClipVertex b) {
    float t0, t1;
    glm::vec4 ca = a.clip, cb = b.clip;
    if (!clip_segment(ca, cb, t0, t1)) return;
    const glm::vec4 color_a = glm::mix(a.color, b.color, t0), color_b = glm::mix(a.color, b.color, t1);
    const int width = frame.color.width, height = frame.color.height;
    const glm::vec3 wa = window_of(ca, width, height), wb = window_of(cb, width, height);
    rasterize_line(glm::vec2(wa), glm::vec2(wb), width, height, [&](int x, int y, float t) {
        // Perspective-correct colour (§14.5.1, eq. 14.7), linear depth (eq. 14.6).
        const float ia = (1.0f - t) / ca.w, ib = t / cb.w;
        write_fragment(frame, x, y, (1.0f - t) * wa.z + t * wb.z, (ia * color_a + ib * color_b) / (ia + ib));
    });
}

void draw_point(RenderedFrame& frame, const ClipVertex& p) {
    const glm::vec4 c = p.clip;
    // A point is clipped by its position alone (GL 4.5 §13.5).
    for (int axis = 0; axis < 3; ++axis)
        if (!(c[axis] >= -c.w && c[axis] <= c.w)) return;
    const glm::vec3 w = window_of(c, frame.color.width, frame.color.height);
    rasterize_point(glm::vec2(w), 1.0f, frame.color.width, frame.color.height,
                    [&](int x, int y) { write_fragment(frame, x, y, w.z, p.color); });
}

}  // namespace

ModelLines::ModelLines(const Model& model, bool wireframe)
    : wireframe_(wireframe), triangle_instances_(model.instances), line_instances_(model.line_instances) {
    for (const LineMesh& mesh : model.line_meshes)
        lines_.push_back({mesh.positions, vertex_colors(model, mesh), mesh.indices, mesh.points, false});
    if (!wireframe) return;
    for (const Mesh& mesh : model.meshes) {
        const bool double_sided = mesh.material >= 0 && std::size_t(mesh.material) < model.materials.size() &&
                                  model.materials[std::size_t(mesh.material)].double_sided;
        triangles_.push_back({mesh.positions, vertex_colors(model, mesh), mesh.indices, false, !double_sided});
    }
}

void ModelLines::set_instances(std::vector<MeshInstance> triangle_instances, std::vector<MeshInstance> line_instances) {
    triangle_instances_ = std::move(triangle_instances);
    line_instances_ = std::move(line_instances);
}

void ModelLines::draw_mesh(RenderedFrame& frame, const Segments& mesh, const glm::mat4& clip_from_object) const {
    std::vector<ClipVertex> v(mesh.positions.size());
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = {clip_from_object * glm::vec4(mesh.positions[i], 1.0f), mesh.colors[i]};
    if (mesh.points) {
        for (std::uint32_t i : mesh.indices) draw_point(frame, v[i]);
        return;
    }
    for (std::size_t k = 0; k + 1 < mesh.indices.size(); k += 2)
        draw_segment(frame, v[mesh.indices[k]], v[mesh.indices[k + 1]]);
}

void ModelLines::draw(RenderedFrame& frame, const glm::mat4& view_projection, const glm::vec4& background) const {
    if (wireframe_) {
        frame.color.fill(background);
        frame.depth.fill(1.0f);
        const int width = frame.color.width, height = frame.color.height;
        for (const MeshInstance& instance : triangle_instances_) {
            const Segments& mesh = triangles_[std::size_t(instance.mesh)];
            const glm::mat4 clip_from_object = view_projection * instance.world;
            std::vector<ClipVertex> v(mesh.positions.size());
            for (std::size_t i = 0; i < v.size(); ++i)
                v[i] = {clip_from_object * glm::vec4(mesh.positions[i], 1.0f), mesh.colors[i]};
            // Counter-clockwise in window space is front (a mirrored instance flips it, §3.7.4).
            const bool mirrored = instance.mirrored();
            for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
                const ClipVertex& a = v[mesh.indices[t]];
                const ClipVertex& b = v[mesh.indices[t + 1]];
                const ClipVertex& c = v[mesh.indices[t + 2]];
                if (mesh.one_sided && a.clip.w > 0.0f && b.clip.w > 0.0f && c.clip.w > 0.0f) {
                    const glm::vec2 pa = glm::vec2(window_of(a.clip, width, height)),
                                    pb = glm::vec2(window_of(b.clip, width, height)),
                                    pc = glm::vec2(window_of(c.clip, width, height));
                    const float area = (pb.x - pa.x) * (pc.y - pa.y) - (pc.x - pa.x) * (pb.y - pa.y);
                    if (mirrored ? area >= 0.0f : area <= 0.0f) continue;  // back-facing (or no area): culled
                }
                draw_segment(frame, a, b);
                draw_segment(frame, b, c);
                draw_segment(frame, c, a);
            }
        }
    }
    for (const MeshInstance& instance : line_instances_)
        draw_mesh(frame, lines_[std::size_t(instance.mesh)], view_projection * instance.world);
}

}  // namespace rk
