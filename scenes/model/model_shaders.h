// The shaders a model file is drawn with (scenes/model/model_renderer.*): glTF 2.0's metallic-roughness
// material (§3.9.2, the BRDF of Appendix B in pipeline/techniques/pbr/brdf.h) lit by the file's
// KHR_lights_punctual lights, on the stage with their shadow maps, and an environment (image-based
// lighting, pipeline/techniques/pbr/environment.h) — written either as the shaded colour or as
// one of the AOVs (normal, position, albedo).
//
// Per fragment (all colours linear):
//   base      = baseColorFactor × baseColorTexture × COLOR_0                 (§3.9.2)
//   metallic  = metallicFactor × B,  roughness = roughnessFactor × G of the metallic-roughness texture
//   N         = the interpolated normal, or with a normal texture the tangent frame's
//               normalize(T·x + B·y + N·z), (x, y, z) = (2·texel − 1)·(scale, scale, 1)   (§3.9.3)
//   colour    = Σ_lights f(l, v)·E·max(N·l, 0)·visibility          (Appendix B; punctual_light.h)
//             + occlusion × env_intensity × IBL(N, v)                (environment.h, split sum)
//             + emissiveFactor × emissive_strength × emissiveTexture (§3.9.3, KHR_materials_emissive_strength)
//   occlusion = 1 + strength·(R − 1) of the occlusion texture; it darkens the image light only,
//               as the Khronos sample viewer does (punctual lights are direct light, which the
//               baked occlusion does not describe).
// KHR_materials_unlit materials output the base colour as is.
//
// Every texture is read at its own texture coordinate set (TEXCOORD_0 or _1) moved by its
// KHR_texture_transform, uv' = M·(uv, 1); its level of detail comes from the 2×2 quad's
// derivatives of uv moved by M's linear part, as GL's textureGrad takes them (§8.14.1), so
// minified textures are filtered from their mipmaps instead of aliasing.
#pragma once

#include "pipeline/blend_path.h"
#include "pipeline/shader.h"
#include "pipeline/techniques/pbr/brdf.h"
#include "pipeline/techniques/pbr/environment.h"
#include "pipeline/techniques/pbr/punctual_light.h"
#include "pipeline/techniques/cube_shadow.h"
#include "pipeline/techniques/shadow_bias.h"
#include "pipeline/techniques/shadow_pass.h"
#include "pipeline/world_position_shader.h"
#include "raster/color.h"
#include "raster/shadow_sampler.h"
#include "raster/texture.h"
#include "scenes/model/model.h"

#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <span>

namespace rk {

// One vertex of a model mesh as the renderer uploads it: missing attributes are filled with
// glTF's defaults (texcoords 0, colour white; missing normals are replaced by flat normals,
// missing tangents generated where a normal texture needs them, else +X).
struct ModelVertex {
    glm::vec3 position;
    glm::vec3 normal;
    glm::vec2 texcoord;
    glm::vec4 color;
    glm::vec2 texcoord1{0.0f};
    glm::vec4 tangent{1.0f, 0.0f, 0.0f, 1.0f};
};

struct SurfaceVaryings {
    glm::vec3 world;      // world-space position
    glm::vec3 normal;     // world-space normal, normalised per fragment
    glm::vec2 texcoord;   // TEXCOORD_0
    glm::vec4 color;      // COLOR_0
    glm::vec2 texcoord1;  // TEXCOORD_1
    glm::vec4 tangent;    // world-space tangent (xyz) and the bitangent's sign (w)
};

// World position p = M·x, clip position = VP·p, normal = (M⁻¹)ᵀ·n: the inverse transpose keeps
// normals perpendicular to the surface under non-uniform scale, and for a mirrored instance it
// mirrors them with the surface, so they still point outward. Tangents lie in the surface and
// transform with M itself; a mirrored instance flips the handedness, so w is multiplied by the
// sign of det M (B = w·(N × T) must stay the image of the file's bitangent).
struct SurfaceVertexShader {
    using Varyings = SurfaceVaryings;
    glm::mat4 view_projection;
    glm::mat4 world;
    glm::mat3 normal_matrix;
    float handedness = 1.0f;  // sign of det M
    void operator()(const ModelVertex& in, VertexOut<Varyings>& out) const {
        const glm::vec4 p = world * glm::vec4(in.position, 1.0f);
        out.position = view_projection * p;
        out.varyings.world = glm::vec3(p);
        out.varyings.normal = normal_matrix * in.normal;
        out.varyings.texcoord = in.texcoord;
        out.varyings.color = in.color;
        out.varyings.texcoord1 = in.texcoord1;
        out.varyings.tangent = glm::vec4(glm::mat3(world) * glm::vec3(in.tangent), in.tangent.w * handedness);
    }
};

// A texture of a material as the shader reads it (texture null = none).
struct MaterialTexture {
    const Texture2D<glm::vec4>* texture = nullptr;
    Sampler sampler;
    int texcoord = 0;  // 0 or 1
    glm::mat3 transform{1.0f};
};

// A material as the fragment shader reads it. Textures hold linear, straight-alpha texels,
// rows in the file's order (see ModelRenderer).
struct SurfaceMaterial {
    glm::vec4 base_color_factor{1.0f};
    MaterialTexture base_color, metallic_roughness, normal, occlusion, emissive;
    float metallic = 1.0f, roughness = 1.0f, specular = 1.0f;
    float normal_scale = 1.0f, occlusion_strength = 1.0f;
    glm::vec3 emissive_factor{0.0f};  // emissiveFactor × emissive_strength
    bool unlit = false;
    Material::AlphaMode alpha_mode = Material::AlphaMode::opaque;
    float alpha_cutoff = 0.5f;
    bool any_texture() const {
        return base_color.texture || metallic_roughness.texture || normal.texture || occlusion.texture ||
               emissive.texture;
    }
};

// The shadow map(s) of one light that casts shadows on the stage (scenes/model/model_renderer.h says
// which do): one orthographic map for a directional light, one perspective map for a spot light,
// six perspective faces for a point light (pipeline/techniques/cube_shadow.h).
struct LightShadow {
    int light = -1;                        // index into ModelLighting::lights
    int faces = 1;                         // 1, or 6: a cube, the face chosen by the major axis
    glm::vec3 position{0.0f};              // the light's (the cube's centre)
    std::array<const ShadowMap*, 6> maps{};
    std::array<glm::mat4, 6> world_to_shadow{};  // per map: T(½)·S(½)·P_light·V_light
    float texel_world_size = 0.0f;         // orthographic map: w_texel of the normal offset (constant)
};

// The shadows of a frame and how they are tested: the same sampler, filter and bias for every map.
struct ModelShadows {
    std::span<const LightShadow> lights;  // empty: no shadows
    ShadowSampler sampler;                // NEAREST, border 1 (outside the map = lit), LEQUAL
    int pcf = 3;                          // 3×3 percentage-closer filtering: soft-edged shadows
    // Slope-scaled bias max(0.002·(1 − N·L), 0.0004) in window depth of an orthographic map (for a
    // perspective map the same view-depth shift, perspective_depth_bias), and a normal offset of
    // one texel so that curved surfaces do not shadow themselves: the rules of
    // pipeline/techniques/shadow_bias.h, which the shadow scene's frames show one by one.
    ShadowBias bias = stage_shadow_bias();

    static ShadowBias stage_shadow_bias() {
        ShadowBias b;
        b.depth = DepthBias::slope_scaled;
        b.slope_scale = 0.002f;
        b.slope_min = 0.0004f;
        b.normal_offset_texels = 1.0f;
        return b;
    }

    const LightShadow* of(int light) const {
        for (const LightShadow& s : lights)
            if (s.light == light) return &s;
        return nullptr;
    }

    // The shadow test of light s at p (normal n, N·L = n_dot_l): 1 lit .. 0 shadowed, as the
    // shadow scene tests it (shadow_pass.h, shadow_bias.h).
    float visibility(const LightShadow& s, const glm::vec3& p, const glm::vec3& n, float n_dot_l) const {
        if (s.faces == 1 && !s.maps[0]->light.perspective) {
            const glm::vec3 lookup = normal_offset_position(bias, p, n, s.texel_world_size);
            const glm::vec4 q = s.world_to_shadow[0] * glm::vec4(lookup, 1.0f);
            return shadow_visibility(s.maps[0]->depth, sampler, pcf, q, shadow_bias(bias, n_dot_l));
        }
        // Perspective: the texel width grows with the view depth z_v (shadow_texel_world_size);
        // a cube's face is chosen again after the normal offset (it may cross into a neighbour).
        int face = s.faces == 6 ? cube_face(p - s.position) : 0;
        const ShadowMap* map = s.maps[face];
        const float z_p = -(map->light.view * glm::vec4(p, 1.0f)).z;
        const float texel = 2.0f * std::max(z_p, 0.0f) / (map->light.projection[0][0] * float(map->depth.width));
        const glm::vec3 lookup = normal_offset_position(bias, p, n, texel);
        if (s.faces == 6) {
            face = cube_face(lookup - s.position);
            map = s.maps[face];
        }
        const float z_v = -(map->light.view * glm::vec4(lookup, 1.0f)).z;
        if (!(z_v > 0.0f)) return 1.0f;  // behind the light: outside its frustum, lit
        const glm::vec4 q = s.world_to_shadow[face] * glm::vec4(lookup, 1.0f);
        const float b =
            perspective_shadow_bias(bias, n_dot_l, texel, map->light.near_plane, map->light.far_plane, z_v);
        return shadow_visibility(map->depth, sampler, pcf, q, b);
    }
};

// What lights a frame: punctual lights (radiometric units as KHR_lights_punctual gives them:
// E in lux for directional, I/d² for point and spot) and the environment's image light. The
// view direction V = normalize(eye − p); for an orthographic camera the constant direction
// towards the viewer.
struct ModelLighting {
    glm::vec3 eye{0.0f};
    glm::vec3 to_viewer{0.0f, 0.0f, 1.0f};
    bool orthographic = false;
    std::span<const pbr::PunctualLight> lights;
    const pbr::PrefilteredEnvironment* environment = nullptr;  // null = no image light
    float environment_intensity = 1.0f;
    glm::mat3 world_to_environment{1.0f};  // R_y(−rotation): a world direction in the image's frame
    ModelShadows shadows;                  // shadows.lights empty: no shadows

    glm::vec3 view_direction(const glm::vec3& p) const { return orthographic ? to_viewer : glm::normalize(eye - p); }

    // Outgoing radiance of the material m at p with shading normal n (geometric normal ng for
    // the shadow's offset), occlusion ao on the image light.
    glm::vec3 shade(const pbr::MetallicRoughness& m, const glm::vec3& p, const glm::vec3& n, const glm::vec3& ng,
                    float ao) const {
        const glm::vec3 v = view_direction(p);
        glm::vec3 c(0.0f);
        for (std::size_t i = 0; i < lights.size(); ++i) {
            const pbr::LightSample s = pbr::sample_punctual(lights[i], p);
            const float n_dot_l = glm::dot(n, s.l);
            if (n_dot_l <= 0.0f) continue;
            glm::vec3 e = s.illuminance * n_dot_l;
            if (const LightShadow* sh = shadows.of(int(i)))
                e *= shadows.visibility(*sh, p, ng, std::max(glm::dot(ng, s.l), 0.0f));
            c += pbr::gltf_brdf(m, n, v, s.l) * e;
        }
        if (environment)
            c += (environment_intensity * ao) *
                 pbr::ibl_radiance(*environment, m, world_to_environment * n, world_to_environment * v);
        return c;
    }

    // The irradiance a Lambertian surface with normal n receives (the stage's ground).
    glm::vec3 irradiance(const glm::vec3& p, const glm::vec3& n) const {
        glm::vec3 e(0.0f);
        for (std::size_t i = 0; i < lights.size(); ++i) {
            const pbr::LightSample s = pbr::sample_punctual(lights[i], p);
            const float n_dot_l = glm::dot(n, s.l);
            if (n_dot_l <= 0.0f) continue;
            float vis = 1.0f;
            if (const LightShadow* sh = shadows.of(int(i))) vis = shadows.visibility(*sh, p, n, n_dot_l);
            e += s.illuminance * (n_dot_l * vis);
        }
        if (environment)
            e += environment_intensity * pbr::sh_irradiance(environment->irradiance_sh, world_to_environment * n);
        return e;
    }
};

// What a pass of the surface shader writes.
enum class SurfaceOutput : std::uint8_t {
    shaded,  // the lit colour; BLEND materials premultiplied (rgb·a, a), others opaque (a = 1)
    albedo,  // base colour only (the MASK casters of the shadow map, which write no colour)
    // shaded at location 0, and the AOVs in the same pass, one draw buffer each (multiple render
    // targets, as glDrawBuffers): location 1 the shading normal N (world space, facing the
    // viewer, normal texture applied), for N.X/Y/Z; location 2 the world position, for P.X/Y/Z;
    // location 3 the base colour, for albedo.R/G/B. BLEND draws mask locations 1..3 off
    // (glColorMaski).
    shaded_aovs,
};

// Texture coordinates of one texture read: uv' = M·(uv, 1), derivatives by M's linear part.
struct TextureLookup {
    glm::vec2 st, dx, dy;
};
inline TextureLookup texture_lookup(const MaterialTexture& t, const glm::vec2 (&uv)[2], const glm::vec2 (&dx)[2],
                                    const glm::vec2 (&dy)[2]) {
    const int set = t.texcoord;
    const glm::mat2 linear(glm::vec2(t.transform[0]), glm::vec2(t.transform[1]));
    return {glm::vec2(t.transform * glm::vec3(uv[set], 1.0f)), linear * dx[set], linear * dy[set]};
}
inline glm::vec4 read_texture(const MaterialTexture& t, const glm::vec2 (&uv)[2], const glm::vec2 (&dx)[2],
                              const glm::vec2 (&dy)[2]) {
    const TextureLookup l = texture_lookup(t, uv, dx, dy);
    return texture_grad(*t.texture, t.sampler, l.st, l.dx, l.dy);
}

// The base colour's alpha of one fragment: factor × COLOR_0 × texture (glTF 2.0 §3.9.2).
inline float base_alpha(const SurfaceMaterial& m, const SurfaceVaryings& in, const glm::vec2 (&dx)[2],
                        const glm::vec2 (&dy)[2]) {
    float a = m.base_color_factor.a * in.color.a;
    if (m.base_color.texture) {
        const glm::vec2 uv[2] = {in.texcoord, in.texcoord1};
        a *= read_texture(m.base_color, uv, dx, dy).a;
    }
    return a;
}

// The surface's fragment shader. Masked is glTF's alphaMode MASK: fragments whose alpha is
// below alphaCutoff are discarded (glTF 2.0 §3.9.4), the others drawn opaque. Being a
// compile-time switch, only masked draws lose the early depth test (shader.h: may_discard).
//
// With alpha_to_coverage (multisampled draws with RenderState::sample_alpha_to_coverage and
// sample_alpha_to_one), MASK does not cut at the pixel centre: the cutoff's edge is spread over
// one pixel, alpha' = (α − cutoff) / fwidth(α) + ½ clamped to [0, 1], which is ½ where α crosses
// the cutoff and reaches 0 and 1 half a pixel to either side; the multisample stage turns
// alpha' into that many of the pixel's samples. The cut-out keeps its place (alpha' ≥ ½ exactly
// where α ≥ cutoff) and its edge is anti-aliased like a triangle's. fwidth = |dFdx| + |dFdy|, as
// GLSL's; where α is flat (fwidth 0) the cut is the hard one.
template <SurfaceOutput Out, bool Masked>
struct SurfaceShader {
    static constexpr bool may_discard = Masked;
    static constexpr BlendPaths blend_paths = {BlendPath::replace, BlendPath::premultiplied_over};  // OPAQUE, BLEND
    static constexpr bool multisample = true;  // --samples
    const SurfaceMaterial* material;
    const ModelLighting* lighting;
    bool alpha_to_coverage = false;  // only read when Masked

    void operator()(const FragmentQuad<SurfaceVaryings>& quad, FragmentQuadOut& out) const {
        const SurfaceMaterial& m = *material;
        glm::vec2 dx[2] = {glm::vec2(0.0f), glm::vec2(0.0f)}, dy[2] = {glm::vec2(0.0f), glm::vec2(0.0f)};
        if (m.any_texture()) {
            const glm::vec2 st0[4] = {quad.in[0].texcoord, quad.in[1].texcoord, quad.in[2].texcoord,
                                      quad.in[3].texcoord};
            const glm::vec2 st1[4] = {quad.in[0].texcoord1, quad.in[1].texcoord1, quad.in[2].texcoord1,
                                      quad.in[3].texcoord1};
            dx[0] = dFdx(st0);
            dy[0] = dFdy(st0);
            dx[1] = dFdx(st1);
            dy[1] = dFdy(st1);
        }
        float coverage_alpha[4] = {1.0f, 1.0f, 1.0f, 1.0f};  // alpha' of alpha to coverage, per lane
        if constexpr (Masked) {
            if (alpha_to_coverage) {
                float a[4];
                for (int lane = 0; lane < 4; ++lane) a[lane] = base_alpha(m, quad.in[lane], dx, dy);
                const float fw = std::abs(dFdx(a)) + std::abs(dFdy(a));
                for (int lane = 0; lane < 4; ++lane)
                    coverage_alpha[lane] = fw > 0.0f ? std::clamp((a[lane] - m.alpha_cutoff) / fw + 0.5f, 0.0f, 1.0f)
                                                     : (a[lane] < m.alpha_cutoff ? 0.0f : 1.0f);
            }
        }
        for (int lane = 0; lane < 4; ++lane) {
            const SurfaceVaryings& in = quad.in[lane];
            FragmentOut& o = out.lane[lane];
            const glm::vec2 uv[2] = {in.texcoord, in.texcoord1};
            glm::vec4 base = m.base_color_factor * in.color;
            if (m.base_color.texture) base *= read_texture(m.base_color, uv, dx, dy);
            if constexpr (Masked) {
                if (alpha_to_coverage ? coverage_alpha[lane] <= 0.0f : base.a < m.alpha_cutoff) {
                    o.discard();
                    continue;
                }
            }
            if constexpr (Out == SurfaceOutput::albedo) {
                o.color0 = glm::vec4(glm::vec3(base), coverage_alpha[lane]);
                continue;
            }
            const glm::vec3 ng = geometric_normal(in, quad.front_facing);
            const glm::vec3 n = m.normal.texture ? mapped_normal(in, ng, quad.front_facing, uv, dx, dy) : ng;
            glm::vec3 rgb = glm::vec3(base);
            if (!m.unlit) {
                pbr::MetallicRoughness mr{glm::vec3(base), m.metallic, m.roughness, m.specular};
                if (m.metallic_roughness.texture) {
                    const glm::vec4 t = read_texture(m.metallic_roughness, uv, dx, dy);
                    mr.roughness *= t.g;
                    mr.metallic *= t.b;
                }
                float ao = 1.0f;
                if (m.occlusion.texture)
                    ao = 1.0f + m.occlusion_strength * (read_texture(m.occlusion, uv, dx, dy).r - 1.0f);
                rgb = lighting->shade(mr, in.world, n, ng, ao);
                glm::vec3 emission = m.emissive_factor;
                if (m.emissive.texture) emission *= glm::vec3(read_texture(m.emissive, uv, dx, dy));
                rgb += emission;
            }
            o.color0 = m.alpha_mode == Material::AlphaMode::blend ? glm::vec4(rgb * base.a, base.a)
                                                                  : glm::vec4(rgb, coverage_alpha[lane]);
            if constexpr (Out == SurfaceOutput::shaded_aovs) {
                o.extra_color[0] = glm::vec4(n, 1.0f);
                o.extra_color[1] = glm::vec4(in.world, 1.0f);
                o.extra_color[2] = glm::vec4(glm::vec3(base), 1.0f);
            }
        }
    }

    // The interpolated normal, normalised, turned towards the viewer on back faces of
    // double-sided materials (glTF 2.0 §3.9.5: "back-face … normals reversed"). A degenerate
    // normal (zero in the file) falls back to the view direction.
    glm::vec3 geometric_normal(const SurfaceVaryings& in, bool front_facing) const {
        const float len2 = glm::dot(in.normal, in.normal);
        if (!(len2 > 1e-24f)) return lighting->view_direction(in.world);
        const glm::vec3 n = in.normal / std::sqrt(len2);
        return front_facing ? n : -n;
    }

    // The normal texture's normal in the tangent frame (T, B, N) (glTF 2.0 §3.9.3): T is the
    // interpolated tangent made perpendicular to N (Gram-Schmidt), B = w·(N × T). On a back face
    // the whole frame is reversed (T, B, N → −T, −B, −N, as the sample viewer does), so the
    // result is the front's perturbed normal reversed: a thin sheet seen from behind.
    glm::vec3 mapped_normal(const SurfaceVaryings& in, const glm::vec3& n_facing, bool front_facing,
                            const glm::vec2 (&uv)[2], const glm::vec2 (&dx)[2], const glm::vec2 (&dy)[2]) const {
        const SurfaceMaterial& m = *material;
        const glm::vec3 n = front_facing ? n_facing : -n_facing;
        glm::vec3 t = glm::vec3(in.tangent) - n * glm::dot(n, glm::vec3(in.tangent));
        const float len2 = glm::dot(t, t);
        if (!(len2 > 1e-24f)) return n_facing;
        t /= std::sqrt(len2);
        const glm::vec3 b = (in.tangent.w < 0.0f ? -1.0f : 1.0f) * glm::cross(n, t);
        const glm::vec3 texel = glm::vec3(read_texture(m.normal, uv, dx, dy)) * 2.0f - 1.0f;
        const glm::vec3 mapped = t * (texel.x * m.normal_scale) + b * (texel.y * m.normal_scale) + n * texel.z;
        const float mlen2 = glm::dot(mapped, mapped);
        if (!(mlen2 > 1e-24f)) return n_facing;
        return (front_facing ? 1.0f : -1.0f) * mapped / std::sqrt(mlen2);
    }
};

// ---- The stage's ground -------------------------------------------------------------------------

// The ground's vertices are in world space (pipeline/world_position_shader.h).
using GroundVertex = WorldPositionVertex;
using GroundVaryings = WorldPositionVaryings;
using GroundVertexShader = WorldPositionVertexShader;

// A light grey floor with a faint checker of `tile`-sized squares (for a sense of scale),
// fading into the background colour towards its rim so that it has no visible edge:
//   colour = mix(base/π·E, background, smoothstep(0.6·R, R, |p − centre|))
// The checker is box-filtered over each pixel's footprint (the quad's derivatives of the
// position, like a texture's LOD), so it turns grey in the distance instead of into moiré:
//   with p in tile units and w = max(|∂p/∂x|, |∂p/∂y|) per axis,
//   i = 2·(|fract((p − w/2)/2) − ½| − |fract((p + w/2)/2) − ½|) / w,  checker = ½ − ½·i.x·i.y
// (the integral of the ±1 square wave over [p − w/2, p + w/2], per axis, multiplied).
template <SurfaceOutput Out>
struct GroundShader {
    static constexpr bool multisample = true;
    const ModelLighting* lighting;
    glm::vec3 centre;
    float radius;
    float tile;
    glm::vec4 background;  // premultiplied, as cleared

    void operator()(const FragmentQuad<GroundVaryings>& quad, FragmentQuadOut& out) const {
        const glm::vec3 up(0.0f, 1.0f, 0.0f);
        glm::vec2 p[4];
        for (int lane = 0; lane < 4; ++lane) p[lane] = glm::vec2(quad.in[lane].world.x, quad.in[lane].world.z) / tile;
        const glm::vec2 w = glm::max(glm::abs(dFdx(p)), glm::abs(dFdy(p))) + glm::vec2(1e-4f);
        for (int lane = 0; lane < 4; ++lane) {
            const glm::vec3& world = quad.in[lane].world;
            glm::vec4& o = out.lane[lane].color0;
            const auto tri = [](glm::vec2 x) { return glm::abs(glm::fract(x * 0.5f) - 0.5f); };
            const glm::vec2 i = 2.0f * (tri(p[lane] - 0.5f * w) - tri(p[lane] + 0.5f * w)) / w;
            const float checker = 0.5f - 0.5f * i.x * i.y;
            const glm::vec3 base(0.44f + 0.06f * checker);
            const glm::vec3 lit = base * lighting->irradiance(world, up) * (1.0f / pbr::pi);  // Lambert: c/π·E
            const float r = glm::length(glm::vec2(world.x - centre.x, world.z - centre.z));
            const float u = std::clamp((r - 0.6f * radius) / (0.4f * radius), 0.0f, 1.0f);
            const float fade = u * u * (3.0f - 2.0f * u);
            o = glm::mix(glm::vec4(lit, 1.0f), background, fade);
            if constexpr (Out == SurfaceOutput::shaded_aovs) {
                out.lane[lane].extra_color[0] = glm::vec4(up, 1.0f);
                out.lane[lane].extra_color[1] = glm::vec4(world, 1.0f);
                out.lane[lane].extra_color[2] = glm::vec4(base, 1.0f);
            }
        }
    }
};

}  // namespace rk
