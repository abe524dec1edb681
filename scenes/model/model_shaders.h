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
#include "raster/lane_texture.h"
#include "raster/shadow_sampler.h"
#include "raster/texture.h"
#include "scenes/model/model.h"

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

// A template over the float type, so that the lane shader reads them as lanes (pipeline/shader.h).
template <class L>
struct SurfaceVaryingsOf {
    Vec3<L> world;      // world-space position
    Vec3<L> normal;     // world-space normal, normalised per fragment
    Vec2<L> texcoord;   // TEXCOORD_0
    Vec4<L> color;      // COLOR_0
    Vec2<L> texcoord1;  // TEXCOORD_1
    Vec4<L> tangent;    // world-space tangent (xyz) and the bitangent's sign (w)
};
using SurfaceVaryings = SurfaceVaryingsOf<float>;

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

    // The same test on lanes, lane by lane (the lanes in `lanes`; the others get 1): a map
    // chosen per lane (a cube's face) and a 3×3 PCF have no vectorised lookup yet.
    template <class L>
    L visibility(const LightShadow& s, const Vec3<L>& p, const Vec3<L>& n, L n_dot_l, unsigned lanes) const {
        return make_lanes<L>([&](int i) {
            return lanes & (1u << i) ? visibility(s, lane(p, i), lane(n, i), lane(n_dot_l, i)) : 1.0f;
        });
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

    template <class L>
    Vec3<L> view_direction(const Vec3<L>& p) const {
        return orthographic ? Vec3<L>(to_viewer) : normalize(Vec3<L>(eye) - p);
    }

    // Outgoing radiance of the material m at p with shading normal n (geometric normal ng for
    // the shadow's offset), occlusion ao on the image light. For one fragment (L = float) or
    // lanes; `lanes` (bit i: lane i) are those whose result is used: the shadow test and the
    // image light, read lane by lane, skip the others (helper and discarded lanes).
    template <class L>
    Vec3<L> shade(const pbr::MetallicRoughnessOf<L>& m, const Vec3<L>& p, const Vec3<L>& n, const Vec3<L>& ng, L ao,
                  unsigned lanes = ~0u) const {
        const Vec3<L> v = view_direction<L>(p);
        Vec3<L> c(L(0.0f));
        for (std::size_t i = 0; i < lights.size(); ++i) {
            const pbr::LightSampleOf<L> s = pbr::sample_punctual<L>(lights[i], p);
            const L n_dot_l = dot(n, s.l);
            const Mask<L> facing = !(n_dot_l <= L(0.0f));
            const unsigned lit = mask_bits(facing) & lanes;
            if (!lit) continue;
            Vec3<L> e = s.illuminance * n_dot_l;
            if (const LightShadow* sh = shadows.of(int(i)))
                e = e * shadows.visibility<L>(*sh, p, ng, max(dot(ng, s.l), L(0.0f)), lit);
            c = select(facing, c + pbr::gltf_brdf<L>(m, n, v, s.l) * e, c);
        }
        if (environment) c = c + (L(environment_intensity) * ao) * image_light<L>(m, n, v, lanes);
        return c;
    }

    // ibl_radiance in the environment's frame, lane by lane (the lanes in `lanes`; the others
    // get 0): its lookups (atan2, asin, the prefiltered levels) have no lane version yet.
    template <class L>
    Vec3<L> image_light(const pbr::MetallicRoughnessOf<L>& m, const Vec3<L>& n, const Vec3<L>& v,
                        unsigned lanes) const {
        return make_vec3_lanes<L>([&](int i) {
            if (!(lanes & (1u << i))) return glm::vec3(0.0f);
            const pbr::MetallicRoughness mi{lane(m.base_color, i), lane(m.metallic, i), lane(m.roughness, i),
                                            lane(m.specular, i)};
            return pbr::ibl_radiance(*environment, mi, world_to_environment * lane(n, i),
                                     world_to_environment * lane(v, i));
        });
    }

    // The irradiance a Lambertian surface with the constant normal n receives (the stage's ground).
    template <class L>
    Vec3<L> irradiance(const Vec3<L>& p, const glm::vec3& n, unsigned lanes = ~0u) const {
        Vec3<L> e(L(0.0f));
        for (std::size_t i = 0; i < lights.size(); ++i) {
            const pbr::LightSampleOf<L> s = pbr::sample_punctual<L>(lights[i], p);
            const L n_dot_l = dot(Vec3<L>(n), s.l);
            const Mask<L> facing = !(n_dot_l <= L(0.0f));
            const unsigned lit = mask_bits(facing) & lanes;
            if (!lit) continue;
            L vis(1.0f);
            if (const LightShadow* sh = shadows.of(int(i)))
                vis = shadows.visibility<L>(*sh, p, Vec3<L>(n), n_dot_l, lit);
            e = select(facing, e + s.illuminance * (n_dot_l * vis), e);
        }
        if (environment)
            e = e + Vec3<L>(environment_intensity *
                            pbr::sh_irradiance(environment->irradiance_sh, world_to_environment * n));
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

// The texture coordinate sets a texture may read, and their derivatives across the quad.
template <class L>
struct SurfaceCoordinates {
    PackVec2<L> uv[2];
    PackVec2<L> dx[2] = {PackVec2<L>(L(0.0f)), PackVec2<L>(L(0.0f))};
    PackVec2<L> dy[2] = {PackVec2<L>(L(0.0f)), PackVec2<L>(L(0.0f))};
};

// One texture read: uv' = M·(uv, 1), the derivatives moved by M's linear part, as glm's mat3 ·
// vec3 and mat2 · vec2 compute them (the sum of the columns' products, left to right).
template <class L>
Vec4<L> read_texture(const MaterialTexture& t, const SurfaceCoordinates<L>& c) {
    const int set = t.texcoord;
    const glm::mat3& m = t.transform;
    const PackVec2<L>& uv = c.uv[set];
    const PackVec2<L> st(L(m[0][0]) * uv.x + L(m[1][0]) * uv.y + L(m[2][0]),
                         L(m[0][1]) * uv.x + L(m[1][1]) * uv.y + L(m[2][1]));
    const auto linear = [&](const PackVec2<L>& d) {
        return PackVec2<L>(L(m[0][0]) * d.x + L(m[1][0]) * d.y, L(m[0][1]) * d.x + L(m[1][1]) * d.y);
    };
    return texture_grad(*t.texture, t.sampler, st, linear(c.dx[set]), linear(c.dy[set]));
}

// The surface's fragment shader, one body for the reference lanes (Quad) and the wide ones
// (Pack). Masked is glTF's alphaMode MASK: fragments whose alpha is below alphaCutoff are
// discarded (glTF 2.0 §3.9.4), the others drawn opaque. Being a compile-time switch, only masked
// draws lose the early depth test (shader.h: may_discard).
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

    template <class L>
    void operator()(const Lanes<SurfaceVaryings, L>& in, LaneOut<L>& out) const {
        const SurfaceMaterial& m = *material;
        const SurfaceVaryingsOf<L>& v = in.v;
        SurfaceCoordinates<L> c{{v.texcoord, v.texcoord1}};
        if (m.any_texture())
            for (int set = 0; set < 2; ++set) {
                c.dx[set] = dFdx(c.uv[set]);
                c.dy[set] = dFdy(c.uv[set]);
            }
        Vec4<L> base = Vec4<L>(m.base_color_factor) * v.color;
        if (m.base_color.texture) base = base * read_texture(m.base_color, c);
        L coverage_alpha(1.0f);  // alpha' of alpha to coverage
        if constexpr (Masked) {
            if (alpha_to_coverage) {
                const L a = base.w, cutoff(m.alpha_cutoff);
                const L fw = abs(dFdx(a)) + abs(dFdy(a));
                coverage_alpha = select(fw > L(0.0f), pbr::clamp01((a - cutoff) / fw + L(0.5f)),
                                        select(a < cutoff, L(0.0f), L(1.0f)));
                out.discard(coverage_alpha <= L(0.0f));
            } else {
                out.discard(base.w < L(m.alpha_cutoff));
            }
        }
        if constexpr (Out == SurfaceOutput::albedo) {
            out.color0 = Vec4<L>(xyz(base), coverage_alpha);
            return;
        }
        // The lanes whose colour is kept: live and not discarded (the per-lane lookups skip the rest).
        const unsigned used = in.live & ~mask_bits(out.discarded);
        const Vec3<L> ng = geometric_normal(v, in.front_facing);
        const Vec3<L> n = m.normal.texture ? mapped_normal(v, ng, in.front_facing, c) : ng;
        Vec3<L> rgb = xyz(base);
        if (!m.unlit) {
            pbr::MetallicRoughnessOf<L> mr{xyz(base), L(m.metallic), L(m.roughness), L(m.specular)};
            if (m.metallic_roughness.texture) {
                const Vec4<L> t = read_texture(m.metallic_roughness, c);
                mr.roughness = mr.roughness * t.y;
                mr.metallic = mr.metallic * t.z;
            }
            L ao(1.0f);
            if (m.occlusion.texture)
                ao = L(1.0f) + L(m.occlusion_strength) * (read_texture(m.occlusion, c).x - L(1.0f));
            rgb = lighting->shade<L>(mr, v.world, n, ng, ao, used);
            Vec3<L> emission(m.emissive_factor);
            if (m.emissive.texture) emission = emission * xyz(read_texture(m.emissive, c));
            rgb = rgb + emission;
        }
        out.color0 = m.alpha_mode == Material::AlphaMode::blend ? Vec4<L>(rgb * base.w, base.w)
                                                                : Vec4<L>(rgb, coverage_alpha);
        if constexpr (Out == SurfaceOutput::shaded_aovs) {
            out.extra_color[0] = Vec4<L>(n, L(1.0f));
            out.extra_color[1] = Vec4<L>(v.world, L(1.0f));
            out.extra_color[2] = Vec4<L>(xyz(base), L(1.0f));
        }
    }

    // The interpolated normal, normalised, turned towards the viewer on back faces of
    // double-sided materials (glTF 2.0 §3.9.5: "back-face … normals reversed"). A degenerate
    // normal (zero in the file) falls back to the view direction.
    template <class L>
    Vec3<L> geometric_normal(const SurfaceVaryingsOf<L>& v, bool front_facing) const {
        const L len2 = dot(v.normal, v.normal);
        const Vec3<L> n = v.normal / sqrt(len2);
        return select(!(len2 > L(1e-24f)), lighting->view_direction<L>(v.world), front_facing ? n : -n);
    }

    // The normal texture's normal in the tangent frame (T, B, N) (glTF 2.0 §3.9.3): T is the
    // interpolated tangent made perpendicular to N (Gram-Schmidt), B = w·(N × T). On a back face
    // the whole frame is reversed (T, B, N → −T, −B, −N, as the sample viewer does), so the
    // result is the front's perturbed normal reversed: a thin sheet seen from behind. A
    // degenerate tangent or result falls back to n_facing.
    template <class L>
    Vec3<L> mapped_normal(const SurfaceVaryingsOf<L>& v, const Vec3<L>& n_facing, bool front_facing,
                          const SurfaceCoordinates<L>& c) const {
        const SurfaceMaterial& m = *material;
        const Vec3<L> n = front_facing ? n_facing : -n_facing;
        const Vec3<L> tangent = xyz(v.tangent);
        Vec3<L> t = tangent - n * dot(n, tangent);
        const L len2 = dot(t, t);
        t = t / sqrt(len2);
        const Vec3<L> b = select(v.tangent.w < L(0.0f), L(-1.0f), L(1.0f)) * cross(n, t);
        const Vec3<L> texel = xyz(read_texture(m.normal, c)) * L(2.0f) - L(1.0f);
        const L scale(m.normal_scale);
        const Vec3<L> mapped = t * (texel.x * scale) + b * (texel.y * scale) + n * texel.z;
        const L mlen2 = dot(mapped, mapped);
        const Vec3<L> result = L(front_facing ? 1.0f : -1.0f) * mapped / sqrt(mlen2);
        const Mask<L> degenerate = !((len2 > L(1e-24f)) & (mlen2 > L(1e-24f)));
        return select(degenerate, n_facing, result);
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

    template <class L>
    void operator()(const Lanes<GroundVaryings, L>& in, LaneOut<L>& out) const {
        const glm::vec3 up(0.0f, 1.0f, 0.0f);
        const Vec3<L>& world = in.v.world;
        const PackVec2<L> p = PackVec2<L>(world.x, world.z) / L(tile);
        const PackVec2<L> px = dFdx(p), py = dFdy(p);
        const PackVec2<L> w(max(abs(px.x), abs(py.x)) + L(1e-4f), max(abs(px.y), abs(py.y)) + L(1e-4f));
        const auto tri = [](L x) { return abs(x * L(0.5f) - floor(x * L(0.5f)) - L(0.5f)); };  // |fract(x/2) − ½|
        const auto filtered = [&](L x, L wx) { return L(2.0f) * (tri(x - L(0.5f) * wx) - tri(x + L(0.5f) * wx)) / wx; };
        const L checker = L(0.5f) - L(0.5f) * filtered(p.x, w.x) * filtered(p.y, w.y);
        const Vec3<L> base(L(0.44f) + L(0.06f) * checker);
        const Vec3<L> lit = base * lighting->irradiance<L>(world, up, in.live) * L(1.0f / pbr::pi);  // Lambert: c/π·E
        const L dx = world.x - L(centre.x), dz = world.z - L(centre.z);
        const L r = sqrt(dx * dx + dz * dz);
        const L u = pbr::clamp01((r - L(0.6f * radius)) / L(0.4f * radius));
        const L fade = u * u * (L(3.0f) - L(2.0f) * u);
        out.color0 = mix(Vec4<L>(lit, L(1.0f)), Vec4<L>(background), fade);
        if constexpr (Out == SurfaceOutput::shaded_aovs) {
            out.extra_color[0] = Vec4<L>(glm::vec4(up, 1.0f));
            out.extra_color[1] = Vec4<L>(world, L(1.0f));
            out.extra_color[2] = Vec4<L>(base, L(1.0f));
        }
    }
};

}  // namespace rk
