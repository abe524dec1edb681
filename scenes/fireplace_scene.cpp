// The fireplace scene (the exercise's second task and its figure) and the blend-mode panels of the slides.
// See fireplace_scene.h for what is drawn with which blend state; docs/blending.md for the
// figures and the formulas.
#include "scenes/fireplace_scene.h"

#include "pipeline/render_pass.h"
#include "raster/color.h"
#include "raster/framebuffer.h"
#include "scenes/meshes.h"
#include "scenes/noise.h"
#include "scenes/sampled_attachment.h"

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace rk {

using noise::fbm;
using noise::hash01;

namespace {

constexpr std::uint32_t smoke_seed = 0x5eed5u;
constexpr std::uint32_t fire_seed = 0xf17eu;

// The emitters sit where the logs cross, half a unit behind the pile's centre: the flames rise
// in front of the back log and behind the front one, as in the figure.
constexpr glm::vec3 fire_bed_offset{0.0f, 0.0f, -0.5f};

// The clear colour: the figure's background, sRGB (5, 6, 8) decoded to linear.
constexpr glm::vec4 background{0.00152f, 0.00182f, 0.00243f, 1.0f};

// ---- Logs and ground -------------------------------------------------------------------------

// A glowing fire bed, lighting the logs and the ground around it: a point light with
// irradiance E = I · cos θ / (d² + 1) — inverse square, softened by 1 so the light has a size.
struct FireLight {
    glm::vec3 position;
    glm::vec3 intensity;  // linear RGB
};

// The opaque surfaces lit by the fires: the logs' bark and the ground.
template <class L>
struct FireLitVaryingsOf {
    Vec3<L> world;   // world-space position (lighting)
    Vec3<L> normal;  // world-space normal
    Vec3<L> local;   // object-space position (the bark pattern moves with the log)
};
using FireLitVaryings = FireLitVaryingsOf<float>;

// model is rigid (rotation + translation), so normals transform by its rotation part.
struct FireLitVertexShader {
    using Varyings = FireLitVaryings;
    glm::mat4 view_projection;
    glm::mat4 model;
    void operator()(const MeshVertex& in, VertexOut<Varyings>& out) const {
        const glm::vec4 world = model * glm::vec4(in.position, 1.0f);
        out.position = view_projection * world;
        out.varyings.world = glm::vec3(world);
        out.varyings.normal = glm::mat3(model) * in.normal;
        out.varyings.local = in.position;
    }
};

enum class Surface : std::uint8_t { bark, ground };

// Lambert under the three fire lights plus a faint ambient term; the albedo is modulated by a
// procedural pattern (bark furrows along the log's axis, patches of ash on the ground). The
// ground also "emits" the background colour, so that away from the fires it has exactly the
// clear colour and no horizon shows (the figure has none).
struct FireLitShader {
    static constexpr bool multisample = true;  // --samples
    std::array<FireLight, 3> lights;
    glm::vec3 ambient;
    glm::vec3 albedo;
    glm::vec3 emission;
    Surface surface;
    std::uint32_t seed;

    template <class L>
    void operator()(const Lanes<FireLitVaryings, L>& in, LaneOut<L>& out) const {
        const Vec3<L> n = normalize(in.v.normal);
        Vec3<L> irradiance(ambient);
        for (const FireLight& light : lights) {
            const Vec3<L> d = Vec3<L>(light.position) - in.v.world;
            const L d2 = dot(d, d);
            const L cos_theta = max(dot(n, d) / sqrt(d2), L(0.0f));
            irradiance = irradiance + Vec3<L>(light.intensity) * (cos_theta / (d2 + L(1.0f)));
        }
        out.color0 = Vec4<L>(Vec3<L>(albedo) * pattern(in.v) * irradiance + Vec3<L>(emission), L(1.0f));
    }

    template <class L>
    L pattern(const FireLitVaryingsOf<L>& in) const {
        if (surface == Surface::bark) {
            // The cylinder's axis is object y: noise squeezed across it gives lengthwise furrows.
            // (x, z) rather than the angle around the axis, which would have a seam.
            const L a = noise::fbm_lanes<L>(L(3.0f) * in.local.x, L(0.35f) * in.local.y, 3, seed);
            const L b = noise::fbm_lanes<L>(L(3.0f) * in.local.z, L(0.35f) * in.local.y, 3, seed + 1u);
            return L(0.45f) + L(2.2f) * a * b;
        }
        return L(0.5f) + noise::fbm_lanes<L>(L(0.35f) * in.world.x, L(0.35f) * in.world.z, 4, seed);
    }
};

struct Log {
    TriangleMesh mesh;  // a cylinder around object +y, from y = 0 to its length
    glm::mat4 model;
    glm::vec3 albedo;
};

// A log of `length` whose centre is `center` and axis `axis` (pile space).
glm::mat4 log_placement(glm::vec3 center, glm::vec3 axis, float length) {
    const glm::vec3 y = glm::normalize(axis);
    const glm::vec3 x = glm::normalize(glm::cross(y, std::abs(y.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0)));
    const glm::vec3 z = glm::cross(x, y);  // (x, y, z) right-handed: a proper rotation
    glm::mat4 m(glm::vec4(x, 0.0f), glm::vec4(y, 0.0f), glm::vec4(z, 0.0f), glm::vec4(center, 1.0f));
    return m * glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, -0.5f * length, 0.0f));
}

// One pile, as in the figure: a log across the back, two crossing over it in an X, and a short
// one in front pointing at the viewer.
std::vector<Log> make_pile(const FireplacePile& pile, std::uint32_t seed) {
    struct Spec {
        glm::vec3 center, axis;
        float length, radius;
    };
    const Spec specs[] = {
        {{0.0f, 1.2f, -3.6f}, {1.0f, 0.0f, 0.15f}, 11.0f, 1.2f},    // back, on the ground
        {{-0.6f, 1.9f, 0.4f}, {0.7f, 0.22f, -0.7f}, 11.0f, 1.15f},  // front-left to back-right, onto the back log
        {{0.6f, 2.9f, 0.2f}, {0.7f, -0.3f, 0.7f}, 11.0f, 1.15f},    // back-left to front-right, crossing it
        {{0.4f, 1.1f, 4.2f}, {0.12f, 0.0f, 1.0f}, 7.0f, 1.1f},      // in front, pointing at the viewer
    };
    const glm::mat4 to_world = glm::translate(glm::mat4(1.0f), pile.base) *
                               glm::rotate(glm::mat4(1.0f), glm::radians(pile.yaw_degrees), glm::vec3(0, 1, 0));
    std::vector<Log> logs;
    std::uint32_t k = 0;
    for (const Spec& s : specs) {
        const float tint = 0.85f + 0.3f * hash01(seed, k, 0);
        logs.push_back({make_cylinder(s.radius, s.length, 14), to_world * log_placement(s.center, s.axis, s.length),
                        tint * glm::vec3(0.45f, 0.09f, 0.035f)});
        ++k;
    }
    return logs;
}

// The fire beds glow slightly unsteadily: two incommensurate sines per pile.
std::array<FireLight, 3> fire_lights(double t) {
    std::array<FireLight, 3> lights{};
    const auto piles = fireplace_piles();
    for (int i = 0; i < 3; ++i) {
        const float ft = static_cast<float>(t);
        const float flicker = 1.0f + 0.07f * std::sin(11.0f * ft + 2.1f * i) + 0.04f * std::sin(27.0f * ft + 4.3f * i);
        lights[i] = {piles[i].base + fire_bed_offset + glm::vec3(0.0f, 3.0f, 1.0f),
                     flicker * glm::vec3(0.9f, 0.25f, 0.07f)};
    }
    return lights;
}

// ---- Blend-mode panels (the slides' four pictures per mode) --------------------------------------

enum class PanelMode : std::uint8_t { alpha, additive, weighted_additive, premultiplied_additive, premultiplied_alpha };

struct PanelFrame {
    const char* frame;
    const char* description;
    PanelMode mode;
};

constexpr PanelFrame panel_frames[] = {
    {"panels-alpha", "Alpha Blending: Final = As·Src + (1 − As)·Dst, (SRC_ALPHA, ONE_MINUS_SRC_ALPHA)",
     PanelMode::alpha},
    {"panels-additive", "Additives Blending: Final = Src + Dst, (ONE, ONE); the source is black where it adds nothing",
     PanelMode::additive},
    {"panels-weighted-additive", "Gewichtetes Additives Blending: Final = As·Src + Dst, (SRC_ALPHA, ONE)",
     PanelMode::weighted_additive},
    {"panels-premultiplied-additive",
     "Vormultipliziertes Additives Blending: Final = Src + Dst with Src = rgb·a from the shader, (ONE, ONE)",
     PanelMode::premultiplied_additive},
    {"panels-premultiplied-alpha",
     "Vormultipliziertes Alpha Blending: Final = Src + (1 − As)·Dst, (ONE, ONE_MINUS_SRC_ALPHA); hot core additive, "
     "cool rim alpha-blended, in one draw",
     PanelMode::premultiplied_alpha},
};

BlendState panel_blend(PanelMode mode) {
    switch (mode) {
        case PanelMode::alpha:
            return blend_alpha();
        case PanelMode::additive:
            return blend_additive();
        case PanelMode::weighted_additive:
            return blend_weighted_additive();
        case PanelMode::premultiplied_additive:
            return blend_premultiplied_additive();
        case PanelMode::premultiplied_alpha:
            return blend_premultiplied_alpha();
    }
    return {};
}

// A full-panel quad, given directly in clip space.
struct PanelVertex {
    glm::vec2 ndc;
    glm::vec2 uv;
};
constexpr PanelVertex panel_quad[] = {{{-1, -1}, {0, 0}}, {{1, -1}, {1, 0}}, {{1, 1}, {1, 1}},
                                      {{-1, -1}, {0, 0}}, {{1, 1}, {1, 1}},  {{-1, 1}, {0, 1}}};

struct PanelVaryings {
    glm::vec2 uv;
};

struct PanelVertexShader {
    using Varyings = PanelVaryings;
    void operator()(const PanelVertex& in, VertexOut<Varyings>& out) const {
        out.position = glm::vec4(in.ndc, 0.0f, 1.0f);
        out.varyings.uv = in.uv;
    }
};

// The destination ("Framebuffer bevor"): a colourful picture with dark and bright parts —
// hue across, brightness upwards, a checkerboard to see through transparency (sRGB-authored,
// decoded to linear).
glm::vec3 destination_color(glm::vec2 uv) {
    const float h = 6.0f * std::clamp(uv.x, 0.0f, 0.9999f);
    const float f = h - std::floor(h);
    const int sector = static_cast<int>(h);
    const float v = 1.0f, s = 0.85f, p = v * (1 - s), q = v * (1 - s * f), r = v * (1 - s * (1 - f));
    const glm::vec3 hues[6] = {{v, r, p}, {q, v, p}, {p, v, r}, {p, q, v}, {r, p, v}, {v, p, q}};
    const bool dark_cell = ((static_cast<int>(8.0f * uv.x) + static_cast<int>(8.0f * uv.y)) & 1) != 0;
    const glm::vec3 srgb = hues[sector] * (0.08f + 0.92f * std::clamp(uv.y, 0.0f, 1.0f)) * (dark_cell ? 0.7f : 1.0f);
    return {srgb_to_linear(srgb.r), srgb_to_linear(srgb.g), srgb_to_linear(srgb.b)};
}

struct DestinationShader {
    static constexpr bool multisample = true;  // --samples
    void operator()(const PanelVaryings& in, const FragmentIn&, FragmentOut& out) const {
        out.color0 = glm::vec4(destination_color(in.uv), 1.0f);
    }
};

// The sprite's straight (not premultiplied) colour: a flame gradient, yellow in the middle to
// red at the rim. It is defined over the whole quad — alpha decides where it shows.
glm::vec3 sprite_color(glm::vec2 uv) {
    const float r = std::min(2.0f * glm::length(uv - 0.5f), 1.0f);
    const glm::vec3 core(1.0f, 0.78f, 0.25f), rim(0.85f, 0.08f, 0.02f);
    return core + (rim - core) * r;
}

// The premultiplied-alpha sprite's heat: 1 in the core (additive), 0 at the rim (smoke).
float sprite_heat(glm::vec2 uv) {
    const float r = 2.0f * glm::length(uv - 0.5f);
    const float t = std::clamp((r - 0.15f) / 0.45f, 0.0f, 1.0f);
    return 1.0f - t * t * (3.0f - 2.0f * t);
}

constexpr glm::vec3 sprite_smoke{0.30f, 0.30f, 0.32f};

// The sprite's alpha is the puff texture's variant 1 (its roundest).
constexpr int sprite_variant = 1;

// The sprite: one particle as the slides show it. What it writes per mode:
//   alpha, weighted additive  (C, A)        straight colour and alpha
//   additive                  (G, 1)        G = C·A baked into an RGB "glow" texture (an
//                                           additive texture is authored black where it adds
//                                           nothing; an RGB texture reads A = 1, GL table 15.1)
//   premultiplied additive    (C·A, A)      the shader premultiplies
//   premultiplied alpha       mix((S·A, A), (C·A, 0), heat)   smoke rim, additive core
struct SpriteShader {
    static constexpr bool multisample = true;  // --samples
    // Blending off for the source panel, then each panel's blend state (panel_blend).
    static constexpr BlendPaths blend_paths = {BlendPath::replace, BlendPath::alpha_over, BlendPath::additive,
                                               BlendPath::premultiplied_over};
    const Texture2D<glm::vec4>* puff;
    const Texture2D<glm::vec4>* glow;
    Sampler sampler;
    PanelMode mode;

    void operator()(const FragmentQuad<PanelVaryings>& q, FragmentQuadOut& out) const {
        const glm::vec2 uv[4] = {q.in[0].uv, q.in[1].uv, q.in[2].uv, q.in[3].uv};
        // Both textures have the same size, hence the same λ.
        const float lambda =
            texture_lambda(sampler, lod_from_derivatives({puff->width(), puff->height()}, dFdx(uv), dFdy(uv)));
        for (int lane = 0; lane < 4; ++lane) {
            if (q.is_helper(lane)) continue;
            const float a = texture_at_lambda(*puff, sampler, uv[lane], lambda)[sprite_variant];
            const glm::vec3 c = sprite_color(uv[lane]);
            glm::vec4 src;
            switch (mode) {
                case PanelMode::alpha:
                case PanelMode::weighted_additive:
                    src = glm::vec4(c, a);
                    break;
                case PanelMode::additive:
                    src = glm::vec4(glm::vec3(texture_at_lambda(*glow, sampler, uv[lane], lambda)), 1.0f);
                    break;
                case PanelMode::premultiplied_additive:
                    src = glm::vec4(c * a, a);
                    break;
                case PanelMode::premultiplied_alpha: {
                    const float heat = sprite_heat(uv[lane]);
                    src = glm::vec4(sprite_smoke * a, a) * (1.0f - heat) + glm::vec4(c * a, 0.0f) * heat;
                    break;
                }
            }
            out.lane[lane].color0 = src;
        }
    }
};

// G = C·A per texel of level 0, then the mip chain; alpha 1 (see SpriteShader).
Texture2D<glm::vec4> make_glow_texture(const Texture2D<glm::vec4>& puff) {
    const Image2D<glm::vec4>& base = puff.levels.front();
    Image2D<glm::vec4> image(base.width, base.height);
    for (int y = 0; y < base.height; ++y)
        for (int x = 0; x < base.width; ++x) {
            const glm::vec2 uv((static_cast<float>(x) + 0.5f) / static_cast<float>(base.width),
                               (static_cast<float>(y) + 0.5f) / static_cast<float>(base.height));
            image.at(x, y) = glm::vec4(sprite_color(uv) * base.at(x, y)[sprite_variant], 1.0f);
        }
    Texture2D<glm::vec4> tex;
    tex.levels.push_back(std::move(image));
    generate_mipmaps(tex);
    return tex;
}

// Copies `src` into `dst` at (x0, y0), mapping each texel with f.
template <class T, class F>
void blit(Image2D<T>& dst, const Image2D<glm::vec4>& src, int x0, int y0, F f) {
    for (int y = 0; y < src.height; ++y)
        for (int x = 0; x < src.width; ++x) dst.at(x0 + x, y0 + y) = f(src.at(x, y));
}

// ---- The scene -------------------------------------------------------------------------------

class FireplaceScene final : public Scene {
public:
    FireplaceScene() : puff_(make_puff_texture()), glow_(make_glow_texture(puff_)) {
        const auto piles = fireplace_piles();
        for (std::size_t i = 0; i < piles.size(); ++i)
            for (Log& log : make_pile(piles[i], 101u + static_cast<std::uint32_t>(i))) logs_.push_back(std::move(log));
        ground_ = make_box({-90.0f, -1.0f, -90.0f}, {90.0f, 0.0f, 40.0f});
    }

    std::string name() const override { return "fireplace"; }
    std::string description() const override {
        return "the exercise's second task: smoke (alpha), fire (additive), smoke+fire (premultiplied) over three log "
               "piles; "
               "the blend-mode panels of the slides";
    }
    std::vector<NamedItem> frames() const override {
        std::vector<NamedItem> f{
            {"default", "the three fires of the course's result image (animated by FrameRequest::time)"},
            {"particle-layer",
             "the particles alone as one premultiplied layer (alpha = coverage); AOVs opaque.R/G/B: the frame "
             "without them"}};
        for (const PanelFrame& p : panel_frames) f.push_back({p.frame, p.description});
        return f;
    }
    std::vector<NamedItem> cameras() const override {
        return {{"default", "the figure's view: the three piles from the front, slightly above"}};
    }

    std::vector<SceneParameter> parameters(const std::string& frame_name) const override {
        const std::size_t frame = find_named(frames(), frame_name, "frame", name());
        if (frame >= 2) {  // a panels frame: its blend mode
            std::vector<std::string> modes;
            for (const PanelFrame& p : panel_frames) modes.push_back(std::string(p.frame).substr(7));
            return {{"blend", "the panels' blend mode (the slides' five)",
                     static_cast<float>(panel_frames[frame - 2].mode), 0.0f, 0.0f, 1.0f, modes}};
        }
        std::vector<SceneParameter> p = {
            {"particles.smoke", "smoke particles per pile (the course's slider 'Smoke Particles': 256)", 256.0f, 0.0f,
             2048.0f, 1.0f, {}},
            {"particles.fire", "fire particles per pile (the course's slider 'Fire Particles': 1024)", 1024.0f, 0.0f,
             4096.0f, 1.0f, {}},
        };
        for (SceneParameter& o : orbit_parameters()) p.push_back(std::move(o));
        return p;
    }

    RenderedFrame render(const FrameRequest& req) const override {
        check_parameters(req.parameters, parameters(req.frame), name());
        // frames(): default, particle-layer, then the panels.
        const std::size_t frame = find_named(frames(), req.frame, "frame", name());
        if (frame == 0) return render_fires(req);
        if (frame == 1) return render_particle_layer(req);
        const auto mode = parameter(req.parameters, "blend");
        const PanelMode panel_mode = mode ? static_cast<PanelMode>(static_cast<int>(*mode)) : panel_frames[frame - 2].mode;
        return render_panels(panel_mode, req);
    }

private:
    Camera request_camera(const FrameRequest& req) const {
        if (req.custom_camera) return orbit_camera(*req.custom_camera, req.parameters);
        find_named(cameras(), req.camera, "camera", name());
        return orbit_camera(fireplace_camera(), req.parameters);
    }

    // The piles with the request's particle counts (a pile without smoke or fire keeps none).
    static std::array<FireplacePile, 3> request_piles(const FrameRequest& req) {
        auto piles = fireplace_piles();
        const auto smoke = parameter(req.parameters, "particles.smoke");
        const auto fire = parameter(req.parameters, "particles.fire");
        for (FireplacePile& p : piles) {
            if (smoke && p.smoke_count > 0) p.smoke_count = static_cast<int>(*smoke);
            if (fire && p.fire_count > 0) p.fire_count = static_cast<int>(*fire);
        }
        return piles;
    }

    // Opaque first: ground and logs, depth tested and written.
    void draw_opaque(RenderPass& pass, const glm::mat4& vp, double t) const {
        RenderState opaque;
        opaque.depth.test = true;
        opaque.raster.cull = CullFace::back;
        const auto lights = fire_lights(t);
        const glm::vec3 ambient(0.004f, 0.002f, 0.002f);
        pass.draw(std::span<const MeshVertex>(ground_.vertices), std::span<const std::uint32_t>(ground_.indices),
                  FireLitVertexShader{vp, glm::mat4(1.0f)},
                  FireLitShader{lights, ambient, glm::vec3(0.010f, 0.008f, 0.007f), glm::vec3(background),
                                Surface::ground, 5u},
                  opaque);
        for (const Log& log : logs_)
            pass.draw(std::span<const MeshVertex>(log.mesh.vertices), std::span<const std::uint32_t>(log.mesh.indices),
                      FireLitVertexShader{vp, log.model},
                      FireLitShader{lights, ambient, log.albedo, glm::vec3(0.0f), Surface::bark, 9u}, opaque);
    }

    // Each pile's particles at time t, sorted back to front for `view`.
    static std::array<std::vector<Particle>, 3> sorted_particles(const std::array<FireplacePile, 3>& piles, double t,
                                                                 const glm::mat4& view) {
        std::array<std::vector<Particle>, 3> sorted;
        for (std::size_t i = 0; i < piles.size(); ++i) {
            sorted[i] = fireplace_particles(piles[i], t);
            sort_back_to_front(sorted[i], view);
        }
        return sorted;
    }

    ParticleFragmentShader particle_shader(ParticleOutput output) const {
        return ParticleFragmentShader{&puff_, puff_sampler(), fireplace_smoke_color, output};
    }

    // The figure: logs, then each pile's particles with its own output and blend state.
    RenderedFrame render_fires(const FrameRequest& req) const {
        const Camera cam = request_camera(req);
        const glm::mat4 view = cam.view();
        const glm::mat4 vp = cam.projection(static_cast<float>(req.width) / static_cast<float>(req.height)) * view;
        const auto piles = request_piles(req);
        const auto sorted = sorted_particles(piles, req.time, view);

        RenderedFrame f;
        f.color = Image2D<glm::vec4>(req.width, req.height);
        f.depth = Image2D<float>(req.width, req.height);
        SampledAttachment<glm::vec4> color(f.color, req.samples, Resolve::average);
        SampledAttachment<float> depth(f.depth, req.samples, Resolve::first_sample);
        RenderPass pass(multisample_framebuffer(color.target(), depth.target(), req.samples), req.threads);
        pass.clear(background, 1.0f);
        draw_opaque(pass, vp, req.time);
        std::array<ParticleBuffers, 3> buffers;
        for (std::size_t i = 0; i < piles.size(); ++i)
            draw_particles(pass, sorted[i], view, vp, particle_shader(piles[i].output), piles[i].blend, buffers[i]);
        pass.finish();
        f.passes.push_back({"colour", pass.stats()});
        color.resolve();
        depth.resolve();
        return f;
    }

    // "particle-layer": the particles alone, as ONE premultiplied layer over transparent black,
    // occluded by the logs (the opaque pass's depth buffer). Every pile is drawn with the
    // premultiplied-alpha equivalent of its own output — (smoke·a, a), (fire·a, 0), the mix —
    // which is the course's point: (ONE, ONE_MINUS_SRC_ALPHA) reproduces both other blends. Its
    // alpha is the coverage 1 − Π(1 − aᵢ) (the additive fire adds none). AOVs "opaque.R/G/B"
    // hold the frame without particles, and Porter–Duff "over" gives back the default frame:
    //   default ≈ layer.rgb + (1 − layer.a) · opaque        (up to float rounding)
    RenderedFrame render_particle_layer(const FrameRequest& req) const {
        static constexpr ParticleOutput premultiplied[3] = {
            ParticleOutput::premultiplied_smoke, ParticleOutput::premultiplied_fire, ParticleOutput::premultiplied_mix};
        const Camera cam = request_camera(req);
        const glm::mat4 view = cam.view();
        const glm::mat4 vp = cam.projection(static_cast<float>(req.width) / static_cast<float>(req.height)) * view;
        const auto sorted = sorted_particles(request_piles(req), req.time, view);

        RenderedFrame f;
        Image2D<glm::vec4> opaque(req.width, req.height);
        f.depth = Image2D<float>(req.width, req.height);
        SampledAttachment<glm::vec4> opaque_color(opaque, req.samples, Resolve::average);
        SampledAttachment<float> opaque_depth(f.depth, req.samples, Resolve::first_sample);
        {
            RenderPass pass(multisample_framebuffer(opaque_color.target(), opaque_depth.target(), req.samples),
                            req.threads);
            pass.clear(background, 1.0f);
            draw_opaque(pass, vp, req.time);
            pass.finish();
            f.passes.push_back({"opaque", pass.stats()});
        }
        f.color = Image2D<glm::vec4>(req.width, req.height);
        // Tested, never written: a copy (of every sample) keeps f.depth the opaque one.
        Image2D<float> depth = *opaque_depth.target();
        SampledAttachment<glm::vec4> color(f.color, req.samples, Resolve::average);
        RenderPass pass(multisample_framebuffer(color.target(), &depth, req.samples), req.threads);
        pass.clear_color(glm::vec4(0.0f));
        std::array<ParticleBuffers, 3> buffers;
        for (int i = 0; i < 3; ++i)
            draw_particles(pass, sorted[i], view, vp, particle_shader(premultiplied[i]), blend_premultiplied_alpha(),
                           buffers[i]);
        pass.finish();
        f.passes.push_back({"particle layer", pass.stats()});
        color.resolve();
        opaque_color.resolve();
        opaque_depth.resolve();
        add_channel_aovs(f, opaque, {"opaque.R", "opaque.G", "opaque.B"});
        return f;
    }

    // Four panels side by side, each rendered by the pipeline at its own size:
    //   source colour (the fragment's RGB, blending off) | destination colour |
    //   source alpha (grey) | final colour (destination, then the sprite blended over it).
    // AOVs "source.R/G/B/A" and "destination.R/G/B" hold the inputs of the blend at the pixels
    // of the final-colour panel (0 elsewhere), so final = formula(source, destination) can be
    // checked pixel by pixel.
    RenderedFrame render_panels(PanelMode mode, const FrameRequest& req) const {
        const int gap = std::max(2, req.width / 96);
        const int side = std::min((req.width - 5 * gap) / 4, req.height - 2 * gap);
        if (side < 8) throw std::invalid_argument("fireplace panels need at least 72x24 pixels");
        const int x0 = (req.width - (4 * side + 3 * gap)) / 2, y0 = (req.height - side) / 2;

        const Sampler sampler = puff_sampler().runtime();
        const SpriteShader sprite{&puff_, &glow_, sampler, mode};
        RenderState replace;  // blending off: the fragment's colour as it is
        RenderState blended;
        blended.blend = panel_blend(mode);
        const std::span<const PanelVertex> quad(panel_quad);
        const std::span<const std::uint32_t> no_indices;

        RenderedFrame f;
        const auto render_panel = [&](const char* name, bool destination, bool source,
                                      const RenderState& sprite_state) {
            Image2D<glm::vec4> image(side, side, glm::vec4(0.0f));
            SampledAttachment<glm::vec4> color(image, req.samples, Resolve::average);
            RenderPass pass(multisample_framebuffer(color.target(), nullptr, req.samples), req.threads);
            pass.clear_color(glm::vec4(0.0f));
            if (destination) pass.draw(quad, no_indices, PanelVertexShader{}, DestinationShader{}, replace);
            if (source) pass.draw(quad, no_indices, PanelVertexShader{}, sprite, sprite_state);
            pass.finish();
            f.passes.push_back({name, pass.stats()});
            color.resolve();
            return image;
        };
        const Image2D<glm::vec4> src = render_panel("panel source", false, true, replace);
        const Image2D<glm::vec4> dst = render_panel("panel destination", true, false, replace);
        const Image2D<glm::vec4> final_color = render_panel("panel final", true, true, blended);

        f.color = Image2D<glm::vec4>(req.width, req.height, glm::vec4(0.02f, 0.02f, 0.02f, 1.0f));
        f.depth = Image2D<float>(req.width, req.height, 1.0f);
        const auto opaque_rgb = [](const glm::vec4& c) { return glm::vec4(glm::vec3(c), 1.0f); };
        const int step = side + gap;
        blit(f.color, src, x0, y0, opaque_rgb);
        blit(f.color, dst, x0 + step, y0, opaque_rgb);
        blit(f.color, src, x0 + 2 * step, y0, [](const glm::vec4& c) { return glm::vec4(c.a, c.a, c.a, 1.0f); });
        blit(f.color, final_color, x0 + 3 * step, y0, opaque_rgb);

        static constexpr const char* names[7] = {"source.R",      "source.G",      "source.B",     "source.A",
                                                 "destination.R", "destination.G", "destination.B"};
        for (int c = 0; c < 7; ++c) {
            Image2D<float> channel(req.width, req.height, 0.0f);
            const Image2D<glm::vec4>& from = c < 4 ? src : dst;
            blit(channel, from, x0 + 3 * step, y0, [c](const glm::vec4& v) { return v[c & 3]; });
            f.aovs.emplace_back(names[c], std::move(channel));
        }
        return f;
    }

    Texture2D<glm::vec4> puff_;
    Texture2D<glm::vec4> glow_;
    std::vector<Log> logs_;
    TriangleMesh ground_;
};

}  // namespace

std::array<FireplacePile, 3> fireplace_piles() {
    return {{
        {"smoke", {-15.0f, 0.0f, 0.0f}, 35.0f, 256, 0, ParticleOutput::smoke_straight, blend_alpha()},
        {"fire", {0.0f, 0.0f, 0.0f}, -8.0f, 0, 1024, ParticleOutput::fire_additive, blend_additive()},
        {"smoke+fire",
         {15.0f, 0.0f, 0.0f},
         62.0f,
         256,
         1024,
         ParticleOutput::premultiplied_mix,
         blend_premultiplied_alpha()},
    }};
}

Camera fireplace_camera() {
    Camera c;
    c.eye = {0.0f, 26.0f, 45.0f};
    c.target = {0.0f, 13.5f, 0.0f};
    c.fov_y_degrees = 45.0f;
    c.near_plane = 1.0f;
    c.far_plane = 300.0f;
    return c;
}

std::vector<Particle> fireplace_particles(const FireplacePile& pile, double t) {
    std::vector<Particle> p;
    const glm::vec3 bed = pile.base + fire_bed_offset;
    simulate_particles({ParticleKind::smoke, bed, glm::vec3(0.0f, 1.0f, 0.0f), pile.smoke_count, smoke_seed}, t, p);
    simulate_particles({ParticleKind::fire, bed, glm::vec3(0.0f, 1.0f, 0.0f), pile.fire_count, fire_seed}, t, p);
    return p;
}

std::unique_ptr<Scene> make_fireplace_scene() { return std::make_unique<FireplaceScene>(); }

}  // namespace rk
