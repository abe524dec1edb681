#include "raster/clip.h"

#include <cmath>
#include <utility>

namespace rk {

namespace {

constexpr int volume_planes = 6;

// Signed distance of v to clip plane `plane` (≥ 0 inside). The volume planes are
// w + x ≥ 0, w − x ≥ 0, w + y ≥ 0, w − y ≥ 0, w + z ≥ 0, w − z ≥ 0 (§13.5).
float plane_distance(const glm::vec4& p, const float* clip_distance, int plane) {
    switch (plane) {
        case 0: return p.w + p.x;
        case 1: return p.w - p.x;
        case 2: return p.w + p.y;
        case 3: return p.w - p.y;
        case 4: return p.w + p.z;
        case 5: return p.w - p.z;
        default: return clip_distance[plane - volume_planes];
    }
}

bool plane_enabled(int plane, const ClipConfig& config) {
    if (plane == 4 || plane == 5) return !config.depth_clamp;
    if (plane >= volume_planes) return plane - volume_planes < config.clip_distance_count;
    return true;
}

// The point at parameter t from `from` towards `to`: from + t (to − from).
ClipVertex interpolate(const ClipVertex& from, const ClipVertex& to, float t, const ClipConfig& config) {
    ClipVertex r;
    r.position = from.position + t * (to.position - from.position);
    for (int i = 0; i < config.clip_distance_count; ++i)
        r.clip_distance[i] = from.clip_distance[i] + t * (to.clip_distance[i] - from.clip_distance[i]);
    for (int i = 0; i < config.varying_count; ++i)
        r.varyings[i] = from.varyings[i] + t * (to.varyings[i] - from.varyings[i]);
    return r;
}

// Where the edge from `in` (distance d_in ≥ 0) to `out` (d_out < 0) crosses the plane. The
// crossing is at t = d_in / (d_in − d_out) from `in`, or equally at t' = 1 − t =
// d_out / (d_out − d_in) from `out`; it is computed from the end *nearer* the plane, so that
// the parameter is ≤ ½. Rounding t costs |B − A|·ulp(t)/2 in position, and a float in [¼, ½)
// has half the ulp of one in [½, 1): with both ends a million units away (t ≈ ½), starting
// from the far end puts the cut up to 0.06 units (2 pixels of a 64-wide viewport) inside
// x = −w, leaving the viewport's outermost column empty where GL covers it. Mesa's clipper
// (the draw module's do_clip_tri, which llvmpipe uses with its guard band off) chooses the end
// the same way, the inside one on a tie. The choice depends only on the two vertices, not on
// the direction the edge is walked, so an edge shared by two triangles is cut at bit-identical
// points in both (watertight clipped edges).
ClipVertex cut_edge(const ClipVertex& in, const ClipVertex& out, float d_in, float d_out, const ClipConfig& config) {
    if (-d_out < d_in) return interpolate(out, in, d_out / (d_out - d_in), config);
    return interpolate(in, out, d_in / (d_in - d_out), config);
}

float plane_distance(const ClipVertex& v, int plane) { return plane_distance(v.position, v.clip_distance, plane); }

bool all_finite(const glm::vec4& p, const float* clip_distance, const ClipConfig& config) {
    bool ok = std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) && std::isfinite(p.w);
    for (int i = 0; i < config.clip_distance_count; ++i) ok = ok && std::isfinite(clip_distance[i]);
    return ok;
}

}  // namespace

std::uint32_t outcode(const glm::vec4& position, const float* clip_distance, const ClipConfig& config) {
    if (!all_finite(position, clip_distance, config)) return outcode_invalid;
    std::uint32_t code = 0;
    const int planes = volume_planes + config.clip_distance_count;
    for (int p = 0; p < planes; ++p)
        if (plane_enabled(p, config) && plane_distance(position, clip_distance, p) < 0.0f) code |= 1u << p;
    return code;
}

int clip_triangle(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c, int provoking,
                  const ClipConfig& config, ClipVertex* out) {
    const std::uint32_t ca = outcode(a, config), cb = outcode(b, config), cc = outcode(c, config);
    if ((ca | cb | cc) & outcode_invalid) return 0;  // NaN/Inf: drop the primitive
    if (ca & cb & cc) return 0;                      // all three outside one plane

    // Two polygon buffers, swapped after each plane.
    ClipVertex buffer[2][max_clipped_vertices];
    ClipVertex* src = buffer[0];
    ClipVertex* dst = buffer[1];
    src[0] = a;
    src[1] = b;
    src[2] = c;
    int count = 3;

    const std::uint32_t crossing = ca | cb | cc;
    const int planes = volume_planes + config.clip_distance_count;
    for (int p = 0; p < planes && count > 0; ++p) {
        if (!(crossing & (1u << p))) continue;  // no vertex of the triangle is outside plane p
        int n = 0;
        for (int i = 0; i < count; ++i) {
            const ClipVertex& cur = src[i];
            const ClipVertex& next = src[(i + 1) % count];
            const float d_cur = plane_distance(cur, p);
            const float d_next = plane_distance(next, p);
            const bool in_cur = d_cur >= 0.0f, in_next = d_next >= 0.0f;
            if (in_cur) dst[n++] = cur;
            if (in_cur != in_next) {
                if (in_cur)
                    dst[n++] = cut_edge(cur, next, d_cur, d_next, config);
                else
                    dst[n++] = cut_edge(next, cur, d_next, d_cur, config);
            }
        }
        count = n;
        std::swap(src, dst);
    }
    if (count < 3) return 0;

    // Flat varyings come from the provoking vertex of the original triangle (§13.4), whatever
    // vertex of the clipped polygon ends up provoking for each output triangle.
    if (config.flat_mask) {
        const ClipVertex& pv = provoking == 0 ? a : provoking == 1 ? b : c;
        for (int i = 0; i < count; ++i)
            for (int k = 0; k < config.varying_count; ++k)
                if (config.flat_mask & (1u << k)) src[i].varyings[k] = pv.varyings[k];
    }
    for (int i = 0; i < count; ++i) out[i] = src[i];
    return count;
}

}  // namespace rk
