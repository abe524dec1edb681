// rasterkit explain (tools/pixel_history.h, pipeline/pixel_trace.h): the explained pixel is the
// rendered one, the traced render is the frame, the fragments listed are all there are, and the
// course's per-pixel decisions (acne, dual-source water, oblique clipping) show in the history.
#include "pipeline/render_pass.h"
#include "raster/blend.h"
#include "scenes/scene.h"
#include "tools/pixel_history.h"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>
#include <optional>
#include <random>
#include <set>
#include <string>

using namespace rk;
using rk::cli::PixelHistory;

namespace {

constexpr int size = 96;

std::function<RenderedFrame()> scene_frame(const std::string& scene, const std::string& frame, int w = size,
                                           int h = size) {
    return [=] {
        const std::unique_ptr<Scene> s = find_scene(scene);
        FrameRequest r;
        r.frame = frame;
        r.width = w;
        r.height = h;
        r.aovs = false;
        return s->render(r);
    };
}

bool same_bits(const glm::vec4& a, const glm::vec4& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool same_image(const Image2D<glm::vec4>& a, const Image2D<glm::vec4>& b) {
    return a.width == b.width && a.height == b.height &&
           std::memcmp(a.texels.data(), b.texels.data(), a.texels.size() * sizeof(glm::vec4)) == 0;
}

std::vector<FragmentRecord> fragments_of(const PixelHistory& h, int pass, int target) {
    std::vector<FragmentRecord> out;
    for (const FragmentRecord& f : h.trace->fragments())
        if (f.pass == pass && f.target == target) out.push_back(f);
    return out;
}

const DrawRecord& draw_of(const PixelHistory& h, const FragmentRecord& f) {
    for (const DrawRecord& d : h.trace->draws())
        if (d.pass == f.pass && d.draw == f.draw) return d;
    FAIL("no draw record");
    return h.trace->draws().front();
}

// The last of these fragments that wrote colour.
std::optional<FragmentRecord> last_written(const std::vector<FragmentRecord>& fs) {
    std::optional<FragmentRecord> last;
    for (const FragmentRecord& f : fs)
        if (f.color_written) last = f;
    return last;
}

// Frames whose colour is made after the passes, not a pass's colour attachment: the fireplace's
// side-by-side panels (each panel its own small pass) and the visualisations of a depth buffer.
const std::set<std::string> composited = {
    "fireplace/panels-alpha",          "fireplace/panels-additive",         "fireplace/panels-weighted-additive",
    "fireplace/panels-premultiplied-additive", "fireplace/panels-premultiplied-alpha",
    "landscape/reflection-depth-standard",     "landscape/reflection-depth-oblique"};

// Calls f(x, y, colour in a, colour in b) at the pixels (image coordinates, every `step`-th of the
// lower two thirds) where frames a and b of a scene differ, until f has returned true three times;
// returns how often it did.
template <class F>
int at_differing_pixels(const std::string& scene, const std::string& a, const std::string& b, int w, int step, F&& f) {
    const RenderedFrame fa = scene_frame(scene, a, w, w)(), fb = scene_frame(scene, b, w, w)();
    int n = 0;
    for (int y = w / 3; y < w && n < 3; y += step)
        for (int x = step / 2; x < w && n < 3; x += step) {
            const glm::vec4 ca = fa.color.at(x, w - 1 - y), cb = fb.color.at(x, w - 1 - y);
            if (!same_bits(ca, cb) && f(x, y, ca, cb)) ++n;
        }
    return n;
}

}  // namespace

TEST_CASE("explain: for random pixels of every scene and frame, the explained colour is the rendered pixel") {
    std::mt19937 rng(20);
    std::uniform_int_distribution<int> coord(0, size - 1);
    int direct = 0, total = 0, written = 0;
    std::set<std::string> not_direct;
    for (const std::string& scene : builtin_scene_names()) {
        for (const NamedItem& frame : find_scene(scene)->frames()) {
            const std::string name = scene + "/" + frame.name;
            CAPTURE(name);
            const auto render = scene_frame(scene, frame.name);
            const RenderedFrame normal = render();
            for (int k = 0; k < 2; ++k) {
                const int x = coord(rng), y = coord(rng);
                CAPTURE(x);
                CAPTURE(y);
                const PixelHistory h = cli::explain_pixel(render, name, size, size, x, y);
                // The traced render is the frame, bit for bit (the traced instantiations change nothing).
                CHECK(same_image(h.frame.color, normal.color));
                ++total;
                if (h.final_pass < 0) {
                    not_direct.insert(name);
                    continue;
                }
                if (!h.direct) {
                    not_direct.insert(name);
                    continue;
                }
                ++direct;
                CHECK(same_bits(h.final_color, normal.color.at(x, size - 1 - y)));
                // The history is complete: the last fragment written in that pass left the colour the
                // attachment holds after it.
                if (const std::optional<FragmentRecord> f = last_written(fragments_of(h, h.final_pass, 0))) {
                    CHECK(same_bits(f->after, h.final_color));
                    ++written;
                }
            }
        }
    }
    // Every frame that is not a composite is explained to its last bit.
    for (const std::string& n : not_direct) {
        CAPTURE(n);
        CHECK(composited.count(n) == 1);
    }
    MESSAGE(direct << " of " << total << " pixels explained to the frame's colour, " << written
                   << " of them by a fragment of their final pass");
    CHECK(direct > total / 2);
    CHECK(written > direct / 2);
}

namespace {

struct CountVertex {
    glm::vec4 position;
};
struct CountVS {
    using Varyings = NoVaryings;
    void operator()(const CountVertex& v, VertexOut<NoVaryings>& out) const { out.position = v.position; }
};
// Adds 1 to red per fragment: with (ONE, ONE) the colour counts the fragments.
struct CountFS {
    template <class L>
    void operator()(const Lanes<NoVaryings, L>&, LaneOut<L>& out) const {
        out.color0 = Vec4<L>(L(1.0f), L(0.0f), L(0.0f), L(0.0f));
    }
};

std::vector<CountVertex> random_triangles(std::mt19937& rng, int n) {
    std::uniform_real_distribution<float> u(-1.6f, 1.6f), z(-1.5f, 1.5f), w(0.5f, 1.5f);
    std::vector<CountVertex> v;
    for (int i = 0; i < 3 * n; ++i) {
        const float ww = w(rng);
        v.push_back({glm::vec4(u(rng) * ww, u(rng) * ww, z(rng) * ww, ww)});  // some cross near/far: clipped
    }
    return v;
}

}  // namespace

TEST_CASE("explain: the fragments listed are the depth complexity a counting render measures") {
    constexpr int n = 24;
    std::mt19937 rng(7);
    const std::vector<CountVertex> tris = random_triangles(rng, 60);
    for (CullFace cull : {CullFace::none, CullFace::back}) {
        RenderState st;
        st.raster.cull = cull;
        st.blend.enabled = true;  // (ONE, ONE), GL_FUNC_ADD
        st.blend.dst_factor_rgb = st.blend.dst_factor_alpha = BlendFactor::one;
        Image2D<glm::vec4> count(n, n);
        const auto render = [&] {
            RenderPass pass(Framebuffer{&count, nullptr}, 2);
            pass.clear_color(glm::vec4(0.0f));
            pass.draw(std::span<const CountVertex>(tris), {}, CountVS{}, CountFS{}, st);
            pass.finish();
            RenderedFrame f;
            f.color = count;
            f.passes.push_back({"count", pass.stats()});
            return f;
        };
        const RenderedFrame counted = render();
        std::uint64_t listed_total = 0;
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) {
                const PixelHistory h = cli::explain_pixel(render, "count", n, n, x, y);
                const std::size_t listed = fragments_of(h, 0, 0).size();
                CAPTURE(x);
                CAPTURE(y);
                CHECK(float(listed) == counted.color.at(x, n - 1 - y).r);
                listed_total += listed;
                // Each fragment comes from a primitive the geometry stage listed as covering the centre.
                for (const FragmentRecord& f : fragments_of(h, 0, 0)) {
                    bool found = false;
                    for (const PrimitiveRecord& p : h.trace->primitives())
                        found = found || (p.primitive == f.primitive && p.covers_centre && p.outcome == "rasterized");
                    CHECK(found);
                }
            }
        CHECK(listed_total == counted.passes[0].stats.fragments_shaded);
        CHECK(listed_total > 0);
    }
}

TEST_CASE("explain: a shadow-acne pixel shows the light pass's depth closer than the receiver by less than the bias") {
    constexpr int w = 128;
    const int explained = at_differing_pixels("shadow", "acne", "bias", w, 3, [&](int x, int y, const glm::vec4& acne,
                                                                             const glm::vec4& biased) {
            if (!(acne.r < biased.r)) return false;  // darker without bias: acne
            const PixelHistory a = cli::explain_pixel(scene_frame("shadow", "acne", w, w), "acne", w, w, x, y);
            const PixelHistory b = cli::explain_pixel(scene_frame("shadow", "bias", w, w), "bias", w, w, x, y);
            const std::optional<FragmentRecord> fa = last_written(fragments_of(a, a.final_pass, 0));
            const std::optional<FragmentRecord> fb = last_written(fragments_of(b, b.final_pass, 0));
            if (!fa || !fb || fa->lookups.empty() || fb->lookups.empty()) return false;
            if (fa->primitive != fb->primitive || fa->draw != fb->draw) return false;  // the same receiver
            CAPTURE(x);
            CAPTURE(y);
            const LookupEvent& la = fa->lookups.front();
            const LookupEvent& lb = fb->lookups.front();
            const float bias = la.d_ref - lb.d_ref;  // what the bias frame subtracts at this receiver
            CHECK(std::abs(bias - 0.003f) < 1e-6f);  // the frame's constant bias (D_ref's rounding)
            // A texel the unbiased lookup failed and the biased one passed: the light saw the
            // receiver itself, a little closer than its reference — by less than the bias.
            bool false_shadow = false;
            for (std::size_t i = 0; i < la.texels.size() && i < lb.texels.size(); ++i) {
                const TexelRead& t = la.texels[i];
                REQUIRE(t.texel == lb.texels[i].texel);
                CHECK(t.value.x == lb.texels[i].value.x);  // the same light pass
                if (t.passed == 0.0f && lb.texels[i].passed == 1.0f) {
                    const float gap = la.d_ref - t.value.x;
                    CHECK(gap > 0.0f);
                    CHECK(gap < bias);
                    false_shadow = true;
                    // The light pass's texel is traced: a fragment of a depth-only pass wrote D_t there.
                    bool writer = false;
                    for (std::size_t k = 0; k < a.trace->targets().size(); ++k) {
                        const TraceTarget& tt = a.trace->targets()[k];
                        if (!tt.depth_only || tt.x != t.texel.x || tt.y != t.texel.y) continue;
                        for (const FragmentRecord& f : a.trace->fragments())
                            writer = writer || (f.target == int(k) && f.depth_passed && f.z == t.value.x);
                    }
                    CHECK(writer);
                }
            }
            CHECK(false_shadow);
            return true;
        });
    CHECK(explained > 0);
}

TEST_CASE("explain: a water pixel shows both dual-source colours and the (ONE, SRC1_COLOR) blend") {
    constexpr int w = 128;
    int found = 0;
    for (int y = w - 8; y > w / 2 && found == 0; y -= 6) {
        const PixelHistory h = cli::explain_pixel(scene_frame("landscape", "final", w, w), "final", w, w, w / 2, y);
        for (const FragmentRecord& f : h.trace->fragments()) {
            if (f.target != 0 || !f.color_written) continue;
            const DrawRecord& d = draw_of(h, f);
            if (d.label.find("Water") == std::string::npos) continue;
            CAPTURE(y);
            CHECK(d.state.blend.enabled);
            CHECK(d.state.blend.src_factor_rgb == BlendFactor::one);
            CHECK(d.state.blend.dst_factor_rgb == BlendFactor::src1_color);
            CHECK(cli::blend_calls(d.state.blend).find("glBlendFuncSeparate(GL_ONE, GL_SRC1_COLOR") !=
                  std::string::npos);
            // Both source colours are recorded: GL's equation of them and the colour before gives the
            // colour after, bit for bit.
            CHECK(same_bits(blend_float(d.state.blend, f.color0, f.color1, f.before), f.after));
            CHECK(!same_bits(f.color0, f.color1));
            // And the text names them.
            const std::string text = cli::history_text(h);
            CHECK(text.find("(dual-source)") != std::string::npos);
            CHECK(text.find("glBlendFuncSeparate(GL_ONE, GL_SRC1_COLOR") != std::string::npos);
            ++found;
        }
    }
    CHECK(found > 0);
}

TEST_CASE("explain: reflection-oblique shows the fragment the oblique near plane removed where reflection-unclipped shades it") {
    constexpr int w = 128;
    const int shown = at_differing_pixels("landscape", "reflection-oblique", "reflection-unclipped", w, 7,
                                          [&](int x, int y, const glm::vec4&, const glm::vec4&) {
            const PixelHistory u =
                cli::explain_pixel(scene_frame("landscape", "reflection-unclipped", w, w), "u", w, w, x, y);
            const PixelHistory o = cli::explain_pixel(scene_frame("landscape", "reflection-oblique", w, w), "o", w, w, x, y);
            // A fragment the unclipped map wrote here whose primitive (the same draw) the oblique
            // map's near plane removes at this pixel.
            std::optional<FragmentRecord> f;
            const std::vector<PrimitiveRecord> primitives = o.trace->primitives();
            const PrimitiveRecord* removed = nullptr;
            for (const FragmentRecord& g : fragments_of(u, u.final_pass, 0))
                for (const PrimitiveRecord& p : primitives)
                    if (g.color_written && p.target == 0 && p.pass == o.final_pass && p.draw == g.draw &&
                        p.primitive == g.primitive && !p.removed_by.empty())
                        f = g, removed = &p;
            if (!f) return false;
            CAPTURE(x);
            CAPTURE(y);
            CHECK(removed->removed_by.rfind("near", 0) == 0);
            CHECK(!removed->covers_centre);
            for (const FragmentRecord& g : fragments_of(o, o.final_pass, 0))
                CHECK(!(g.draw == f->draw && g.primitive == f->primitive));
            CHECK(cli::history_text(o).find("the near (z >= -w) plane removes it") != std::string::npos);
            return true;
        });
    CHECK(shown > 0);
}

TEST_CASE("explain: a pixel outside the frame is a usage error; the JSON names its schema") {
    CHECK_THROWS_WITH_AS(cli::explain_pixel(scene_frame("basic", ""), "basic", size, size, size, 0),
                         doctest::Contains("outside the 96x96 frame"), std::runtime_error);
    CHECK_THROWS(cli::explain_pixel(scene_frame("basic", ""), "basic", size, size, 0, -1));
    const PixelHistory h = cli::explain_pixel(scene_frame("basic", ""), "basic", size, size, size / 2, size / 2);
    const nlohmann::json j = cli::history_json(h);
    CHECK(j["schema"] == "rasterkit-explain/1");
    CHECK(j["fragments"].size() == h.trace->fragments().size());
    CHECK(j["fragments"].size() > 0);
    CHECK(j["frame_color"][0].get<float>() == h.frame_color.r);
}
