#include "scenes/model/model_renderer.h"

#include "pipeline/render_pass.h"
#include "pipeline/techniques/cube_shadow.h"
#include "pipeline/techniques/shadow_pass.h"
#include "raster/blend.h"
#include "raster/color.h"
#include "raster/framebuffer.h"
#include "raster/multisample_resolve.h"
#include "scenes/model/tangent_frames.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <span>

namespace rk {

namespace {

using PreparedMesh = ModelRenderer::PreparedMesh;
using PreparedTexture = ModelRenderer::PreparedTexture;

// The file's rows are uploaded in order, row 0 = the image's top row = t 0: glTF's texture
// coordinates have their origin at the top left (model.h), so sampling at (s, t) = texcoord
// shows the image the right way up without any flip — as OpenGL renders glTF. (Hence not
// texture_from_rgba8, which flips for bottom-left-origin coordinates.) sRGB texels are decoded
// to linear before the mipmaps are built, so filtering happens in linear space (GL §8.24).
PreparedTexture prepare_texture(const TextureImage& image) {
    PreparedTexture t;
    Image2D<glm::vec4> level(image.width, image.height);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const std::uint8_t* p = &image.rgba8[(static_cast<std::size_t>(y) * image.width + x) * 4];
            const Rgba8 c{p[0], p[1], p[2], p[3]};
            level.at(x, y) = image.srgb ? srgb8_alpha8_to_linear(c) : rgba8_to_vec4(c);
        }
    t.texture.levels.push_back(std::move(level));
    generate_mipmaps(t.texture);
    t.sampler = trilinear_sampler(image.wrap_s, image.wrap_t);
    t.sampler.min_filter = image.min_filter;  // the file's sampler; trilinear without one
    t.sampler.mag_filter = image.mag_filter;
    return t;
}

glm::vec3 face_normal(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
    const glm::vec3 n = glm::cross(b - a, c - a);
    const float len2 = glm::dot(n, n);
    return len2 > 0.0f ? n / std::sqrt(len2) : glm::vec3(0.0f, 0.0f, 1.0f);
}

// Indexed as in the file when it has normals; otherwise every triangle gets its own three
// vertices with the face normal (glTF 2.0 §3.7.2.1: "flat normals"). Tangents are the file's,
// else generated (scenes/model/tangent_frames.h) from the texture coordinates the material's normal
// texture reads (`normal_texcoord`, -1 = it has none: tangents stay +X, unused).
PreparedMesh prepare_mesh(const Mesh& mesh, int normal_texcoord) {
    PreparedMesh out;
    out.material = mesh.material;
    const auto vertex = [&](std::uint32_t i, const glm::vec3& normal) {
        ModelVertex v{mesh.positions[i], normal, mesh.texcoords.empty() ? glm::vec2(0.0f) : mesh.texcoords[i],
                      mesh.colors.empty() ? glm::vec4(1.0f) : mesh.colors[i]};
        if (!mesh.texcoords1.empty()) v.texcoord1 = mesh.texcoords1[i];
        if (!mesh.tangents.empty()) v.tangent = mesh.tangents[i];
        return v;
    };
    if (!mesh.normals.empty()) {
        out.vertices.reserve(mesh.positions.size());
        for (std::uint32_t i = 0; i < mesh.positions.size(); ++i) out.vertices.push_back(vertex(i, mesh.normals[i]));
        out.indices = mesh.indices;
    } else {
        out.vertices.reserve(mesh.indices.size());
        for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
            const std::uint32_t i[3] = {mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]};
            const glm::vec3 n = face_normal(mesh.positions[i[0]], mesh.positions[i[1]], mesh.positions[i[2]]);
            for (std::uint32_t k : i) out.vertices.push_back(vertex(k, n));
        }
        out.indices.resize(out.vertices.size());
        std::iota(out.indices.begin(), out.indices.end(), 0u);
    }
    const bool have_uv = normal_texcoord == 0 ? !mesh.texcoords.empty() : !mesh.texcoords1.empty();
    if (mesh.tangents.empty() && normal_texcoord >= 0 && have_uv && !out.vertices.empty()) {
        std::vector<glm::vec3> p, n;
        std::vector<glm::vec2> uv;
        for (const ModelVertex& v : out.vertices) {
            p.push_back(v.position);
            n.push_back(v.normal);
            uv.push_back(normal_texcoord == 0 ? v.texcoord : v.texcoord1);
        }
        const std::vector<glm::vec4> t = generate_tangents(p, n, uv, out.indices);
        for (std::size_t i = 0; i < t.size(); ++i) out.vertices[i].tangent = t[i];
    }
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    for (const ModelVertex& v : out.vertices) {
        lo = glm::min(lo, v.position);
        hi = glm::max(hi, v.position);
    }
    out.centre = out.vertices.empty() ? glm::vec3(0.0f) : 0.5f * (lo + hi);
    return out;
}

// (M⁻¹)ᵀ of the upper 3×3; a singular M (a zero scale) flattens its triangles to nothing, so
// any normal matrix will do there.
glm::mat3 normal_matrix(const glm::mat4& world) {
    const glm::mat3 m(world);
    const float det = glm::determinant(m);
    return std::abs(det) > 1e-30f ? glm::transpose(glm::inverse(m)) : glm::mat3(1.0f);
}

// The ground, the sun and the shadow map of --stage.
struct Stage {
    std::vector<GroundVertex> ground;
    std::vector<std::uint32_t> indices;
    glm::vec3 centre{0.0f};
    float radius = 1.0f;
    float tile = 1.0f;
    glm::vec3 sun_direction = stage_sun_direction;  // propagation
};

Stage make_stage(const glm::vec3& bounds_min, const BoundingSphere& sphere, float reach) {
    Stage s;
    s.centre = {sphere.centre.x, bounds_min.y, sphere.centre.z};
    s.radius = reach;
    // Checker squares of a round size near half the model's radius: 10^round(log10 r) / 2.
    s.tile = 0.5f * std::pow(10.0f, std::round(std::log10(sphere.radius)));
    const float x0 = s.centre.x - reach, x1 = s.centre.x + reach, z0 = s.centre.z - reach, z1 = s.centre.z + reach;
    const float y = s.centre.y;
    // Counter-clockwise seen from above (+y): the ground is one-sided, invisible from below.
    s.ground = {{{x0, y, z1}}, {{x1, y, z1}}, {{x1, y, z0}}, {{x0, y, z0}}};
    s.indices = {0, 1, 2, 0, 2, 3};
    return s;
}

// The box the sun's orthographic shadow map is fitted to: the model's bounds and, so that its
// whole shadow on the ground is inside the map, the bounds' corners projected along the sun
// onto the ground plane: p = c + t·d with t = (c.y − y_ground) / (−d.y).
Bounds shadow_bounds(const glm::vec3& lo, const glm::vec3& hi, const Stage& stage) {
    Bounds b{lo, hi};
    for (int i = 0; i < 8; ++i) {
        const glm::vec3 c((i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z);
        const float t = (c.y - stage.centre.y) / -stage.sun_direction.y;
        const glm::vec3 p = c + t * stage.sun_direction;
        b.lo = glm::min(b.lo, p);
        b.hi = glm::max(b.hi, p);
    }
    return b;
}

constexpr int shadow_map_size = 2048;  // the directional light's (the sun's)
// A spot light's map and each face of a point light's cube: 1024² (4 MiB of float depth each).
constexpr int point_shadow_map_size = 1024;
// The maps are widened by this many texels beyond the cone or the cube face (cube_shadow.h), so
// that the 3×3 PCF taps (1 texel) and the normal offset (1 texel) stay inside, with one to spare.
constexpr float shadow_margin_texels = 3.0f;
// A spot cone wider than 60° from its axis is shadowed with the cube: one perspective map of a
// wider cone spends its texels unevenly (tan(fov/2) grows without bound towards 90°).
constexpr float max_spot_map_cone = 1.0471975512f;

// The stage's sun when the file has no directional light: 3.5 lux, so that a white Lambertian
// surface facing it reflects 3.5/π ≈ 1.1 — about three times what the (halved) studio light
// gives the ground, so that the shadow reads clearly; the tone curve's shoulder takes the rest.
constexpr float stage_sun_illuminance = 3.5f;

// Everything the draws of one frame share; records them into passes.
struct FrameDraws {
    const std::vector<PreparedMesh>& meshes;
    const std::vector<MeshInstance>& instances;
    const std::vector<Material>& materials;
    const std::vector<SurfaceMaterial>& surfaces;  // per material, same indices
    const ModelLighting& lighting;
    glm::mat4 view_projection;
    bool alpha_to_coverage = false;  // MASK surfaces of the colour pass (multisampled only)
    const Stage* stage = nullptr;    // null: no stage
    glm::vec4 background{0.0f};      // the clear colour, premultiplied (the ground fades into it)

    int material_of(const MeshInstance& inst) const {
        const int m = meshes[static_cast<std::size_t>(inst.mesh)].material;
        return m >= 0 ? m : static_cast<int>(materials.size()) - 1;  // the default material is last
    }
    Material::AlphaMode mode_of(const MeshInstance& inst) const {
        return materials[static_cast<std::size_t>(material_of(inst))].alpha_mode;
    }

    template <SurfaceOutput Out>
    void draw(RenderPass& pass, const MeshInstance& inst, std::span<const std::uint32_t> indices, const glm::mat4& vp,
              bool depth_only_target = false) const {
        const PreparedMesh& mesh = meshes[static_cast<std::size_t>(inst.mesh)];
        const int m = material_of(inst);
        const Material& material = materials[static_cast<std::size_t>(m)];
        const SurfaceMaterial* surface = &surfaces[static_cast<std::size_t>(m)];
        RenderState s;
        s.depth.test = true;
        // A shadow map is drawn from both sides (a one-sided caster still blocks the sun).
        s.raster.cull = material.double_sided || depth_only_target ? CullFace::none : CullFace::back;
        s.raster.front_face = inst.mirrored() ? FrontFace::cw : FrontFace::ccw;
        if (Out != SurfaceOutput::albedo && material.alpha_mode == Material::AlphaMode::blend) {
            s.blend = blend_premultiplied_alpha();
            s.depth.write = false;
            // The AOVs hold the nearest opaque surface: a blended one leaves them alone.
            s.blend.extra_write_mask.fill(glm::bvec4(false));
        }
        const SurfaceVertexShader vs{vp, inst.world, normal_matrix(inst.world), inst.mirrored() ? -1.0f : 1.0f};
        const std::span<const ModelVertex> vertices(mesh.vertices);
        if (material.alpha_mode == Material::AlphaMode::mask) {
            // GL's SAMPLE_ALPHA_TO_COVERAGE with SAMPLE_ALPHA_TO_ONE: the shader's alpha' picks
            // the samples, and the samples it covers are written opaque (model_shaders.h).
            const bool a2c = alpha_to_coverage && Out != SurfaceOutput::albedo;
            s.sample_alpha_to_coverage = s.sample_alpha_to_one = a2c;
            pass.draw(vertices, indices, vs, SurfaceShader<Out, true>{surface, &lighting, a2c}, s);
        }
        else
            pass.draw(vertices, indices, vs, SurfaceShader<Out, false>{surface, &lighting}, s);
    }

    // OPAQUE and MASK instances, in the file's order.
    template <SurfaceOutput Out>
    void draw_opaque(RenderPass& pass) const {
        for (const MeshInstance& inst : instances)
            if (mode_of(inst) != Material::AlphaMode::blend)
                draw<Out>(pass, inst, meshes[static_cast<std::size_t>(inst.mesh)].indices, view_projection);
    }

    // BLEND instances back to front by the view depth of their bounds' centre, and within each
    // instance its triangles back to front by their centroids — the usual approximation of
    // order-dependent transparency (exact only where objects and triangles do not interleave).
    template <SurfaceOutput Out>
    void draw_blended(RenderPass& pass, const glm::mat4& view) const {
        std::vector<std::pair<float, std::size_t>> order;  // (view-space z, instance)
        for (std::size_t i = 0; i < instances.size(); ++i)
            if (mode_of(instances[i]) == Material::AlphaMode::blend) {
                const glm::vec3 c = meshes[static_cast<std::size_t>(instances[i].mesh)].centre;
                order.emplace_back((view * instances[i].world * glm::vec4(c, 1.0f)).z, i);
            }
        // The camera looks down −z: the farthest has the most negative z and goes first.
        std::stable_sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
        std::vector<std::pair<float, std::uint32_t>> tris;
        std::vector<std::uint32_t> sorted;
        for (const auto& [z, i] : order) {
            const MeshInstance& inst = instances[i];
            const PreparedMesh& mesh = meshes[static_cast<std::size_t>(inst.mesh)];
            const glm::mat4 model_view = view * inst.world;
            tris.clear();
            for (std::uint32_t t = 0; t * 3 + 2 < mesh.indices.size(); ++t) {
                const glm::vec3 centroid =
                    (mesh.vertices[mesh.indices[3 * t]].position + mesh.vertices[mesh.indices[3 * t + 1]].position +
                     mesh.vertices[mesh.indices[3 * t + 2]].position) /
                    3.0f;
                tris.emplace_back((model_view * glm::vec4(centroid, 1.0f)).z, t);
            }
            std::stable_sort(tris.begin(), tris.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
            sorted.clear();
            for (const auto& [tz, t] : tris)
                for (int k = 0; k < 3; ++k) sorted.push_back(mesh.indices[3 * t + k]);
            // draw() runs the geometry stage at once: `sorted` may be reused afterwards.
            draw<Out>(pass, inst, sorted, view_projection);
        }
    }

    // The stage's ground, if any.
    template <SurfaceOutput Out>
    void draw_ground(RenderPass& pass) const {
        if (!stage) return;
        RenderState s;
        s.depth.test = true;
        s.raster.cull = CullFace::back;
        pass.draw(std::span<const GroundVertex>(stage->ground), std::span<const std::uint32_t>(stage->indices),
                  GroundVertexShader{view_projection},
                  GroundShader<Out>{&lighting, stage->centre, stage->radius, stage->tile, background}, s);
    }
};

// The lighting of one frame without its punctual lights and shadows (added once the stage's
// shadow maps are known): the camera, for the view direction, and the environment's image light.
ModelLighting camera_and_image_light(const ModelView& view, const ModelRenderOptions& opt) {
    ModelLighting lighting;
    lighting.eye = view.eye();
    lighting.to_viewer = -view.forward();
    lighting.orthographic = view.orthographic;
    if (opt.environment_intensity > 0.0f) {
        lighting.environment = opt.environment ? opt.environment : &pbr::default_studio_environment();
        // On the stage the sun is the key light: the image light is halved so that its shadow reads.
        lighting.environment_intensity = opt.environment_intensity * (opt.stage ? 0.5f : 1.0f);
        // The environment turned by θ about +Y: a world direction d is found at R_y(−θ)·d in the image.
        lighting.world_to_environment = glm::mat3(
            glm::rotate(glm::mat4(1.0f), glm::radians(-opt.environment_rotation_degrees), glm::vec3(0, 1, 0)));
    }
    return lighting;
}

// The stage's shadow maps of one frame: of the file's first directional light that shines
// downwards, else of the stage's sun, and of the file's first point and spot lights
// (ModelRenderOptions). Each map is rendered, or taken from its cache when light and casters are
// unchanged: a sequence whose camera moves (a turntable) reuses it (light_pass_cache.h).
class StageShadows {
public:
    StageShadows(const FrameDraws& draws, std::vector<LightPassCache>& caches, int threads)
        : draws_(draws), caches_(caches), threads_(threads) {
        // The casters, the same for every map: OPAQUE and MASK instances (BLEND surfaces cast no
        // shadow: a shadow map holds one opaque depth per texel).
        for (const MeshInstance& inst : draws.instances) {
            const Material::AlphaMode mode = draws.mode_of(inst);
            if (mode == Material::AlphaMode::blend) continue;
            const PreparedMesh& mesh = draws.meshes[std::size_t(inst.mesh)];
            casters_.add_caster(std::span<const ModelVertex>(mesh.vertices),
                                std::span<const std::uint32_t>(mesh.indices), inst.world,
                                mode == Material::AlphaMode::opaque ? -1 : draws.material_of(inst));
        }
    }

    // The sun's map, fitted to the model's bounds lo..hi and its shadow on the ground. Without a
    // directional light in `lights` that shines downwards, the stage's sun is added to them.
    void add_sun(std::vector<pbr::PunctualLight>& lights, Stage& stage, const glm::vec3& lo, const glm::vec3& hi,
                 const glm::vec3& centre, std::vector<PassReport>& passes) {
        const auto directional = std::find_if(lights.begin(), lights.end(), [](const pbr::PunctualLight& l) {
            return l.type == pbr::PunctualType::directional && l.direction.y < -1e-3f;
        });
        LightShadow sun;
        if (directional == lights.end()) {
            pbr::PunctualLight stage_sun;
            stage_sun.type = pbr::PunctualType::directional;
            stage_sun.direction = stage.sun_direction;
            stage_sun.intensity = stage_sun_illuminance;
            lights.push_back(stage_sun);
            sun.light = int(lights.size()) - 1;
        } else {
            // (A light that does not shine downwards cannot cast a shadow onto the ground.)
            stage.sun_direction = directional->direction;
            sun.light = int(directional - lights.begin());
        }
        PassStats stats;
        bool reused = true;
        const auto map = shadow_map(directional_light_matrices(stage.sun_direction, shadow_bounds(lo, hi, stage)),
                                    shadow_map_size, caches_[0], stats, reused);
        // A reused map did no work this frame: its row says so (and counts nothing).
        passes.push_back({reused ? "shadow reused" : "shadow map", stats});
        sun.maps[0] = map.get();
        sun.world_to_shadow[0] = map->world_to_texture();
        sun.texel_world_size = shadow_texel_world_size(*map, centre);
        shadows_.push_back(sun);
    }

    // The maps of the first max_shadowed_point_lights point and spot lights that reach the model
    // (bounding sphere `sphere`): one perspective map of a spot light, a cube of a point light.
    void add_point_and_spot(const std::vector<pbr::PunctualLight>& lights, const BoundingSphere& sphere,
                            std::vector<PassReport>& passes) {
        for (int i = 0; i < int(lights.size()) && int(shadows_.size()) <= max_shadowed_point_lights; ++i) {
            const pbr::PunctualLight& l = lights[std::size_t(i)];
            if (l.type == pbr::PunctualType::directional) continue;
            float n = 0.0f, fp = 0.0f;
            if (!point_light_depth_range(l.position, sphere.centre, sphere.radius, l.range, n, fp)) continue;
            // A spot light whose cone is too wide for one perspective map is shadowed as a point light.
            const bool cube = l.type == pbr::PunctualType::point || l.outer_cone_angle > max_spot_map_cone;
            LightShadow s;
            s.light = i;
            s.faces = cube ? 6 : 1;
            s.position = l.position;
            PassStats stats;
            bool reused = true;
            const glm::vec3 axis = glm::normalize(l.direction);
            for (int face = 0; face < s.faces; ++face) {
                const LightMatrices m =
                    cube ? cube_face_matrices(l.position, face, n, fp, point_shadow_map_size, shadow_margin_texels)
                         : spot_light_matrices(l.position, axis, light_up(axis),
                                               spot_map_fov(l.outer_cone_angle, point_shadow_map_size,
                                                            shadow_margin_texels),
                                               n, fp);
                const auto map = shadow_map(m, point_shadow_map_size,
                                            caches_[std::size_t(6 * shadows_.size() - 5 + face)], stats, reused);
                s.maps[std::size_t(face)] = map.get();
                s.world_to_shadow[std::size_t(face)] = map->world_to_texture();
            }
            // Named by the light (a wide spot's row counts the cube's six passes).
            const bool spot = l.type == pbr::PunctualType::spot;
            passes.push_back({std::string(spot ? "spot" : "point") + (reused ? " reused" : " shadow"), stats});
            shadows_.push_back(s);
        }
    }

    std::span<const LightShadow> lights() const { return shadows_; }

private:
    // One map of `size`² from `light`, or the cached one.
    std::shared_ptr<const ShadowMap> shadow_map(const LightMatrices& light, int size, LightPassCache& cache,
                                                PassStats& stats, bool& all_reused) {
        LightPassKey key = casters_;
        key.size = size;
        key.view = light.view;
        key.projection = light.projection;
        bool reused = false;
        std::shared_ptr<const ShadowMap> map = cache.find_or_render(
            key,
            [&] {
                ShadowMap m = make_shadow_map(size, light);
                draw_opaque_casters(m, stats);
                draw_masked_casters(m, stats);
                return m;
            },
            &reused);
        all_reused = all_reused && reused;
        maps_.push_back(map);
        return map;
    }

    void draw_opaque_casters(ShadowMap& m, PassStats& stats) const {
        ShadowPass pass(m, {}, CullFace::none, threads_);
        for (const MeshInstance& inst : draws_.instances)
            if (draws_.mode_of(inst) == Material::AlphaMode::opaque) {
                const PreparedMesh& mesh = draws_.meshes[std::size_t(inst.mesh)];
                pass.draw(std::span<const ModelVertex>(mesh.vertices), std::span<const std::uint32_t>(mesh.indices),
                          inst.world);
            }
        pass.finish();
        stats += pass.stats();
    }

    // MASK casters need their cut-outs: drawn with the surface shader (which discards) into the
    // same depth attachment, no colour — ShadowPass's DepthOnly cannot discard.
    void draw_masked_casters(ShadowMap& m, PassStats& stats) const {
        RenderPass pass(Framebuffer{nullptr, &m.depth}, threads_);
        for (const MeshInstance& inst : draws_.instances)
            if (draws_.mode_of(inst) == Material::AlphaMode::mask)
                draws_.draw<SurfaceOutput::albedo>(pass, inst, draws_.meshes[std::size_t(inst.mesh)].indices,
                                                   m.view_projection(), true);
        pass.finish();
        stats += pass.stats();
    }

    const FrameDraws& draws_;
    std::vector<LightPassCache>& caches_;
    int threads_;
    LightPassKey casters_;
    std::vector<std::shared_ptr<const ShadowMap>> maps_;  // kept alive for the frame
    std::vector<LightShadow> shadows_;
};

// The colour pass's attachments. With samples > 1 the pass renders into multisample images
// (samples interleaved per pixel, raster/framebuffer.h), resolved afterwards: the colour
// averaged, depth and the AOVs sample 0. With any AOV asked for, the normal, position and
// albedo are draw buffers 1..3 (multiple render targets).
struct ColourTargets {
    Framebuffer fb;
    int samples = 1;
    Image2D<glm::vec4> normal, position, albedo;  // empty unless asked for

    // ms_color, ms_depth: the renderer's multisample images, reallocated when the size changed.
    ColourTargets(RenderedFrame& f, Image2D<glm::vec4>& ms_color, Image2D<float>& ms_depth,
                  const ModelRenderOptions& opt)
        : fb{&f.color, &f.depth}, samples(opt.samples) {
        const int width = f.color.width, height = f.color.height, n = samples;
        if (n > 1) {
            if (ms_color.width != width * n || ms_color.height != height) {
                ms_color = multisample_image(width, height, n, glm::vec4(0.0f));
                ms_depth = multisample_image(width, height, n, 1.0f);
            }
            fb = Framebuffer{&ms_color, &ms_depth};
            fb.samples = n;
        }
        if (opt.normal_aov || opt.position_aov || opt.albedo_aov) {
            normal = position = albedo = multisample_image(width, height, n, glm::vec4(0.0f));
            fb.extra_color = {&normal, &position, &albedo};
        }
    }
    ColourTargets(const ColourTargets&) = delete;  // fb points at the AOV images
    ColourTargets& operator=(const ColourTargets&) = delete;

    bool aovs() const { return !normal.empty(); }

    // The multisample images into the frame's single-sample ones.
    void resolve(RenderedFrame& f) {
        if (samples <= 1) return;
        resolve_box(*fb.color, samples, f.color);
        resolve_sample(*fb.depth, samples, 0, f.depth);
        for (Image2D<glm::vec4>* aov : {&normal, &position, &albedo}) {
            if (aov->empty()) continue;
            Image2D<glm::vec4> single(f.color.width, f.color.height);
            resolve_sample(*aov, samples, 0, single);
            *aov = std::move(single);
        }
    }
};

// The counters of the model's triangles alone: the pass's between `start` and `end` less the
// ground's (drawn between `opaque` and `ground`).
PassStats model_triangles(const PassStats& start, const PassStats& opaque, const PassStats& ground,
                          const PassStats& end) {
    PassStats model;
    model.triangles_submitted = opaque.triangles_submitted - start.triangles_submitted + end.triangles_submitted -
                                ground.triangles_submitted;
    model.triangles_culled =
        opaque.triangles_culled - start.triangles_culled + end.triangles_culled - ground.triangles_culled;
    model.triangles_rasterized = opaque.triangles_rasterized - start.triangles_rasterized +
                                 end.triangles_rasterized - ground.triangles_rasterized;
    return model;
}

// The frame's warning when the model has triangles and none of them is drawn.
void warn_if_unseen(const PassStats& model, RenderedFrame& f) {
    if (model.triangles_submitted > 0 && model.triangles_rasterized == 0)
        f.warnings.push_back(
            "nothing of the model is drawn: of its " + std::to_string(model.triangles_submitted) +
            (model.triangles_submitted == 1 ? " triangle " : " triangles ") + std::to_string(model.triangles_culled) +
            " face away from the camera (back faces of one-sided materials are culled; the file's winding may "
            "be the other way round) and " +
            std::to_string(model.triangles_submitted - model.triangles_culled) +
            " are outside the view or too small to cover a pixel");
}

// Colour, and the AOVs in the same pass: with any AOV asked for, the shaders also write the
// normal, position and albedo to draw buffers 1..3; BLEND draws mask those off (glColorMaski),
// so they hold the nearest opaque surface.
template <SurfaceOutput Out>
void draw_colour_pass(const FrameDraws& draws, const glm::mat4& view, RenderPass& pass, RenderedFrame& f) {
    const PassStats start = pass.stats();
    draws.draw_opaque<Out>(pass);
    const PassStats opaque = pass.stats();
    // After the model, so that the early depth test skips the ground it hides.
    draws.draw_ground<Out>(pass);
    const PassStats ground = pass.stats();
    draws.draw_blended<Out>(pass, view);
    warn_if_unseen(model_triangles(start, opaque, ground, pass.stats()), f);
}

}  // namespace

SurfaceMaterial ModelRenderer::surface_material(const Material& m) const {
    SurfaceMaterial s;
    s.base_color_factor = m.base_color_factor;
    s.alpha_mode = m.alpha_mode;
    s.alpha_cutoff = m.alpha_cutoff;
    s.metallic = m.metallic_factor;
    s.roughness = m.roughness_factor;
    s.specular = m.specular_factor;
    s.normal_scale = m.normal_scale;
    s.occlusion_strength = m.occlusion_strength;
    s.emissive_factor = m.emissive_factor * m.emissive_strength;
    s.unlit = m.unlit;
    const auto bind = [&](MaterialTexture& t, int index, const TextureTransform& uv) {
        if (index < 0 || std::size_t(index) >= textures_.size()) return;
        t.texture = &textures_[std::size_t(index)].texture;
        t.sampler = textures_[std::size_t(index)].sampler;
        t.texcoord = std::clamp(uv.texcoord, 0, 1);
        t.transform = uv.matrix;
    };
    bind(s.base_color, m.base_color_texture, m.base_color_uv);
    bind(s.metallic_roughness, m.metallic_roughness_texture, m.metallic_roughness_uv);
    bind(s.normal, m.normal_texture, m.normal_uv);
    bind(s.occlusion, m.occlusion_texture, m.occlusion_uv);
    bind(s.emissive, m.emissive_texture, m.emissive_uv);
    return s;
}

ModelRenderer::ModelRenderer(const Model& model)
    : instances_(model.instances),
      materials_(model.materials),
      bounds_min_(model.bounds_min),
      bounds_max_(model.bounds_max),
      sphere_(bounding_sphere(model)) {
    meshes_.reserve(model.meshes.size());
    for (const Mesh& mesh : model.meshes) {
        const bool normal_mapped = mesh.material >= 0 && std::size_t(mesh.material) < model.materials.size() &&
                                   model.materials[std::size_t(mesh.material)].normal_texture >= 0;
        meshes_.push_back(
            prepare_mesh(mesh, normal_mapped ? model.materials[std::size_t(mesh.material)].normal_uv.texcoord : -1));
    }
    for (const ModelLight& l : model.lights) {
        pbr::PunctualLight p;
        p.type = l.type == ModelLight::Type::directional ? pbr::PunctualType::directional
                 : l.type == ModelLight::Type::spot      ? pbr::PunctualType::spot
                                                         : pbr::PunctualType::point;
        p.color = l.color;
        p.intensity = l.intensity;
        p.range = l.range;
        p.position = l.position;
        p.direction = l.direction;
        p.inner_cone_angle = l.inner_cone;
        p.outer_cone_angle = l.outer_cone;
        lights_.push_back(p);
    }
    textures_.reserve(model.textures.size());
    for (const TextureImage& image : model.textures) textures_.push_back(prepare_texture(image));
    // glTF 2.0 §3.9.6: the default material is white, opaque, one-sided.
    Material fallback;
    fallback.name = "(default)";
    materials_.push_back(fallback);
    // Instances of meshes the loader did not produce cannot be drawn; it never makes them.
    std::erase_if(instances_,
                  [&](const MeshInstance& i) { return i.mesh < 0 || std::size_t(i.mesh) >= meshes_.size(); });
}

RenderedFrame ModelRenderer::render(const ModelView& view, int width, int height, const ModelRenderOptions& opt) const {
    check_image_size(width, height);
    RenderedFrame f;
    f.world_to_camera = view.view;
    f.world_to_ndc = view.projection * view.view;
    // The clear colour premultiplied, as the colour buffer holds it.
    const glm::vec4 background(opt.background * opt.background_alpha, opt.background_alpha);
    f.color = Image2D<glm::vec4>(width, height, glm::vec4(0.0f));
    f.depth = Image2D<float>(width, height, 1.0f);

    std::vector<SurfaceMaterial> surfaces;
    surfaces.reserve(materials_.size());
    for (const Material& m : materials_) surfaces.push_back(surface_material(m));

    ModelLighting lighting = camera_and_image_light(view, opt);
    std::vector<pbr::PunctualLight> lights = lights_;
    Stage stage = make_stage(bounds_min_, sphere_, stage_reach());
    // (FrameDraws holds `lighting` by reference: its lights and shadows are set below.)
    const FrameDraws draws{meshes_,
                           instances_,
                           materials_,
                           surfaces,
                           lighting,
                           view.projection * view.view,
                           opt.alpha_to_coverage && opt.samples > 1,
                           opt.stage ? &stage : nullptr,
                           background};

    StageShadows shadows(draws, *shadow_caches_, opt.threads);
    if (opt.stage) {
        shadows.add_sun(lights, stage, bounds_min_, bounds_max_, sphere_.centre, f.passes);
        shadows.add_point_and_spot(lights, sphere_, f.passes);
        lighting.shadows.lights = shadows.lights();
    }
    lighting.lights = lights;

    std::unique_lock<std::mutex> ms_lock;  // the multisample images, one render at a time
    if (opt.samples > 1) ms_lock = std::unique_lock<std::mutex>(multisample_->mutex);
    ColourTargets targets(f, multisample_->color, multisample_->depth, opt);
    {
        RenderPass pass(targets.fb, opt.threads);
        pass.clear(background, 1.0f);
        if (targets.aovs())
            draw_colour_pass<SurfaceOutput::shaded_aovs>(draws, view.view, pass, f);
        else
            draw_colour_pass<SurfaceOutput::shaded>(draws, view.view, pass, f);
        pass.finish();
        f.passes.push_back({"colour", pass.stats()});
    }
    targets.resolve(f);
    if (opt.normal_aov) add_channel_aovs(f, targets.normal, {"N.X", "N.Y", "N.Z"});
    if (opt.position_aov) add_channel_aovs(f, targets.position, {"P.X", "P.Y", "P.Z"});
    if (opt.albedo_aov) add_channel_aovs(f, targets.albedo, {"albedo.R", "albedo.G", "albedo.B"});
    return f;
}

}  // namespace rk
