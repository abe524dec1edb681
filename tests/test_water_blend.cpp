// The water surface: Schlick's Fresnel factor (pipeline/techniques/fresnel.h) and the dual-source
// blend (ONE, SRC1_COLOR) that adds the reflection and multiplies the transmitted terrain colour,
// against OpenGL on an RGBA32F target.
#include "mirror_draw.h"
#include "pipeline/techniques/fresnel.h"
#include "random_draws.h"

#include <doctest/doctest.h>

#include <cmath>
#include <random>

using namespace rk;
using namespace rk::test;

TEST_CASE("Schlick's Fresnel factor: R0 head-on, 1 at grazing incidence, monotonic between") {
    CHECK(schlick_fresnel(1.0f, water_fresnel_r0) == water_fresnel_r0);
    CHECK(schlick_fresnel(0.0f, water_fresnel_r0) == 1.0f);
    CHECK(schlick_fresnel(-0.3f, water_fresnel_r0) == 1.0f);  // clamped: a normal turned away
    CHECK(schlick_fresnel(1.7f, water_fresnel_r0) == water_fresnel_r0);
    // At 60° (cos = ½): R0 + (1 − R0)/32, exact in float for R0 = 1/64.
    CHECK(schlick_fresnel(0.5f, 1.0f / 64.0f) == 1.0f / 64.0f + (63.0f / 64.0f) / 32.0f);
    float last = 2.0f;
    double worst = 0.0;
    for (int i = 0; i <= 1000; ++i) {
        const float cos_theta = i / 1000.0f;
        const float r = schlick_fresnel(cos_theta, water_fresnel_r0);
        CHECK(r <= last);
        const double r0 = double(water_fresnel_r0);
        worst = std::max(worst, std::abs(r - (r0 + (1.0 - r0) * std::pow(1.0 - double(cos_theta), 5.0))));
        last = r;
    }
    MESSAGE("worst difference from the double-precision formula: " << worst);
    CHECK(worst < 5e-7);  // observed 1.8e-7 (3 ulp, near R = 1); margin ×2.7
}

TEST_CASE("dual-source water blend (ONE, SRC1_COLOR) against GL, float-exact on dyadic values") {
    // Terrain colours already in the framebuffer, then the water on top of part of it:
    //     result = 1·add_color + mul_color·dst,  add = R·reflected, mul = (1 − R)·transmission.
    // With R = k/64, reflected and transmission j/256 and dst i/256 every product and the sum
    // are exact in float, so GL and rasterkit must agree bit for bit, and with the formula.
    std::mt19937 rng(61);
    std::uniform_int_distribution<int> r64(0, 64), c256(0, 256), hdr(0, 1024);
    const auto k = [](int n, float d) { return static_cast<float>(n) / d; };
    const int n = 8;  // an 8×8 grid of quads, each with its own values
    GlDraw terrain, water;
    terrain.interpolation = water.interpolation = oracle::Interpolation::flat;
    water.blend = true;
    water.dual_source = true;
    water.src_rgb = water.src_alpha = 1;       // GL_ONE
    water.dst_rgb = water.dst_alpha = 0x88F9;  // GL_SRC1_COLOR
    struct Cell {
        glm::vec4 dst, add, mul;
    };
    std::vector<Cell> cells;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const float x0 = -1.0f + 2.0f * i / n, y0 = -1.0f + 2.0f * j / n, x1 = x0 + 2.0f / n, y1 = y0 + 2.0f / n;
            const glm::vec4 q[4] = {{x0, y0, 0, 1}, {x1, y0, 0, 1}, {x1, y1, 0, 1}, {x0, y1, 0, 1}};
            Cell c;
            c.dst = glm::vec4(random_vec<3>([&] { return k(hdr(rng), 256); }), 1.0f);  // HDR terrain
            const float R = k(r64(rng), 64);
            const glm::vec3 reflected = random_vec<3>([&] { return k(hdr(rng), 256); });
            const glm::vec3 transmission = random_vec<3>([&] { return k(c256(rng), 256); });
            c.add = glm::vec4(R * reflected, 0.0f);
            c.mul = glm::vec4((1.0f - R) * transmission, 1.0f);  // alpha: keep the destination's
            cells.push_back(c);
            for (int v : {0, 1, 2, 0, 2, 3}) {
                terrain.vertices.push_back(vertex(q[v], c.dst));
                GlVertex w = vertex(q[v], c.add);
                w.color1 = c.mul;
                water.vertices.push_back(w);
            }
        }
    const GlFrameSpec spec{64, 64};
    const GlFrame g = gl().render(spec, {terrain, water});
    const GlFrame r = render_rk(spec, {terrain, water});
    CHECK(count_color_mismatches(r, g) == 0);
    INFO(describe_mismatches(r, g));
    int formula_mismatches = 0;
    for (int y = 0; y < spec.height; ++y)
        for (int x = 0; x < spec.width; ++x) {
            const Cell& c = cells[static_cast<std::size_t>((y * n / spec.height) * n + x * n / spec.width)];
            formula_mismatches += r.color_at(x, y) != c.add + c.mul * c.dst;
        }
    CHECK(formula_mismatches == 0);
    MESSAGE(cells.size() << " cells, " << spec.width * spec.height << " px compared with GL and with add + mul·dst");
}
