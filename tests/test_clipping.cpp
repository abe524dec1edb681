// Homogeneous clipping against OpenGL (llvmpipe) and against the analytic attribute values.
// Interior coverage must match GL exactly; where a clipped edge makes new vertices, coverage
// may differ within one pixel of an edge (GL implementations clip differently — llvmpipe
// uses a guard band — and the new vertices snap differently).
#include "analytic.h"
#include "mirror_draw.h"
#include "raster/clip.h"
#include "random_draws.h"

#include <doctest/doctest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <limits>
#include <random>

using namespace rk;
using namespace rk::test;

namespace {

struct ClipCaseResult {
    int interior_mismatches = 0;
    int edge_mismatches = 0;
    double worst_attribute_error = 0.0;
    int covered = 0;
};

// Renders the draw with both, compares coverage (alpha = 1 marks covered) and checks the
// interpolated colour of every triangle-covered pixel against the analytic value.
ClipCaseResult run_clip_case(const GlDraw& d, int w, int h) {
    const GlFrameSpec spec{w, h};
    const GlFrame g = gl().render(spec, {d});
    const GlFrame r = render_rk(spec, {d});
    ClipCaseResult res;
    const auto gl_covered = [&](int x, int y) { return g.color_at(x, y).a != 0.0f; };
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const bool rc = r.color_at(x, y).a != 0.0f, gc = gl_covered(x, y);
            if (rc != gc) (near_boundary(x, y, w, h, gl_covered) ? res.edge_mismatches : res.interior_mismatches)++;
            if (!rc) continue;
            ++res.covered;
            // Which triangle? Each has its own alpha tag (alpha = 1 + index/64); analytic value:
            const int tri = static_cast<int>(std::lround((r.color_at(x, y).a - 1.0f) * 64.0f));
            const GlVertex* v = &d.vertices[static_cast<std::size_t>(3 * tri)];
            const glm::dvec2 n = ndc_of_pixel(x, y, w, h);
            const auto lambda = clip_barycentrics(v[0].position, v[1].position, v[2].position, n.x, n.y);
            REQUIRE(lambda.has_value());
            for (int k = 0; k < 3; ++k) {
                const double expect =
                    (*lambda)[0] * v[0].color0[k] + (*lambda)[1] * v[1].color0[k] + (*lambda)[2] * v[2].color0[k];
                res.worst_attribute_error =
                    std::max(res.worst_attribute_error, std::abs(expect - double(r.color_at(x, y)[k])));
            }
        }
    return res;
}

GlVertex tagged(glm::vec4 p, glm::vec3 color, int triangle) {
    return vertex(p, glm::vec4(color, 1.0f + triangle / 64.0f));
}

glm::vec3 random_color(std::mt19937& rng) {
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    return {u(rng), u(rng), u(rng)};
}

}  // namespace

TEST_CASE("triangles with one, two or three vertices outside each clip plane") {
    std::mt19937 rng(1234);
    std::uniform_real_distribution<float> inside(-0.8f, 0.8f), wdist(0.5f, 3.0f);
    int cases = 0, exact = 0, worst_edge = 0;
    double worst_attr = 0;
    for (int plane = 0; plane < 6; ++plane)
        for (int outside = 1; outside <= 3; ++outside)
            for (float far : {1.6f, 30000.0f}) {
                GlDraw d;
                for (int tri = 0; tri < 4; ++tri)
                    for (int k = 0; k < 3; ++k) {
                        const float w = wdist(rng);
                        glm::vec4 p(random_vec<3>(inside, rng) * w, w);
                        if (k < outside) p[plane / 2] = (plane % 2 ? 1.0f : -1.0f) * far * w * (1.0f + 0.1f * tri);
                        d.vertices.push_back(tagged(p, random_color(rng), tri));
                    }
                const ClipCaseResult r = run_clip_case(d, 64, 64);
                CAPTURE(plane);
                CAPTURE(outside);
                CAPTURE(far);
                CHECK(r.interior_mismatches == 0);
                CHECK(r.edge_mismatches <= 8);
                CHECK(r.worst_attribute_error < 1e-5);
                if (outside == 3) CHECK(r.covered == 0);
                ++cases;
                exact += r.edge_mismatches == 0 && r.interior_mismatches == 0;
                worst_edge = std::max(worst_edge, r.edge_mismatches);
                worst_attr = std::max(worst_attr, r.worst_attribute_error);
            }
    MESSAGE("clip-plane cases: " << exact << " of " << cases << " identical to GL; worst: " << worst_edge
                                 << " edge pixels, attribute error " << worst_attr);
}

TEST_CASE("vertices with w near zero and behind the eye") {
    std::mt19937 rng(55);
    for (float w_small : {1e-3f, 1e-6f, 0.0f, -0.5f}) {
        GlDraw d;
        d.vertices.push_back(tagged({0.3f, 0.2f, 0.5f, w_small}, random_color(rng), 0));
        d.vertices.push_back(tagged({-0.5f, -0.5f, 0.0f, 1.0f}, random_color(rng), 0));
        d.vertices.push_back(tagged({0.6f, -0.4f, 0.2f, 1.0f}, random_color(rng), 0));
        const ClipCaseResult r = run_clip_case(d, 64, 64);
        CAPTURE(w_small);
        CHECK(r.interior_mismatches == 0);
        CHECK(r.edge_mismatches <= 8);
        CHECK(r.worst_attribute_error < 1e-5);
    }
}

TEST_CASE("a huge triangle covering the viewport") {
    GlDraw d;
    d.vertices.push_back(tagged({-30000.0f, -30000.0f, 0.0f, 1.0f}, {1, 0, 0}, 0));
    d.vertices.push_back(tagged({30000.0f, -30000.0f, 0.0f, 1.0f}, {0, 1, 0}, 0));
    d.vertices.push_back(tagged({0.0f, 30000.0f, 0.0f, 1.0f}, {0, 0, 1}, 0));
    const ClipCaseResult r = run_clip_case(d, 64, 64);
    CHECK(r.covered == 64 * 64);
    CHECK(r.interior_mismatches == 0);
    CHECK(r.edge_mismatches == 0);
    CHECK(r.worst_attribute_error < 1e-5);
}

TEST_CASE("triangles crossing the near plane in perspective") {
    // A ground-like quad under a perspective camera that runs from in front of the camera to
    // behind it: the near plane cuts it.
    const glm::mat4 proj = glm::perspective(glm::radians(60.0f), 1.0f, 0.5f, 20.0f);
    const glm::vec3 corners[4] = {{-4, -1, 3}, {4, -1, 3}, {4, -1, -15}, {-4, -1, -15}};
    GlDraw d;
    const int quad[6] = {0, 1, 2, 0, 2, 3};
    for (int i = 0; i < 6; ++i)
        d.vertices.push_back(tagged(proj * glm::vec4(corners[quad[i]], 1.0f),
                                    glm::vec3(quad[i] & 1, (quad[i] >> 1) & 1, 0.5f), i / 3));
    const ClipCaseResult r = run_clip_case(d, 64, 64);
    CHECK(r.covered > 1000);
    CHECK(r.interior_mismatches == 0);
    CHECK(r.edge_mismatches <= 8);
    CHECK(r.worst_attribute_error < 1e-5);
    MESSAGE("near-plane quad: " << r.edge_mismatches << " edge pixels differ, attribute error "
                                << r.worst_attribute_error);
}

TEST_CASE("user clip planes (gl_ClipDistance)") {
    std::mt19937 rng(8);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    for (int planes = 1; planes <= 8; ++planes) {
        GlDraw d;
        d.clip_distances = planes;
        std::vector<glm::vec4> eq;
        for (int i = 0; i < planes; ++i) eq.push_back({u(rng), u(rng), 0.0f, 0.6f});  // keeps the centre
        for (int tri = 0; tri < 3; ++tri)
            for (int k = 0; k < 3; ++k) {
                const float w = 1.0f + 0.5f * k;
                const glm::vec3 color = random_color(rng);  // drawn before the position (random_draws.h)
                GlVertex v = tagged({u(rng) * w, u(rng) * w, u(rng) * 0.5f * w, w}, color, tri);
                for (int i = 0; i < planes; ++i) v.clip_distance[i] = glm::dot(eq[i], v.position);
                d.vertices.push_back(v);
            }
        const ClipCaseResult r = run_clip_case(d, 64, 64);
        CAPTURE(planes);
        CHECK(r.interior_mismatches == 0);
        CHECK(r.edge_mismatches <= 12);
        CHECK(r.worst_attribute_error < 1e-5);
    }
}

TEST_CASE("a NaN or infinite clip distance or position drops the primitive") {
    const float bad[] = {std::nanf(""), std::numeric_limits<float>::infinity()};
    for (float b : bad)
        for (int where = 0; where < 2; ++where) {
            GlDraw d;
            d.clip_distances = 1;
            for (int k = 0; k < 3; ++k) {
                GlVertex v = tagged({k == 1 ? 0.9f : -0.9f, k == 2 ? 0.9f : -0.9f, 0.0f, 1.0f}, {1, 1, 1}, 0);
                v.clip_distance[0] = 1.0f;
                if (k == 1) (where ? v.position.x : v.clip_distance[0]) = b;
                d.vertices.push_back(v);
            }
            const GlFrame r = render_rk(GlFrameSpec{32, 32}, {d});
            int covered = 0;
            for (const glm::vec4& c : r.color) covered += c.a != 0.0f;
            CHECK(covered == 0);
        }
}

TEST_CASE("depth clamp leaves no hole where the near and far planes would cut") {
    const glm::mat4 proj = glm::perspective(glm::radians(60.0f), 1.0f, 2.0f, 6.0f);
    // A wall tilted through both the near (z = −2) and the far (z = −6) plane.
    const glm::vec3 corners[4] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -9}, {-1, 1, -9}};
    GlDraw d;
    d.depth_clamp = true;
    const int quad[6] = {0, 1, 2, 0, 2, 3};
    for (int i = 0; i < 6; ++i) d.vertices.push_back(tagged(proj * glm::vec4(corners[quad[i]], 1.0f), {1, 1, 1}, i / 3));
    const GlFrameSpec spec{64, 64};
    const GlFrame g = gl().render(spec, {d});
    const GlFrame r = render_rk(spec, {d});
    GlDraw unclamped = d;
    unclamped.depth_clamp = false;
    const GlFrame r_cut = render_rk(spec, {unclamped});
    int covered = 0, covered_cut = 0, mismatches = 0, depth_out_of_range = 0;
    for (int i = 0; i < 64 * 64; ++i) {
        covered += r.color[i].a != 0.0f;
        covered_cut += r_cut.color[i].a != 0.0f;
        mismatches += (r.color[i].a != 0.0f) != (g.color[i].a != 0.0f);
        if (r.color[i].a != 0.0f) depth_out_of_range += r.depth[i] < 0.0f || r.depth[i] > 1.0f;
    }
    CHECK(covered > covered_cut + 200);  // the clamp really kept what clipping removes
    CHECK(mismatches == 0);
    CHECK(depth_out_of_range == 0);
    // No hole: every row between the quad's first and last covered row is one solid run.
    for (int y = 0; y < 64; ++y) {
        int first = -1, last = -1, count = 0;
        for (int x = 0; x < 64; ++x)
            if (r.color_at(x, y).a != 0.0f) {
                if (first < 0) first = x;
                last = x;
                ++count;
            }
        if (first >= 0) CHECK(count == last - first + 1);
    }
}

TEST_CASE("clip_triangle: watertight cut points and flat varyings from the provoking vertex") {
    ClipConfig cfg;
    cfg.varying_count = 2;
    cfg.flat_mask = 0b10;
    ClipVertex a{}, b{}, c{};
    a.position = {-2.0f, 0.0f, 0.0f, 1.0f};
    b.position = {0.5f, 0.5f, 0.0f, 1.0f};
    c.position = {0.5f, -0.5f, 0.0f, 1.0f};
    a.varyings[0] = 0.0f, b.varyings[0] = 1.0f, c.varyings[0] = 2.0f;
    a.varyings[1] = 10.0f, b.varyings[1] = 11.0f, c.varyings[1] = 12.0f;
    ClipVertex p1[max_clipped_vertices], p2[max_clipped_vertices];
    const int n1 = clip_triangle(a, b, c, 2, cfg, p1);
    const int n2 = clip_triangle(b, a, c, 2, cfg, p2);  // same edges, other order
    REQUIRE(n1 == 4);
    REQUIRE(n2 == 4);
    // The cut points of edge a–b are bit-identical in both.
    int shared = 0;
    for (int i = 0; i < n1; ++i)
        for (int j = 0; j < n2; ++j) shared += p1[i].position == p2[j].position;
    CHECK(shared == 4);
    for (int i = 0; i < n1; ++i) {
        CHECK(p1[i].position.x >= -p1[i].position.w);
        CHECK(p1[i].varyings[1] == 12.0f);  // flat: the provoking (last) vertex's value
    }
}

TEST_CASE("clip_triangle: the cut is computed from the end nearer the plane (exact at ±1e6, as GL's clipper)") {
    // A triangle reaching a million units past every side of the view volume, w = 1: clipped,
    // it is the whole square [−1, 1]². The edge from (1e6, −1e6) to (−1e6, −1e6) crosses x = −w at
    // t ≈ ½ from either end; from the inside end t = 0.50000048 rounds in [½, 1) and the cut
    // lands at x = −0.9375 (2 pixels inside a 64-wide viewport), from the nearer outside end
    // t = 0.49999949 rounds in [¼, ½), with half the ulp, and the cut is x = −1 exactly.
    ClipConfig cfg;
    ClipVertex a{}, b{}, c{};
    a.position = {-1e6f, -1e6f, 0.0f, 1.0f};
    b.position = {1e6f, -1e6f, 0.0f, 1.0f};
    c.position = {0.0f, 1e6f, 0.0f, 1.0f};
    ClipVertex out[max_clipped_vertices];
    const int n = clip_triangle(a, b, c, 2, cfg, out);
    REQUIRE(n >= 4);
    float lo_x = 2.0f, hi_x = -2.0f, lo_y = 2.0f, hi_y = -2.0f;
    for (int i = 0; i < n; ++i) {
        lo_x = std::min(lo_x, out[i].position.x / out[i].position.w);
        hi_x = std::max(hi_x, out[i].position.x / out[i].position.w);
        lo_y = std::min(lo_y, out[i].position.y / out[i].position.w);
        hi_y = std::max(hi_y, out[i].position.y / out[i].position.w);
    }
    CHECK(lo_x == -1.0f);
    CHECK(hi_x == 1.0f);
    CHECK(lo_y == -1.0f);
    CHECK(hi_y == 1.0f);
}
