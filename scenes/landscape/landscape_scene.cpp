#include "scenes/landscape/landscape_scene.h"

#include "pipeline/render_pass.h"
#include "pipeline/techniques/absorption.h"
#include "pipeline/techniques/oblique_projection.h"
#include "pipeline/techniques/planar_reflection.h"
#include "pipeline/techniques/shadow_pass.h"
#include "pipeline/techniques/texture_space.h"
#include "scenes/landscape/landscape_shaders.h"
#include "scenes/landscape/landscape_targets.h"
#include "scenes/landscape/rocket.h"
#include "scenes/landscape/terrain_patches.h"
#include "scenes/landscape/terrain_textures.h"
#include "scenes/particles.h"
#include "scenes/sampled_attachment.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <stdexcept>

namespace rk {

LandscapeSetup landscape_setup() {
    LandscapeSetup s;
    // The course's camera (docs/landscape.md): position, view direction, near 1, far 2500. The
    // field of view is not given; 60° puts the horizon and the big rock where the figure has them.
    s.camera.eye = {432.1f, 92.9f, 969.3f};
    s.camera.target = s.camera.eye + glm::normalize(glm::vec3(-0.327f, -0.030f, -0.945f));
    s.camera.fov_y_degrees = 60.0f;
    s.camera.near_plane = 1.0f;
    s.camera.far_plane = 2500.0f;
    // The figure's big rock, 35° left of the view direction about 120 units ahead, and a hollow
    // ahead and to the right, where the figure looks down onto the lake.
    s.field.landmarks = {{{335.0f, 899.0f}, 40.0f, 110.0f}, {{450.0f, 800.0f}, 90.0f, -45.0f}};
    return s;
}

ReflectionMatrices reflection_matrices(const Camera& camera, float aspect, float water_height) {
    ReflectionMatrices m;
    m.view = camera.view();
    m.projection = camera.projection(aspect);
    // The water plane y = h as (0, 1, 0, −h), turned so that the camera is on its + side: that is
    // the half the reflection keeps (above the water for a camera above it, below for one below).
    m.world_plane = plane_facing(glm::vec4(0.0f, 1.0f, 0.0f, -water_height), camera.eye);
    m.mirror = reflection_about_height(water_height);
    m.view_reflected = m.view * m.mirror;
    // The plane in the mirrored camera's view space (slide "Ebenentransformation"): the mirrored
    // eye is on its − side, as the oblique projection requires.
    m.view_plane = transform_plane(m.view_reflected, m.world_plane);
    m.projection_oblique = m.view_plane.w < 0.0f ? oblique_near_plane(m.projection, m.view_plane) : m.projection;
    m.rvp_to_tex = reflection_texture_matrix(m.projection_oblique, m.view_reflected);
    return m;
}

namespace {

// ---- Frames -----------------------------------------------------------------------------------

enum class FrameKind : std::uint8_t {
    composite,         // the passes into the camera's view
    reflection_map,    // the reflection pass's colour
    reflection_depth,  // the reflection pass's depth, stretched to grey
    water_buffer,      // one of the water's inputs (R, src0, src1) where the water is
};

struct FrameSpec {
    const char* name;
    const char* description;
    FrameKind kind;
    ReflectionClip clip = ReflectionClip::oblique;
    TerrainOutput terrain = TerrainOutput::absorbed;
    bool water = true;
    bool trail = true;
    WaterOutput water_output = WaterOutput::blended;
    const char* camera = "sheet";  // the frame's default camera
    ReflectionLookup lookup = ReflectionLookup::point;
};

std::vector<FrameSpec> frame_specs() {
    using K = FrameKind;
    using C = ReflectionClip;
    using T = TerrainOutput;
    return {
        {"final",
         "the sheet's figure 1c: terrain, absorption, water with reflection and Fresnel, sky, rocket and trail",
         K::composite},
        {"terrain", "the terrain without absorption (no water surface): what lies under the water as if it were clear",
         K::composite, C::oblique, T::unabsorbed, false, false},
        {"absorption", "the terrain with absorption color *= exp(-sigma_t (d_eye + d_sun)) (the sheet's figure 5b)",
         K::composite, C::oblique, T::absorbed, false, false},
        {"path-length", "d_eye + d_sun as false colour: blue 0, cyan 15, green 30, yellow 45, red 60 units and more",
         K::composite, C::oblique, T::path_length, false, false},
        {"water", "absorption, reflection, Fresnel and surface transmission without the trail (the sheet's figure 5c)",
         K::composite, C::oblique, T::absorbed, true, false},
        {"water-direction",
         "the water frame with the sheet's lookup RVP_to_tex * (reflect(d), 0): the waves distort the reflection",
         K::composite, C::oblique, T::absorbed, true, false, WaterOutput::blended, "sheet", ReflectionLookup::direction},
        {"reflection-unclipped", "the reflection map without clipping: the terrain under the water shows (wrong)",
         K::reflection_map, C::none, T::absorbed, true, true, WaterOutput::blended, "grazing"},
        {"reflection-discard", "the reflection map clipped in the fragment shader (discard behind the water plane)",
         K::reflection_map, C::discard, T::absorbed, true, true, WaterOutput::blended, "grazing"},
        {"reflection-oblique", "the reflection map clipped by the oblique near plane (nothing behind it is shaded)",
         K::reflection_map, C::oblique, T::absorbed, true, true, WaterOutput::blended, "grazing"},
        {"reflection-depth-standard", "the reflection map's depth with the standard projection (discard clipping)",
         K::reflection_depth, C::discard, T::absorbed, true, true, WaterOutput::blended, "grazing"},
        {"reflection-depth-oblique", "the reflection map's depth with the oblique projection: the skewed far plane",
         K::reflection_depth, C::oblique, T::absorbed, true, true, WaterOutput::blended, "grazing"},
        {"fresnel", "the water's Fresnel reflectance R (Schlick, R0 = 0.02) as grey", K::water_buffer, C::oblique,
         T::absorbed, true, false, WaterOutput::fresnel},
        {"water-add", "the water's source colour 0: add_color = R * reflected", K::water_buffer, C::oblique,
         T::absorbed, true, false, WaterOutput::add_color},
        {"water-mul", "the water's source colour 1: mul_color = (1 - R) * (0.6, 0.8, 0.8)^1.5", K::water_buffer,
         C::oblique, T::absorbed, true, false, WaterOutput::mul_color},
        {"final-unclipped", "the final frame with an unclipped reflection map (wrong on purpose)", K::composite,
         C::none, T::absorbed, true, true, WaterOutput::blended, "grazing"},
    };
}

std::vector<NamedCamera> scene_cameras(const LandscapeSetup& setup) {
    Camera under = setup.camera;
    under.eye = {300.0f, 22.0f, 560.0f};
    under.target = under.eye + glm::normalize(glm::vec3(-0.35f, 0.12f, -0.93f));
    Camera grazing = setup.camera;
    grazing.eye = {300.0f, 31.5f, 560.0f};
    grazing.target = grazing.eye + glm::normalize(glm::vec3(-0.35f, -0.005f, -0.93f));
    return {{"sheet", "the course's view (the exercise's figures)", setup.camera},
            {"underwater", "below the water line looking up: the clip plane's orientation flips", under},
            {"grazing", "1.5 units above the water, looking along it", grazing}};
}

// ---- Per-frame state ----------------------------------------------------------------------------

// The light of the scene: a white sun (a little warm) and a blue sky light.
SunLight scene_sun(const glm::vec3& sun_direction) {
    SunLight l;
    l.direction = sun_direction;
    l.irradiance = {1.25f, 1.2f, 1.1f};
    l.ambient = {0.16f, 0.2f, 0.28f};
    return l;
}

std::array<SkyVertex, 3> sky_triangle() { return {{{{-1.0f, -1.0f}}, {{3.0f, -1.0f}}, {{-1.0f, 3.0f}}}}; }

// The world height of the fragment (the reflection map's "reflection.height" channel), with the
// discard variant's clip.
struct HeightShader {
    static constexpr bool may_discard = true;
    bool discard;
    glm::vec4 plane;
    template <class L>
    void operator()(const Lanes<TerrainVaryings, L>& in, LaneOut<L>& out) const {
        if (discard) out.discard(dot(Vec4<L>(in.v.world, L(1.0f)), Vec4<L>(plane)) < L(0.0f));
        out.color0 = Vec4<L>(in.v.world.y);
    }
};

struct BlackShader {
    static constexpr bool multisample = true;  // --samples
    template <class L>
    void operator()(const Lanes<TerrainVaryings, L>&, LaneOut<L>& out) const {
        out.color0 = Vec4<L>(L(0.0f), L(0.0f), L(0.0f), L(1.0f));
    }
};

// The numbers a request may vary (LandscapeScene::parameters): the setup's, or the request's.
struct Knobs {
    float water_height = 0.0f;
    glm::vec3 sun_direction{0.0f};  // propagation
    glm::vec3 sigma_t{0.0f};        // the water's extinction per unit, per channel
    float fresnel_r0 = 0.0f;
    float wave_strength = 0.0f;
    float lod_distance = 0.0f;      // full terrain detail within this distance of the eye
};

// What one view (the camera or the mirrored camera) draws with.
struct ViewSetup {
    const Knobs* knobs = nullptr;
    glm::mat4 view, projection;  // projection: the one rasterised with (oblique or standard)
    glm::mat4 sky_inverse_vp;    // inverse(P_standard · view) for the sky's rays
    glm::vec3 eye;               // the (mirrored) eye, for the sky
    glm::vec3 real_eye;          // the camera's own eye (absorption)
    glm::mat4 cull_vp;           // frustum the patches are culled against
    std::optional<glm::vec4> keep_side;
    FrontFace front_face = FrontFace::ccw;
    bool mirrored = false;
    bool discard = false;
    glm::vec4 clip_plane{0.0f};
};

class LandscapeScene final : public Scene {
public:
    LandscapeScene() : setup_(landscape_setup()), frames_(frame_specs()), cameras_(scene_cameras(setup_)) {
        flight_ = rocket_flight();
        rocket_ = make_rocket(flight_);
    }

    std::string name() const override { return "landscape"; }
    std::string description() const override {
        return "terrain, lake with planar reflection (three clipping ways), absorption, sky, rocket and trail "
               "(the exercise's third task)";
    }
    std::vector<NamedItem> frames() const override { return frame_items(std::span<const FrameSpec>(frames_)); }
    std::vector<NamedItem> cameras() const override { return camera_items(cameras_); }

    std::vector<NamedMatrix> matrices(const FrameRequest& req) const override {
        const Camera cam = request_camera(req);
        const ReflectionMatrices m = reflection_matrices(cam, aspect(req), knobs(req).water_height);
        std::vector<NamedMatrix> out;
        out.push_back({"V", "the camera's view matrix", m.view});
        out.push_back({"P", "the camera's projection (GL clip volume)", m.projection});
        out.push_back({"R", "the mirror at the water plane: translate(0, 2h, 0) * scale(1, -1, 1)", m.mirror});
        out.push_back({"V_reflected", "V * R: the mirrored camera", m.view_reflected});
        out.push_back(
            {"P_oblique", "P with its near plane replaced by the water plane (Lengyel)", m.projection_oblique});
        out.push_back({"RVP_to_tex", "T(0.5) * S(0.5) * P_oblique * V_reflected", m.rvp_to_tex});
        NamedMatrix wp{"world_plane", "the water plane (n, d), oriented towards the camera", glm::mat4(1.0f), true,
                       m.world_plane};
        NamedMatrix vp{"view_plane", "the water plane in the mirrored camera's view space: (V_reflected^-1)^T * plane",
                       glm::mat4(1.0f), true, m.view_plane};
        out.push_back(wp);
        out.push_back(vp);
        return out;
    }

    RenderedFrame render(const FrameRequest& req) const override {
        check_parameters(req.parameters, parameters(req.frame), name());
        FrameSpec spec = find_frame(req.frame);
        if (const auto clip = parameter(req.parameters, "clip")) spec.clip = static_cast<ReflectionClip>(int(*clip));
        if (req.samples > 1 && (spec.kind == FrameKind::reflection_map || spec.kind == FrameKind::reflection_depth))
            throw std::invalid_argument(std::string("landscape frame '") + spec.name +
                                        "' is the reflection pass, which renders one sample per pixel (the water "
                                        "reads it as a texture): --samples applies to the camera's view");
        const Knobs k = knobs(req);
        const Camera cam = request_camera(req);
        const ReflectionMatrices m = reflection_matrices(cam, aspect(req), k.water_height);
        // One render at a time: the passes and targets are the scene's, kept between frames.
        const std::lock_guard<std::mutex> lock(targets_mutex_);
        LandscapeTargets& t = targets(req);
        RenderedFrame f;

        // Pass 1: the shadow map (every patch, the camera's level of detail).
        f.passes.push_back({"shadow map", render_shadow_map(m, cam, t, k)});
        const ShadowMap& shadow = t.shadow;

        // Pass 2: the reflection map.
        const Image2D<glm::vec4>& reflection = t.reflection;
        const PassStats reflection_stats = render_reflection(m, cam, spec.clip, shadow, req, t, k);
        if (spec.kind == FrameKind::reflection_map || spec.kind == FrameKind::reflection_depth) {
            // The frame is the reflection pass itself: it is the frame's last pass.
            f.passes.push_back({"reflection", reflection_stats});
            f.depth = t.reflection_depth;
            if (spec.kind == FrameKind::reflection_map) {
                f.color = reflection;
            } else {
                f.color = depth_as_grey(t.reflection_depth);
            }
            f.aovs.emplace_back("reflection.depth", t.reflection_depth);
            f.aovs.emplace_back("reflection.height", reflection_height(m, cam, spec.clip, req, k));
            return f;
        }
        f.passes.push_back({"reflection", reflection_stats});

        // Passes 3–5 into the camera's view, in three render passes over the same colour and depth
        // buffers that differ in their extra draw buffers (the EXR channels): the terrain writes
        // its path lengths to one, the water its src0, R and src1 to two others, and the rocket,
        // sky and trail none, so that each channel holds what its own pass wrote. A caller that
        // reads no AOVs gets passes without those draw buffers: the colour and depth are the same.
        const bool aovs = req.aovs;
        if (aovs) {
            t.make_aov_buffers();
            t.path.fill(glm::vec4(-1.0f));  // −1: no terrain here
            t.water_add.fill(glm::vec4(0.0f));
            t.water_mul.fill(glm::vec4(0.0f));
        }
        const ViewSetup camera_view = direct_view(m, cam, k);
        PassStats camera_stats;
        {
            Framebuffer fb = t.camera_framebuffer();
            if (aovs) fb.extra_color[0] = &t.path;
            RenderPass& pass = t.pass(t.terrain_pass[aovs], fb);
            pass.clear(glm::vec4(0.0f, 0.0f, 0.0f, 1.0f), 1.0f);
            select_patches(camera_view, cam, t.camera_mesh);
            if (spec.kind == FrameKind::water_buffer) {
                draw_terrain_black(pass, camera_view, t.camera_mesh);
            } else {
                draw_terrain(pass, camera_view, t.camera_mesh, shadow, spec.terrain, false);
            }
            pass.finish();
            camera_stats += pass.stats();
        }
        if (aovs) add_rgb(f, "terrain", resolved(t.color, t.samples, Resolve::average));
        if (spec.water) {
            Framebuffer fb = t.camera_framebuffer();
            if (aovs) {
                fb.extra_color[0] = &t.water_add;
                fb.extra_color[1] = &t.water_mul;
            }
            RenderPass& pass = t.pass(t.water_pass[aovs], fb);
            draw_water(pass, camera_view, reflection, m.rvp_to_tex, cam.eye, spec.water_output, spec.lookup);
            pass.finish();
            camera_stats += pass.stats();
        }
        if (spec.kind == FrameKind::composite) {
            RenderPass& pass = t.pass(t.overlay_pass, t.camera_framebuffer());
            draw_rocket(pass, camera_view);
            draw_sky(pass, camera_view);
            if (spec.trail) draw_trail(pass, camera_view, req.time, glm::vec2(req.width, req.height), t);
            pass.finish();
            camera_stats += pass.stats();
        }
        f.passes.push_back({"camera", camera_stats});
        // The view's samples resolved: colour averaged, depth and the data channels sample 0.
        f.color = resolved(t.color, t.samples, Resolve::average);
        f.depth = resolved(t.depth, t.samples, Resolve::first_sample);

        if (aovs) {
            add_rgb(f, "reflection", reflection);
            add_channel_aovs(f, resolved(t.path, t.samples, Resolve::first_sample),
                             {"path.eye", "path.sun", "path.length"});
            add_channel_aovs(f, resolved(t.water_add, t.samples, Resolve::first_sample),
                             {"water.add.R", "water.add.G", "water.add.B", "water.fresnel"});
            add_channel_aovs(f, resolved(t.water_mul, t.samples, Resolve::first_sample),
                             {"water.mul.R", "water.mul.G", "water.mul.B"});
        }
        return f;
    }

private:
    static float aspect(const FrameRequest& req) { return float(req.width) / float(req.height); }

    const FrameSpec& find_frame(const std::string& frame) const {
        return frames_[find_named(frames(), frame, "frame", name())];
    }
    // The frame's own camera unless another is asked for by name or given; then the orbit.
    Camera request_camera(const FrameRequest& req) const {
        if (req.custom_camera) return orbit_camera(*req.custom_camera, req.parameters);
        const std::string camera = req.camera.empty() ? std::string(find_frame(req.frame).camera) : req.camera;
        return orbit_camera(cameras_[find_named(cameras(), camera, "camera", name())].camera, req.parameters);
    }

    // The sun's direction of propagation from its azimuth and elevation (degrees) towards the sun.
    static glm::vec3 sun_from_angles(float azimuth, float elevation) {
        const float a = glm::radians(azimuth), e = glm::radians(elevation);
        return -glm::vec3(std::cos(e) * std::sin(a), std::sin(e), std::cos(e) * std::cos(a));
    }

    Knobs knobs(const FrameRequest& req) const {
        const ParameterValues& v = req.parameters;
        Knobs k;
        k.water_height = parameter(v, "water.height").value_or(setup_.water_height);
        k.sun_direction = setup_.sun_direction;
        const auto azimuth = parameter(v, "sun.azimuth"), elevation = parameter(v, "sun.elevation");
        const SunAngles own = sun_angles();
        const float a = azimuth.value_or(own.azimuth), e = elevation.value_or(own.elevation);
        if (a != own.azimuth || e != own.elevation) k.sun_direction = sun_from_angles(a, e);
        const glm::vec3 sigma = water_extinction();
        k.sigma_t = {parameter(v, "sigma_t.r").value_or(sigma.r), parameter(v, "sigma_t.g").value_or(sigma.g),
                     parameter(v, "sigma_t.b").value_or(sigma.b)};
        k.fresnel_r0 = parameter(v, "fresnel.r0").value_or(water_fresnel_r0);
        k.wave_strength = parameter(v, "waves").value_or(wave_strength);
        k.lod_distance = parameter(v, "lod.distance").value_or(PatchSelection{}.lod_distance);
        return k;
    }

    // The setup's sun as azimuth and elevation (degrees) of the direction towards it.
    struct SunAngles {
        float azimuth, elevation;
    };
    SunAngles sun_angles() const {
        const glm::vec3 to_sun = -setup_.sun_direction;
        return {glm::degrees(std::atan2(to_sun.x, to_sun.z)), glm::degrees(std::asin(to_sun.y))};
    }

public:
    std::vector<SceneParameter> parameters(const std::string& frame) const override {
        const FrameSpec& spec = find_frame(frame);
        const glm::vec3 sigma = water_extinction();
        const SunAngles sun = sun_angles();
        std::vector<SceneParameter> p = {
            {"clip", "how the reflection pass keeps out what lies below the water (none shows it: wrong)",
             static_cast<float>(spec.clip), 0.0f, 0.0f, 1.0f, {"none", "discard", "oblique"}},
            {"water.height", "the water plane's height y = h (the mirror of the reflection pass)", setup_.water_height,
             15.0f, 45.0f, 0.0f, {}},
            {"sun.azimuth", "the sun's azimuth, degrees (0 = towards +z)", sun.azimuth, -180.0f, 180.0f, 0.0f, {}},
            {"sun.elevation", "the sun's elevation above the horizon, degrees", sun.elevation, 5.0f, 89.0f, 0.0f, {}},
            {"sigma_t.r", "the water's extinction sigma_t, red, per unit (Beer: T = exp(-sigma_t d))", sigma.r, 0.0f,
             0.5f, 0.0f, {}},
            {"sigma_t.g", "the water's extinction sigma_t, green, per unit", sigma.g, 0.0f, 0.5f, 0.0f, {}},
            {"sigma_t.b", "the water's extinction sigma_t, blue, per unit", sigma.b, 0.0f, 0.5f, 0.0f, {}},
            {"fresnel.r0", "Schlick's R0: the reflectance looking straight down (water: 0.02)", water_fresnel_r0, 0.0f,
             1.0f, 0.0f, {}},
            {"waves", "the wave normals' strength (0 = a flat mirror)", wave_strength, 0.0f, 0.5f, 0.0f, {}},
            {"lod.distance", "level of detail: full terrain resolution within this distance, half up to twice it, ...",
             PatchSelection{}.lod_distance, 10.0f, 1000.0f, 0.0f, {}},
        };
        for (SceneParameter& o : orbit_parameters()) p.push_back(std::move(o));
        return p;
    }

private:
    static constexpr float wave_strength = 0.06f;

    // Where the rocket flies: placed so that the camera of the sheet sees it where the figure has
    // it (the nozzle at about (390, 45) of 512², climbing to the upper right, the trail coming up
    // from behind the far hills left of the middle).
    RocketFlight rocket_flight() const {
        const Camera& c = setup_.camera;
        const glm::mat4 inv = glm::inverse(c.projection(1.0f) * c.view());
        // A point at pixel (px, py) of 512² (y down, as the figure is read) and distance d.
        const auto at_pixel = [&](float px, float py, float d) {
            const glm::vec2 ndc(px / 256.0f - 1.0f, 1.0f - py / 256.0f);
            const glm::vec3 far = dehomogenize(inv * glm::vec4(ndc, 1.0f, 1.0f));
            return c.eye + d * glm::normalize(far - c.eye);
        };
        RocketFlight f;
        f.nozzle = at_pixel(388.0f, 46.0f, 650.0f);
        f.bend = at_pixel(215.0f, 175.0f, 900.0f);
        f.launch = at_pixel(172.0f, 250.0f, 1150.0f);
        f.length = 16.0f;
        return f;
    }

    // The map's texels follow the image's: 4 per image pixel along the larger side (2048 at 512²),
    // at least 256 and at most the setup's size.
    int shadow_map_size(const FrameRequest& req) const {
        return std::clamp(4 * std::max(req.width, req.height), 256, setup_.shadow_map_size);
    }

    // The light pass into the targets' shadow map, on a ShadowPass kept between frames.
    PassStats render_shadow_map(const ReflectionMatrices& m, const Camera& cam, LandscapeTargets& t,
                                const Knobs& k) const {
        ShadowMap& map = t.shadow;
        map.light = directional_light_matrices(k.sun_direction, assets().bounds);
        TerrainMesh& mesh = t.shadow_mesh;
        PatchSelection sel;
        sel.cull = false;
        sel.lod_eye = cam.eye;
        sel.lod_distance = k.lod_distance;  // the camera pass's level of detail, …
        // … but no caster grid finer than about 2.5 shadow-map texels: the map's texel is 1.7
        // units at 2048² (512² frames), coarser than the camera's full-detail grid of 1 unit, so
        // casters at a 4-unit grid write nearly the same depths. Measured on the final frame at
        // 512²: 288k instead of 549k shadow triangles; 10 pixels change, 6 by more than 1/255,
        // the largest by 0.022 (an 8-unit grid: 180k, 26 pixels above 1/255, up to 0.030; a
        // 16-unit grid: 525 pixels, up to 0.16, visible). The receivers' bias of 3 units absorbs
        // the coarser surface's chords.
        const float texel = shadow_texel_world_size(map, assets().bounds.lo);
        while (2 * sel.min_step <= int(2.5f * texel)) sel.min_step *= 2;
        // Only patches whose shadow can fall into a view that reads the map: the camera's and the
        // mirrored camera's (culled like their own patches, with the standard projection). The
        // sun shines towards +z, the course's camera looks towards −z: the full-detail ground
        // behind the camera casts its shadows away from everything seen. The margin of 4 texels
        // covers the 2 × 2 PCF footprint (terrain_patches.h, Frustum::shadow_reaches).
        sel.receiver_views = {direct_view(m, cam, k).cull_vp, mirrored_view(m, cam, ReflectionClip::none, k).cull_vp};
        sel.light_direction = k.sun_direction;
        sel.caster_margin = 4.0f * texel;
        assets().patches.build(sel, mesh);
        if (!t.shadow_pass)
            t.shadow_pass = std::make_unique<ShadowPass>(map, PolygonOffset{}, CullFace::none, t.threads);
        ShadowPass& pass = *t.shadow_pass;
        pass.begin_frame();
        // The displaced grid as positions (the light pass takes any vertex with a position).
        std::vector<CasterVertex>& positions = t.caster_positions;
        positions.resize(mesh.vertices.size());
        for (std::size_t k = 0; k < mesh.vertices.size(); ++k) {
            const GridVertex& v = mesh.vertices[k];
            const glm::vec2 xz = assets().field.world_xz(v.i, v.j);
            positions[k].position = {xz.x, assets().field.at(int(v.i), int(v.j)) - v.drop, xz.y};
        }
        pass.draw(std::span<const CasterVertex>(positions), std::span<const std::uint32_t>(mesh.indices));
        pass.draw(std::span<const MeshVertex>(rocket_.vertices), std::span<const std::uint32_t>(rocket_.indices));
        pass.finish();
        return pass.stats();
    }

    ViewSetup direct_view(const ReflectionMatrices& m, const Camera& cam, const Knobs& k) const {
        ViewSetup v;
        v.knobs = &k;
        v.view = m.view;
        v.projection = m.projection;
        v.sky_inverse_vp = glm::inverse(m.projection * m.view);
        v.eye = cam.eye;
        v.real_eye = cam.eye;
        v.cull_vp = m.projection * m.view;
        return v;
    }

    ViewSetup mirrored_view(const ReflectionMatrices& m, const Camera& cam, ReflectionClip clip, const Knobs& k) const {
        ViewSetup v;
        v.knobs = &k;
        v.view = m.view_reflected;
        v.projection = clip == ReflectionClip::oblique ? m.projection_oblique : m.projection;
        v.sky_inverse_vp = glm::inverse(m.projection * m.view_reflected);
        v.eye = glm::vec3(m.mirror * glm::vec4(cam.eye, 1.0f));
        v.real_eye = cam.eye;
        v.cull_vp = m.projection * m.view_reflected;
        if (clip != ReflectionClip::none) v.keep_side = m.world_plane;
        v.front_face = FrontFace::cw;  // det R = −1 turns every triangle's winding
        v.mirrored = true;
        v.discard = clip == ReflectionClip::discard;
        v.clip_plane = m.world_plane;
        return v;
    }

    void select_patches(const ViewSetup& v, const Camera& cam, TerrainMesh& mesh) const {
        PatchSelection sel;
        sel.view_projection = v.cull_vp;
        sel.lod_eye = cam.eye;  // the real camera decides the detail, also for its reflection
        sel.lod_distance = v.knobs->lod_distance;
        sel.keep_side = v.keep_side;
        sel.skirts = !v.mirrored;
        assets().patches.build(sel, mesh);
    }

    RenderState opaque_state(const ViewSetup& v) const {
        RenderState s;
        s.depth.test = true;
        s.raster.cull = CullFace::back;
        s.raster.front_face = v.front_face;
        return s;
    }

    template <bool Discard>
    TerrainShader<Discard> terrain_shader(const ViewSetup& v, const ShadowMap& shadow, TerrainOutput out) const {
        TerrainShader<Discard> fs{};
        fs.textures = &assets().textures;
        fs.sampler = terrain_sampler();
        fs.shadow = &shadow;
        fs.shadow_sampler = TerrainShadowSampler{};
        // 3 units where the sun faces the ground, up to 12 where it grazes it.
        fs.bias.depth = DepthBias::grazing_scaled;
        fs.bias.constant = 3.0f / (shadow.light.far_plane - shadow.light.near_plane);
        fs.bias.grazing_scale = 3.0f;
        fs.sun = scene_sun(v.knobs->sun_direction);
        fs.water_height = v.knobs->water_height;
        fs.eye = v.real_eye;
        fs.sigma_t = v.knobs->sigma_t;
        fs.output = out;
        fs.clip_plane = v.clip_plane;
        return fs;
    }

    void draw_terrain(RenderPass& pass, const ViewSetup& v, const TerrainMesh& mesh, const ShadowMap& shadow,
                      TerrainOutput out, bool discard) const {
        const TerrainVertexShader vs{&assets().field, v.projection * v.view, shadow.world_to_texture()};
        const auto vertices = std::span<const GridVertex>(mesh.vertices);
        const auto indices = std::span<const std::uint32_t>(mesh.indices);
        if (discard)
            pass.draw(vertices, indices, vs, terrain_shader<true>(v, shadow, out), opaque_state(v));
        else
            pass.draw(vertices, indices, vs, terrain_shader<false>(v, shadow, out), opaque_state(v));
    }

    void draw_terrain_black(RenderPass& pass, const ViewSetup& v, const TerrainMesh& mesh) const {
        const TerrainVertexShader vs{&assets().field, v.projection * v.view, glm::mat4(1.0f)};
        pass.draw(std::span<const GridVertex>(mesh.vertices), std::span<const std::uint32_t>(mesh.indices), vs,
                  BlackShader{}, opaque_state(v));
    }

    void draw_rocket(RenderPass& pass, const ViewSetup& v) const {
        const LitShader fs{glm::vec3(0.03f), scene_sun(v.knobs->sun_direction), glm::vec3(0.0f)};
        pass.draw(std::span<const MeshVertex>(rocket_.vertices), std::span<const std::uint32_t>(rocket_.indices),
                  LitVertexShader{v.projection * v.view}, fs, opaque_state(v));
    }

    void draw_sky(RenderPass& pass, const ViewSetup& v) const {
        RenderState s;
        s.depth.test = true;
        s.depth.func = CompareFunc::lequal;
        s.depth.write = false;
        const auto tri = sky_triangle();
        pass.draw(std::span<const SkyVertex>(tri), {}, SkyVertexShader{},
                  SkyShader{v.sky_inverse_vp, v.eye, -v.knobs->sun_direction, SkyColors{}}, s);
    }

    void draw_trail(RenderPass& pass, const ViewSetup& v, double time, glm::vec2 viewport,
                    LandscapeTargets& t) const {
        std::vector<Particle>& particles = t.particles;
        particles = rocket_trail(flight_, 700, time, 5u);
        sort_back_to_front(particles, v.view);
        ParticleBuffers& buffers = t.particle_buffers;
        const ParticleFragmentShader fs{&assets().puff, puff_sampler(), rocket_smoke_color,
                                        ParticleOutput::premultiplied_mix};
        const glm::mat4 vp = v.projection * v.view;
        if (v.discard)  // the discard variant clips the trail too, as the oblique plane does
            draw_particles(pass, particles, v.view, vp,
                           PlaneDiscard<ParticleFragmentShader>{fs, glm::inverse(vp), viewport, v.clip_plane},
                           blend_premultiplied_alpha(), buffers);
        else
            draw_particles(pass, particles, v.view, vp, fs, blend_premultiplied_alpha(), buffers);
    }

    // The water plane: one quad over the whole terrain at y = h.
    void draw_water(RenderPass& pass, const ViewSetup& v, const Image2D<glm::vec4>& reflection,
                    const glm::mat4& rvp_to_tex, const glm::vec3& eye, WaterOutput out,
                    ReflectionLookup lookup) const {
        const Bounds b = assets().bounds;
        const float h = v.knobs->water_height;
        const WaterVertex quad[4] = {
            {{b.lo.x, h, b.lo.z}}, {{b.lo.x, h, b.hi.z}}, {{b.hi.x, h, b.hi.z}}, {{b.hi.x, h, b.lo.z}}};
        const std::uint32_t idx[6] = {0, 1, 2, 0, 2, 3};
        const glm::vec3 surface = glm::pow(glm::vec3(0.6f, 0.8f, 0.8f), glm::vec3(1.5f));
        const WaterShader fs{&reflection, ReflectionSampler{}, &assets().textures, rvp_to_tex, eye, h,
                             v.knobs->wave_strength, surface, lookup, out, v.knobs->fresnel_r0};
        RenderState s;
        s.depth.test = true;
        s.raster.cull = CullFace::none;  // seen from above and from below
        if (out == WaterOutput::blended) s.blend = blend_dual_source_water();
        pass.draw(std::span<const WaterVertex>(quad), std::span<const std::uint32_t>(idx),
                  WaterVertexShader{v.projection * v.view}, fs, s);
    }

    PassStats render_reflection(const ReflectionMatrices& m, const Camera& cam, ReflectionClip clip,
                                const ShadowMap& shadow, const FrameRequest& req, LandscapeTargets& t,
                                const Knobs& k) const {
        const ViewSetup v = mirrored_view(m, cam, clip, k);
        RenderPass& pass = t.pass(t.reflection_pass, Framebuffer{&t.reflection, &t.reflection_depth});
        pass.clear(glm::vec4(0.0f, 0.0f, 0.0f, 1.0f), 1.0f);
        select_patches(v, cam, t.reflection_mesh);
        draw_terrain(pass, v, t.reflection_mesh, shadow, TerrainOutput::absorbed, v.discard);
        draw_rocket(pass, v);
        draw_sky(pass, v);
        draw_trail(pass, v, req.time, glm::vec2(req.width, req.height), t);
        pass.finish();
        return pass.stats();
    }

    // The world height of what each pixel of the reflection map shows (+∞ for the sky): the
    // tests' check that nothing behind the plane survives clipping.
    Image2D<float> reflection_height(const ReflectionMatrices& m, const Camera& cam, ReflectionClip clip,
                                     const FrameRequest& req, const Knobs& k) const {
        const ViewSetup v = mirrored_view(m, cam, clip, k);
        Image2D<glm::vec4> color(req.width, req.height);
        Image2D<float> depth(req.width, req.height);
        RenderPass pass(Framebuffer{&color, &depth}, req.threads);
        pass.clear(glm::vec4(std::numeric_limits<float>::infinity()), 1.0f);
        TerrainMesh mesh;
        select_patches(v, cam, mesh);
        const TerrainVertexShader vs{&assets().field, v.projection * v.view, glm::mat4(1.0f)};
        pass.draw(std::span<const GridVertex>(mesh.vertices), std::span<const std::uint32_t>(mesh.indices), vs,
                  HeightShader{v.discard, v.clip_plane}, opaque_state(v));
        pass.finish();
        Image2D<float> out(req.width, req.height);
        for (std::size_t k = 0; k < out.texels.size(); ++k) out.texels[k] = color.texels[k].r;
        return out;
    }

    // Window depth stretched to [0, 1] over the range the image uses (the sky at 1 stays white):
    // a perspective depth buffer is nearly 1 everywhere, so the raw values would show nothing.
    static Image2D<glm::vec4> depth_as_grey(const Image2D<float>& depth) {
        float lo = 1.0f, hi = 0.0f;
        for (float z : depth.texels)
            if (z < 1.0f) {
                lo = std::min(lo, z);
                hi = std::max(hi, z);
            }
        Image2D<glm::vec4> img(depth.width, depth.height);
        for (std::size_t k = 0; k < img.texels.size(); ++k) {
            const float z = depth.texels[k];
            const float g = z >= 1.0f || hi <= lo ? 1.0f : (z - lo) / (hi - lo);
            img.texels[k] = glm::vec4(glm::vec3(g), 1.0f);
        }
        return img;
    }

    static void add_rgb(RenderedFrame& f, const std::string& name, const Image2D<glm::vec4>& img) {
        for (int c = 0; c < 3; ++c) {
            Image2D<float> ch(img.width, img.height);
            for (std::size_t k = 0; k < ch.texels.size(); ++k) ch.texels[k] = img.texels[k][c];
            f.aovs.emplace_back(name + "." + "RGB"[c], std::move(ch));
        }
    }

    // The height field, its patches and the textures take seconds to build: they are made on
    // the first render, not when the scene is listed (`rasterkit scenes` builds every scene).
    struct Assets {
        explicit Assets(const HeightfieldParams& p)
            : field(p),
              bounds(field.bounds()),
              patches(field),
              textures(make_terrain_textures()),
              puff(make_puff_texture()) {}
        Heightfield field;
        Bounds bounds;  // of the whole terrain
        TerrainPatches patches;
        TerrainTextures textures;
        Texture2D<glm::vec4> puff;
    };
    const Assets& assets() const {
        std::call_once(assets_once_, [&] { assets_ = std::make_unique<const Assets>(setup_.field); });
        return *assets_;
    }

    // The targets and passes for this request's size and thread count, kept from the last frame
    // when it had the same (LandscapeTargets). Called with targets_mutex_ held.
    LandscapeTargets& targets(const FrameRequest& req) const {
        const int shadow = shadow_map_size(req);
        if (!targets_ || !targets_->fits(req.width, req.height, req.threads, shadow, req.samples)) {
            targets_.reset();  // the old ones' memory first
            targets_ = std::make_unique<LandscapeTargets>(req.width, req.height, req.threads, shadow, req.samples);
        }
        return *targets_;
    }

    LandscapeSetup setup_;
    mutable std::once_flag assets_once_;
    mutable std::unique_ptr<const Assets> assets_;
    mutable std::mutex targets_mutex_;
    mutable std::unique_ptr<LandscapeTargets> targets_;
    std::vector<FrameSpec> frames_;
    std::vector<NamedCamera> cameras_;
    RocketFlight flight_;
    TriangleMesh rocket_;
};

}  // namespace

std::unique_ptr<Scene> make_landscape_scene() { return std::make_unique<LandscapeScene>(); }

}  // namespace rk
