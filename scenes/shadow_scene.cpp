#include "scenes/shadow_scene.h"

#include "pipeline/render_pass.h"
#include "pipeline/techniques/shadow_pass.h"
#include "pipeline/techniques/texture_space.h"
#include "pipeline/world_position_shader.h"
#include "scenes/sampled_attachment.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace rk {

ShadowSceneSetup shadow_scene_setup() {
    ShadowSceneSetup s;
    // The course's spot light and camera (docs/shadow-mapping.md lists the numbers).
    s.light.position = {17.20f, 18.57f, -3.54f};
    s.light.direction = glm::normalize(glm::vec3(-0.742f, -0.660f, 0.119f));
    s.light.up = {0.0f, 1.0f, 0.0f};
    s.light.fov_degrees = 45.0f;
    s.light.near_plane = 10.0f;
    s.light.far_plane = 65.0f;
    s.light.cos_inner = std::cos(glm::radians(1.0f));
    s.light.cos_outer = std::cos(glm::radians(22.5f));
    s.light.emission = 450.0f;
    s.camera.eye = {22.23f, 25.59f, 18.17f};
    s.camera.target = s.camera.eye + glm::normalize(glm::vec3(-0.631f, -0.625f, -0.460f));
    // Not given by the course (docs/course.md): 60° matches its result image (the cylinder and
    // the torus land where the image has them).
    s.camera.fov_y_degrees = 60.0f;
    s.camera.near_plane = 0.5f;
    s.camera.far_plane = 200.0f;

    // The course mesh's layout (shadow-scene-donuts.obj), with our own geometry:
    // the 80×80 slab, 0.1 thick, its top at y = 0.05.
    s.objects.push_back(make_box({-40.0f, -0.05f, -40.0f}, {40.0f, 0.05f, 40.0f}));
    // The torus (R = 2, r = 0.5) standing up, tilted back: its axis points almost at the camera.
    {
        const glm::vec3 axis = glm::normalize(glm::vec3(0.686f, 0.530f, 0.498f));
        const glm::vec3 centre(1.02f, 2.76f, 2.25f);
        // Rotate +y (make_torus's axis) onto `axis`.
        const glm::vec3 y(0.0f, 1.0f, 0.0f);
        const float angle = std::acos(glm::dot(y, axis));
        const glm::mat4 m =
            glm::rotate(glm::translate(glm::mat4(1.0f), centre), angle, glm::normalize(glm::cross(y, axis)));
        s.objects.push_back(transformed(make_torus(2.0f, 0.5f, 96, 32), m));
    }
    // The cylinder, r = 1, h = 6, standing on the slab.
    s.objects.push_back(
        transformed(make_cylinder(1.0f, 6.0f, 64), glm::translate(glm::mat4(1.0f), glm::vec3(-8.07f, 0.0f, -4.66f))));
    // In place of the monkey head: a sphere of about its size, resting on the slab.
    s.objects.push_back(
        transformed(make_sphere(2.4f, 64, 32), glm::translate(glm::mat4(1.0f), glm::vec3(-9.25f, 2.45f, 8.36f))));
    return s;
}

namespace {

// ---- Shaders of the camera pass -----------------------------------------------------------------

// Every object receives shadows: the camera pass draws them all with these (the model files'
// surfaces have their own shaders, scenes/model/model_shaders.h).
// World position, normal and shadow-map coordinate (pipeline/world_position_shader.h).
using ReceiverVaryings = ShadowReceiverVaryings;
using ReceiverVertexShader = ShadowReceiverVertexShader<MeshVertex>;

// What the camera pass writes to draw buffer 0, one per slide figure. Draw buffers 1 and 2 get
// the EXR channels in the same pass: (D_t, visibility, D_ref, 1) and (albedo · E, 1).
enum class View : std::uint8_t {
    shaded,           // albedo · E · visibility: the final image
    unshadowed,       // albedo · E: the camera view without shadows
    mask,             // the comparison's result: white lit, black shadowed
    projected_depth,  // the shadow map projected onto the scene (linearised light depth)
};

// A value shown as grey. Like the course's framework, visualisations are written as colours
// (linear, so the PNG encodes them to sRGB like any radiance): the near face then matches the
// course's result image to within ±2 of 255.
inline glm::vec4 grey(float v) { return {v, v, v, 1.0f}; }

struct ReceiverShader {
    static constexpr bool multisample = true;  // --samples
    const ShadowMap* map;
    glm::mat4 world_to_shadow;
    ShadowSampler sampler;
    ShadowBias bias;
    int pcf;
    View view;
    float albedo;
    SpotLight light;
    bool directional;
    glm::vec3 sun_to_light;  // directional: −propagation direction
    float sun_irradiance;

    void operator()(const ReceiverVaryings& in, const FragmentIn& frag, FragmentOut& out) const {
        shade<false>(in, frag, out);
    }
    // The same, its shadow lookup reported to `rasterkit explain` (raster/lookup_trace.h).
    void traced(const ReceiverVaryings& in, const FragmentIn& frag, FragmentOut& out) const {
        shade<true>(in, frag, out);
    }
    template <bool Traced>
    void shade(const ReceiverVaryings& in, const FragmentIn& frag, FragmentOut& out) const {
        glm::vec3 n = glm::normalize(in.normal);
        if (!frag.front_facing) n = -n;  // seen from inside (e.g. cut by the near plane)
        float n_dot_l, irradiance;
        if (directional) {
            n_dot_l = glm::dot(n, sun_to_light);
            irradiance = sun_irradiance * std::max(n_dot_l, 0.0f);
        } else {
            const SpotIllumination s = spot_illumination(light, in.world, n);
            n_dot_l = s.n_dot_l;
            irradiance = s.irradiance;
        }
        // Normal offset moves the lookup point, so its coordinate is computed here; otherwise
        // the interpolated one is used.
        glm::vec4 q = in.shadow_coord;
        if (bias.normal_offset_texels != 0.0f)
            q = world_to_shadow *
                glm::vec4(normal_offset_position(bias, in.world, n, shadow_texel_world_size(*map, in.world)), 1.0f);
        const float b = shadow_bias(bias, n_dot_l);
        const float visibility = Traced ? shadow_visibility_traced(map->depth, sampler, pcf, q, b)
                                        : shadow_visibility(map->depth, sampler, pcf, q, b);
        const float lit = albedo * irradiance;
        // The EXR channels (draw buffers 1 and 2), whatever draw buffer 0 shows.
        const glm::vec3 p = dehomogenize(q);
        out.extra_color[0] = glm::vec4(q.w > 0.0f ? stored_depth(p) : 1.0f, visibility, q.w > 0.0f ? p.z : 1.0f, 1.0f);
        out.extra_color[1] = glm::vec4(glm::vec3(lit), 1.0f);
        switch (view) {
            case View::shaded:
                out.color0 = glm::vec4(glm::vec3(lit * visibility), 1.0f);
                break;
            case View::unshadowed:
                out.color0 = glm::vec4(glm::vec3(lit), 1.0f);
                break;
            case View::mask:
                out.color0 = grey(visibility);
                break;
            case View::projected_depth: {
                // Projective texturing: the shadow map as a slide projector would throw it.
                const bool inside = q.w > 0.0f && p.x >= 0.0f && p.x <= 1.0f && p.y >= 0.0f && p.y <= 1.0f;
                out.color0 = inside ? grey(linear_light_depth(map->light, stored_depth(p))) : glm::vec4(0, 0, 0, 1);
                break;
            }
        }
    }

    // D_t: the shadow map's texel at (s, t) as NEAREST reads it (the border beyond the edges).
    float stored_depth(const glm::vec3& p) const {
        const glm::ivec2 ij =
            nearest_texel({map->depth.width, map->depth.height}, sampler.wrap_s, sampler.wrap_t, glm::vec2(p.x, p.y));
        return fetch_texel(map->depth, ij, sampler.border_depth);
    }
};

// ---- The light frustum overlay -------------------------------------------------------------------

// A vertex already in the camera's clip space (the wire box's lines are built there).
struct WireVertex {
    glm::vec4 clip;
};
struct WireVertexShader {
    using Varyings = NoVaryings;
    void operator()(const WireVertex& in, VertexOut<Varyings>& out) const { out.position = in.clip; }
};
struct WhiteShader {
    static constexpr bool multisample = true;  // --samples
    template <class L>
    void operator()(const Lanes<NoVaryings, L>&, LaneOut<L>& out) const {
        out.color0 = Vec4<L>(L(1.0f));
    }
};

// The frustum's near face with the shadow map on it.
struct FaceVertex {
    glm::vec3 position;
    glm::vec2 st;
};
struct FaceVaryings {
    glm::vec2 st;
};
struct FaceVertexShader {
    using Varyings = FaceVaryings;
    glm::mat4 view_projection;
    void operator()(const FaceVertex& in, VertexOut<Varyings>& out) const {
        out.position = view_projection * glm::vec4(in.position, 1.0f);
        out.varyings.st = in.st;
    }
};
struct FaceShader {
    static constexpr bool multisample = true;  // --samples
    const ShadowMap* map;
    void operator()(const FaceVaryings& in, const FragmentIn&, FragmentOut& out) const {
        const glm::ivec2 ij =
            nearest_texel({map->depth.width, map->depth.height}, Wrap::clamp_to_edge, Wrap::clamp_to_edge, in.st);
        out.color0 = grey(linear_light_depth(map->light, map->depth.at(ij.x, ij.y)));
    }
};

// The corners of the light's frustum: inverse(VP_light) applied to the corners of the NDC cube
// (corner i has x = ±1 by bit 0, y by bit 1, z by bit 2).
std::array<glm::vec3, 8> frustum_corners(const ShadowMap& map) {
    const glm::mat4 inv = glm::inverse(map.view_projection());
    std::array<glm::vec3, 8> c;
    for (int i = 0; i < 8; ++i) {
        const glm::vec4 p =
            inv * glm::vec4((i & 1) ? 1.0f : -1.0f, (i & 2) ? 1.0f : -1.0f, (i & 4) ? 1.0f : -1.0f, 1.0f);
        c[static_cast<std::size_t>(i)] = dehomogenize(p);
    }
    return c;
}

// A 1-pixel line from a to b (world) as two triangles in clip space: the segment is clipped to
// the near plane (z ≥ −w), then widened by ½ pixel each way along its minor axis — the
// parallelogram GL rasterizes for a non-antialiased line of width 1 (GL 4.5 §14.5.2.1).
void add_line(std::vector<WireVertex>& out, const glm::mat4& view_projection, const Viewport& vp, glm::vec3 a,
              glm::vec3 b) {
    glm::vec4 ca = view_projection * glm::vec4(a, 1.0f), cb = view_projection * glm::vec4(b, 1.0f);
    const float da = ca.z + ca.w, db = cb.z + cb.w;  // signed distance to the near plane
    if (da < 0.0f && db < 0.0f) return;
    if (da < 0.0f) ca = ca + (cb - ca) * (da / (da - db));
    if (db < 0.0f) cb = cb + (ca - cb) * (db / (db - da));
    const glm::vec2 na = glm::vec2(ca) / ca.w, nb = glm::vec2(cb) / cb.w;
    const glm::vec2 window_delta = (nb - na) * glm::vec2(0.5f * vp.width, 0.5f * vp.height);
    // ½ pixel in NDC along the minor axis: 2 · ½ / size.
    const glm::vec2 half = std::abs(window_delta.x) >= std::abs(window_delta.y) ? glm::vec2(0.0f, 1.0f / vp.height)
                                                                                : glm::vec2(1.0f / vp.width, 0.0f);
    const auto offset = [&](const glm::vec4& c, float sign) {
        return WireVertex{c + glm::vec4(sign * half * c.w, 0.0f, 0.0f)};
    };
    const WireVertex q[4] = {offset(ca, -1.0f), offset(cb, -1.0f), offset(cb, 1.0f), offset(ca, 1.0f)};
    for (int i : {0, 1, 2, 0, 2, 3}) out.push_back(q[i]);
}

// ---- Frames ------------------------------------------------------------------------------------------

struct FrameSpec {
    const char* name;
    const char* description;
    View view;
    ShadowBias bias;
    std::vector<int> pcf_panels;  // one panel per PCF size (2×2 grid for four)
    bool directional;
    const char* camera;  // the frame's default camera
};

ShadowBias no_bias() {
    ShadowBias b;
    b.depth = DepthBias::none;
    return b;
}
ShadowBias constant_bias(float b_const) {
    ShadowBias b;
    b.depth = DepthBias::constant;
    b.constant = b_const;
    return b;
}
ShadowBias slope_scaled_bias() {
    ShadowBias b;
    b.depth = DepthBias::slope_scaled;
    b.slope_scale = 0.01f;
    b.slope_min = 0.0005f;
    return b;
}
ShadowBias polygon_offset_bias() {
    ShadowBias b = no_bias();
    b.polygon_offset = PolygonOffset{true, 2.0f, 64.0f, 0.0f};
    return b;
}
ShadowBias normal_offset_bias() {
    ShadowBias b = no_bias();
    b.normal_offset_texels = 1.5f;
    return b;
}

// The bias modes a request chooses from (parameter bias.mode), and which one a bias is.
constexpr std::array<const char*, 5> bias_modes = {"none", "constant", "slope-scaled", "polygon-offset",
                                                   "normal-offset"};
int bias_mode(const ShadowBias& b) {
    if (b.polygon_offset.enabled) return 3;
    if (b.normal_offset_texels != 0.0f) return 4;
    return b.depth == DepthBias::constant ? 1 : b.depth == DepthBias::slope_scaled ? 2 : 0;
}

std::vector<FrameSpec> frame_specs(const ShadowSceneSetup& setup) {
    const ShadowBias course = setup.bias;  // constant 0.003
    return {
        {"shadows",
         "the course's result image: camera view with shadows and shading (bias 0.003)",
         View::shaded,
         course,
         {1},
         false,
         "sheet"},
        {"no-shadows",
         "camera view without shadows (slide 'Kameraansicht ohne Schatten')",
         View::unshadowed,
         course,
         {1},
         false,
         "sheet"},
        {"light-depth",
         "the light's depth buffer projected onto the scene (slide 'Tiefenpuffer projiziert auf Szene')",
         View::projected_depth,
         course,
         {1},
         false,
         "sheet"},
        {"shadow-mask",
         "result of the depth comparison, white lit / black shadowed (slide 'Shadow Mask')",
         View::mask,
         course,
         {1},
         false,
         "sheet"},
        {"acne",
         "shadows without bias: shadow acne (slide 'ohne Shadow Bias')",
         View::shaded,
         no_bias(),
         {1},
         false,
         "closeup"},
        {"bias",
         "shadows with the course's constant bias 0.003 (slide 'mit Shadow Bias')",
         View::shaded,
         course,
         {1},
         false,
         "closeup"},
        {"peter-panning",
         "too much bias (0.03): shadows detach from their casters",
         View::shaded,
         constant_bias(0.03f),
         {1},
         false,
         "closeup"},
        {"pcf",
         "PCF side by side: 1x1 | 2x2 bilinear (top), 3x3 | 5x5 (bottom)",
         View::shaded,
         course,
         {1, 2, 3, 5},
         false,
         "pcf"},
        {"slope-scaled",
         "slope-scaled bias max(0.01(1 - N.L), 0.0005) instead of the constant",
         View::shaded,
         slope_scaled_bias(),
         {1},
         false,
         "closeup"},
        {"polygon-offset",
         "polygon offset (factor 2, units 64) in the light pass instead of a bias",
         View::shaded,
         polygon_offset_bias(),
         {1},
         false,
         "closeup"},
        {"normal-offset",
         "normal offset (1.5 texels along N) instead of a depth bias",
         View::shaded,
         normal_offset_bias(),
         {1},
         false,
         "closeup"},
        {"directional",
         "a directional light (orthographic shadow map fitted to the scene's bounds)",
         View::shaded,
         course,
         {1},
         true,
         "sheet"},
    };
}

std::vector<NamedCamera> scene_cameras(const ShadowSceneSetup& setup) {
    Camera closeup;
    closeup.eye = {0.0f, 9.0f, 16.0f};
    closeup.target = {-12.0f, 0.0f, 0.0f};
    closeup.fov_y_degrees = 45.0f;
    closeup.near_plane = 0.5f;
    closeup.far_plane = 200.0f;
    Camera pcf;
    pcf.eye = {-3.0f, 5.0f, 5.0f};
    pcf.target = {-1.6f, 0.0f, 3.4f};
    pcf.fov_y_degrees = 34.0f;
    pcf.near_plane = 0.1f;
    pcf.far_plane = 100.0f;
    return {{"sheet", "the course's view of the scene (the exercise's figure)", setup.camera},
            {"closeup", "close to the cylinder and the sphere: acne and detached shadows", closeup},
            {"pcf", "looking down at the torus's shadow (the lit hole in it), for the PCF comparison", pcf}};
}

class ShadowScene final : public Scene {
public:
    ShadowScene() : setup_(shadow_scene_setup()), frames_(frame_specs(setup_)), cameras_(scene_cameras(setup_)) {
        bounds_ = mesh_bounds(setup_.objects.front());
        for (const TriangleMesh& m : setup_.objects) {
            const Bounds b = mesh_bounds(m);
            bounds_.lo = glm::min(bounds_.lo, b.lo);
            bounds_.hi = glm::max(bounds_.hi, b.hi);
        }
    }

    std::string name() const override { return "shadow"; }
    std::string description() const override {
        return "the course's shadow-mapping scene: spot light, shadow map, bias, PCF (the exercise's first task)";
    }
    std::vector<NamedItem> frames() const override { return frame_items(std::span<const FrameSpec>(frames_)); }
    std::vector<NamedItem> cameras() const override { return camera_items(cameras_); }

    std::vector<SceneParameter> parameters(const std::string& frame) const override {
        const FrameSpec& spec = find_frame(frame);
        const ShadowBias& b = spec.bias;
        const ShadowBias slope = slope_scaled_bias(), offset = polygon_offset_bias(), normal = normal_offset_bias();
        const float pcf = static_cast<float>(spec.pcf_panels.front());
        std::vector<SceneParameter> p = {
            {"bias.mode", "how the lookup keeps a surface from shadowing itself (slides 'Shadow Bias')",
             static_cast<float>(bias_mode(b)), 0.0f, 0.0f, 1.0f, {bias_modes.begin(), bias_modes.end()}},
            {"bias.constant", "constant: b in D_ref - b <= D_t, window depth (the course: 0.003; 0 gives acne)",
             b.depth == DepthBias::constant ? b.constant : setup_.bias.constant, 0.0f, 0.05f, 0.0f, {}},
            {"bias.slope", "slope-scaled: k of max(k (1 - N.L), 0.0005)",
             b.depth == DepthBias::slope_scaled ? b.slope_scale : slope.slope_scale, 0.0f, 0.05f, 0.0f, {}},
            {"offset.factor", "polygon offset in the light pass: factor (times the depth slope)",
             (b.polygon_offset.enabled ? b : offset).polygon_offset.factor, 0.0f, 8.0f, 0.0f, {}},
            {"offset.units", "polygon offset in the light pass: units (of the depth resolution)",
             (b.polygon_offset.enabled ? b : offset).polygon_offset.units, 0.0f, 256.0f, 0.0f, {}},
            {"normal-offset", "normal offset: the lookup moved along N by this many texels",
             b.normal_offset_texels != 0.0f ? b.normal_offset_texels : normal.normal_offset_texels, 0.0f, 4.0f,
             0.0f, {}},
            {"map.size", "shadow map resolution, texels per side", static_cast<float>(setup_.shadow_map_size), 64.0f,
             4096.0f, 64.0f, {}},
        };
        if (spec.pcf_panels.size() == 1)  // the pcf frame shows four sizes side by side
            p.push_back({"pcf", "PCF: n x n comparisons averaged (1 = one NEAREST compare, 2 = LINEAR)", pcf, 1.0f,
                         7.0f, 1.0f, {}});
        if (!spec.directional)
            for (int i = 0; i < 3; ++i)
                p.push_back({std::string("light.") + "xyz"[i],
                             "the spot light's position (it keeps aiming at the same point)", setup_.light.position[i],
                             i == 1 ? 2.0f : -40.0f, 40.0f, 0.0f, {}});
        for (SceneParameter& o : orbit_parameters()) p.push_back(std::move(o));
        return p;
    }

    RenderedFrame render(const FrameRequest& req) const override {
        check_parameters(req.parameters, parameters(req.frame), name());
        const FrameSpec spec = adjusted_frame(find_frame(req.frame), req.parameters);
        const Camera camera = orbit_camera(
            req.custom_camera ? *req.custom_camera : find_camera(req.camera.empty() ? spec.camera : req.camera),
            req.parameters);
        const SpotLight spot = adjusted_light(req.parameters);
        const int map_size =
            static_cast<int>(parameter(req.parameters, "map.size").value_or(float(setup_.shadow_map_size)));

        // Pass 1: the shadow map.
        const LightMatrices light =
            spec.directional ? directional_light_matrices(sun_direction(), bounds_) : spot_light_matrices(spot);
        ShadowMap map = make_shadow_map(map_size, light);
        RenderedFrame f;
        {
            ShadowPass pass(map, spec.bias.polygon_offset, CullFace::none, req.threads);
            for (const TriangleMesh& m : setup_.objects)
                pass.draw(std::span<const MeshVertex>(m.vertices), std::span<const std::uint32_t>(m.indices));
            pass.finish();
            f.passes.push_back({"shadow map", pass.stats()});
        }

        // Pass 2: the camera pass. Draw buffer 0 is the frame; the EXR channels go to draw buffers
        // 1 and 2 in the same pass (multiple render targets), which start as glClearBufferfv
        // would leave them: (1, 0, 1, 0) — far, shadowed, far — and 0. A caller that reads no
        // AOV (a PNG) gets no draw buffers 1 and 2: their outputs are discarded, as GL discards
        // outputs whose draw buffer is GL_NONE, and draw buffer 0 is written the same.
        f.color = Image2D<glm::vec4>(req.width, req.height, glm::vec4(0.0f));
        f.depth = Image2D<float>(req.width, req.height, 1.0f);
        Image2D<glm::vec4> aov_light, aov_lit;
        if (req.aovs) {
            aov_light = Image2D<glm::vec4>(req.width, req.height, glm::vec4(1, 0, 1, 0));
            aov_lit = Image2D<glm::vec4>(req.width, req.height, glm::vec4(0.0f));
        }
        {
            // With --samples N the camera pass is multisampled (the shadow map stays one depth per
            // texel: the receivers read it, they do not draw into it).
            SampledAttachment<glm::vec4> color(f.color, req.samples, Resolve::average);
            SampledAttachment<float> depth(f.depth, req.samples, Resolve::first_sample);
            SampledAttachment<glm::vec4> light(aov_light, req.aovs ? req.samples : 1, Resolve::first_sample);
            SampledAttachment<glm::vec4> lit(aov_lit, req.aovs ? req.samples : 1, Resolve::average);
            Framebuffer fb{color.target(), depth.target()};
            if (req.aovs) fb.extra_color = {light.target(), lit.target(), nullptr};
            fb.samples = req.samples;
            RenderPass pass(fb, req.threads);
            pass.clear(glm::vec4(0, 0, 0, 1), 1.0f);
            const int panels = static_cast<int>(spec.pcf_panels.size());
            const int columns = panels > 1 ? 2 : 1, rows = (panels + columns - 1) / columns;
            for (int i = 0; i < panels; ++i) {
                Viewport vp;
                vp.width = req.width / columns;
                vp.height = req.height / rows;
                vp.x = (i % columns) * vp.width;
                vp.y = (rows - 1 - i / columns) * vp.height;  // panel 0 top left
                draw_view(pass, vp, camera, map, spec, spot, spec.pcf_panels[static_cast<std::size_t>(i)]);
            }
            pass.finish();
            f.passes.push_back({"camera", pass.stats()});
            color.resolve();
            depth.resolve();
            light.resolve();
            lit.resolve();
        }

        // Panel captions (drawn by `rasterkit figures`), in the panels' order: top left first.
        const int panels = static_cast<int>(spec.pcf_panels.size());
        for (int i = 0; panels > 1 && i < panels; ++i) {
            const int n = spec.pcf_panels[static_cast<std::size_t>(i)];
            const int size = std::max(6, req.height / 28);
            f.labels.push_back({n == 1   ? "1×1: one NEAREST compare"
                                : n == 2 ? "2×2: LINEAR compare"
                                         : std::to_string(n) + "×" + std::to_string(n) + " PCF",
                                (i % 2) * (req.width / 2) + size / 2, (i / 2) * (req.height / 2) + size / 2, size});
        }

        if (req.aovs) {
            add_channel_aovs(f, aov_light, {"light.depth", "shadow.mask", "light.ref"});
            add_channel_aovs(f, aov_lit, {"lit.R", "lit.G", "lit.B"});
        }
        return f;
    }

private:
    // frames() and cameras() list frames_ and cameras_ in order.
    const FrameSpec& find_frame(const std::string& frame) const {
        return frames_[find_named(frames(), frame, "frame", name())];
    }
    Camera find_camera(const std::string& camera) const {
        return cameras_[find_named(cameras(), camera, "camera", name())].camera;
    }
    // The directional frame's sun: along the spot light's axis, so its shadows compare with the spot's.
    glm::vec3 sun_direction() const { return setup_.light.direction; }

    // The frame with the request's bias and PCF parameters: a bias mode brings the slide's values
    // for that mode (the frames' own), then the amounts of that mode apply.
    FrameSpec adjusted_frame(FrameSpec spec, const ParameterValues& values) const {
        ShadowBias& b = spec.bias;
        if (const auto mode = parameter(values, "bias.mode")) {
            const float constant = b.depth == DepthBias::constant ? b.constant : setup_.bias.constant;
            switch (static_cast<int>(*mode)) {
                case 0: b = no_bias(); break;
                case 1: b = constant_bias(constant); break;
                case 2: b = slope_scaled_bias(); break;
                case 3: b = polygon_offset_bias(); break;
                default: b = normal_offset_bias(); break;
            }
        }
        if (const auto v = parameter(values, "bias.constant"); v && b.depth == DepthBias::constant) b.constant = *v;
        if (const auto v = parameter(values, "bias.slope"); v && b.depth == DepthBias::slope_scaled) b.slope_scale = *v;
        PolygonOffset& offset = b.polygon_offset;
        if (const auto v = parameter(values, "offset.factor"); v && offset.enabled) offset.factor = *v;
        if (const auto v = parameter(values, "offset.units"); v && offset.enabled) offset.units = *v;
        if (const auto v = parameter(values, "normal-offset"); v && bias_mode(b) == 4) b.normal_offset_texels = *v;
        if (const auto v = parameter(values, "pcf")) spec.pcf_panels.front() = static_cast<int>(*v);
        return spec;
    }

    // The spot light moved to light.x/y/z, still aimed at the point its axis meets the ground.
    SpotLight adjusted_light(const ParameterValues& values) const {
        SpotLight l = setup_.light;
        const auto x = parameter(values, "light.x"), y = parameter(values, "light.y"), z = parameter(values, "light.z");
        const glm::vec3 position{x.value_or(l.position.x), y.value_or(l.position.y), z.value_or(l.position.z)};
        if (position == l.position) return l;  // its own place: the light as it is
        const glm::vec3 aim = l.position + l.direction * (-l.position.y / l.direction.y);
        l.position = position;
        l.direction = glm::normalize(aim - l.position);
        return l;
    }

    void draw_view(RenderPass& pass, const Viewport& vp, const Camera& camera, const ShadowMap& map,
                   const FrameSpec& spec, const SpotLight& light, int pcf) const {
        const glm::mat4 vp_camera = camera.projection(float(vp.width) / float(vp.height)) * camera.view();
        RenderState state;
        state.raster.viewport = vp;
        state.raster.cull = CullFace::back;
        state.depth.test = true;
        const ReceiverVertexShader vs{vp_camera, map.world_to_texture()};
        const ReceiverShader fs{&map,      map.world_to_texture(), setup_.sampler, spec.bias,        pcf,
                                spec.view, setup_.albedo,          light,          spec.directional, -sun_direction(),
                                0.8f};
        for (const TriangleMesh& m : setup_.objects)
            pass.draw(std::span<const MeshVertex>(m.vertices), std::span<const std::uint32_t>(m.indices), vs, fs,
                      state);
        // The light frustum as a wire box; for the spot light its near face shows the shadow map.
        // It is in the frame only: the EXR channels' draw buffers are masked off (glColorMaski).
        const std::array<glm::vec3, 8> c = frustum_corners(map);
        RenderState overlay_state = state;
        overlay_state.blend.extra_write_mask.fill(glm::bvec4(false));
        overlay_state.raster.cull = CullFace::none;
        overlay_state.depth.func = CompareFunc::lequal;
        if (!spec.directional) {
            const FaceVertex face[4] = {{c[0], {0, 0}}, {c[1], {1, 0}}, {c[3], {1, 1}}, {c[2], {0, 1}}};
            const std::uint32_t idx[6] = {0, 1, 2, 0, 2, 3};
            pass.draw(std::span<const FaceVertex>(face), std::span<const std::uint32_t>(idx),
                      FaceVertexShader{vp_camera}, FaceShader{&map}, overlay_state);
        }
        std::vector<WireVertex> lines;
        for (int i = 0; i < 8; ++i)
            for (int bit : {1, 2, 4})
                if (!(i & bit))
                    add_line(lines, vp_camera, vp, c[static_cast<std::size_t>(i)],
                             c[static_cast<std::size_t>(i | bit)]);
        // Pulled towards the camera so that the edges win over the near face they bound.
        RenderState line_state = overlay_state;
        line_state.raster.polygon_offset = PolygonOffset{true, 0.0f, -64.0f, 0.0f};
        pass.draw(std::span<const WireVertex>(lines), {}, WireVertexShader{}, WhiteShader{}, line_state);
    }

    ShadowSceneSetup setup_;
    std::vector<FrameSpec> frames_;
    std::vector<NamedCamera> cameras_;
    Bounds bounds_;
};

}  // namespace

std::unique_ptr<Scene> make_shadow_scene() { return std::make_unique<ShadowScene>(); }

}  // namespace rk
