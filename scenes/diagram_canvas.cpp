#include "scenes/diagram_canvas.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rk {

namespace {

template <class L>
struct ColorVaryingsOf {
    Vec4<L> color;
};
using ColorVaryings = ColorVaryingsOf<float>;

// Diagram units to clip space: the viewport maps NDC [−1, 1]² onto it (GL §13.8), so the
// diagram rectangle is mapped linearly onto [−1, 1]², with w = 1 (no perspective).
struct DiagramVertexShader {
    using Varyings = ColorVaryings;
    glm::vec2 origin, extent;
    template <class V>
    void operator()(const V& in, VertexOut<Varyings>& out) const {
        const glm::vec2 ndc = 2.0f * (in.position - origin) / extent - 1.0f;
        out.position = glm::vec4(ndc, 0.0f, 1.0f);
        out.varyings.color = in.color;
    }
};

struct ColorShader {
    static constexpr BlendPaths blend_paths = {BlendPath::replace, BlendPath::premultiplied_over};
    template <class L>
    void operator()(const Lanes<ColorVaryings, L>& in, LaneOut<L>& out) const {
        out.color0 = in.v.color;
    }
};

}  // namespace

DiagramCanvas::DiagramCanvas(const Viewport& area, const DiagramRect& diagram) {
    const float w = diagram.x1 - diagram.x0, h = diagram.y1 - diagram.y0;
    scale_ = std::min(float(area.width) / w, float(area.height) / h);
    // The fitted viewport, centred in the area; the diagram is widened to fill it exactly, so
    // that one diagram unit is `scale_` pixels along both axes.
    viewport_ = area;
    const float cx = 0.5f * (diagram.x0 + diagram.x1), cy = 0.5f * (diagram.y0 + diagram.y1);
    const float half_w = 0.5f * float(area.width) / scale_, half_h = 0.5f * float(area.height) / scale_;
    diagram_ = {cx - half_w, cy - half_h, cx + half_w, cy + half_h};
}

void DiagramCanvas::push(glm::vec2 p, glm::vec4 premultiplied) { vertices_.push_back({p, premultiplied}); }

void DiagramCanvas::triangle(glm::vec2 a, glm::vec2 b, glm::vec2 c, glm::vec4 color) {
    const glm::vec4 pm(glm::vec3(color) * color.a, color.a);
    push(a, pm);
    push(b, pm);
    push(c, pm);
}

void DiagramCanvas::rect(glm::vec2 lo, glm::vec2 hi, glm::vec4 color) {
    triangle(lo, {hi.x, lo.y}, hi, color);
    triangle(lo, hi, {lo.x, hi.y}, color);
}

void DiagramCanvas::line(glm::vec2 a, glm::vec2 b, float width_px, glm::vec4 color) {
    const glm::vec2 d = b - a;
    const float len = std::sqrt(glm::dot(d, d));
    if (!(len > 0.0f)) return;
    // Half the width, in diagram units, across the segment (its normal).
    const glm::vec2 n = glm::vec2(-d.y, d.x) / len * (0.5f * std::max(width_px, 1.0f) / scale_);
    triangle(a - n, b - n, b + n, color);
    triangle(a - n, b + n, a + n, color);
}

void DiagramCanvas::dot(glm::vec2 centre, float radius_px, glm::vec4 color) {
    constexpr int segments = 16;
    const float r = std::max(radius_px, 0.75f) / scale_;
    for (int i = 0; i < segments; ++i) {
        const float a0 = 2.0f * std::numbers::pi_v<float> * float(i) / segments;
        const float a1 = 2.0f * std::numbers::pi_v<float> * float(i + 1) / segments;
        triangle(centre, centre + r * glm::vec2(std::cos(a0), std::sin(a0)),
                 centre + r * glm::vec2(std::cos(a1), std::sin(a1)), color);
    }
}

void DiagramCanvas::grid(glm::vec2 lo, glm::vec2 hi, float step, float width_px, glm::vec4 color) {
    for (float x = lo.x; x <= hi.x + 1e-3f * step; x += step) line({x, lo.y}, {x, hi.y}, width_px, color);
    for (float y = lo.y; y <= hi.y + 1e-3f * step; y += step) line({lo.x, y}, {hi.x, y}, width_px, color);
}

void DiagramCanvas::draw(RenderPass& pass) const {
    RenderState state;
    state.raster.viewport = viewport_;
    state.blend = blend_premultiplied_alpha();
    const DiagramVertexShader vs{{diagram_.x0, diagram_.y0}, {diagram_.x1 - diagram_.x0, diagram_.y1 - diagram_.y0}};
    pass.draw(std::span<const Vertex>(vertices_), {}, vs, ColorShader{}, state);
}

}  // namespace rk
