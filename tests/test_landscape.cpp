// The landscape scene (scenes/landscape/*): the height field and its patches, the three ways of
// clipping the reflection map, the camera below the water, and whole frames.
//   - grid normals are perpendicular to the vectors joining the four neighbours;
//   - every patch triangle (surface and skirt) faces up or outwards (CCW seen from outside);
//   - frustum culling keeps a box that a frustum sees and drops one behind the camera;
//   - discard-clipped and oblique-clipped reflection maps agree in colour away from the water
//     line, the oblique one shades fewer fragments, and nothing behind the plane survives the
//     oblique clip farther than one pixel from the water line (the unclipped map shows that the
//     check can fail);
//   - below the water the kept side of the plane flips and the oblique near plane still has the
//     mirrored eye on its negative side;
//   - every frame renders for every camera; frames are bit-identical for 1 and 2 threads.
//   - the terrain's lookup (raster's vectorised trilinear REPEAT lanes) equals the one-fragment
//     lookup bit for bit;
//   - a frame on the passes and targets kept from earlier frames (of other sizes, cameras, kinds,
//     times, with or without AOVs) equals the same frame from a new scene, bit for bit.
#include "scenes/landscape/heightfield.h"
#include "scenes/landscape/landscape_scene.h"
#include "scenes/landscape/landscape_shaders.h"
#include "scenes/landscape/terrain_patches.h"
#include "scenes/landscape/terrain_textures.h"
#include "scenes/scene.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

using namespace rk;

namespace {

const Scene& landscape() {
    static const std::unique_ptr<Scene> scene = make_landscape_scene();
    return *scene;
}

RenderedFrame render(const std::string& frame, int size, const std::string& camera = "", int threads = 0) {
    FrameRequest r;
    r.frame = frame;
    r.camera = camera;
    r.width = r.height = size;
    r.threads = threads;
    return landscape().render(r);
}

const Image2D<float>& aov(const RenderedFrame& f, const std::string& name) {
    for (const auto& [n, img] : f.aovs)
        if (n == name) return img;
    FAIL("no AOV " << name);
    return f.aovs.front().second;
}

HeightfieldParams small_field() {
    HeightfieldParams p;
    p.size_x = p.size_z = 129;
    p.origin = {0.0f, 0.0f};
    p.base_period = 40.0f;
    return p;
}

}  // namespace

TEST_CASE("grid normals are perpendicular to the neighbour vectors p and q") {
    const Heightfield f(small_field());
    for (int j = 1; j < 128; j += 7)
        for (int i = 1; i < 128; i += 5) {
            const glm::vec3 p(2.0f, f.at(i + 1, j) - f.at(i - 1, j), 0.0f);
            const glm::vec3 q(0.0f, f.at(i, j + 1) - f.at(i, j - 1), 2.0f);
            const glm::vec3 n = f.normal(i, j);
            CHECK(std::abs(glm::dot(n, p)) < 1e-4f * glm::length(p));
            CHECK(std::abs(glm::dot(n, q)) < 1e-4f * glm::length(q));
            CHECK(n.y > 0.0f);
        }
}

TEST_CASE("the height field's row-by-row build equals the per-point height bit for bit") {
    // The grid is built from tabulated lattice coordinates and per-row lattice values
    // (heightfield.cpp); terrain_height computes each point alone, as the noise is defined.
    HeightfieldParams p = small_field();
    p.size_x = 301;  // not square, an odd size, a negative origin, and the scene's landmarks' kind
    p.size_z = 77;
    p.origin = {-137.0f, 52.0f};
    p.landmarks = {{{10.0f, 90.0f}, 30.0f, 40.0f}, {{-60.0f, 100.0f}, 20.0f, -25.0f}};
    const Heightfield f(p);
    long long differing = 0;
    for (int j = 0; j < p.size_z; ++j)
        for (int i = 0; i < p.size_x; ++i)
            differing += f.at(i, j) != terrain_height(p, f.world_xz(float(i), float(j)));
    CHECK(differing == 0);
}

TEST_CASE("patch triangles face up (surface) or out of their patch (skirts), at every level of detail") {
    HeightfieldParams one = small_field();
    one.size_x = one.size_z = 33;  // one patch of 32 × 32 quads, centred at (16, 16)
    const Heightfield f(one);
    const TerrainPatches patches(f, 32);
    for (float lod : {1000.0f, 30.0f, 4.0f}) {
        PatchSelection sel;
        sel.cull = false;
        sel.lod_eye = {0.0f, 0.0f, 0.0f};
        sel.lod_distance = lod;
        TerrainMesh mesh;
        patches.build(sel, mesh);
        REQUIRE(mesh.patches == 1);
        int surface = 0, skirt = 0;
        for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
            const GridVertex* v[3] = {&mesh.vertices[mesh.indices[t]], &mesh.vertices[mesh.indices[t + 1]],
                                      &mesh.vertices[mesh.indices[t + 2]]};
            glm::vec3 p[3];
            for (int k = 0; k < 3; ++k)
                p[k] = glm::vec3(v[k]->i, f.at(int(v[k]->i), int(v[k]->j)) - v[k]->drop, v[k]->j);
            const glm::vec3 n = glm::cross(p[1] - p[0], p[2] - p[0]);
            if (v[0]->drop == 0.0f && v[1]->drop == 0.0f && v[2]->drop == 0.0f) {
                ++surface;
                CHECK(n.y > 0.0f);
                continue;
            }
            ++skirt;
            const glm::vec3 mid = (p[0] + p[1] + p[2]) / 3.0f;
            CHECK(std::abs(n.y) < 1e-3f * glm::length(n));                                            // vertical
            CHECK(glm::dot(glm::vec2(n.x, n.z), glm::vec2(mid.x, mid.z) - glm::vec2(16.0f)) > 0.0f);  // outwards
        }
        CHECK(surface > 0);
        CHECK(skirt > 0);
    }
}

TEST_CASE("min_step: no patch finer than it, coarser ones unchanged (the shadow pass's casters)") {
    HeightfieldParams one = small_field();  // 129² samples: 4 × 4 patches of 32 quads
    const Heightfield f(one);
    const TerrainPatches patches(f, 32);
    PatchSelection sel;
    sel.cull = false;
    sel.skirts = false;
    sel.lod_eye = {0.0f, 0.0f, 0.0f};
    sel.lod_distance = 40.0f;  // the patch at the eye at step 1, the far ones at 2
    TerrainMesh fine, coarse;
    patches.build(sel, fine);
    sel.min_step = 4;
    patches.build(sel, coarse);
    REQUIRE(coarse.patches == 16);
    CHECK(coarse.indices.size() == 16u * (32u / 4u) * (32u / 4u) * 6u);
    CHECK(fine.indices.size() > coarse.indices.size());
    for (const GridVertex& v : coarse.vertices) {
        CHECK(int(v.i) % 4 == 0);
        CHECK(int(v.j) % 4 == 0);
    }
}

TEST_CASE("frustum culling: a box in view is kept, one behind the camera is dropped") {
    Camera c;
    c.eye = {0, 0, 0};
    c.target = {0, 0, -1};
    c.near_plane = 1.0f;
    c.far_plane = 100.0f;
    const Frustum fr(c.projection(1.0f) * c.view());
    CHECK(fr.intersects({{-1, -1, -20}, {1, 1, -10}}));
    CHECK_FALSE(fr.intersects({{-1, -1, 10}, {1, 1, 20}}));      // behind
    CHECK_FALSE(fr.intersects({{-1, -1, -300}, {1, 1, -200}}));  // beyond far
    CHECK(fr.intersects({{-500, -1, -50}, {500, 1, -40}}));      // straddles the sides
}

TEST_CASE("reflection maps: discard and oblique agree away from the water line; oblique shades fewer fragments") {
    // The grazing camera: its mirror image is just under the water, above the lake beds, so the
    // unclipped map shows the ground under the water (from the sheet's camera, higher up, the
    // mirrored eye is under the ground, which back-face culling then hides).
    const int size = 160;
    const RenderedFrame discard = render("reflection-discard", size, "grazing");
    const RenderedFrame oblique = render("reflection-oblique", size, "grazing");
    const RenderedFrame unclipped = render("reflection-unclipped", size, "grazing");
    const float h = landscape_setup().water_height;

    // Fewer fragments: the oblique near plane clips before shading, discard shades and throws away.
    MESSAGE("fragments shaded: unclipped " << unclipped.passes.back().stats.fragments_shaded << ", discard "
                                           << discard.passes.back().stats.fragments_shaded << ", oblique "
                                           << oblique.passes.back().stats.fragments_shaded);
    CHECK(oblique.passes.back().stats.fragments_shaded < discard.passes.back().stats.fragments_shaded);

    // Away from the water line: pixels whose 3×3 neighbourhood shows only ground at least one
    // unit above the water (or sky) in both maps.
    const Image2D<float>& hd = aov(discard, "reflection.height");
    const Image2D<float>& ho = aov(oblique, "reflection.height");
    const auto clear_of_line = [&](const Image2D<float>& img, int x, int y) {
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                const int u = std::clamp(x + dx, 0, size - 1), v = std::clamp(y + dy, 0, size - 1);
                if (!(img.at(u, v) >= h + 1.0f)) return false;
            }
        return true;
    };
    int compared = 0, differing = 0;
    float worst = 0.0f;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            if (!clear_of_line(hd, x, y) || !clear_of_line(ho, x, y)) continue;
            ++compared;
            const glm::vec4 d = glm::abs(discard.color.at(x, y) - oblique.color.at(x, y));
            const float m = std::max({d.r, d.g, d.b, d.a});
            worst = std::max(worst, m);
            if (m > 1e-5f) ++differing;
        }
    MESSAGE("compared " << compared << " pixels, " << differing << " differ, worst " << worst);
    CHECK(compared > size * size / 2);
    // Observed at 160²: 1 of 25429 pixels differs (by 0.0014): the same fragments are shaded with
    // the same inputs, only the depth values differ between the two projections, which can
    // change a depth-test tie. Allowed: 0.2 % of the compared pixels (about 50), a margin of 50×.
    CHECK(differing <= compared / 500);

    // Nothing behind the plane farther than one pixel from the water line.
    const auto stray = [&](const Image2D<float>& img) {
        int n = 0;
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x) {
                if (!(img.at(x, y) < h)) continue;
                bool near_line = false;
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) {
                        const int u = std::clamp(x + dx, 0, size - 1), v = std::clamp(y + dy, 0, size - 1);
                        if (img.at(u, v) >= h) near_line = true;
                    }
                if (!near_line) ++n;
            }
        return n;
    };
    CHECK(stray(ho) == 0);
    CHECK(stray(hd) == 0);
    CHECK(stray(aov(unclipped, "reflection.height")) > 0);  // the check can fail
}

TEST_CASE("the camera below the water flips the plane; the mirrored eye stays on the negative side") {
    const LandscapeSetup s = landscape_setup();
    FrameRequest above, below;
    above.camera = "sheet";
    below.camera = "underwater";
    const auto plane = [&](const FrameRequest& r, const std::string& name) {
        for (const NamedMatrix& m : landscape().matrices(r))
            if (m.name == name) return m.vector;
        FAIL("no " << name);
        return glm::vec4(0.0f);
    };
    const glm::vec4 wa = plane(above, "world_plane"), wb = plane(below, "world_plane");
    CHECK(wa == glm::vec4(0.0f, 1.0f, 0.0f, -s.water_height));
    CHECK(wb == glm::vec4(0.0f, -1.0f, 0.0f, s.water_height));
    CHECK(plane(above, "view_plane").w < 0.0f);
    CHECK(plane(below, "view_plane").w < 0.0f);
    // Oblique clipping below the water keeps the under-water side: no fragment above the water
    // farther than a pixel from the water line.
    const RenderedFrame f = render("reflection-oblique", 128, "underwater");
    const Image2D<float>& ht = aov(f, "reflection.height");
    int above_water = 0, terrain = 0;
    for (float v : ht.texels) {
        if (std::isinf(v)) continue;
        ++terrain;
        above_water += v > s.water_height + 1.0f;
    }
    CHECK(terrain > 0);
    CHECK(above_water == 0);
}

TEST_CASE("every frame renders for every camera") {
    for (const NamedItem& frame : landscape().frames())
        for (const NamedItem& camera : landscape().cameras()) {
            CAPTURE(frame.name);
            CAPTURE(camera.name);
            const RenderedFrame f = render(frame.name, 48, camera.name);
            CHECK(f.color.width == 48);
            bool finite = true;
            for (const glm::vec4& c : f.color.texels) finite = finite && std::isfinite(c.r + c.g + c.b + c.a);
            CHECK(finite);
        }
    CHECK_THROWS_AS(render("no-such-frame", 16), std::invalid_argument);
    CHECK_THROWS_AS(render("final", 16, "no-such-camera"), std::invalid_argument);
}

TEST_CASE("shadow casters whose shadow cannot reach a view are dropped; one that can is kept") {
    // A camera at the origin looking along −z; light shining towards +z (from in front of the
    // camera towards it) and down.
    Camera c;
    c.eye = {0, 0, 0};
    c.target = {0, 0, -1};
    c.near_plane = 1.0f;
    c.far_plane = 100.0f;
    const Frustum fr(c.projection(1.0f) * c.view());
    const glm::vec3 towards_camera = glm::normalize(glm::vec3(0.0f, -0.5f, 1.0f));
    const Bounds behind{{-1, -1, 10}, {1, 1, 20}}, ahead_beyond{{-1, -1, -300}, {1, 1, -200}};
    CHECK_FALSE(fr.shadow_reaches(behind, towards_camera, 0.0f));  // its shadow falls away from the view
    CHECK(fr.shadow_reaches(ahead_beyond, towards_camera, 0.0f));   // beyond far, but its shadow comes in
    CHECK_FALSE(fr.shadow_reaches(ahead_beyond, -towards_camera, 0.0f));
    CHECK(fr.shadow_reaches({{-1, -1, -20}, {1, 1, -10}}, towards_camera, 0.0f));  // inside: always
    // The margin: a box 2.5 units behind the near plane (z = −1) is kept with a margin larger
    // than that distance and dropped with a smaller one.
    const Bounds just_behind{{-1, -1, 1.5f}, {1, 1, 3}};
    CHECK_FALSE(fr.shadow_reaches(just_behind, towards_camera, 1.0f));
    CHECK(fr.shadow_reaches(just_behind, towards_camera, 4.0f));
}

TEST_CASE("EXR channels: path lengths and the water's R, src0, src1 equal the separate frames") {
    // The composite writes them in the same passes, to extra draw buffers; the separate frames
    // write them to draw buffer 0. Same fragments, same shader arithmetic: equal bit for bit.
    const int size = 96;
    const RenderedFrame final_frame = render("final", size);
    for (const char* name : {"terrain.R", "terrain.G", "terrain.B", "reflection.R", "reflection.G", "reflection.B",
                             "path.eye", "path.sun", "path.length", "water.add.R", "water.add.G", "water.add.B",
                             "water.fresnel", "water.mul.R", "water.mul.G", "water.mul.B"}) {
        CAPTURE(name);
        bool found = false;
        for (const auto& [n, img] : final_frame.aovs) found = found || n == name;
        CHECK(found);
    }
    // Path length: the false colour of path.length is the path-length frame wherever the terrain
    // was drawn (path.length ≥ 0; −1 elsewhere: sky and rocket).
    const RenderedFrame path = render("path-length", size);
    const Image2D<float>& length = aov(final_frame, "path.length");
    const Image2D<float>& eye = aov(final_frame, "path.eye");
    const Image2D<float>& sun = aov(final_frame, "path.sun");
    int terrain = 0, under_water = 0, colour_differs = 0, channels_differ = 0;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            channels_differ += aov(path, "path.length").at(x, y) != length.at(x, y);
            if (length.at(x, y) < 0.0f) continue;
            ++terrain;
            under_water += length.at(x, y) > 0.0f;
            colour_differs += glm::vec4(false_colour(length.at(x, y)), 1.0f) != path.color.at(x, y);
            CHECK(length.at(x, y) == eye.at(x, y) + sun.at(x, y));
        }
    CHECK(terrain > size * size / 3);
    CHECK(under_water > size * size / 10);
    CHECK(colour_differs == 0);
    CHECK(channels_differ == 0);
    // The water's inputs: each channel equals its frame's colour (0 where there is no water).
    struct Channel {
        const char* frame;
        const char* names[3];
    };
    for (const Channel& c : {Channel{"fresnel", {"water.fresnel", "water.fresnel", "water.fresnel"}},
                             Channel{"water-add", {"water.add.R", "water.add.G", "water.add.B"}},
                             Channel{"water-mul", {"water.mul.R", "water.mul.G", "water.mul.B"}}}) {
        CAPTURE(c.frame);
        const RenderedFrame f = render(c.frame, size);
        int water = 0, differing = 0;
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x) {
                water += aov(final_frame, "water.mul.G").at(x, y) > 0.0f;
                for (int k = 0; k < 3; ++k) differing += aov(final_frame, c.names[k]).at(x, y) != f.color.at(x, y)[k];
            }
        CHECK(water > size * size / 10);
        CHECK(differing == 0);
    }
}

TEST_CASE("the sheet's direction lookup and the point lookup: the water frames differ only by the waves") {
    // For flat water the two lookups give the same texture coordinate (test_planar_reflection.cpp:
    // the x, y and w of RVP_to_tex·(reflect(d), 0) and of RVP_to_tex·(p, 1) are the same up to
    // rounding). The frames' water has waves (strength 0.06): the direction follows the wave
    // normal, so the reflection ripples, where the point lookup ignores the normal.
    const int size = 128;
    const RenderedFrame point = render("water", size);
    const RenderedFrame direction = render("water-direction", size);
    const Image2D<float>& water = aov(point, "water.mul.G");
    int pixels = 0, differing = 0;
    double sum = 0.0;
    float worst = 0.0f;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const glm::vec3 d = glm::abs(glm::vec3(point.color.at(x, y)) - glm::vec3(direction.color.at(x, y)));
            const float m = std::max({d.r, d.g, d.b});
            if (!(water.at(x, y) > 0.0f)) {
                CHECK(m == 0.0f);  // no water: the lookup is not used
                continue;
            }
            ++pixels;
            sum += m;
            worst = std::max(worst, m);
            differing += m > 1.0f / 255.0f;
        }
    const double mean = sum / pixels;
    MESSAGE("water pixels " << pixels << ": mean difference " << mean << ", worst " << worst << ", " << differing
                            << " differ by more than 1/255");
    CHECK(pixels > size * size / 10);
    CHECK(mean > 0.0);  // the waves do enter the direction lookup
    // Observed at 128²: mean 0.00055 over 3015 water pixels, worst 0.079 (65 pixels differ by more
    // than 1/255): the ripples. Allowed: twice each.
    CHECK(mean < 0.0011);
    CHECK(worst < 0.16f);
}

TEST_CASE("the final frame is bit-identical for 1 and 2 threads") {
    const RenderedFrame a = render("final", 96, "", 1);
    const RenderedFrame b = render("final", 96, "", 2);
    CHECK(a.color.texels == b.color.texels);
    CHECK(a.depth.texels == b.depth.texels);
}

// The scene keeps its passes, render targets and meshes from one frame to the next of the same
// size and thread count (scenes/landscape/landscape_targets.h). Nothing of one frame may show in
// the next: a frame rendered after frames at another size, from another camera, of another kind,
// at another time and without AOVs equals, bit for bit, the same request rendered first by a new
// scene (whose targets are new).
TEST_CASE("kept passes and targets: a frame equals the same frame from a new scene, whatever was rendered before") {
    FrameRequest req;
    req.frame = "final";
    req.width = 72;
    req.height = 56;  // not square: width and height must not be swapped anywhere
    req.time = 0.2;
    req.threads = 2;
    const RenderedFrame reference = make_landscape_scene()->render(req);

    const auto same = [](const RenderedFrame& a, const RenderedFrame& b) {
        bool aovs = a.aovs.size() == b.aovs.size();
        for (std::size_t k = 0; aovs && k < a.aovs.size(); ++k)
            aovs = a.aovs[k].first == b.aovs[k].first && a.aovs[k].second.texels == b.aovs[k].second.texels;
        return a.color.texels == b.color.texels && a.depth.texels == b.depth.texels && aovs;
    };
    const Scene& scene = landscape();
    CHECK(same(scene.render(req), reference));
    CHECK(same(scene.render(req), reference));  // the second frame on the kept passes

    FrameRequest other = req;
    other.width = 64;  // another size: new targets, then back to the first size
    other.height = 64;
    const RenderedFrame small = scene.render(other);
    CHECK(small.color.width == 64);
    CHECK(same(scene.render(req), reference));

    other = req;  // the same size with another camera, frame kind and time
    other.camera = "underwater";
    other.time = 1.5;
    const RenderedFrame under = scene.render(other);
    CHECK_FALSE(under.color.texels == reference.color.texels);  // the check above can fail
    other.camera = "grazing";
    other.frame = "reflection-discard";
    scene.render(other);
    other.frame = "water-mul";
    scene.render(other);
    CHECK(same(scene.render(req), reference));

    // Without AOVs: the passes without the extra draw buffers give the same colour and depth;
    // and the passes with them are still right afterwards.
    FrameRequest plain = req;
    plain.aovs = false;
    const RenderedFrame without = scene.render(plain);
    CHECK(without.aovs.empty());
    CHECK(without.color.texels == reference.color.texels);
    CHECK(without.depth.texels == reference.depth.texels);
    CHECK(same(scene.render(req), reference));

    // Another thread count makes new passes: the frame is still the same.
    FrameRequest one = req;
    one.threads = 1;
    CHECK(same(scene.render(one), reference));
}

// The terrain's lookups take raster/lane_texture.h's vectorised trilinear REPEAT path for eight
// lanes (TerrainSampler fixes the state). It must give the one-fragment textureLod's bits:
// checked over coordinates inside, far outside and below zero, λ from magnification to past the
// last level (every level pair and both single-level cases), the two quads of a Pack at the same
// λ and at different ones (different levels), on the scene's textures (power-of-two sides: the
// masked wrap) and on a small texture with sides 6 × 10 (the modulo).
TEST_CASE("the terrain's lane texture lookup equals the one-fragment lookup bit for bit") {
    const TerrainTextures textures = make_terrain_textures(64);
    Texture2D<glm::vec4> odd;
    odd.levels.emplace_back(6, 10);
    for (int y = 0; y < 10; ++y)
        for (int x = 0; x < 6; ++x) odd.levels[0].at(x, y) = glm::vec4(0.1f * float(x), 0.07f * float(y), 0.3f, 1.0f);
    generate_mipmaps(odd);
    const TerrainSampler sampler = terrain_sampler();
    const Sampler runtime = sampler.runtime();
    const Texture2D<glm::vec4>* all[] = {&textures.grass, &textures.rock, &textures.sand, &textures.waves, &odd};
    for (const Texture2D<glm::vec4>* tex : all) {
        int mismatches = 0, lookups = 0;
        const float q = float(tex->level_count() - 1);
        for (float lambda = -1.0f; lambda <= q + 1.0f; lambda += 0.37f)
            for (const float other : {0.0f, 1.3f})  // quad 1's λ − quad 0's
                for (float s = -37.3f; s < 40.0f; s += 1.93f)
                    for (float t = -21.1f; t < 25.0f; t += 2.71f) {
                        const auto lane_st = [&](int i) {
                            return glm::vec2(s + 0.013f * lambda + 0.37f * float(i), t - 0.021f * lambda - 0.11f * float(i));
                        };
                        const auto lane_lambda = [&](int i) { return quad_of_lane<Pack>(i) == 0 ? lambda : lambda + other; };
                        const PackVec2<Pack> st(make_lanes<Pack>([&](int i) { return lane_st(i).x; }),
                                                make_lanes<Pack>([&](int i) { return lane_st(i).y; }));
                        const PackVec4<Pack> a = texture_lod(*tex, sampler, st, make_lanes<Pack>(lane_lambda));
                        for (int i = 0; i < pack_width; ++i) {
                            const glm::vec4 got = lane(a, i);
                            const glm::vec4 want = texture_lod(*tex, runtime, lane_st(i), lane_lambda(i));
                            mismatches += std::memcmp(&got, &want, sizeof got) != 0;
                            ++lookups;
                        }
                    }
        CHECK(lookups > 100000);
        CHECK(mismatches == 0);
    }
}
