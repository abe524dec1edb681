// The depth-comparison sampler (raster/shadow_sampler.*) against OpenGL: sampler2DShadow on a
// GL_DEPTH_COMPONENT32F texture with TEXTURE_COMPARE_MODE = COMPARE_REF_TO_TEXTURE, through the
// oracle (Mesa llvmpipe). GL 4.5 §8.23.1 defines the comparison per texel; with LINEAR the result
// is "proportional to the number of comparison passes" — llvmpipe compares the four texels of
// the bilinear footprint and weights the 0/1 results, which is what rasterkit does, so the
// results must be equal exactly on dyadic coordinates.
#include "raster/shadow_sampler.h"

#include "mirror_draw.h"  // compare_from_gl, gl()
#include "random_draws.h"

#include <doctest/doctest.h>

#include <random>
#include <string>
#include <vector>

using namespace rk;
using namespace rk::test;
using oracle::GlSample;
using oracle::GlTexture;
using oracle::TexelFormat;

namespace {

constexpr unsigned gl_nearest = 0x2600, gl_linear = 0x2601;
constexpr unsigned gl_repeat = 0x2901, gl_clamp_to_edge = 0x812F, gl_clamp_to_border = 0x812D;
constexpr unsigned gl_compare_funcs[8] = {0x0200, 0x0201, 0x0202, 0x0203, 0x0204, 0x0205, 0x0206, 0x0207};
const char* const compare_names[8] = {"NEVER", "LESS", "EQUAL", "LEQUAL", "GREATER", "NOTEQUAL", "GEQUAL", "ALWAYS"};

Wrap wrap_from_gl(unsigned e) {
    switch (e) {
        case gl_repeat: return Wrap::repeat;
        case gl_clamp_to_edge: return Wrap::clamp_to_edge;
        case gl_clamp_to_border: return Wrap::clamp_to_border;
    }
    throw std::invalid_argument("wrap mode not used here");
}

// The same depth texture as an Image2D (rasterkit) and a GlTexture (the oracle).
struct DepthTexture {
    Image2D<float> image;
    GlTexture gl;
};

DepthTexture depth_texture(int w, int h, const std::vector<float>& texels, unsigned filter, unsigned wrap,
                           unsigned compare_func, float border = 1.0f) {
    DepthTexture t;
    t.image = Image2D<float>(w, h);
    t.image.texels.assign(texels.begin(), texels.end());
    t.gl.format = TexelFormat::depth32f;
    t.gl.width = w;
    t.gl.height = h;
    t.gl.levels.resize(1);
    for (float d : texels) t.gl.levels[0].push_back({d, 0, 0, 0});
    t.gl.min_filter = t.gl.mag_filter = filter;
    t.gl.wrap_s = t.gl.wrap_t = wrap;
    t.gl.border_color = {border, border, border, border};
    t.gl.compare = true;
    t.gl.compare_func = compare_func;
    return t;
}

ShadowSampler sampler_for(const GlTexture& t) {
    ShadowSampler s;
    s.filter = t.min_filter == gl_linear ? Filter::linear : Filter::nearest;
    s.wrap_s = wrap_from_gl(t.wrap_s);
    s.wrap_t = wrap_from_gl(t.wrap_t);
    s.compare_func = compare_from_gl(t.compare_func);
    s.border_depth = t.border_color.r;
    return s;
}

GlSample shadow_lookup(glm::vec2 st, float ref) {
    GlSample s;
    s.kind = GlSample::Kind::shadow;
    s.uv = st;
    s.ref = ref;
    return s;
}

// Every lookup through rasterkit and through GL; returns the number of results that differ.
int count_mismatches(const DepthTexture& t, const std::vector<GlSample>& lookups) {
    const std::vector<glm::vec4> g = gl().sample(t.gl, lookups);
    const ShadowSampler s = sampler_for(t.gl);
    int wrong = 0;
    for (std::size_t i = 0; i < lookups.size(); ++i) {
        const float r = texture_shadow(t.image, s, glm::vec3(lookups[i].uv, lookups[i].ref));
        if (r != g[i].r) {
            if (wrong < 5)
                MESSAGE("lookup (" << lookups[i].uv.x << ", " << lookups[i].uv.y << ") ref " << lookups[i].ref
                                   << ": rasterkit " << r << ", GL " << g[i].r);
            ++wrong;
        }
    }
    return wrong;
}

// A 4×4 texture of dyadic depths k/16 (k = 1 … 16, shuffled), so no two neighbours are equal.
std::vector<float> dyadic_texels() {
    std::vector<float> t;
    for (int k = 0; k < 16; ++k) t.push_back(static_cast<float>((k * 7) % 16 + 1) / 16.0f);
    return t;
}

}  // namespace

TEST_CASE("shadow compare: the eight functions of §8.23.1, D_ref below, equal to and above D_t") {
    // Hand-checked table for D_t = 0.5: (D_ref = 0.25, 0.5, 0.75).
    const float expected[8][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0},
                                  {0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}};
    const float refs[3] = {0.25f, 0.5f, 0.75f};
    for (int f = 0; f < 8; ++f)
        for (int k = 0; k < 3; ++k) {
            CAPTURE(compare_names[f]);
            CAPTURE(refs[k]);
            CHECK(shadow_compare(compare_from_gl(gl_compare_funcs[f]), refs[k], 0.5f) == expected[f][k]);
        }
}

TEST_CASE("shadow sampler vs GL: every compare function, NEAREST, dyadic references incl. D_ref = D_t") {
    const std::vector<float> texels = dyadic_texels();
    for (int f = 0; f < 8; ++f) {
        CAPTURE(compare_names[f]);
        const DepthTexture t = depth_texture(4, 4, texels, gl_nearest, gl_clamp_to_border, gl_compare_funcs[f]);
        std::vector<GlSample> lookups;
        int equal_refs = 0;
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < 4; ++i) {
                // Anywhere inside texel (i, j): its centre and two dyadic points off-centre.
                for (glm::vec2 in : {glm::vec2(0.5f), glm::vec2(0.125f, 0.875f), glm::vec2(0.9375f, 0.0625f)}) {
                    const glm::vec2 st = (glm::vec2(i, j) + in) / 4.0f;
                    const float d = texels[static_cast<std::size_t>(j * 4 + i)];
                    for (float ref : {d - 1.0f / 64.0f, d, d + 1.0f / 64.0f}) {
                        lookups.push_back(shadow_lookup(st, ref));
                        equal_refs += ref == d;
                    }
                }
            }
        REQUIRE(equal_refs == 48);
        CHECK(count_mismatches(t, lookups) == 0);
    }
}

TEST_CASE("shadow sampler vs GL: LINEAR compares four texels, then weights them (0.2, 0.4, 0.6, 0.8; ref 0.5)") {
    // Texels (bottom row) 0.2 0.4, (top row) 0.6 0.8. With LEQUAL and D_ref = 0.5 the bottom
    // row fails and the top row passes: the result is Σ w·cmp = w(0,1) + w(1,1) = β (the
    // vertical weight) — a fraction, not 0 or 1. Filtering the depths first and comparing once
    // would give 0 or 1.
    const std::vector<float> texels = {0.2f, 0.4f, 0.6f, 0.8f};
    for (unsigned func : {gl_compare_funcs[3], gl_compare_funcs[4]}) {  // LEQUAL, GREATER
        CAPTURE(func);
        const DepthTexture t = depth_texture(2, 2, texels, gl_linear, gl_clamp_to_edge, func);
        const ShadowSampler s = sampler_for(t.gl);
        std::vector<GlSample> lookups;
        std::vector<double> expected;
        // Dyadic (α, β) inside the square of the four texel centres: u − ½ = α, v − ½ = β.
        for (double alpha : {0.0, 0.25, 0.5, 0.75, 0.875})
            for (double beta : {0.125, 0.25, 0.5, 0.625, 1.0}) {
                const glm::vec2 st(static_cast<float>((alpha + 0.5) / 2.0), static_cast<float>((beta + 0.5) / 2.0));
                lookups.push_back(shadow_lookup(st, 0.5f));
                double e = 0.0;
                const double w[4] = {(1 - alpha) * (1 - beta), alpha * (1 - beta), (1 - alpha) * beta, alpha * beta};
                for (int k = 0; k < 4; ++k) e += w[k] * shadow_compare(s.compare_func, 0.5f, texels[k]);
                expected.push_back(e);
            }
        const std::vector<glm::vec4> g = gl().sample(t.gl, lookups);
        int fractional = 0;
        for (std::size_t i = 0; i < lookups.size(); ++i) {
            CAPTURE(lookups[i].uv.x);
            CAPTURE(lookups[i].uv.y);
            const float r = texture_shadow(t.image, s, glm::vec3(lookups[i].uv, 0.5f));
            CHECK(static_cast<double>(r) == expected[i]);
            CHECK(g[i].r == r);
            fractional += r > 0.0f && r < 1.0f;
        }
        CHECK(fractional >= 15);  // β ∈ (0, 1) for 20 of the 25 points
    }
}

TEST_CASE("shadow sampler vs GL: clamp to border with border depth 1 lights everything outside the map") {
    const std::vector<float> texels = dyadic_texels();
    for (float border : {1.0f, 0.0f})
        for (unsigned filter : {gl_nearest, gl_linear}) {
            CAPTURE(border);
            CAPTURE(filter);
            const DepthTexture t =
                depth_texture(4, 4, texels, filter, gl_clamp_to_border, gl_compare_funcs[3], border);
            const ShadowSampler s = sampler_for(t.gl);
            std::vector<GlSample> lookups;
            // Far outside, and straddling the edges (LINEAR mixes border and edge texels).
            for (glm::vec2 st : {glm::vec2(-0.5f, 0.5f), glm::vec2(1.5f, 0.25f), glm::vec2(0.375f, -2.0f),
                                 glm::vec2(0.625f, 1.0625f), glm::vec2(0.0f, 0.5f), glm::vec2(1.0f, 1.0f),
                                 glm::vec2(-0.0625f, 0.8125f)})
                for (float ref : {0.5f, 1.0f}) lookups.push_back(shadow_lookup(st, ref));
            CHECK(count_mismatches(t, lookups) == 0);
            // Far outside the map, a reference ≤ 1 compares against the border: lit iff border = 1.
            CHECK(texture_shadow(t.image, s, {-0.5f, 0.5f, 0.999f}) == border);
            CHECK(texture_shadow(t.image, s, {0.5f, 3.0f, 0.25f}) == border);
        }
}

TEST_CASE("shadow sampler vs GL: random lookups, every wrap mode, NEAREST and LINEAR") {
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> texel(1, 64);
    std::vector<float> texels;
    for (int k = 0; k < 8 * 8; ++k) texels.push_back(static_cast<float>(texel(rng)) / 64.0f);
    // Dyadic coordinates (multiples of 1/256 of the map) and references (multiples of 1/64,
    // often equal to a texel).
    std::uniform_int_distribution<int> coord(-300, 556), ref(0, 64);
    for (unsigned wrap : {gl_repeat, gl_clamp_to_edge, gl_clamp_to_border})
        for (unsigned filter : {gl_nearest, gl_linear})
            for (unsigned func : {gl_compare_funcs[1], gl_compare_funcs[3], gl_compare_funcs[5], gl_compare_funcs[6]}) {
                CAPTURE(wrap);
                CAPTURE(filter);
                CAPTURE(func);
                const DepthTexture t = depth_texture(8, 8, texels, filter, wrap, func, 0.75f);
                std::vector<GlSample> lookups;
                for (int n = 0; n < 300; ++n) {
                    const float r = ref(rng) / 64.0f;  // drawn before the coordinates (random_draws.h)
                    lookups.push_back(shadow_lookup({coord(rng) / 256.0f, coord(rng) / 256.0f}, r));
                }
                CHECK(count_mismatches(t, lookups) == 0);
            }
}

TEST_CASE("PCF: 1 is one NEAREST compare, 2 one LINEAR compare, n ≥ 3 the mean of n×n texel compares") {
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> depth(0.0f, 1.0f);
    Image2D<float> map(16, 16);
    for (float& d : map.texels) d = depth(rng);
    ShadowSampler s;  // LEQUAL, border 1
    std::uniform_real_distribution<float> coord(-0.1f, 1.1f), ref(0.0f, 1.0f);
    for (int n = 0; n < 500; ++n) {
        const float r = ref(rng);  // drawn before the coordinates (random_draws.h)
        const glm::vec3 str(random_vec<2>(coord, rng), r);
        ShadowSampler nearest = s, linear = s;
        nearest.filter = Filter::nearest;
        linear.filter = Filter::linear;
        CHECK(shadow_pcf(map, s, str, 1) == texture_shadow(map, nearest, str));
        CHECK(shadow_pcf(map, linear, str, 1) == texture_shadow(map, nearest, str));  // n selects the filter
        CHECK(shadow_pcf(map, s, str, 2) == texture_shadow(map, linear, str));
        // n = 3, 5: count the texels (i0 + di, j0 + dj) around the texel (i0, j0) holding (s, t)
        // — integer texel arithmetic, independent of the implementation's float offsets.
        const int i0 = static_cast<int>(std::floor(str.x * 16.0f)), j0 = static_cast<int>(std::floor(str.y * 16.0f));
        for (int size : {3, 5}) {
            CAPTURE(size);
            int passed = 0;
            for (int dj = -size / 2; dj <= size / 2; ++dj)
                for (int di = -size / 2; di <= size / 2; ++di) {
                    const int i = i0 + di, j = j0 + dj;
                    const bool inside = i >= 0 && j >= 0 && i < 16 && j < 16;
                    passed += str.z <= (inside ? map.at(i, j) : 1.0f);
                }
            CHECK(shadow_pcf(map, s, str, size) == doctest::Approx(passed / float(size * size)).epsilon(1e-6));
        }
    }
}

TEST_CASE("PCF: a straight shadow edge becomes a ramp n texels wide") {
    // Left half of the map at depth 0.25 (a caster), right half 1 (nothing); receiver at 0.5.
    Image2D<float> map(32, 32, 1.0f);
    for (int j = 0; j < 32; ++j)
        for (int i = 0; i < 16; ++i) map.at(i, j) = 0.25f;
    ShadowSampler s;
    s.wrap_s = s.wrap_t = Wrap::clamp_to_edge;  // the map's own edges are not shadow edges
    for (int n : {1, 3, 5}) {
        CAPTURE(n);
        int partial = 0;
        float previous = 0.0f;
        for (int i = 0; i < 32; ++i) {
            const float v = shadow_pcf(map, s, {(i + 0.5f) / 32.0f, 0.5f, 0.5f}, n);
            CHECK(v >= previous);  // monotonic across the edge
            previous = v;
            partial += v > 0.0f && v < 1.0f;
        }
        CHECK(partial == n - 1);  // texel centres strictly inside the ramp
    }
}
