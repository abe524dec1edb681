// The raster-stages scene's figures show what the pipeline does, so what they show is checked
// here against independent computations: the fill rule draws every pixel centre on a shared
// edge exactly once, and the helper lanes are exactly the uncovered pixels of the 2×2 quads
// that hold a covered one.
#include "scenes/raster_stages_scene.h"

#include <doctest/doctest.h>

#include <cmath>

using namespace rk;

namespace {

// Twice a pixel centre's coordinates are integers: exact tests on the fan's edges.
long twice(float v) { return std::lround(2.0f * v); }

bool strictly_inside_segment(glm::vec2 p, glm::vec2 a, glm::vec2 b) {
    const long px = twice(p.x), py = twice(p.y), ax = twice(a.x), ay = twice(a.y), bx = twice(b.x), by = twice(b.y);
    if ((bx - ax) * (py - ay) - (by - ay) * (px - ax) != 0) return false;
    const long t = (px - ax) * (bx - ax) + (py - ay) * (by - ay), len2 = (bx - ax) * (bx - ax) + (by - ay) * (by - ay);
    return 0 < t && t < len2;
}

}  // namespace

TEST_CASE("fill rule figure: centres on the fan's shared edges are drawn exactly once, none twice") {
    const std::vector<glm::vec2> fan = fill_rule_triangles();
    const Image2D<float> count = fill_rule_counts();
    REQUIRE(count.width == fill_w);
    // A spoke: the edge from the centre vertex (every triangle's first) to a rim vertex; it is
    // shared by two triangles, so its centres must be drawn by exactly one of them.
    int on_spokes = 0;
    for (int y = 0; y < fill_h; ++y)
        for (int x = 0; x < fill_w; ++x) {
            const glm::vec2 p(x + 0.5f, y + 0.5f);
            CAPTURE(x);
            CAPTURE(y);
            CHECK(count.at(x, y) <= 1.0f);  // no pixel drawn twice
            bool spoke = false;
            for (std::size_t i = 0; i < fan.size(); i += 3)
                spoke = spoke || strictly_inside_segment(p, fan[i], fan[i + 1]);
            if (spoke) {
                ++on_spokes;
                CHECK(count.at(x, y) == 1.0f);
            }
        }
    CHECK(count.at(6, 4) == 1.0f);  // the vertex all seven triangles share
    MESSAGE(on_spokes << " pixel centres lie inside the fan's shared edges");
    CHECK(on_spokes >= 10);  // the figure has something to show (the fan was built for it)
}

TEST_CASE("quads figure: helper lanes are the uncovered pixels of quads with a covered pixel") {
    const std::array<glm::vec2, 3> t = quads_triangle();
    const Image2D<float> lanes = quad_lanes();
    REQUIRE(lanes.width == quad_w);
    // Coverage in double from the unsnapped vertices (counter-clockwise): valid as an oracle
    // because no centre lies within snapping distance of an edge (checked below): snapping to
    // 1/256 px moves a vertex by at most 1/512 px per axis, so an edge by at most √2/512 px.
    Image2D<int> covered(quad_w, quad_h, 0);
    double closest = 1e9;
    for (int y = 0; y < quad_h; ++y)
        for (int x = 0; x < quad_w; ++x) {
            bool in = true;
            for (int e = 0; e < 3; ++e) {
                const glm::dvec2 a(t[e]), b(t[(e + 1) % 3]), p(x + 0.5, y + 0.5);
                const double d = ((b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x)) / glm::length(b - a);
                closest = std::min(closest, std::abs(d));
                in = in && d > 0.0;
            }
            covered.at(x, y) = in;
        }
    REQUIRE(closest > std::sqrt(2.0) / 512.0);  // observed 0.0063 px
    int live = 0, helpers = 0;
    for (int y = 0; y < quad_h; ++y)
        for (int x = 0; x < quad_w; ++x) {
            const int qx = x & ~1, qy = y & ~1;
            const bool quad_live =
                covered.at(qx, qy) || covered.at(qx + 1, qy) || covered.at(qx, qy + 1) || covered.at(qx + 1, qy + 1);
            const float expected = covered.at(x, y) ? 1.0f : quad_live ? 2.0f : 0.0f;
            CAPTURE(x);
            CAPTURE(y);
            CHECK(lanes.at(x, y) == expected);
            live += expected == 1.0f;
            helpers += expected == 2.0f;
        }
    MESSAGE(live << " covered lanes, " << helpers << " helper lanes");
    CHECK(helpers > 0);
}

TEST_CASE("raster-stages scene: every frame renders with captions; bad names are errors") {
    const auto scene = find_scene("raster-stages");
    REQUIRE(scene);
    for (const NamedItem& frame : scene->frames()) {
        CAPTURE(frame.name);
        FrameRequest req;
        req.frame = frame.name;
        req.width = req.height = 128;
        const RenderedFrame f = scene->render(req);
        CHECK(f.color.width == 128);
        CHECK(!f.labels.empty());
        for (const FrameLabel& l : f.labels) CHECK((l.x >= 0 && l.y >= 0 && l.x < 128 && l.y < 128));
    }
    FrameRequest bad;
    bad.frame = "nope";
    CHECK_THROWS_AS(scene->render(bad), std::invalid_argument);
    bad.frame = "tiles";
    bad.camera = "nope";
    CHECK_THROWS_AS(scene->render(bad), std::invalid_argument);
}
