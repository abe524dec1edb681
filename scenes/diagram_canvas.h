// A 2D drawing surface for the figures that explain the rasterizer: rectangles, lines, dots and
// triangles in "diagram units", drawn as triangles by rasterkit's own pipeline into a viewport.
//
// Diagram units are chosen by the figure (for most, one unit = one pixel of the small
// framebuffer being explained, y up as in GL window coordinates). The canvas fits the diagram's
// rectangle into its viewport with a uniform scale, centred, so squares stay square at any
// image size. Shapes are recorded in call order and drawn in one draw call with premultiplied
// alpha blending (slide "Vormultipliziertes Alpha Blending"), so later shapes paint over
// earlier ones — the draw's triangles are blended in submission order (GL §17.3).
#pragma once

#include "pipeline/render_pass.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace rk {

struct DiagramRect {
    float x0, y0, x1, y1;
};

class DiagramCanvas {
public:
    // `area`: the part of the framebuffer to draw into; `diagram`: the diagram units shown there.
    DiagramCanvas(const Viewport& area, const DiagramRect& diagram);

    // Output pixels per diagram unit.
    float scale() const { return scale_; }

    // Colours are straight (not premultiplied) linear RGB with an alpha.
    void rect(glm::vec2 lo, glm::vec2 hi, glm::vec4 color);
    void triangle(glm::vec2 a, glm::vec2 b, glm::vec2 c, glm::vec4 color);
    // A segment `width_px` output pixels wide (at least one pixel, so it never vanishes).
    void line(glm::vec2 a, glm::vec2 b, float width_px, glm::vec4 color);
    // A filled disc of `radius_px` output pixels.
    void dot(glm::vec2 centre, float radius_px, glm::vec4 color);
    // The lines x = x0, x0 + step, … and y = y0, y0 + step, … across the rectangle.
    void grid(glm::vec2 lo, glm::vec2 hi, float step, float width_px, glm::vec4 color);

    // Records everything drawn so far as one draw call of `pass`.
    void draw(RenderPass& pass) const;

private:
    struct Vertex {
        glm::vec2 position;  // diagram units
        glm::vec4 color;     // premultiplied
    };
    void push(glm::vec2 p, glm::vec4 premultiplied);

    Viewport viewport_;
    DiagramRect diagram_;
    float scale_;
    std::vector<Vertex> vertices_;
};

}  // namespace rk
