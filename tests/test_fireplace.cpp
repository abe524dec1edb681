// The fireplace scene (scenes/fireplace_scene.*) and its particles (scenes/particles.*):
//   - order: additive terms (fire, α = 0 in the premultiplied draw) commute, alpha blending of
//     differently coloured smoke does not — the reason the sheet's premultiplied blend can mix
//     both in one draw with only the smoke needing the back-to-front sort;
//   - premultiplied alpha reproduces alpha and additive blending (sheet 07 task 2);
//   - the blend-mode panels obey the slides' formulas, pixel by pixel;
//   - determinism (same frame twice, 1 vs 2 threads), animation, and what the figure shows:
//     orange fire, grey smoke.
#include "scenes/fireplace_scene.h"
#include "scenes/particles.h"

#include "pipeline/render_pass.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <random>
#include <string>

using namespace rk;

namespace {

constexpr int test_size = 256;

// The scene's camera, for a square test image.
struct View {
    Camera camera = fireplace_camera();
    glm::mat4 view = camera.view();
    glm::mat4 view_projection = camera.projection(1.0f) * view;

    // Window coordinates (GL's: origin lower left, pixel centres at +½) of a world point.
    glm::ivec2 pixel(glm::vec3 world, int size) const {
        const glm::vec4 clip = view_projection * glm::vec4(world, 1.0f);
        const glm::vec2 ndc = glm::vec2(clip) / clip.w;
        return glm::ivec2((0.5f * ndc + 0.5f) * static_cast<float>(size));
    }
};

const Texture2D<glm::vec4>& puff() {
    static const Texture2D<glm::vec4> texture = make_puff_texture();
    return texture;
}

ParticleFragmentShader shader(ParticleOutput output) {
    return ParticleFragmentShader{&puff(), puff_sampler(), fireplace_smoke_color, output};
}

// Rounds a shader's outputs to multiples of 2^-12. Sums of such numbers below 2^12 are exact in
// float, so additive blending becomes exact arithmetic: any difference between two orders would
// then be the blend unit's, not rounding.
template <class FS>
struct Quantized {
    FS fs;
    template <class L>
    void operator()(const Lanes<ParticleVaryings, L>& in, LaneOut<L>& out) const {
        fs(in, out);
        out.color0 = make_vec4_lanes<L>([&](int i) { return glm::round(lane(out.color0, i) * 4096.0f) / 4096.0f; });
    }
};

// The particles, in the given order, in one draw over a cleared target (depth cleared to 1).
template <class FS>
Image2D<glm::vec4> render_particles(const std::vector<Particle>& particles, const FS& fs, const BlendState& blend,
                                    glm::vec4 clear = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f)) {
    const View v;
    Image2D<glm::vec4> color(test_size, test_size);
    Image2D<float> depth(test_size, test_size, 1.0f);
    RenderPass pass(Framebuffer{&color, &depth});
    pass.clear(clear, 1.0f);
    ParticleBuffers buffers;
    draw_particles(pass, particles, v.view, v.view_projection, fs, blend, buffers);
    pass.finish();
    return color;
}

std::vector<Particle> sorted_particles(int pile, double t = 0.0) {
    std::vector<Particle> p = fireplace_particles(fireplace_piles()[static_cast<std::size_t>(pile)], t);
    sort_back_to_front(p, View{}.view);
    return p;
}

// Fisher–Yates on the elements at `slots`, with a fixed seed.
void shuffle_slots(std::vector<Particle>& p, const std::vector<std::size_t>& slots, unsigned seed) {
    std::mt19937 rng(seed);
    for (std::size_t i = slots.size(); i > 1; --i) {
        const std::size_t j = std::uniform_int_distribution<std::size_t>(0, i - 1)(rng);
        std::swap(p[slots[i - 1]], p[slots[j]]);
    }
}

std::vector<Particle> shuffled(std::vector<Particle> p, unsigned seed) {
    std::vector<std::size_t> all(p.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
    shuffle_slots(p, all, seed);
    return p;
}

// How many particles are not where they were.
int moved(const std::vector<Particle>& a, const std::vector<Particle>& b) {
    int n = 0;
    for (std::size_t i = 0; i < a.size(); ++i) n += std::memcmp(&a[i], &b[i], sizeof(Particle)) != 0;
    return n;
}

bool bit_identical(const Image2D<glm::vec4>& a, const Image2D<glm::vec4>& b) {
    return a.width == b.width && a.height == b.height &&
           std::memcmp(a.texels.data(), b.texels.data(), a.texels.size() * sizeof(glm::vec4)) == 0;
}

struct Difference {
    float max_rgb = 0.0f;  // largest |Δ| of R, G or B
    int pixels = 0;        // pixels whose RGB differ by more than `visible`
};
Difference difference(const Image2D<glm::vec4>& a, const Image2D<glm::vec4>& b, float visible = 1.0f / 255.0f) {
    Difference d;
    for (std::size_t i = 0; i < a.texels.size(); ++i) {
        const glm::vec3 delta = glm::abs(glm::vec3(a.texels[i]) - glm::vec3(b.texels[i]));
        const float m = std::max({delta.r, delta.g, delta.b});
        d.max_rgb = std::max(d.max_rgb, m);
        d.pixels += m > visible;
    }
    return d;
}

float max_rgb(const Image2D<glm::vec4>& a) {
    float m = 0.0f;
    for (const glm::vec4& c : a.texels) m = std::max({m, c.r, c.g, c.b});
    return m;
}

// Mean colour over a square of half-side r around a pixel.
glm::vec3 mean_rgb(const Image2D<glm::vec4>& image, glm::ivec2 centre, int r) {
    glm::dvec3 sum(0.0);
    int n = 0;
    for (int y = centre.y - r; y <= centre.y + r; ++y)
        for (int x = centre.x - r; x <= centre.x + r; ++x) {
            sum += glm::dvec3(glm::vec3(image.at(x, y)));
            ++n;
        }
    return glm::vec3(sum / static_cast<double>(n));
}

float mean_channel(const Image2D<float>& image, glm::ivec2 centre, int r) {
    double sum = 0.0;
    int n = 0;
    for (int y = centre.y - r; y <= centre.y + r; ++y)
        for (int x = centre.x - r; x <= centre.x + r; ++x, ++n) sum += image.at(x, y);
    return static_cast<float>(sum / n);
}

float luminance(glm::vec3 c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }

const Image2D<float>& aov(const RenderedFrame& f, const std::string& name) {
    for (const auto& [n, image] : f.aovs)
        if (n == name) return image;
    FAIL("no AOV " << name);
    throw std::logic_error("unreachable");
}

RenderedFrame render_frame(const std::string& frame, int width, int height, int threads = 0, double time = 0.0) {
    const auto scene = find_scene("fireplace");
    REQUIRE(scene);
    FrameRequest req;
    req.frame = frame;
    req.width = width;
    req.height = height;
    req.threads = threads;
    req.time = time;
    return scene->render(req);
}

}  // namespace

// ---- Order (in)dependence --------------------------------------------------------------------------

TEST_CASE("additive fire commutes: the middle pile in any order gives the same image") {
    const FireplacePile pile = fireplace_piles()[1];
    REQUIRE(pile.fire_count == 1024);
    const std::vector<Particle> sorted = sorted_particles(1);
    const std::vector<Particle> permuted = shuffled(sorted, 1);
    REQUIRE(moved(sorted, permuted) > 1000);

    // With exact arithmetic (outputs on a 2^-12 grid) the two orders give the same bits.
    const Quantized<ParticleFragmentShader> exact{shader(pile.output)};
    const Image2D<glm::vec4> a = render_particles(sorted, exact, pile.blend);
    const Image2D<glm::vec4> b = render_particles(permuted, exact, pile.blend);
    CHECK(max_rgb(a) > 0.3f);  // the fire is there
    CHECK(bit_identical(a, b));

    // With the real shader only float rounding of the sums can differ: a few ulps.
    const Difference d = difference(render_particles(sorted, shader(pile.output), pile.blend),
                                    render_particles(permuted, shader(pile.output), pile.blend));
    MESSAGE("additive fire, unquantised: max |Δ| = " << d.max_rgb);
    CHECK(d.max_rgb < 1e-5f);
    CHECK(d.pixels == 0);
}

TEST_CASE("premultiplied: hot fire (α = 0) commutes — in any order, exactly") {
    const FireplacePile pile = fireplace_piles()[2];
    REQUIRE(pile.blend.dst_factor_rgb == BlendFactor::one_minus_src_alpha);
    std::vector<Particle> hot;
    for (const Particle& p : sorted_particles(2))
        if (p.heat == 1.0f) hot.push_back(p);  // mix(…, (fire·a, 0), 1) has α = 0 exactly
    MESSAGE(hot.size() << " of " << pile.fire_count << " fire particles are at full heat");
    REQUIRE(hot.size() > 200);
    const std::vector<Particle> permuted = shuffled(hot, 2);
    REQUIRE(moved(hot, permuted) > 200);

    const Quantized<ParticleFragmentShader> exact{shader(pile.output)};
    const Image2D<glm::vec4> a = render_particles(hot, exact, pile.blend);
    CHECK(max_rgb(a) > 0.2f);
    CHECK(bit_identical(a, render_particles(permuted, exact, pile.blend)));
}

TEST_CASE("alpha blending does not commute: the left smoke in another order is another image") {
    const FireplacePile pile = fireplace_piles()[0];
    REQUIRE(pile.output == ParticleOutput::smoke_straight);
    const std::vector<Particle> sorted = sorted_particles(0);
    const std::vector<Particle> permuted = shuffled(sorted, 3);
    const glm::vec4 grey(0.5f, 0.5f, 0.5f, 1.0f);

    // The scene's smoke is dark (0.075 × shade), so the order changes it only a little — but by
    // far more than rounding (which is what the additive cases above differ by, ~1e-7).
    const Difference scene = difference(render_particles(sorted, shader(pile.output), pile.blend, grey),
                                        render_particles(permuted, shader(pile.output), pile.blend, grey));
    MESSAGE("alpha-blended smoke, shuffled: max |Δ| = " << scene.max_rgb);
    CHECK(scene.max_rgb > 1e-4f);

    // The same particles as white smoke (shades 0.5 .. 1.5): a visible difference.
    ParticleFragmentShader white = shader(pile.output);
    white.smoke = glm::vec3(1.0f);
    const Difference d = difference(render_particles(sorted, white, pile.blend, grey),
                                    render_particles(permuted, white, pile.blend, grey));
    MESSAGE("white smoke, shuffled: max |Δ| = " << d.max_rgb << ", " << d.pixels << " pixels differ by > 1/255");
    CHECK(d.max_rgb > 0.01f);
    CHECK(d.pixels > 200);
}

TEST_CASE("the mixed premultiplied draw: α = 0 particles commute with each other, the rest does not") {
    const FireplacePile pile = fireplace_piles()[2];
    const std::vector<Particle> sorted = sorted_particles(2);
    REQUIRE(sorted.size() == 256 + 1024);
    const auto is_additive = [](const Particle& p) { return p.heat == 1.0f; };

    // Shuffle the α = 0 particles inside each run of consecutive α = 0 particles: every smoke
    // or cooling particle (α > 0) keeps the same set of particles before it.
    std::vector<Particle> in_runs = sorted;
    for (std::size_t i = 0; i < sorted.size();) {
        std::size_t j = i;
        while (j < sorted.size() && is_additive(sorted[j])) ++j;
        std::vector<std::size_t> run;
        for (std::size_t k = i; k < j; ++k) run.push_back(k);
        shuffle_slots(in_runs, run, static_cast<unsigned>(i));
        i = std::max(j, i + 1);
    }
    const int moved_in_runs = moved(sorted, in_runs);
    MESSAGE(moved_in_runs << " α = 0 particles moved within their runs");
    REQUIRE(moved_in_runs > 50);

    const Image2D<glm::vec4> reference = render_particles(sorted, shader(pile.output), pile.blend);
    const Difference same = difference(reference, render_particles(in_runs, shader(pile.output), pile.blend));
    MESSAGE("α = 0 shuffled within runs: max |Δ| = " << same.max_rgb);
    CHECK(same.max_rgb < 1e-5f);
    CHECK(same.pixels == 0);

    // Shuffling the α > 0 particles among themselves (the α = 0 ones stay put) changes it.
    std::vector<std::size_t> alpha_slots;
    for (std::size_t k = 0; k < sorted.size(); ++k)
        if (!is_additive(sorted[k])) alpha_slots.push_back(k);
    std::vector<Particle> alpha_shuffled = sorted;
    shuffle_slots(alpha_shuffled, alpha_slots, 4);
    const Difference other = difference(reference, render_particles(alpha_shuffled, shader(pile.output), pile.blend));
    MESSAGE("α > 0 shuffled: max |Δ| = " << other.max_rgb << ", " << other.pixels << " pixels differ visibly");
    CHECK(other.max_rgb > 0.01f);
    CHECK(other.pixels > 500);
}

TEST_CASE("premultiplied alpha reproduces alpha blending and additive blending (sheet 07 task 2)") {
    // (rgb·a, a) with (ONE, ONE_MINUS_SRC_ALPHA) is As·Src + (1 − As)·Dst: the same products and
    // sums as (rgb, a) with (SRC_ALPHA, ONE_MINUS_SRC_ALPHA), so the same RGB bits.
    // (rgb·a, 0) with (ONE, ONE_MINUS_SRC_ALPHA) is Src + 1·Dst: additive, bit for bit.
    const glm::vec4 bg(0.2f, 0.3f, 0.4f, 1.0f);
    const auto rgb_identical = [](const Image2D<glm::vec4>& a, const Image2D<glm::vec4>& b) {
        for (std::size_t i = 0; i < a.texels.size(); ++i)
            if (std::memcmp(&a.texels[i], &b.texels[i], 3 * sizeof(float)) != 0) return false;
        return true;
    };
    const std::vector<Particle> smoke = sorted_particles(0);
    const Image2D<glm::vec4> alpha = render_particles(smoke, shader(ParticleOutput::smoke_straight), blend_alpha(), bg);
    CHECK(rgb_identical(alpha, render_particles(smoke, shader(ParticleOutput::premultiplied_smoke),
                                                blend_premultiplied_alpha(), bg)));
    const std::vector<Particle> fire = sorted_particles(1);
    const Image2D<glm::vec4> additive =
        render_particles(fire, shader(ParticleOutput::fire_additive), blend_additive(), bg);
    CHECK(rgb_identical(additive, render_particles(fire, shader(ParticleOutput::premultiplied_fire),
                                                   blend_premultiplied_alpha(), bg)));
    // And the mix is exactly these at its ends: heat 0 is smoke, heat 1 is fire.
    const glm::vec3 s(0.1f, 0.2f, 0.3f);
    CHECK(particle_color(ParticleOutput::premultiplied_mix, 0.37f, 0.0f, s) ==
          particle_color(ParticleOutput::premultiplied_smoke, 0.37f, 0.0f, s));
    CHECK(particle_color(ParticleOutput::premultiplied_mix, 0.37f, 1.0f, s) ==
          particle_color(ParticleOutput::premultiplied_fire, 0.37f, 1.0f, s));
}

// ---- The frames ------------------------------------------------------------------------------

TEST_CASE("the scene is registered with its frames; unknown names are refused") {
    const auto scene = find_scene("fireplace");
    REQUIRE(scene);
    std::vector<std::string> names;
    for (const NamedItem& f : scene->frames()) names.push_back(f.name);
    CHECK(names == std::vector<std::string>{"default", "particle-layer", "panels-alpha", "panels-additive",
                                            "panels-weighted-additive", "panels-premultiplied-additive",
                                            "panels-premultiplied-alpha"});
    FrameRequest bad;
    bad.frame = "no-such-frame";
    CHECK_THROWS_AS(scene->render(bad), std::invalid_argument);
    bad.frame = "default";
    bad.camera = "no-such-camera";
    CHECK_THROWS_AS(scene->render(bad), std::invalid_argument);
}

TEST_CASE("the default frame is deterministic: twice, and with 1 vs 2 threads, bit-identical") {
    const auto start = std::chrono::steady_clock::now();
    const RenderedFrame a = render_frame("default", 512, 512, 2);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    MESSAGE("default frame 512x512, 2 threads: " << ms << " ms (" << a.total().fragments_shaded << " fragments)");
    const RenderedFrame b = render_frame("default", 512, 512, 2);
    const RenderedFrame c = render_frame("default", 512, 512, 1);
    CHECK(bit_identical(a.color, b.color));
    CHECK(bit_identical(a.color, c.color));
    CHECK(std::memcmp(a.depth.texels.data(), c.depth.texels.data(), a.depth.texels.size() * sizeof(float)) == 0);
    REQUIRE(a.aovs.size() == c.aovs.size());
    for (std::size_t i = 0; i < a.aovs.size(); ++i)
        CHECK(std::memcmp(a.aovs[i].second.texels.data(), c.aovs[i].second.texels.data(),
                          a.aovs[i].second.texels.size() * sizeof(float)) == 0);

    const RenderedFrame p1 = render_frame("panels-premultiplied-alpha", 512, 128, 1);
    const RenderedFrame p2 = render_frame("panels-premultiplied-alpha", 512, 128, 2);
    CHECK(bit_identical(p1.color, p2.color));
}

TEST_CASE("FrameRequest::time animates the particles") {
    const RenderedFrame a = render_frame("default", test_size, test_size, 0, 0.0);
    const RenderedFrame b = render_frame("default", test_size, test_size, 0, 0.25);
    const Difference d = difference(a.color, b.color);
    CHECK(d.pixels > 1000);
}

TEST_CASE("what the figure shows: orange fire, grey smoke, both over a near-black background") {
    const int n = test_size;
    const RenderedFrame f = render_frame("default", n, n);
    const View v;
    const glm::vec3 background = mean_rgb(f.color, {n / 2, n - 12}, 8);  // above everything
    const glm::vec3 fire = mean_rgb(f.color, v.pixel({0.0f, 6.0f, 0.0f}, n), 6);
    const glm::vec3 smoke = mean_rgb(f.color, v.pixel({-16.5f, 9.0f, 0.0f}, n), 6);
    const glm::vec3 mixed = mean_rgb(f.color, v.pixel({15.0f, 6.0f, 0.0f}, n), 6);
    MESSAGE("background " << luminance(background) << ", fire (" << fire.r << ", " << fire.g << ", " << fire.b
                          << "), smoke (" << smoke.r << ", " << smoke.g << ", " << smoke.b << "), mixed (" << mixed.r
                          << ", " << mixed.g << ", " << mixed.b << ")");
    CHECK(luminance(background) < 0.003f);
    // Fire: far brighter than the background, and orange: R > G > B, R several times G.
    CHECK(luminance(fire) > 50.0f * luminance(background));
    CHECK(fire.r > 3.0f * fire.g);
    CHECK(fire.g > 5.0f * fire.b);
    // Smoke: brighter than the background, and grey: the channels within 15 % of each other.
    CHECK(luminance(smoke) > 5.0f * luminance(background));
    CHECK(std::max({smoke.r, smoke.g, smoke.b}) < 1.15f * std::min({smoke.r, smoke.g, smoke.b}));
    // Smoke and fire: orange, but dimmed and greyed by the smoke compared with the pure fire.
    CHECK(mixed.r > mixed.g);
    CHECK(mixed.r < fire.r);
    CHECK(mixed.b / mixed.r > fire.b / fire.r);

}

TEST_CASE("the particle layer composited over the opaque frame is the default frame (Porter-Duff over)") {
    const int n = test_size;
    const RenderedFrame fires = render_frame("default", n, n);
    const RenderedFrame layer = render_frame("particle-layer", n, n);
    const Image2D<float>&r = aov(layer, "opaque.R"), &g = aov(layer, "opaque.G"), &b = aov(layer, "opaque.B");
    float worst = 0.0f;
    for (std::size_t i = 0; i < fires.color.texels.size(); ++i) {
        const glm::vec4 l = layer.color.texels[i];
        const glm::vec3 over = glm::vec3(l) + (1.0f - l.a) * glm::vec3(r.texels[i], g.texels[i], b.texels[i]);
        const glm::vec3 err = glm::abs(over - glm::vec3(fires.color.texels[i]));
        worst = std::max({worst, err.r, err.g, err.b});
    }
    MESSAGE("|layer over opaque − default| ≤ " << worst);
    CHECK(worst < 1e-5f);
    // The depth buffer is the opaque one in both (particles never write depth).
    CHECK(std::memcmp(fires.depth.texels.data(), layer.depth.texels.data(),
                      fires.depth.texels.size() * sizeof(float)) == 0);
    // The layer's alpha is coverage: the smoke covers, the additive fire covers nothing.
    const View v;
    const auto alpha_at = [&](glm::vec3 world) {
        Image2D<float> a(n, n);
        for (std::size_t i = 0; i < a.texels.size(); ++i) a.texels[i] = layer.color.texels[i].a;
        return mean_channel(a, v.pixel(world, n), 6);
    };
    CHECK(alpha_at({-16.5f, 9.0f, 0.0f}) > 0.2f);
    CHECK(alpha_at({0.0f, 6.0f, 0.0f}) < 0.01f);
}

TEST_CASE("each blend-mode panel's final colour is the slide's formula of its source and destination") {
    struct Mode {
        const char* frame;
        // Final colour from source S (rgb), source alpha A and destination D, per the slide.
        glm::dvec3 (*final_color)(glm::dvec3 S, double A, glm::dvec3 D);
    };
    const Mode modes[] = {
        {"panels-alpha", [](glm::dvec3 S, double A, glm::dvec3 D) { return A * S + (1.0 - A) * D; }},
        {"panels-additive", [](glm::dvec3 S, double, glm::dvec3 D) { return S + D; }},
        {"panels-weighted-additive", [](glm::dvec3 S, double A, glm::dvec3 D) { return A * S + D; }},
        {"panels-premultiplied-additive", [](glm::dvec3 S, double, glm::dvec3 D) { return S + D; }},
        {"panels-premultiplied-alpha", [](glm::dvec3 S, double A, glm::dvec3 D) { return S + (1.0 - A) * D; }},
    };
    for (const Mode& m : modes) {
        const std::string frame = m.frame;
        CAPTURE(frame);
        const RenderedFrame f = render_frame(m.frame, 512, 128);
        const Image2D<float>&sr = aov(f, "source.R"), &sg = aov(f, "source.G"), &sb = aov(f, "source.B"),
                      &sa = aov(f, "source.A"), &dr = aov(f, "destination.R"), &dg = aov(f, "destination.G"),
                      &db = aov(f, "destination.B");
        int pixels = 0, changed = 0, unchanged = 0;
        double worst = 0.0;
        for (int y = 0; y < f.color.height; ++y)
            for (int x = 0; x < f.color.width; ++x) {
                const glm::dvec3 D(dr.at(x, y), dg.at(x, y), db.at(x, y));
                if (D == glm::dvec3(0.0)) continue;  // not the final-colour panel
                ++pixels;
                const glm::dvec3 S(sr.at(x, y), sg.at(x, y), sb.at(x, y));
                const glm::dvec3 want = m.final_color(S, sa.at(x, y), D);
                const glm::dvec3 got(glm::vec3(f.color.at(x, y)));
                const glm::dvec3 err = glm::abs(got - want);
                worst = std::max({worst, err.r, err.g, err.b});
                const double change = std::max({std::abs(got.r - D.r), std::abs(got.g - D.g), std::abs(got.b - D.b)});
                changed += change > 0.05;
                unchanged += change == 0.0;
            }
        MESSAGE(frame << ": " << pixels << " pixels, worst |final − formula| = " << worst << ", " << changed
                        << " changed by > 0.05, " << unchanged << " unchanged");
        CHECK(pixels > 90 * 90);
        CHECK(worst < 1e-5);
        CHECK(changed > pixels / 10);    // the sprite shows …
        CHECK(unchanged > pixels / 20);  // … and outside the puff it leaves the destination exactly as it was
    }
}

TEST_CASE("the panels' sources: additive reads an RGB texture (A = 1); premultiplied alpha mixes both kinds") {
    const RenderedFrame add = render_frame("panels-additive", 512, 128);
    const Image2D<float>& add_a = aov(add, "source.A");
    const Image2D<float>& add_d = aov(add, "destination.R");
    for (std::size_t i = 0; i < add_a.texels.size(); ++i)
        if (add_d.texels[i] != 0.0f) REQUIRE(add_a.texels[i] == 1.0f);

    const RenderedFrame pm = render_frame("panels-premultiplied-alpha", 512, 128);
    const Image2D<float>& a = aov(pm, "source.A");
    const Image2D<float>& r = aov(pm, "source.R");
    const Image2D<float>& d = aov(pm, "destination.R");
    int additive = 0, over = 0;
    for (std::size_t i = 0; i < a.texels.size(); ++i) {
        if (d.texels[i] == 0.0f) continue;
        additive += a.texels[i] == 0.0f && r.texels[i] > 0.2f;  // hot core: (C·A, 0)
        over += a.texels[i] > 0.3f;                             // smoky rim: (S·A, A)
    }
    MESSAGE("premultiplied-alpha sprite: " << additive << " additive pixels, " << over << " alpha pixels");
    CHECK(additive > 200);
    CHECK(over > 200);

    // Weighted additive, As·Src + Dst, and premultiplied additive, (Src·As) + Dst: the same
    // product and the same sum, so the same final colour, bit for bit.
    const RenderedFrame weighted = render_frame("panels-weighted-additive", 512, 128);
    const RenderedFrame premultiplied = render_frame("panels-premultiplied-additive", 512, 128);
    const Image2D<float>& dst = aov(weighted, "destination.R");
    int compared = 0, equal = 0;
    for (std::size_t i = 0; i < dst.texels.size(); ++i) {
        if (dst.texels[i] == 0.0f) continue;  // only the final-colour panel
        ++compared;
        equal += std::memcmp(&weighted.color.texels[i], &premultiplied.color.texels[i], 3 * sizeof(float)) == 0;
    }
    CHECK(compared > 90 * 90);
    CHECK(equal == compared);
}
