// Point and line rasterization as OpenGL 4.5 specifies them for width and size 1 without
// multisampling, in window coordinates (x right, y up, pixel (i, j) covering [i, i+1) × [j, j+1),
// its centre at (i + ½, j + ½)):
//
//   points (§14.4): a point of size s at (x, y) produces the fragments whose centres lie in the
//     square [x − s/2, x + s/2) × [y − s/2, y + s/2) (half-open: a centre on the right or top edge
//     belongs to the next square);
//   lines (§14.5.1, the diamond-exit rule): fragment f with centre c has the diamond
//     R_f = { p : |p.x − c.x| + |p.y − c.y| < ½ }. The segment from p_a to p_b produces f when it
//     leaves R_f: when the last point of the segment inside R_f is not p_b itself. Writing the
//     segment p(t) = p_a + t·(p_b − p_a), the line is inside R_f on an open interval (t_in, t_out);
//     f is produced iff 0 < t_out ≤ 1. Ties (a segment along a diamond's edge or through its
//     corner, e.g. a line on a pixel boundary) are broken as §14.5.1 says, by moving both end
//     points by −(ε, ε²): here ε = 2⁻¹⁸, below the precision of float window coordinates of small
//     frames and with ε² still above double's at the largest (2¹⁴). A segment that starts inside R_f
//     and leaves it produces f; one that ends inside R_f does not, so two segments sharing an end
//     point never both produce its fragment (the reason for the rule). An x-major segment
//     (|Δx| ≥ |Δy|) meets at most one diamond per pixel column, so it produces one fragment in
//     each column it crosses; y-major ones likewise per row.
//   The fragment's parameter t (for depth and varyings, §14.5.1 eq. 14.5) is that of the point of
//   the segment nearest to the fragment centre, clamped to [0, 1].
//
// Window coordinates are first snapped to 1/256 pixel, round half to even (raster/setup.h's
// subpixel precision for triangles, and llvmpipe's for every primitive).
//
// Clipping (§13.5) of a segment against the clip volume −w ≤ x, y, z ≤ w is clip_segment.
#pragma once

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>

namespace rk {

// A window coordinate on the 1/256-pixel grid (nearbyint rounds half to even by default).
inline double snap_to_subpixel(float v) { return std::nearbyint(double(v) * 256.0) / 256.0; }

// Clips the segment a→b (clip coordinates) to the view volume; false when nothing is left. On
// true, a and b are the ends of the visible part, and t0, t1 their parameters on the original.
inline bool clip_segment(glm::vec4& a, glm::vec4& b, float& t0, float& t1) {
    t0 = 0.0f;
    t1 = 1.0f;
    const glm::vec4 d = b - a;
    // Liang–Barsky: each plane w ± coordinate ≥ 0 is linear along the segment.
    for (int axis = 0; axis < 3; ++axis)
        for (float sign : {1.0f, -1.0f}) {
            const float start = a.w + sign * a[axis];
            const float delta = d.w + sign * d[axis];
            if (delta == 0.0f) {
                if (start < 0.0f) return false;
                continue;
            }
            const float t = -start / delta;
            if (delta > 0.0f)
                t0 = std::max(t0, t);
            else
                t1 = std::min(t1, t);
            if (t0 > t1) return false;
        }
    const glm::vec4 from = a;
    a = from + t0 * d;
    b = from + t1 * d;
    return true;
}

// The parameter interval (t_in, t_out) on which the line a + t·d is inside the open diamond of
// centre c; false when it never is.
inline bool diamond_interval(glm::dvec2 a, glm::dvec2 d, glm::dvec2 c, double& t_in, double& t_out) {
    // |u| + |v| < ½ is the four half-planes ±u ± v < ½, each linear in t.
    const glm::dvec2 r = a - c;
    t_in = -INFINITY;
    t_out = INFINITY;
    for (double su : {1.0, -1.0})
        for (double sv : {1.0, -1.0}) {
            const double start = su * r.x + sv * r.y, slope = su * d.x + sv * d.y;
            if (slope == 0.0) {
                if (start >= 0.5) return false;
                continue;
            }
            const double t = (0.5 - start) / slope;
            if (slope > 0.0)
                t_out = std::min(t_out, t);
            else
                t_in = std::max(t_in, t);
        }
    return t_in < t_out;
}

// Calls emit(x, y, t) for every fragment of the segment a→b (window coordinates) inside
// [0, width) × [0, height), by the diamond-exit rule; t is the fragment's parameter on a→b.
template <class Emit>
void rasterize_line(glm::vec2 a, glm::vec2 b, int width, int height, Emit&& emit) {
    constexpr double epsilon = 1.0 / (1 << 18);
    const glm::dvec2 sa(snap_to_subpixel(a.x), snap_to_subpixel(a.y)), sb(snap_to_subpixel(b.x), snap_to_subpixel(b.y));
    const glm::dvec2 pa = sa - glm::dvec2(epsilon, epsilon * epsilon), d = sb - sa;
    if (d.x == 0.0 && d.y == 0.0) return;  // a zero-length segment leaves no diamond
    const bool x_major = std::fabs(d.x) >= std::fabs(d.y);
    const int major = x_major ? 0 : 1, minor = 1 - major;
    const int major_limit = x_major ? width : height, minor_limit = x_major ? height : width;
    const double lo = std::min(pa[major], pa[major] + d[major]), hi = std::max(pa[major], pa[major] + d[major]);
    const int first = std::max(0, int(std::floor(lo)) - 1), last = std::min(major_limit - 1, int(std::floor(hi)) + 1);
    for (int i = first; i <= last; ++i) {
        // Where the line crosses this column's (row's) centre line; the diamond it meets there is
        // the only one of the column it can meet (|slope| ≤ 1), its neighbours checked for ties.
        const double s = (i + 0.5 - pa[major]) / d[major];
        const double across = pa[minor] + s * d[minor];
        const int j0 = int(std::floor(across));
        for (int j = j0 - 1; j <= j0 + 1; ++j) {
            if (j < 0 || j >= minor_limit) continue;
            glm::dvec2 centre;
            centre[major] = i + 0.5;
            centre[minor] = j + 0.5;
            double t_in, t_out;
            if (!diamond_interval(pa, d, centre, t_in, t_out)) continue;
            if (!(t_out > 0.0 && t_out <= 1.0)) continue;  // never inside, or still inside at p_b
            const double t = std::clamp(glm::dot(centre - pa, d) / glm::dot(d, d), 0.0, 1.0);
            if (x_major)
                emit(i, j, float(t));
            else
                emit(j, i, float(t));
        }
    }
}

// Calls emit(x, y) for every fragment of a point of the given size at p (window coordinates)
// inside [0, width) × [0, height).
template <class Emit>
void rasterize_point(glm::vec2 p, float size, int width, int height, Emit&& emit) {
    const double half = size * 0.5, x = snap_to_subpixel(p.x), y = snap_to_subpixel(p.y);
    // Centres i + ½ in [p − half, p + half): i from ceil(p − half − ½) to ceil(p + half − ½) − 1.
    const int x0 = std::max(0, int(std::ceil(x - half - 0.5))), x1 = std::min(width, int(std::ceil(x + half - 0.5)));
    const int y0 = std::max(0, int(std::ceil(y - half - 0.5))), y1 = std::min(height, int(std::ceil(y + half - 0.5)));
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) emit(x, y);
}

}  // namespace rk
