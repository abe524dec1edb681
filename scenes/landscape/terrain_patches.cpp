#include "scenes/landscape/terrain_patches.h"

#include <algorithm>
#include <cmath>

namespace rk {

Frustum::Frustum(const glm::mat4& m) {
    // glm is column-major: row r of M is (m[0][r], m[1][r], m[2][r], m[3][r]).
    const auto row = [&](int r) { return glm::vec4(m[0][r], m[1][r], m[2][r], m[3][r]); };
    const glm::vec4 w = row(3);
    for (int k = 0; k < 3; ++k) {
        planes[2 * k] = w + row(k);      // −w ≤ x_k
        planes[2 * k + 1] = w - row(k);  //  x_k ≤ w
    }
}

bool Frustum::reaches(const glm::vec4& p, const Bounds& b) {
    // The box's corner farthest along the plane's normal (the "positive vertex").
    const glm::vec3 v(p.x >= 0.0f ? b.hi.x : b.lo.x, p.y >= 0.0f ? b.hi.y : b.lo.y, p.z >= 0.0f ? b.hi.z : b.lo.z);
    return glm::dot(glm::vec3(p), v) + p.w >= 0.0f;
}

bool Frustum::intersects(const Bounds& b) const {
    for (const glm::vec4& p : planes)
        if (!reaches(p, b)) return false;
    return true;
}

bool Frustum::shadow_reaches(const Bounds& b, const glm::vec3& light_direction, float margin) const {
    for (const glm::vec4& p : planes) {
        const float length = glm::length(glm::vec3(p));
        if (!(length > 0.0f)) continue;
        const glm::vec4 grown = p + glm::vec4(0.0f, 0.0f, 0.0f, margin * length);  // margin units farther out
        if (!reaches(grown, b) && glm::dot(glm::vec3(p), light_direction) <= 0.0f) return false;
    }
    return true;
}

TerrainPatches::TerrainPatches(const Heightfield& field, int patch_quads) : field_(field), quads_(patch_quads) {
    for (int j0 = 0; j0 + quads_ < field.size_z(); j0 += quads_)
        for (int i0 = 0; i0 + quads_ < field.size_x(); i0 += quads_) {
            const glm::vec2 r = field.range(i0, j0, i0 + quads_, j0 + quads_);
            const glm::vec2 lo = field.world_xz(float(i0), float(j0));
            const glm::vec2 hi = field.world_xz(float(i0 + quads_), float(j0 + quads_));
            // Skirts hang below the lowest sample: the box reaches down to hold them.
            patches_.push_back({i0, j0, {{lo.x, r.x - float(quads_), lo.y}, {hi.x, r.y, hi.y}}});
        }
}

int TerrainPatches::lod_step(float distance, float lod_distance) const {
    int step = 1;
    while (step < quads_ && float(2 * step) * lod_distance <= distance) step *= 2;
    return step;
}

void TerrainPatches::build(const PatchSelection& sel, TerrainMesh& mesh) const {
    mesh.vertices.clear();
    mesh.indices.clear();
    mesh.patches = mesh.patches_culled = mesh.patches_under = 0;
    const Frustum frustum(sel.view_projection);
    std::vector<Frustum> receivers;
    for (const glm::mat4& m : sel.receiver_views) receivers.emplace_back(m);
    const auto casts_into_a_receiver = [&](const Bounds& b) {
        if (receivers.empty()) return true;
        for (const Frustum& r : receivers)
            if (r.shadow_reaches(b, sel.light_direction, sel.caster_margin)) return true;
        return false;
    };
    for (const Patch& p : patches_) {
        if (sel.keep_side && !Frustum::reaches(*sel.keep_side, p.bounds)) {
            ++mesh.patches_under;
            continue;
        }
        if (sel.cull ? !frustum.intersects(p.bounds) : !casts_into_a_receiver(p.bounds)) {
            ++mesh.patches_culled;
            continue;
        }
        ++mesh.patches;
        const glm::vec3 nearest = glm::clamp(sel.lod_eye, p.bounds.lo, p.bounds.hi);
        const int s = lod_step(glm::length(nearest - sel.lod_eye), sel.lod_distance);
        const int n = quads_ / s;  // quads per side
        const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
        for (int b = 0; b <= n; ++b)
            for (int a = 0; a <= n; ++a) mesh.vertices.push_back({float(p.i0 + a * s), float(p.j0 + b * s), 0.0f});
        const auto id = [&](int a, int b) { return base + static_cast<std::uint32_t>(b * (n + 1) + a); };
        // (i, j) → (i, j+1) → (i+1, j) is counter-clockwise seen from +y: (0,0,1) × (1,0,0) = (0,1,0).
        for (int b = 0; b < n; ++b)
            for (int a = 0; a < n; ++a) {
                const std::uint32_t q[6] = {id(a, b),     id(a, b + 1), id(a + 1, b),
                                            id(a + 1, b), id(a, b + 1), id(a + 1, b + 1)};
                mesh.indices.insert(mesh.indices.end(), q, q + 6);
            }
        // Skirts: for a border edge A → B with its dropped copies A', B', the triangles
        // (A, B, A') and (B, B', A') have the normal (B − A) × (0, −1, 0) = (Δz, 0, −Δx), which
        // points out of the patch when the border is walked with the patch on its left seen
        // from above: +i along j0, +j along i1, −i along j1, −j along i0.
        const float drop = 2.0f * float(s) + 2.0f;
        const auto skirt = [&](int a0, int b0, int da, int db) {
            for (int k = 0; k < n; ++k) {
                const int a = a0 + k * da, b = b0 + k * db;
                const auto top = static_cast<std::uint32_t>(mesh.vertices.size());
                const GridVertex va = mesh.vertices[id(a, b)], vb = mesh.vertices[id(a + da, b + db)];
                mesh.vertices.push_back({va.i, va.j, drop});
                mesh.vertices.push_back({vb.i, vb.j, drop});
                const std::uint32_t t[6] = {id(a, b), id(a + da, b + db), top, id(a + da, b + db), top + 1, top};
                mesh.indices.insert(mesh.indices.end(), t, t + 6);
            }
        };
        if (!sel.skirts) continue;
        skirt(0, 0, 1, 0);   // j = j0, outward −z
        skirt(n, 0, 0, 1);   // i = i1, outward +x
        skirt(n, n, -1, 0);  // j = j1, outward +z
        skirt(0, n, 0, -1);  // i = i0, outward −x
    }
}

}  // namespace rk
