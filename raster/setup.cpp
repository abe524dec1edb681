#include "raster/setup.h"

#include "raster/fill_rule.h"

#include <algorithm>
#include <cmath>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace rk {

PixelRect overlap(const PixelRect& a, const PixelRect& b) {
    return {std::max(a.x0, b.x0), std::max(a.y0, b.y0), std::min(a.x1, b.x1), std::min(a.y1, b.y1)};
}

WindowVertex to_window(const glm::vec4& clip, const Viewport& vp) {
    const float inv_w = 1.0f / clip.w;
    const float xd = clip.x * inv_w, yd = clip.y * inv_w, zd = clip.z * inv_w;
    const float px = static_cast<float>(vp.width), py = static_cast<float>(vp.height);
    // x_w = s·x_d + o with one rounding (std::fma), as llvmpipe evaluates it (lp_build_fmuladd in
    // its viewport transform): rounding s·x_d first can move a vertex by one 1/256 snapping step
    // and change coverage (tests/test_coverage.cpp, the W3 case). The rest of the project keeps
    // -ffp-contract=off, so this is the only fused operation.
    WindowVertex w;
    w.x = std::fma(px * 0.5f, xd, static_cast<float>(vp.x) + px * 0.5f);
    w.y = std::fma(py * 0.5f, yd, static_cast<float>(vp.y) + py * 0.5f);
    w.z = std::fma((vp.depth_far - vp.depth_near) * 0.5f, zd, (vp.depth_near + vp.depth_far) * 0.5f);
    w.inv_w = inv_w;
    return w;
}

PlaneSolver::PlaneSolver(const WindowVertex (&v)[3]) {
    x0 = v[0].x;
    y0 = v[0].y;
    e1x = double(v[1].x) - x0;
    e1y = double(v[1].y) - y0;
    e2x = double(v[2].x) - x0;
    e2y = double(v[2].y) - y0;
    const double det = e1x * e2y - e2x * e1y;
    inv_det = det != 0.0 ? 1.0 / det : 0.0;  // degenerate in float: constant planes
}

Plane PlaneSolver::solve(float f0, float f1, float f2) const {
    // Cramer's rule on  [e1x e1y; e2x e2y] · (dfdx, dfdy) = (f1 − f0, f2 − f0).
    const double d1 = double(f1) - f0, d2 = double(f2) - f0;
    Plane p;
    p.a0 = f0;
    p.dadx = static_cast<float>((d1 * e2y - d2 * e1y) * inv_det);
    p.dady = static_cast<float>((e1x * d2 - e2x * d1) * inv_det);
    return p;
}

HomogeneousPlaneSolver::HomogeneousPlaneSolver(const glm::vec4 (&clip)[3], const Viewport& vp) {
    const double sx = vp.width * 0.5, tx = vp.x + vp.width * 0.5;
    const double sy = vp.height * 0.5, ty = vp.y + vp.height * 0.5;
    glm::dmat3 m;
    for (int i = 0; i < 3; ++i)
        m[i] = glm::dvec3(sx * clip[i].x + tx * clip[i].w, sy * clip[i].y + ty * clip[i].w, double(clip[i].w));
    const double det = glm::determinant(m);
    valid = std::isfinite(det) && det != 0.0;
    if (valid) inverse = glm::inverse(m);
}

Plane HomogeneousPlaneSolver::solve_over_w(float f0, float f1, float f2, float ref_x, float ref_y) const {
    // Row vector fᵀ·M⁻¹ (glm is column-major: m[col][row]).
    const glm::dvec3 f(f0, f1, f2);
    const glm::dvec3 abc = f * inverse;  // (A, B, C) with f/w = A x + B y + C
    Plane p;
    p.dadx = static_cast<float>(abc.x);
    p.dady = static_cast<float>(abc.y);
    p.a0 = static_cast<float>(abc.x * ref_x + abc.y * ref_y + abc.z);
    return p;
}

Plane HomogeneousPlaneSolver::solve_depth(const glm::vec4 (&clip)[3], const Viewport& vp, float ref_x,
                                          float ref_y) const {
    const glm::dvec3 abc = glm::dvec3(clip[0].z, clip[1].z, clip[2].z) * inverse;  // z_ndc plane
    const double s = (double(vp.depth_far) - vp.depth_near) * 0.5, t = (double(vp.depth_near) + vp.depth_far) * 0.5;
    Plane p;
    p.dadx = static_cast<float>(s * abc.x);
    p.dady = static_cast<float>(s * abc.y);
    p.a0 = static_cast<float>(s * (abc.x * ref_x + abc.y * ref_y + abc.z) + t);
    return p;
}

namespace {

// std::llrint(v): v rounded to the nearest integer, ties to even (the default rounding mode).
// On x86-64 that is one cvtsd2si, which rounds by MXCSR — round to nearest even unless a program
// changes it, exactly as llrint follows the current mode. Without -fno-math-errno g++ calls
// llrint through the PLT instead (six calls per triangle, 4 % of setup in perf).
inline std::int64_t round_to_int64(double v) {
#if defined(__SSE2__) && defined(__x86_64__)
    return _mm_cvtsd_si64(_mm_set_sd(v));
#else
    return std::llrint(v);
#endif
}

// Edge opposite vertex i of a counter-clockwise (positive-area) triangle, from vertex j to k,
// in 1/256-pixel units: E(P) = A·Px + B·Py + C, positive inside. (A, B) is the inward normal.
EdgeFunction make_edge(std::int64_t xj, std::int64_t yj, std::int64_t xk, std::int64_t yk) {
    const std::int64_t a = yj - yk;
    const std::int64_t b = xk - xj;
    const std::int64_t c = -(a * xj + b * yj);
    // Pixel centre (px, py) is at (256 px + 128, 256 py + 128) in sub-pixel units; the fill
    // rule's tie-break is folded into the constant (raster/fill_rule.h).
    EdgeFunction e;
    e.dx = a * subpixel_one;
    e.dy = b * subpixel_one;
    e.c = c + (a + b) * (subpixel_one / 2) + fill_rule_bias(a, b);
    return e;
}

}  // namespace

bool setup_triangle(const WindowVertex (&v)[3], const RasterState& state, const PixelRect& region,
                    TriangleSetup& out, bool* culled, const ClippedFrom* parent, bool inv_w_plane) {
    if (culled) *culled = false;
    // Positions must be finite and inside the range the 64-bit edge functions are exact for.
    constexpr float max_coord = 1 << 20;
    for (const WindowVertex& w : v)
        if (!(std::fabs(w.x) < max_coord && std::fabs(w.y) < max_coord && std::isfinite(w.z) &&
              std::isfinite(w.inv_w)))
            return false;

    // Snap to 1/256 px, round half to even (the default FP rounding mode of llrint).
    std::int64_t X[3], Y[3];
    for (int i = 0; i < 3; ++i) {
        X[i] = round_to_int64(double(v[i].x) * subpixel_one);
        Y[i] = round_to_int64(double(v[i].y) * subpixel_one);
    }
    const std::int64_t area2 = (X[1] - X[0]) * (Y[2] - Y[0]) - (X[2] - X[0]) * (Y[1] - Y[0]);
    if (area2 == 0) return false;

    // §14.6.1: positive area in window coordinates (y up) is counter-clockwise.
    const bool ccw = area2 > 0;
    out.front_facing = ccw == (state.front_face == FrontFace::ccw);
    const bool cull = (state.cull == CullFace::front_and_back) ||
                      (state.cull == CullFace::back && !out.front_facing) ||
                      (state.cull == CullFace::front && out.front_facing);
    if (cull) {
        if (culled) *culled = true;
        return false;
    }

    // Edge functions want counter-clockwise order: walk a clockwise triangle backwards.
    const int i1 = ccw ? 1 : 2, i2 = ccw ? 2 : 1;
    out.edge[0] = make_edge(X[i1], Y[i1], X[i2], Y[i2]);
    out.edge[1] = make_edge(X[i2], Y[i2], X[0], Y[0]);
    out.edge[2] = make_edge(X[0], Y[0], X[i1], Y[i1]);

    // Pixels whose centres 256 p + 128 lie within [min, max] of the snapped vertices; with
    // several samples per pixel, every pixel the box overlaps (raster/multisample_coverage.h).
    const std::int64_t xmin = std::min({X[0], X[1], X[2]}), xmax = std::max({X[0], X[1], X[2]});
    const std::int64_t ymin = std::min({Y[0], Y[1], Y[2]}), ymax = std::max({Y[0], Y[1], Y[2]});
    // (Samples lie strictly inside their pixel, so the pixel holding a vertex is the extreme one.)
    const bool per_sample = state.samples > 1;
    const std::int64_t centre = per_sample ? 0 : subpixel_one / 2, round_up = per_sample ? 0 : subpixel_one - 1;
    const auto ceil_px = [&](std::int64_t s) { return int((s - centre + round_up) >> subpixel_bits); };
    const auto floor_px = [&](std::int64_t s) { return int((s - centre) >> subpixel_bits); };
    constexpr PixelRect int16_range{-32768, -32768, 32767, 32767};  // what PixelBounds16 holds
    const PixelRect bounds = overlap(overlap(region, int16_range),
                                     PixelRect{ceil_px(xmin), ceil_px(ymin), floor_px(xmax) + 1, floor_px(ymax) + 1});
    if (bounds.empty()) return false;
    out.bounds = bounds;

    out.ref_x = v[0].x;
    out.ref_y = v[0].y;
    if (parent && parent->solver.valid) {
        // A clipped piece: the whole triangle's planes (1/w is the plane of f/w for f = 1).
        out.z = parent->solver.solve_depth(parent->clip, state.viewport, out.ref_x, out.ref_y);
        out.inv_w = inv_w_plane ? parent->solver.solve_over_w(1.0f, 1.0f, 1.0f, out.ref_x, out.ref_y) : Plane{};
    } else {
        // Planes from the unsnapped window positions, as llvmpipe computes its interpolants.
        const PlaneSolver solver(v);
        out.z = solver.solve(v[0].z, v[1].z, v[2].z);
        out.inv_w = inv_w_plane ? solver.solve(v[0].inv_w, v[1].inv_w, v[2].inv_w) : Plane{};
    }
    out.z_min = std::min({v[0].z, v[1].z, v[2].z});
    out.z_max = std::max({v[0].z, v[1].z, v[2].z});
    // polygon_offset is 0 when the offset is disabled; the call is skipped then.
    out.z_offset = state.polygon_offset.enabled
                       ? polygon_offset(state.polygon_offset, out.z.dadx, out.z.dady,
                                        std::max(std::fabs(out.z_min), std::fabs(out.z_max)))
                       : 0.0f;
    return true;
}

}  // namespace rk
