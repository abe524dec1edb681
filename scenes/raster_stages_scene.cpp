#include "scenes/raster_stages_scene.h"

#include "pipeline/render_pass.h"
#include "raster/clip.h"
#include "raster/framebuffer.h"
#include "raster/coverage.h"
#include "raster/setup.h"
#include "scenes/diagram_canvas.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace rk {

namespace {

// ---- Colours and layout ----------------------------------------------------------------------------

constexpr glm::vec4 background{0.02f, 0.02f, 0.025f, 1.0f};
constexpr glm::vec4 empty_cell{0.06f, 0.06f, 0.07f, 1.0f};
constexpr glm::vec4 grid_line{0.25f, 0.25f, 0.28f, 1.0f};
constexpr glm::vec4 edge_line{1.0f, 1.0f, 1.0f, 0.9f};
constexpr glm::vec4 white{1.0f, 1.0f, 1.0f, 1.0f};

// Distinct, mid-bright linear colours, one per triangle.
constexpr std::array<glm::vec4, 8> palette = {{{0.60f, 0.12f, 0.10f, 1.0f},
                                               {0.10f, 0.40f, 0.12f, 1.0f},
                                               {0.10f, 0.18f, 0.65f, 1.0f},
                                               {0.65f, 0.45f, 0.04f, 1.0f},
                                               {0.40f, 0.08f, 0.50f, 1.0f},
                                               {0.05f, 0.42f, 0.45f, 1.0f},
                                               {0.55f, 0.20f, 0.35f, 1.0f},
                                               {0.30f, 0.30f, 0.30f, 1.0f}}};

// A frame is a caption strip on top (`lines` lines of text) and panels side by side below it.
struct Layout {
    int width, height;
    int line;   // caption line height, pixels
    int strip;  // caption strip height, pixels
    // Panel i of n, in GL window coordinates (y up): below the strip.
    Viewport panel(int i, int n) const {
        Viewport vp;
        vp.width = width / n;
        vp.x = i * vp.width;
        vp.y = 0;
        vp.height = height - strip;
        return vp;
    }
};

Layout layout_for(const FrameRequest& req, int lines) {
    const int line = std::max(6, req.height / 36);
    const int strip = std::min(req.height / 3, lines * (line + line / 3) + line / 3);
    return {req.width, req.height, line, strip};
}

// Caption `line` of the strip, starting `x` pixels from the left edge of the image.
void caption(RenderedFrame& f, const Layout& l, int line, int x, const std::string& text) {
    f.labels.push_back({text, x + l.line / 2, l.line / 3 + line * (l.line + l.line / 3), l.line});
}

RenderedFrame blank_frame(const FrameRequest& req) {
    RenderedFrame f;
    f.color = Image2D<glm::vec4>(req.width, req.height, background);
    f.depth = Image2D<float>(req.width, req.height, 1.0f);
    return f;
}

// ---- A small framebuffer, rendered by the pipeline ---------------------------------------------------

struct FlatVertex {
    glm::vec2 position;  // window coordinates of the small framebuffer
    glm::vec4 color;
};

template <class L>
struct FlatVaryingsOf {
    Vec4<L> color;
};
using FlatVaryings = FlatVaryingsOf<float>;

// Window coordinates of a `w`×`h` framebuffer to clip space (inverse of GL §13.8's viewport map).
struct WindowVertexShader {
    using Varyings = FlatVaryings;
    float w, h;
    void operator()(const FlatVertex& in, VertexOut<Varyings>& out) const {
        out.position = glm::vec4(2.0f * in.position.x / w - 1.0f, 2.0f * in.position.y / h - 1.0f, 0.0f, 1.0f);
        out.varyings.color = in.color;
    }
};

struct FlatShader {
    static constexpr BlendPaths blend_paths = {BlendPath::replace, BlendPath::additive};
    template <class L>
    void operator()(const Lanes<FlatVaryings, L>& in, LaneOut<L>& out) const {
        out.color0 = in.v.color;
    }
};

void add_triangle(std::vector<FlatVertex>& v, glm::vec2 a, glm::vec2 b, glm::vec2 c, glm::vec4 color) {
    v.push_back({a, color});
    v.push_back({b, color});
    v.push_back({c, color});
}

// Renders flat triangles into a w×h float framebuffer; `blend` off means the last one wins.
Image2D<glm::vec4> render_small(int w, int h, const std::vector<FlatVertex>& tris, const BlendState& blend,
                                glm::vec4 clear) {
    Image2D<glm::vec4> img(w, h, clear);
    RenderPass pass(Framebuffer{&img, nullptr}, 1);
    RenderState state;
    state.blend = blend;
    pass.draw(std::span<const FlatVertex>(tris), {}, WindowVertexShader{float(w), float(h)}, FlatShader{}, state);
    pass.finish();
    return img;
}

// One cell per pixel of `img`, coloured as the pixel, then the pixel grid.
void draw_cells(DiagramCanvas& canvas, const Image2D<glm::vec4>& img) {
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) canvas.rect({x, y}, {x + 1, y + 1}, img.at(x, y));
    canvas.grid({0, 0}, {img.width, img.height}, 1.0f, std::max(1.0f, canvas.scale() / 24.0f), grid_line);
}

void draw_outline(DiagramCanvas& canvas, const std::vector<FlatVertex>& tris, float width_px, glm::vec4 color) {
    for (std::size_t i = 0; i + 2 < tris.size(); i += 3)
        for (int e = 0; e < 3; ++e) canvas.line(tris[i + e].position, tris[i + (e + 1) % 3].position, width_px, color);
}

// The frame's statistics for --stats: every figure pass is recorded here, in one place.
void record_pass(RenderedFrame& f, const RenderPass& pass) { f.passes.push_back({"figure", pass.stats()}); }

// Draws the canvases into the frame's colour image, in one pass.
void render_canvases(RenderedFrame& f, const std::vector<DiagramCanvas>& canvases, int threads) {
    RenderPass pass(Framebuffer{&f.color, &f.depth}, threads);
    for (const DiagramCanvas& c : canvases) c.draw(pass);
    pass.finish();
    record_pass(f, pass);
}

// ---- Fill rule ---------------------------------------------------------------------------------------

// A fan of seven triangles around the pixel centre (6.5, 4.5) of a 12×9 framebuffer. Every
// vertex is a pixel centre and every edge direction is a small integer vector, so many pixel
// centres lie exactly on the shared edges — where the fill rule must pick exactly one owner.
std::vector<FlatVertex> fill_rule_fan() {
    const std::vector<glm::vec2> p = fill_rule_triangles();
    std::vector<FlatVertex> v;
    for (std::size_t i = 0; i + 2 < p.size(); i += 3) add_triangle(v, p[i], p[i + 1], p[i + 2], palette[i / 3 % 8]);
    return v;
}

// Exactly on the segment a–b? The points are pixel centres (k + ½), so twice their coordinates
// are integers and the cross product is exact.
bool on_segment(glm::vec2 p, glm::vec2 a, glm::vec2 b) {
    const auto I = [](float v) { return static_cast<long>(std::lround(2.0f * v)); };
    const long px = I(p.x), py = I(p.y), ax = I(a.x), ay = I(a.y), bx = I(b.x), by = I(b.y);
    if ((bx - ax) * (py - ay) - (by - ay) * (px - ax) != 0) return false;
    return std::min(ax, bx) <= px && px <= std::max(ax, bx) && std::min(ay, by) <= py && py <= std::max(ay, by);
}

RenderedFrame fill_rule_frame(const FrameRequest& req) {
    RenderedFrame f = blank_frame(req);
    const Layout l = layout_for(req, 2);
    const std::vector<FlatVertex> fan = fill_rule_fan();
    // The owner of each pixel (last draw wins; no pixel is drawn twice, see below) and, with
    // additive blending of 1 per fragment, how many triangles covered it.
    const Image2D<glm::vec4> owner = render_small(fill_w, fill_h, fan, BlendState{}, empty_cell);
    const Image2D<float> count = fill_rule_counts();

    const Viewport vp = l.panel(0, 1);
    const DiagramRect shown{-0.25f, -0.25f, fill_w + 0.25f, fill_h + 0.25f};
    DiagramCanvas canvas(vp, shown);
    draw_cells(canvas, owner);
    draw_outline(canvas, fan, std::max(1.0f, canvas.scale() / 16.0f), edge_line);
    // Pixel centres: a ring where the centre lies exactly on an edge, a small dot elsewhere;
    // a red disc would mark a centre covered twice (none is).
    for (int y = 0; y < fill_h; ++y)
        for (int x = 0; x < fill_w; ++x) {
            const glm::vec2 p(x + 0.5f, y + 0.5f);
            bool on_edge = false;
            for (std::size_t i = 0; i < fan.size(); i += 3)
                for (int e = 0; e < 3; ++e)
                    on_edge = on_edge || on_segment(p, fan[i + e].position, fan[i + (e + 1) % 3].position);
            const float r = canvas.scale();
            if (count.at(x, y) > 1.0f) canvas.dot(p, 0.3f * r, {1.0f, 0.0f, 0.0f, 1.0f});
            if (on_edge) {
                canvas.dot(p, 0.16f * r, white);
                canvas.dot(p, 0.11f * r, owner.at(x, y));
            } else {
                canvas.dot(p, 0.05f * r, {0.8f, 0.8f, 0.8f, 0.8f});
            }
        }
    render_canvases(f, {canvas}, req.threads);
    caption(f, l, 0, 0, "Fill rule: each ringed centre (on an edge) is drawn once");
    caption(f, l, 1, 0, "left and bottom edges own them (y up) = top-left with y down");
    return f;
}

// ---- Clipping ----------------------------------------------------------------------------------------

RenderedFrame clipping_frame(const FrameRequest& req) {
    RenderedFrame f = blank_frame(req);
    const Layout l = layout_for(req, 2);
    const Viewport vp = l.panel(0, 1);
    const DiagramRect shown{-2.1f, -2.1f, 2.1f, 2.1f};  // NDC x, y (w = 1 here: clip = NDC)
    DiagramCanvas canvas(vp, shown);

    // The clip volume's x–y square, then the whole triangle, faintly.
    canvas.rect({-1, -1}, {1, 1}, {0.08f, 0.12f, 0.22f, 1.0f});
    const glm::vec4 tri[3] = {{-1.85f, -0.55f, 0.0f, 1.0f}, {1.55f, -1.7f, 0.0f, 1.0f}, {0.35f, 1.9f, 0.0f, 1.0f}};
    canvas.triangle(tri[0], tri[1], tri[2], {0.5f, 0.5f, 0.5f, 0.25f});

    // The clipper's polygon, drawn as the fan (p0, p_i, p_i+1) the geometry stage draws.
    ClipVertex in[3] = {};
    for (int i = 0; i < 3; ++i) in[i].position = tri[i];
    ClipVertex out[max_clipped_vertices];
    const int n = clip_triangle(in[0], in[1], in[2], 2, ClipConfig{}, out);
    for (int i = 1; i + 1 < n; ++i)
        canvas.triangle(out[0].position, out[i].position, out[i + 1].position, palette[std::size_t(i - 1) % 7]);
    for (int i = 1; i + 1 < n; ++i) {
        canvas.line(out[0].position, out[i].position, 2.0f, edge_line);
        canvas.line(out[i].position, out[i + 1].position, 2.0f, edge_line);
    }
    canvas.line(out[n - 1].position, out[0].position, 2.0f, edge_line);
    for (int e = 0; e < 3; ++e) canvas.line(tri[e], tri[(e + 1) % 3], 1.5f, {0.7f, 0.7f, 0.7f, 0.8f});
    // The volume's boundary, then the polygon's vertices: new ones (on a plane) are ringed.
    for (const auto& [a, b] : {std::pair{glm::vec2(-1, -1), glm::vec2(1, -1)},
                               {glm::vec2(1, -1), glm::vec2(1, 1)},
                               {glm::vec2(1, 1), glm::vec2(-1, 1)},
                               {glm::vec2(-1, 1), glm::vec2(-1, -1)}})
        canvas.line(a, b, 2.0f, {0.45f, 0.65f, 1.0f, 1.0f});
    for (int i = 0; i < n; ++i) {
        canvas.dot(out[i].position, 5.0f, white);
        canvas.dot(out[i].position, 3.0f, {0.9f, 0.3f, 0.1f, 1.0f});
    }
    render_canvases(f, {canvas}, req.threads);
    caption(f, l, 0, 0, "Clipping against −w ≤ x, y ≤ w (blue) leaves a " + std::to_string(n) + "-gon,");
    caption(f, l, 1, 0, "drawn as a fan of " + std::to_string(std::max(n - 2, 0)) + " triangles (p₀, pᵢ, pᵢ₊₁)");
    return f;
}

// ---- Tiles and blocks --------------------------------------------------------------------------------

RenderedFrame tiles_frame(const FrameRequest& req) {
    RenderedFrame f = blank_frame(req);
    const Layout l = layout_for(req, 2);
    constexpr int size = 2 * tile_size;  // a 128×128 framebuffer: 2×2 tiles
    const WindowVertex v[3] = {{9.3f, 50.6f, 0.5f, 1.0f}, {103.4f, 8.2f, 0.5f, 1.0f}, {78.7f, 119.9f, 0.5f, 1.0f}};
    RasterState rs;
    rs.viewport = {0, 0, size, size, 0.0f, 1.0f};
    TriangleSetup t;
    if (!setup_triangle(v, rs, PixelRect{0, 0, size, size}, t)) throw std::logic_error("tiles figure: no triangle");

    const Viewport vp = l.panel(0, 1);
    const DiagramRect shown{-1.0f, -1.0f, size + 1.0f, size + 1.0f};
    DiagramCanvas canvas(vp, shown);
    const glm::vec4 accept16{0.08f, 0.38f, 0.10f, 1.0f}, reject16{0.14f, 0.035f, 0.035f, 1.0f};
    const glm::vec4 accept4{0.22f, 0.62f, 0.22f, 1.0f}, reject4{0.34f, 0.09f, 0.08f, 1.0f};
    const glm::vec4 pixel_in{0.95f, 0.80f, 0.15f, 1.0f}, pixel_out{0.35f, 0.30f, 0.10f, 1.0f};
    canvas.rect({0, 0}, {size, size}, empty_cell);
    for (int ty = 0; ty < size; ty += tile_size)
        for (int tx = 0; tx < size; tx += tile_size) {
            // Binning: the tile is visited only when the triangle's bounding box touches it.
            const PixelRect tile{tx, ty, tx + tile_size, ty + tile_size};
            if (overlap(tile, t.bounds).empty()) continue;
            for (int by = ty; by < ty + tile_size; by += 16)
                for (int bx = tx; bx < tx + tile_size; bx += 16) {
                    const BlockClass c16 = classify_block(t, bx, by, 16);
                    if (c16 != BlockClass::partial) {
                        canvas.rect({bx, by}, {bx + 16, by + 16}, c16 == BlockClass::inside ? accept16 : reject16);
                        continue;
                    }
                    for (int y = by; y < by + 16; y += block_size)
                        for (int x = bx; x < bx + 16; x += block_size) {
                            const BlockClass c4 = classify_block(t, x, y, block_size);
                            if (c4 != BlockClass::partial) {
                                canvas.rect({x, y}, {x + 4, y + 4}, c4 == BlockClass::inside ? accept4 : reject4);
                                continue;
                            }
                            const std::uint16_t mask = block_coverage(t, x, y);
                            for (int j = 0; j < 4; ++j)
                                for (int i = 0; i < 4; ++i)
                                    canvas.rect({x + i, y + j}, {x + i + 1, y + j + 1},
                                                (mask >> (4 * j + i)) & 1u ? pixel_in : pixel_out);
                        }
                }
        }
    const float s = canvas.scale();
    canvas.grid({0, 0}, {size, size}, 4.0f, 0.08f * s, {0.0f, 0.0f, 0.0f, 0.35f});
    canvas.grid({0, 0}, {size, size}, 16.0f, 0.25f * s, {0.0f, 0.0f, 0.0f, 0.8f});
    canvas.grid({0, 0}, {size, size}, float(tile_size), 0.8f * s, {0.55f, 0.7f, 1.0f, 1.0f});
    for (int e = 0; e < 3; ++e) canvas.line({v[e].x, v[e].y}, {v[(e + 1) % 3].x, v[(e + 1) % 3].y}, 0.6f * s, white);
    render_canvases(f, {canvas}, req.threads);
    caption(f, l, 0, 0, "64×64 tiles → 16×16 → 4×4 blocks; green accepted, red");
    caption(f, l, 1, 0, "rejected, both without a pixel test; yellow: pixels tested");
    return f;
}

// ---- 2×2 quads ---------------------------------------------------------------------------------------

struct QuadLaneVaryings {
    float unused;
};
struct LaneVertexShader {
    using Varyings = QuadLaneVaryings;
    void operator()(const FlatVertex& in, VertexOut<Varyings>& out) const {
        out.position = glm::vec4(2.0f * in.position.x / quad_w - 1.0f, 2.0f * in.position.y / quad_h - 1.0f, 0, 1);
        out.varyings.unused = 0.0f;
    }
};

// A quad shader that records which lanes of each shaded 2×2 quad are live and which are helper
// invocations. The record is a side effect the figure needs; lanes of one quad belong to one
// tile, so no two worker threads write the same pixel.
struct LaneRecorder {
    Image2D<float>* lanes;  // 0 untouched, 1 live, 2 helper
    void operator()(const FragmentQuad<QuadLaneVaryings>& q, FragmentQuadOut& out) const {
        for (int i = 0; i < 4; ++i) {
            const int x = int(q.frag_coord[i].x), y = int(q.frag_coord[i].y);
            if (x >= 0 && y >= 0 && x < lanes->width && y < lanes->height)
                lanes->at(x, y) = q.is_helper(i) ? 2.0f : 1.0f;
            out.lane[i].color0 = glm::vec4(1.0f);
        }
    }
};

RenderedFrame quads_frame(const FrameRequest& req) {
    RenderedFrame f = blank_frame(req);
    const Layout l = layout_for(req, 2);
    std::vector<FlatVertex> tri;
    const std::array<glm::vec2, 3> p = quads_triangle();
    add_triangle(tri, p[0], p[1], p[2], white);
    const Image2D<float> lanes = quad_lanes();
    Image2D<glm::vec4> cells(quad_w, quad_h, empty_cell);
    int live = 0, helpers = 0;
    for (int y = 0; y < quad_h; ++y)
        for (int x = 0; x < quad_w; ++x) {
            const float s = lanes.at(x, y);
            if (s == 1.0f) cells.at(x, y) = {0.12f, 0.30f, 0.75f, 1.0f}, ++live;
            if (s == 2.0f) cells.at(x, y) = {0.75f, 0.35f, 0.05f, 1.0f}, ++helpers;
        }
    const Viewport vp = l.panel(0, 1);
    const DiagramRect shown{-0.25f, -0.25f, quad_w + 0.25f, quad_h + 0.25f};
    DiagramCanvas canvas(vp, shown);
    draw_cells(canvas, cells);
    canvas.grid({0, 0}, {quad_w, quad_h}, 2.0f, std::max(2.0f, canvas.scale() / 8.0f), {0.8f, 0.8f, 0.85f, 1.0f});
    for (int y = 0; y < quad_h; ++y)
        for (int x = 0; x < quad_w; ++x)
            canvas.dot({x + 0.5f, y + 0.5f}, 0.05f * canvas.scale(), {0.8f, 0.8f, 0.8f, 0.8f});
    draw_outline(canvas, tri, std::max(1.0f, canvas.scale() / 14.0f), white);
    render_canvases(f, {canvas}, req.threads);
    caption(f, l, 0, 0,
            "2×2 quads: " + std::to_string(live) + " covered lanes (blue) and " + std::to_string(helpers) + " helper");
    caption(f, l, 1, 0, "lanes (orange): they feed dFdx/dFdy, write nothing");
    return f;
}

// ---- Interpolation -----------------------------------------------------------------------------------

struct FloorVertex {
    glm::vec3 position;
    glm::vec2 uv;
};

// The same texture coordinate twice: once perspective-correct, once linear in window space.
struct TwoWayVaryings {
    float u, v, u_np, v_np;
    static constexpr std::array<Interpolation, 4> interpolation = {
        Interpolation::smooth, Interpolation::smooth, Interpolation::noperspective, Interpolation::noperspective};
};

struct FloorVertexShader {
    using Varyings = TwoWayVaryings;
    glm::mat4 view_projection;
    void operator()(const FloorVertex& in, VertexOut<Varyings>& out) const {
        out.position = view_projection * glm::vec4(in.position, 1.0f);
        out.varyings = {in.uv.x, in.uv.y, in.uv.x, in.uv.y};
    }
};

// An 8×8 checkerboard in (u, v), from the smooth or the noperspective pair.
struct CheckerShader {
    bool perspective;
    void operator()(const TwoWayVaryings& in, const FragmentIn&, FragmentOut& out) const {
        const float u = perspective ? in.u : in.u_np, v = perspective ? in.v : in.v_np;
        const int k = int(std::floor(8.0f * u)) + int(std::floor(8.0f * v));
        const glm::vec3 c = (k & 1) ? glm::vec3(0.85f) : glm::vec3(0.6f * u, 0.15f, 0.6f * v);
        out.color0 = glm::vec4(c, 1.0f);
    }
};

RenderedFrame interpolation_frame(const FrameRequest& req) {
    RenderedFrame f = blank_frame(req);
    const Layout l = layout_for(req, 2);
    const FloorVertex floor[4] = {
        {{-1, 0, 1}, {0, 0}}, {{1, 0, 1}, {1, 0}}, {{1, 0, -7}, {1, 1}}, {{-1, 0, -7}, {0, 1}}};
    const std::uint32_t idx[6] = {0, 1, 2, 0, 2, 3};
    Camera camera;
    camera.eye = {0.0f, 1.7f, 2.4f};
    camera.target = {0.0f, 0.0f, -2.0f};
    camera.fov_y_degrees = 60.0f;
    RenderPass pass(Framebuffer{&f.color, &f.depth}, req.threads);
    for (int i = 0; i < 2; ++i) {
        Viewport vp = l.panel(i, 2);
        vp.x += 2, vp.width -= 4;  // a gap between the panels
        if (vp.width <= 0 || vp.height <= 0) continue;
        RenderState state;
        state.raster.viewport = vp;
        const glm::mat4 m = camera.projection(float(vp.width) / float(vp.height)) * camera.view();
        pass.draw(std::span<const FloorVertex>(floor), std::span<const std::uint32_t>(idx), FloorVertexShader{m},
                  CheckerShader{i == 0}, state);
    }
    pass.finish();
    record_pass(f, pass);
    caption(f, l, 0, 0, "smooth: (u/w) / (1/w)");
    caption(f, l, 1, 0, "perspective-correct");
    caption(f, l, 0, req.width / 2, "noperspective: linear in x, y");
    caption(f, l, 1, req.width / 2, "a kink along the diagonal");
    return f;
}

// ---- The scene ---------------------------------------------------------------------------------------

struct StageFrame {
    const char* name;
    const char* description;
    RenderedFrame (*render)(const FrameRequest&);
};

const std::vector<StageFrame>& stage_frames() {
    static const std::vector<StageFrame> frames = {
        {"fill-rule", "pixel centres on shared edges: each drawn once (left and bottom edges own them)",
         fill_rule_frame},
        {"clipping", "a triangle clipped against the clip volume, and the fan of pieces", clipping_frame},
        {"tiles", "64x64 tiles, 16x16 and 4x4 blocks with trivial accept and reject, pixel tests", tiles_frame},
        {"quads", "2x2 quads: covered lanes and helper lanes", quads_frame},
        {"interpolation", "perspective-correct (smooth) vs noperspective texture coordinates", interpolation_frame},
    };
    return frames;
}

class RasterStagesScene final : public Scene {
public:
    std::string name() const override { return "raster-stages"; }
    std::string description() const override {
        return "one figure per rasterizer stage, drawn by the rasterizer (see docs/pipeline.md)";
    }
    std::vector<NamedItem> frames() const override {
        std::vector<NamedItem> items;
        for (const StageFrame& f : stage_frames()) items.push_back({f.name, f.description});
        return items;
    }
    std::vector<NamedItem> cameras() const override { return {{"default", "the figure's fixed 2D view"}}; }
    RenderedFrame render(const FrameRequest& req) const override {
        if (!req.camera.empty() && req.camera != "default")
            throw std::invalid_argument("scene 'raster-stages' has no camera '" + req.camera + "' (cameras: default)");
        if (req.custom_camera)
            throw std::invalid_argument("scene 'raster-stages' draws fixed diagrams: it takes no camera");
        check_parameters(req.parameters, {}, name());
        if (req.width < 16 || req.height < 16)
            throw std::invalid_argument("scene 'raster-stages' needs at least 16x16 pixels");
        if (req.samples > 1)
            throw std::invalid_argument("scene 'raster-stages' draws the stages of single-sample rasterization "
                                        "(pixel centres, quads, lanes): it takes no --samples");
        const std::vector<StageFrame>& frames = stage_frames();
        if (req.frame.empty()) return frames.front().render(req);
        std::string list;
        for (const StageFrame& f : frames) {
            if (req.frame == f.name) return f.render(req);
            list += (list.empty() ? "" : ", ") + std::string(f.name);
        }
        throw std::invalid_argument("scene 'raster-stages' has no frame '" + req.frame + "' (frames: " + list + ")");
    }
};

}  // namespace

std::vector<glm::vec2> fill_rule_triangles() {
    const glm::vec2 c(6.5f, 4.5f);
    const glm::vec2 rim[] = {{0.5f, 4.5f}, {2.5f, 0.5f}, {10.5f, 0.5f}, {11.5f, 4.5f},
                             {9.5f, 8.5f}, {6.5f, 8.5f}, {3.5f, 8.5f}};
    std::vector<glm::vec2> v;
    for (int i = 0; i < 7; ++i)
        for (glm::vec2 q : {c, rim[i], rim[(i + 1) % 7]}) v.push_back(q);
    return v;
}

Image2D<float> fill_rule_counts() {
    // Additive blending of 1 per fragment counts the triangles that drew each pixel.
    std::vector<FlatVertex> ones = fill_rule_fan();
    for (FlatVertex& v : ones) v.color = glm::vec4(1.0f);
    const Image2D<glm::vec4> sum = render_small(fill_w, fill_h, ones, blend_additive(), glm::vec4(0.0f));
    Image2D<float> count(fill_w, fill_h);
    for (std::size_t i = 0; i < sum.texels.size(); ++i) count.texels[i] = sum.texels[i].r;
    return count;
}

std::array<glm::vec2, 3> quads_triangle() { return {{{1.3f, 1.6f}, {11.2f, 3.7f}, {3.4f, 9.1f}}}; }

Image2D<float> quad_lanes() {
    std::vector<FlatVertex> tri;
    const std::array<glm::vec2, 3> p = quads_triangle();
    add_triangle(tri, p[0], p[1], p[2], white);
    Image2D<glm::vec4> color(quad_w, quad_h, glm::vec4(0.0f));
    Image2D<float> lanes(quad_w, quad_h, 0.0f);
    RenderPass pass(Framebuffer{&color, nullptr}, 1);
    pass.draw(std::span<const FlatVertex>(tri), {}, LaneVertexShader{}, LaneRecorder{&lanes}, RenderState{});
    pass.finish();
    return lanes;
}

std::unique_ptr<Scene> make_raster_stages_scene() { return std::make_unique<RasterStagesScene>(); }

}  // namespace rk
