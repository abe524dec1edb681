// Triangle setup — from clip space to what the rasterizer steps over.
//
//  1. Perspective divide and viewport transform (OpenGL 4.5 §13.8 "Coordinate
//     Transformations"): x_w = (p_x/2)·x_d + o_x, z_w = ((f−n)/2)·z_d + (n+f)/2.
//  2. Vertex snapping to 8 sub-pixel bits (1/256 px), round half to even — what llvmpipe does
//     (FIXED_ORDER 8 in lp_rast.h), so coverage can match it exactly.
//  3. Facing from the sign of the snapped area (§14.6.1) and face culling; zero area → nothing.
//  4. Three integer edge functions with 64-bit constants and the fill rule (raster/fill_rule.h).
//  5. Plane equations for window depth and for 1/w, the basis of perspective-correct
//     interpolation, and the triangle's polygon offset (raster/polygon_offset.h). This is the
//     only place they are computed: for the piece of a clipped triangle, setup takes the
//     planes from the whole triangle it was cut from (ClippedFrom). pipeline/ adds the
//     varyings' planes.
#pragma once

#include "raster/polygon_offset.h"

#include <glm/glm.hpp>

#include <cstdint>

namespace rk {

inline constexpr int subpixel_bits = 8;
inline constexpr int subpixel_one = 1 << subpixel_bits;  // 256 units per pixel

// glViewport + glDepthRange.
struct Viewport {
    int x = 0, y = 0, width = 0, height = 0;
    float depth_near = 0.0f, depth_far = 1.0f;
};

// A half-open pixel rectangle [x0, x1) × [y0, y1).
struct PixelRect {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    bool empty() const { return x0 >= x1 || y0 >= y1; }
};
// The pixels in both rectangles.
PixelRect overlap(const PixelRect& a, const PixelRect& b);

enum class CullFace : std::uint8_t { none, front, back, front_and_back };  // none = GL_CULL_FACE off
enum class FrontFace : std::uint8_t { ccw, cw };

struct RasterState {
    Viewport viewport;
    bool scissor_test = false;
    PixelRect scissor;
    CullFace cull = CullFace::none;
    FrontFace front_face = FrontFace::ccw;
    bool depth_clamp = false;  // GL_DEPTH_CLAMP (the clipper drops the z planes)
    PolygonOffset polygon_offset;
    int samples = 1;  // of the framebuffer (the render pass sets it): > 1 rasterizes per sample
};

// A vertex after the perspective divide and the viewport transform.
struct WindowVertex {
    float x, y, z;  // window coordinates; z is window depth z_w
    float inv_w;    // 1 / w_clip, for perspective-correct interpolation
};
WindowVertex to_window(const glm::vec4& clip, const Viewport& viewport);

// E(px, py) = c + dx·px + dy·py, evaluated at the centre of pixel (px, py); the centre is
// covered by the edge iff E ≥ 0 (the fill-rule tie-break is folded into c).
struct EdgeFunction {
    std::int64_t c, dx, dy;
    std::int64_t at(int px, int py) const { return c + dx * px + dy * py; }
};

// f(x, y) = a0 + dadx·(x − ref_x) + dady·(y − ref_y), with (x, y) in window coordinates.
struct Plane {
    float a0 = 0.0f, dadx = 0.0f, dady = 0.0f;
    float at(float dx, float dy) const { return a0 + dadx * dx + dady * dy; }
};

// Solves the plane through three window vertices for values f0, f1, f2 (in double).
struct PlaneSolver {
    double x0, y0, e1x, e1y, e2x, e2y, inv_det;
    explicit PlaneSolver(const WindowVertex (&v)[3]);
    Plane solve(float f0, float f1, float f2) const;
};

// Planes of a triangle computed from its clip-space vertices (2D homogeneous rasterization,
// Olano & Greer 1997), valid for any w — also for the parts of a triangle left after clipping.
// With M the 3×3 matrix of columns (x_w·w, y_w·w, w) of the three vertices, any attribute f
// linear on the triangle satisfies  f/w (x_w, y_w) = [f0 f1 f2] · M⁻¹ · (x_w, y_w, 1)ᵀ.
// Clipped pieces take their planes from the whole triangle, not from their own (possibly
// tiny or sliver) vertices, so interpolation stays exact however the clipper cut them.
struct HomogeneousPlaneSolver {
    glm::dmat3 inverse;  // M⁻¹
    bool valid = false;
    HomogeneousPlaneSolver(const glm::vec4 (&clip)[3], const Viewport& viewport);
    // The plane of f/w, with a0 at window position (ref_x, ref_y).
    Plane solve_over_w(float f0, float f1, float f2, float ref_x, float ref_y) const;
    // The plane of window depth z_w (f = z_clip gives z_ndc; then the depth-range transform).
    Plane solve_depth(const glm::vec4 (&clip)[3], const Viewport& viewport, float ref_x, float ref_y) const;
};

// A set-up triangle's pixel bounds in 16 bits: they lie inside the draw region, so inside a
// framebuffer of at most max_image_size (16384) pixels per side. Converts to and from PixelRect.
struct PixelBounds16 {
    std::int16_t x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    PixelBounds16() = default;
    PixelBounds16(const PixelRect& r)  // NOLINT: implicit, like the PixelRect it stores
        : x0(std::int16_t(r.x0)), y0(std::int16_t(r.y0)), x1(std::int16_t(r.x1)), y1(std::int16_t(r.y1)) {}
    operator PixelRect() const { return {x0, y0, x1, y1}; }
    bool empty() const { return x0 >= x1 || y0 >= y1; }
};

// The record the rasterizer reads per triangle: 128 bytes, two cache lines (aligned to them),
// written once by the geometry stage and read by every tile the triangle is binned in.
struct alignas(64) TriangleSetup {
    EdgeFunction edge[3];
    PixelBounds16 bounds;  // pixels whose centres may be covered, clipped to the draw region
    float ref_x, ref_y;    // window position of vertex 0, the planes' reference point
    Plane z;               // window depth z_w, without polygon offset
    float z_min, z_max;    // the vertices' z_w range: interpolated depth is clamped to it
    float z_offset;        // polygon offset o, added after interpolation (§14.6.5)
    Plane inv_w;           // 1/w

    // Depth of the fragment at (dx, dy) from the reference point, before the depth-range clamp.
    // The clamp to the vertices' range removes float error (a convex combination of the
    // vertices' depths cannot leave their range), so an offset of one unit — one step r at the
    // exponent of the largest vertex depth — always changes a fragment's depth.
    float depth_at(float dx, float dy) const {
        const float d = z.at(dx, dy);
        return (d < z_min ? z_min : d > z_max ? z_max : d) + z_offset;
    }
    bool front_facing;
};
static_assert(sizeof(TriangleSetup) == 128, "a triangle record is two cache lines");

// The whole triangle a clipped piece was cut from: its clip-space vertices and their plane
// solver. A piece's depth and 1/w planes come from it, not from the piece's own vertices.
struct ClippedFrom {
    const glm::vec4 (&clip)[3];
    const HomogeneousPlaneSolver& solver;
};

// Sets up one triangle (vertices in submission order) for drawing into `region` (framebuffer ∩
// viewport ∩ scissor; it is clamped to 16-bit pixel coordinates). Returns false when it produces no fragment: culled, zero snapped area,
// non-finite, or no pixel centre of `region` inside its bounding box. `culled` tells why.
// `parent` is set for a piece of a clipped triangle (and ignored when its solver is singular).
// `inv_w_plane` = false (a depth-only draw, which interpolates nothing): out.inv_w is left zero.
bool setup_triangle(const WindowVertex (&v)[3], const RasterState& state, const PixelRect& region,
                    TriangleSetup& out, bool* culled = nullptr, const ClippedFrom* parent = nullptr,
                    bool inv_w_plane = true);

}  // namespace rk
