// The shaders a model file is drawn with (scenes/model_renderer.*): glTF's base colour —
//   base = baseColorFactor × baseColorTexture × COLOR_0      (glTF 2.0 §3.9.2, all linear)
// — lit by a headlight, or by the stage's sun with a shadow map, and written either as the
// shaded colour or as one of the AOVs (normal, position, albedo).
//
// The fragment shader is a quad shader: the texture's level of detail comes from the 2×2
// quad's derivatives of the texture coordinate, as GL's texture() takes it (§8.14.1), so
// minified textures are filtered from their mipmaps (trilinear) instead of aliasing.
#pragma once

#include "pipeline/shader.h"
#include "pipeline/techniques/shadow_bias.h"
#include "pipeline/techniques/shadow_pass.h"
#include "raster/color.h"
#include "raster/shadow_sampler.h"
#include "raster/texture.h"
#include "scenes/model.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace rk {

// One vertex of a model mesh as the renderer uploads it: missing attributes are filled with
// glTF's defaults (texcoord 0, colour white; missing normals are replaced by flat normals).
struct ModelVertex {
    glm::vec3 position;
    glm::vec3 normal;
    glm::vec2 texcoord;
    glm::vec4 color;
};

struct SurfaceVaryings {
    glm::vec3 world;     // world-space position
    glm::vec3 normal;    // world-space normal, normalised per fragment
    glm::vec2 texcoord;  // TEXCOORD_0
    glm::vec4 color;     // COLOR_0
};

// World position p = M·x, clip position = VP·p, normal = normalize((M⁻¹)ᵀ·n): the inverse
// transpose keeps normals perpendicular to the surface under non-uniform scale, and for a
// mirrored instance it mirrors them with the surface, so they still point outward.
struct SurfaceVertexShader {
    using Varyings = SurfaceVaryings;
    glm::mat4 view_projection;
    glm::mat4 world;
    glm::mat3 normal_matrix;
    void operator()(const ModelVertex& in, VertexOut<Varyings>& out) const {
        const glm::vec4 p = world * glm::vec4(in.position, 1.0f);
        out.position = view_projection * p;
        out.varyings.world = glm::vec3(p);
        out.varyings.normal = normal_matrix * in.normal;
        out.varyings.texcoord = in.texcoord;
        out.varyings.color = in.color;
    }
};

// A material as the fragment shader reads it. The texture (null = none) holds linear,
// straight-alpha texels, rows in the file's order (see ModelRenderer).
struct SurfaceMaterial {
    glm::vec4 base_color_factor{1.0f};
    const Texture2D<glm::vec4>* texture = nullptr;
    Sampler sampler;
    Material::AlphaMode alpha_mode = Material::AlphaMode::opaque;
    float alpha_cutoff = 0.5f;
};

// The stage's sun and its shadow map.
struct SunLight {
    const ShadowMap* map = nullptr;
    glm::mat4 world_to_shadow{1.0f};  // T(½)·S(½)·P_light·V_light
    glm::vec3 to_sun{0.0f, 1.0f, 0.0f};
    float irradiance = 0.0f;
    ShadowSampler sampler;  // NEAREST, border 1 (outside the map = lit), LEQUAL
    int pcf = 3;            // 3×3 percentage-closer filtering: soft-edged shadows
    // Slope-scaled bias in window depth of the map, max(0.002·(1 − N·L), 0.0004), and a normal
    // offset of one texel so that curved surfaces do not shadow themselves: the rules of
    // pipeline/techniques/shadow_bias.h, which the shadow scene's frames show one by one.
    ShadowBias bias = stage_shadow_bias();
    float texel_world_size = 0.0f;  // w_texel of the normal offset: one shadow-map texel, world units

    static ShadowBias stage_shadow_bias() {
        ShadowBias b;
        b.depth = DepthBias::slope_scaled;
        b.slope_scale = 0.002f;
        b.slope_min = 0.0004f;
        b.normal_offset_texels = 1.0f;
        return b;
    }
};

// What lights a frame: irradiance E = ambient + headlight·max(N·V, 0) (+ the sun's share), so
// the outgoing radiance of a Lambertian surface is base·E (the 1/π is folded into the
// intensities). The headlight sits at the eye (V = normalize(eye − p)); for an orthographic
// camera V is the constant direction towards the viewer.
struct ModelLighting {
    glm::vec3 eye{0.0f};
    glm::vec3 to_viewer{0.0f, 0.0f, 1.0f};
    bool orthographic = false;
    float ambient = 0.15f;
    float headlight = 0.85f;
    SunLight sun;  // sun.map == null: no sun

    glm::vec3 view_direction(const glm::vec3& p) const { return orthographic ? to_viewer : glm::normalize(eye - p); }

    // The shadow test of the sun at p (normal n, N·L = n_dot_l): 1 lit .. 0 shadowed, as the
    // shadow scene tests it (shadow_pass.h, shadow_bias.h).
    float sun_visibility(const glm::vec3& p, const glm::vec3& n, float n_dot_l) const {
        const glm::vec3 lookup = normal_offset_position(sun.bias, p, n, sun.texel_world_size);
        const glm::vec4 q = sun.world_to_shadow * glm::vec4(lookup, 1.0f);
        return shadow_visibility(sun.map->depth, sun.sampler, sun.pcf, q, shadow_bias(sun.bias, n_dot_l));
    }

    float irradiance(const glm::vec3& p, const glm::vec3& n) const {
        float e = ambient + headlight * std::max(glm::dot(n, view_direction(p)), 0.0f);
        if (sun.map) {
            const float n_dot_l = glm::dot(n, sun.to_sun);
            if (n_dot_l > 0.0f) e += sun.irradiance * n_dot_l * sun_visibility(p, n, n_dot_l);
        }
        return e;
    }
};

// What a pass of the surface shader writes.
enum class SurfaceOutput : std::uint8_t {
    shaded,  // base·E; BLEND materials premultiplied (rgb·a, a), others opaque (a = 1)
    albedo,  // base colour only (the MASK casters of the shadow map, which write no colour)
    // shaded at location 0, and the AOVs in the same pass, one draw buffer each (multiple render
    // targets, as glDrawBuffers): location 1 the shading normal N (world space, facing the
    // viewer), for N.X/Y/Z; location 2 the world position, for P.X/Y/Z; location 3 the base
    // colour, for albedo.R/G/B. BLEND draws mask locations 1..3 off (glColorMaski).
    shaded_aovs,
};

// The surface's fragment shader. Masked is glTF's alphaMode MASK: fragments whose alpha is
// below alphaCutoff are discarded (glTF 2.0 §3.9.4), the others drawn opaque. Being a
// compile-time switch, only masked draws lose the early depth test (shader.h: may_discard).
template <SurfaceOutput Out, bool Masked>
struct SurfaceShader {
    static constexpr bool may_discard = Masked;
    const SurfaceMaterial* material;
    const ModelLighting* lighting;

    void operator()(const FragmentQuad<SurfaceVaryings>& quad, FragmentQuadOut& out) const {
        const SurfaceMaterial& m = *material;
        glm::vec2 dst_dx{0.0f}, dst_dy{0.0f};
        if (m.texture) {
            const glm::vec2 st[4] = {quad.in[0].texcoord, quad.in[1].texcoord, quad.in[2].texcoord,
                                     quad.in[3].texcoord};
            dst_dx = dFdx(st);
            dst_dy = dFdy(st);
        }
        for (int lane = 0; lane < 4; ++lane) {
            const SurfaceVaryings& in = quad.in[lane];
            FragmentOut& o = out.lane[lane];
            glm::vec4 base = m.base_color_factor * in.color;
            if (m.texture) base *= texture_grad(*m.texture, m.sampler, in.texcoord, dst_dx, dst_dy);
            if constexpr (Masked) {
                if (base.a < m.alpha_cutoff) {
                    o.discard();
                    continue;
                }
            }
            if constexpr (Out == SurfaceOutput::albedo) {
                o.color0 = glm::vec4(glm::vec3(base), 1.0f);
                continue;
            }
            const glm::vec3 n = shading_normal(in, quad.front_facing);
            const glm::vec3 rgb = glm::vec3(base) * lighting->irradiance(in.world, n);
            o.color0 =
                m.alpha_mode == Material::AlphaMode::blend ? glm::vec4(rgb * base.a, base.a) : glm::vec4(rgb, 1.0f);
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
    glm::vec3 shading_normal(const SurfaceVaryings& in, bool front_facing) const {
        const float len2 = glm::dot(in.normal, in.normal);
        if (!(len2 > 1e-24f)) return lighting->view_direction(in.world);
        const glm::vec3 n = in.normal / std::sqrt(len2);
        return front_facing ? n : -n;
    }
};

// ---- The stage's ground -------------------------------------------------------------------------

struct GroundVertex {
    glm::vec3 position;
};
struct GroundVaryings {
    glm::vec3 world;
};
struct GroundVertexShader {
    using Varyings = GroundVaryings;
    glm::mat4 view_projection;
    void operator()(const GroundVertex& in, VertexOut<Varyings>& out) const {
        out.position = view_projection * glm::vec4(in.position, 1.0f);
        out.varyings.world = in.position;
    }
};

// A light grey floor with a faint checker of `tile`-sized squares (for a sense of scale),
// fading into the background colour towards its rim so that it has no visible edge:
//   colour = mix(base·E, background, smoothstep(0.6·R, R, |p − centre|))
// The checker is box-filtered over each pixel's footprint (the quad's derivatives of the
// position, like a texture's LOD), so it turns grey in the distance instead of into moiré:
//   with p in tile units and w = max(|∂p/∂x|, |∂p/∂y|) per axis,
//   i = 2·(|fract((p − w/2)/2) − ½| − |fract((p + w/2)/2) − ½|) / w,  checker = ½ − ½·i.x·i.y
// (the integral of the ±1 square wave over [p − w/2, p + w/2], per axis, multiplied).
template <SurfaceOutput Out>
struct GroundShader {
    const ModelLighting* lighting;
    glm::vec3 centre;
    float radius;
    float tile;
    glm::vec3 background;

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
            const glm::vec3 lit = base * lighting->irradiance(world, up);
            const float r = glm::length(glm::vec2(world.x - centre.x, world.z - centre.z));
            const float u = std::clamp((r - 0.6f * radius) / (0.4f * radius), 0.0f, 1.0f);
            const float fade = u * u * (3.0f - 2.0f * u);
            o = glm::vec4(lit + (background - lit) * fade, 1.0f);
            if constexpr (Out == SurfaceOutput::shaded_aovs) {
                out.lane[lane].extra_color[0] = glm::vec4(up, 1.0f);
                out.lane[lane].extra_color[1] = glm::vec4(world, 1.0f);
                out.lane[lane].extra_color[2] = glm::vec4(base, 1.0f);
            }
        }
    }
};

}  // namespace rk
