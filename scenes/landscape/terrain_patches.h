// The terrain as square patches of the height field, chosen per view: a patch outside the view
// frustum is not drawn at all (its triangles would all be clipped away after costing a vertex
// shader run each), and a distant patch is drawn with a coarser grid (every 2nd, 4th, … sample),
// since its triangles would otherwise be smaller than a pixel. Where a coarse patch meets a finer
// one their edges do not match (T-junctions leave cracks through which the sky shows); each
// patch therefore hangs a skirt — a strip of triangles going straight down from its border —
// which fills any crack with the patch's own colour.
#pragma once

#include "scenes/landscape/heightfield.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <optional>
#include <vector>

namespace rk {

// A grid point of the terrain: the vertex shader displaces it (vertex displacement) — its world
// position is (x_0 + i, h(i, j) − drop, z_0 + j). drop > 0 only for the lower edge of a skirt.
struct GridVertex {
    float i, j, drop;
};

struct TerrainMesh {
    std::vector<GridVertex> vertices;
    std::vector<std::uint32_t> indices;
    int patches = 0;         // patches drawn
    int patches_culled = 0;  // outside the frustum
    int patches_under = 0;   // entirely below the clip height (reflection pass)
};

struct PatchSelection {
    glm::mat4 view_projection{1.0f};     // frustum to cull against
    glm::vec3 lod_eye{0.0f};             // distances for the level of detail are measured from here
    std::optional<glm::vec4> keep_side;  // skip patches entirely on this plane's negative side
    float lod_distance = 110.0f;         // full resolution within this distance, half up to twice it, …
    bool cull = true;                    // false: every patch (the shadow map)
    // Skirts hang down from the patch borders inside the ground, where only a camera above the
    // ground never sees them. The mirrored camera of the reflection pass is under the ground
    // (its eye is the real one mirrored at the water): it would see them as walls, so that pass
    // goes without (and risks a crack's width of sky in the reflection instead).
    bool skirts = true;
    // Shadow casters (cull = false): a patch is kept only if its shadow can fall into one of
    // these view-projections' frusta (the views that read the shadow map), grown by
    // `caster_margin` world units — see Frustum::shadow_reaches. Empty: every patch.
    std::vector<glm::mat4> receiver_views;
    glm::vec3 light_direction{0.0f, -1.0f, 0.0f};  // propagation direction of the light
    float caster_margin = 0.0f;
};

class TerrainPatches {
public:
    explicit TerrainPatches(const Heightfield& field, int patch_quads = 64);

    // Fills `mesh` with the selected patches (surface, then skirts, patch by patch), CCW seen
    // from above / from outside.
    void build(const PatchSelection& selection, TerrainMesh& mesh) const;

    int patch_count() const { return static_cast<int>(patches_.size()); }
    int patch_quads() const { return quads_; }

    // The grid step of a patch whose nearest point is `distance` from the eye: the largest
    // power of two ≤ distance / lod_distance, at least 1 and at most the patch size.
    int lod_step(float distance, float lod_distance) const;

private:
    struct Patch {
        int i0, j0;     // first sample; the patch spans [i0, i0 + quads] × [j0, j0 + quads]
        Bounds bounds;  // world box (heights from the samples)
    };
    const Heightfield& field_;
    int quads_;
    std::vector<Patch> patches_;
};

// The six planes of the frustum of a view-projection matrix M, as (n, d) with dot(n, p) + d ≥ 0
// inside: row 4 ± row k of M (Gribb & Hartmann's extraction, from −w ≤ x, y, z ≤ w of the clip
// volume, GL 4.5 §13.5).
struct Frustum {
    glm::vec4 planes[6];
    explicit Frustum(const glm::mat4& m);
    // False when the box lies entirely outside one of the planes (conservative: may keep a box
    // that is outside near a corner).
    bool intersects(const Bounds& b) const;
    // True when some point of the box has dot(plane, (x, 1)) ≥ 0.
    static bool reaches(const glm::vec4& plane, const Bounds& b);
    // False when the box's shadow — the box swept along the light's propagation direction L,
    // {x + t·L : x in the box, t ≥ 0} — lies entirely outside one of the planes moved outwards
    // by `margin` world units. The sweep leaves the half-space dot(n, x) + d < 0 never if
    // dot(n, L) ≤ 0 (moving along L does not increase the distance), and always eventually
    // otherwise; so it is outside iff the box is outside and dot(n, L) ≤ 0 (conservative like
    // intersects). A caster dropped this way writes no shadow-map texel within `margin` of any
    // point of the frustum, so with a margin of a few texels what the frustum's receivers read
    // from the map is unchanged.
    bool shadow_reaches(const Bounds& b, const glm::vec3& light_direction, float margin) const;
};

}  // namespace rk
