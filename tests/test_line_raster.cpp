// Point and line rasterization (raster/line_raster.h): GL 4.5's diamond-exit rule for width-1
// lines (§14.5.1) and size-1 points (§14.4), checked on their invariants and diffed against
// llvmpipe through the OpenGL oracle (tests/oracle).
#include "raster/line_raster.h"

#include "oracle/gl_oracle.h"

#include <doctest/doctest.h>

#include <map>
#include <random>
#include <set>
#include <utility>

using namespace rk;

namespace {

using Pixels = std::set<std::pair<int, int>>;

Pixels line_pixels(glm::vec2 a, glm::vec2 b, int size = 64) {
    Pixels out;
    rasterize_line(a, b, size, size, [&](int x, int y, float) {
        CHECK(out.insert({x, y}).second);  // no fragment twice
    });
    return out;
}

Pixels gl_pixels(const std::vector<oracle::GlVertex>& vertices, unsigned primitive, int size = 64) {
    oracle::GlFrameSpec spec;
    spec.width = spec.height = size;
    oracle::GlDraw draw;
    draw.vertices = vertices;
    draw.primitive = primitive;
    const oracle::GlFrame frame = oracle::GlOracle::instance().render(spec, {draw});
    Pixels out;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x)
            if (frame.color_at(x, y).a > 0.0f) out.insert({x, y});
    return out;
}

// A window position as the clip-space vertex that lands on it in a size² viewport (w = 1).
oracle::GlVertex at_window(glm::vec2 p, int size = 64) {
    oracle::GlVertex v;
    v.position = glm::vec4(p / float(size) * 2.0f - 1.0f, 0.0f, 1.0f);
    return v;
}

// Whether pixel p is a tie for the diamond-exit rule: the snapped segment's nearest approach to
// the diamond's edge, or one of its ends, within one subpixel step (1/256 pixel) of |x − x_c| + |y − y_c| = ½. GL
// leaves such ties to the implementation's precision (§14.5.1 perturbs by an ε of its choosing;
// llvmpipe steps in fixed point), so a difference there is not a difference of rule.
bool near_tie(glm::vec2 a, glm::vec2 b, std::pair<int, int> p) {
    const glm::dvec2 sa(snap_to_subpixel(a.x), snap_to_subpixel(a.y)), sb(snap_to_subpixel(b.x), snap_to_subpixel(b.y));
    const glm::dvec2 c(p.first + 0.5, p.second + 0.5), d = sb - sa;
    const auto f = [&](double t) {
        const glm::dvec2 q = sa + t * d - c;
        return std::fabs(q.x) + std::fabs(q.y);
    };
    // f is convex and piecewise linear in t: its minimum is at an end or where x or y crosses c.
    double lowest = std::min(f(0.0), f(1.0));
    for (int k = 0; k < 2; ++k)
        if (d[k] != 0.0) {
            const double t = (c[k] - sa[k]) / d[k];
            if (t > 0.0 && t < 1.0) lowest = std::min(lowest, f(t));
        }
    const double tolerance = 1.0 / 256.0;
    return std::fabs(lowest - 0.5) < tolerance || std::fabs(f(0.0) - 0.5) < tolerance ||
           std::fabs(f(1.0) - 0.5) < tolerance;
}

}  // namespace

TEST_CASE("an x-major line produces one fragment per pixel column; a y-major one per row") {
    std::mt19937 rng(21);
    std::uniform_real_distribution<float> coordinate(1.0f, 63.0f);
    for (int k = 0; k < 500; ++k) {
        const glm::vec2 a(coordinate(rng), coordinate(rng)), b(coordinate(rng), coordinate(rng));
        const Pixels pixels = line_pixels(a, b);
        const bool x_major = std::fabs(b.x - a.x) >= std::fabs(b.y - a.y);
        std::map<int, int> per_column;
        for (const auto& [x, y] : pixels) ++per_column[x_major ? x : y];
        for (const auto& [column, count] : per_column) CHECK(count == 1);
        // As many columns as the column centre lines (x = k + ½) that the segment crosses between
        // its snapped ends, give or take the end columns: one more where it starts inside a
        // diamond it leaves before the first crossing, one fewer where it ends inside the diamond
        // of the last crossing.
        const double from = x_major ? snap_to_subpixel(a.x) : snap_to_subpixel(a.y);
        const double to = x_major ? snap_to_subpixel(b.x) : snap_to_subpixel(b.y);
        int crossings = 0;
        for (int column = 0; column < 64; ++column)
            crossings += column + 0.5 > std::min(from, to) && column + 0.5 < std::max(from, to);
        CHECK(std::abs(int(pixels.size()) - crossings) <= 1);
        if (!per_column.empty()) CHECK(per_column.rbegin()->first - per_column.begin()->first + 1 == int(pixels.size()));
    }
}

TEST_CASE("diamond exit: a segment between pixel centres produces its start pixel, not its end pixel") {
    // From the centre of (3, 5) to the centre of (11, 8): x-major, 8 columns, 3..10.
    const Pixels pixels = line_pixels({3.5f, 5.5f}, {11.5f, 8.5f});
    CHECK(pixels.size() == 8);
    CHECK(pixels.count({3, 5}) == 1);
    CHECK(pixels.count({11, 8}) == 0);
    // Reversed, the other end is in and the first out.
    const Pixels back = line_pixels({11.5f, 8.5f}, {3.5f, 5.5f});
    CHECK(back.size() == 8);
    CHECK(back.count({11, 8}) == 1);
    CHECK(back.count({3, 5}) == 0);
    // A strip's segments share end points without drawing them twice (the rule's purpose).
    const Pixels next = line_pixels({11.5f, 8.5f}, {20.5f, 2.5f});
    for (const auto& p : next) CHECK(pixels.count(p) == 0);
    // A segment that starts and ends inside one diamond produces nothing.
    CHECK(line_pixels({7.4f, 7.5f}, {7.6f, 7.5f}).empty());
}

TEST_CASE("a point of size 1 produces the one pixel whose centre its square contains") {
    for (glm::vec2 p : {glm::vec2(3.2f, 9.9f), glm::vec2(0.01f, 63.99f), glm::vec2(40.5f, 7.5f)}) {
        Pixels pixels;
        rasterize_point(p, 1.0f, 64, 64, [&](int x, int y) { pixels.insert({x, y}); });
        CHECK(pixels == Pixels{{int(std::floor(p.x)), int(std::floor(p.y))}});
    }
    Pixels three;  // size 3 at a pixel centre: the 3×3 block around it
    rasterize_point({10.5f, 10.5f}, 3.0f, 64, 64, [&](int x, int y) { three.insert({x, y}); });
    CHECK(three.size() == 9);
    CHECK(three.count({9, 9}) == 1);
    CHECK(three.count({11, 11}) == 1);
}

TEST_CASE("a segment is clipped to the view volume, its parameters kept") {
    glm::vec4 a(-3.0f, 0.0f, 0.0f, 1.0f), b(1.0f, 0.0f, 0.0f, 1.0f);
    float t0, t1;
    REQUIRE(clip_segment(a, b, t0, t1));
    CHECK(t0 == doctest::Approx(0.5f));
    CHECK(t1 == 1.0f);
    CHECK(a.x == doctest::Approx(-1.0f));
    glm::vec4 c(0.0f, 0.0f, -2.0f, 1.0f), d(0.0f, 0.0f, -3.0f, 1.0f);  // wholly in front of the near plane
    CHECK_FALSE(clip_segment(c, d, t0, t1));
}

TEST_CASE("oracle: random lines and points cover llvmpipe's pixels") {
    std::mt19937 rng(4);
    std::uniform_real_distribution<float> coordinate(0.5f, 63.5f);
    int lines = 0, differing_lines = 0, differing_pixels = 0, ties = 0;
    for (int k = 0; k < 200; ++k) {
        const glm::vec2 a(coordinate(rng), coordinate(rng)), b(coordinate(rng), coordinate(rng));
        const Pixels ours = line_pixels(a, b), gl = gl_pixels({at_window(a), at_window(b)}, 0x0001 /* GL_LINES */);
        ++lines;
        int differing = 0;
        for (const auto& p : ours) differing += gl.count(p) == 0 && !near_tie(a, b, p);
        for (const auto& p : gl) differing += ours.count(p) == 0 && !near_tie(a, b, p);
        for (const auto& p : ours) ties += gl.count(p) == 0 && near_tie(a, b, p);
        for (const auto& p : gl) ties += ours.count(p) == 0 && near_tie(a, b, p);
        differing_lines += differing > 0;
        differing_pixels += differing;
    }
    MESSAGE(differing_lines, " of ", lines, " random lines differ from llvmpipe beyond ties, ", differing_pixels,
            " pixels in all; ", ties, " pixels differ at near-ties");
    CHECK(differing_pixels == 0);

    int differing_points = 0;
    std::vector<oracle::GlVertex> points;
    Pixels ours;
    for (int k = 0; k < 100; ++k) {
        const glm::vec2 p(coordinate(rng), coordinate(rng));
        points.push_back(at_window(p));
        rasterize_point(p, 1.0f, 64, 64, [&](int x, int y) { ours.insert({x, y}); });
    }
    const Pixels gl = gl_pixels(points, 0x0000 /* GL_POINTS */);
    for (const auto& p : ours) differing_points += gl.count(p) == 0;
    for (const auto& p : gl) differing_points += ours.count(p) == 0;
    CHECK(differing_points == 0);
}
