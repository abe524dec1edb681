// The landscape's shaders: terrain (vertex displacement, slope/height texturing, sun with shadow
// map, Beer's-law absorption), water (Schlick Fresnel, reflection map through RVP_to_tex,
// dual-source output), sky (gradient and sun disk) and the rocket. Straight-line float code, no
// virtual calls, no allocation.
#pragma once

#include "pipeline/blend_path.h"
#include "pipeline/shader.h"
#include "pipeline/techniques/absorption.h"
#include "pipeline/techniques/fresnel.h"
#include "pipeline/techniques/shadow_bias.h"
#include "pipeline/techniques/shadow_pass.h"
#include "pipeline/techniques/texture_space.h"
#include "raster/shadow_sampler.h"
#include "raster/texture.h"
#include "scenes/landscape/heightfield.h"
#include "scenes/landscape/terrain_patches.h"
#include "scenes/landscape/terrain_sampling.h"
#include "scenes/landscape/terrain_textures.h"
#include "scenes/meshes.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace rk {

// The sun and the sky's light, shared by terrain and rocket.
struct SunLight {
    glm::vec3 direction{0.0f, -1.0f, 0.0f};  // propagation direction (unit)
    glm::vec3 irradiance{1.0f};              // on a surface facing the sun
    glm::vec3 ambient{0.0f};                 // sky light on an upward surface
};

// What a terrain fragment writes to draw buffer 0 (one per frame of the scene). Draw buffer 1
// (extra_color[0]) always gets the path lengths (d_eye, d_sun, d_eye + d_sun, 1): the EXR's
// path.* channels, written in the same pass.
enum class TerrainOutput : std::uint8_t {
    absorbed,     // lit colour × T(d_eye + d_sun): the final terrain
    unabsorbed,   // lit colour, as if the water were clear
    path_length,  // d_eye + d_sun as false colour (blue 0 → green → yellow → red 60 units)
};

// The false-colour ramp of the path-length frame: s/60 through blue, cyan, green, yellow, red.
inline glm::vec3 false_colour(float s) {
    const float t = std::clamp(s / 60.0f, 0.0f, 1.0f) * 4.0f;
    const glm::vec3 stops[5] = {{0, 0, 0.4f}, {0, 0.5f, 1}, {0, 0.8f, 0}, {1, 0.9f, 0}, {1, 0, 0}};
    const int k = std::min(static_cast<int>(t), 3);
    return glm::mix(stops[k], stops[k + 1], t - float(k));
}

struct TerrainVaryings {
    glm::vec3 world;
    glm::vec3 normal;
    glm::vec4 shadow_coord;
};

// Vertex displacement: a grid point (i, j) moves up to the height field's height there; its
// normal comes from the four neighbours (Heightfield::normal).
struct TerrainVertexShader {
    using Varyings = TerrainVaryings;
    const Heightfield* field;
    glm::mat4 view_projection;
    glm::mat4 world_to_shadow;
    void operator()(const GridVertex& in, VertexOut<Varyings>& out) const {
        const int i = static_cast<int>(in.i), j = static_cast<int>(in.j);
        const glm::vec2 xz = field->world_xz(in.i, in.j);
        const glm::vec4 p(xz.x, field->at(i, j) - in.drop, xz.y, 1.0f);
        out.position = view_projection * p;
        out.varyings.world = glm::vec3(p);
        out.varyings.normal = field->normal(i, j);
        out.varyings.shadow_coord = world_to_shadow * p;
    }
};

// GLSL smoothstep(e0, e1, x).
inline float smoothstep(float e0, float e1, float x) {
    const float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
    return t * t * (3.0f - 2.0f * t);
}

// The terrain's material and light. A quad shader: the three textures are read with the LOD of
// the quad's derivatives of their coordinates (world xz / period), as GLSL texture() does.
// Discard = true: the reflection pass's "clip in the fragment shader" variant, which throws away
// every fragment with dot((world, 1), clip_plane) < 0 (slide "Clipping im Fragment Shader?").
template <bool Discard>
struct TerrainShader {
    static constexpr bool may_discard = Discard;
    const TerrainTextures* textures;
    Sampler sampler;
    const ShadowMap* shadow;
    ShadowSampler shadow_sampler;
    ShadowBias bias;  // the receiver's depth bias (pipeline/techniques/shadow_bias.h)
    SunLight sun;
    float water_height;
    float min_rock = 0.5f, rock_margin = 0.25f;  // sin θ where rock starts, and the blend width
    float beach_margin = 2.0f;                   // sand up to water_height + this, fading over 1 unit
    glm::vec3 eye;                               // the real camera (absorption's d_eye)
    glm::vec3 sigma_t;
    TerrainOutput output;
    glm::vec4 clip_plane{0.0f};

    void operator()(const FragmentQuad<TerrainVaryings>& q, FragmentQuadOut& out) const {
        glm::vec2 g[4], r[4], s[4];
        for (int k = 0; k < 4; ++k) {
            const glm::vec2 xz(q.in[k].world.x, q.in[k].world.z);
            g[k] = xz / textures->grass_period;
            r[k] = xz / textures->rock_period;
            s[k] = xz / textures->sand_period;
        }
        // The material weights first. Slope: cos θ = n·y, sin θ = √(1 − cos²θ); grass below
        // min_rock, rock above min_rock + margin, smoothstep between. Sand up to water_height +
        // beach_margin, then linearly within one unit to grass/rock.
        glm::vec3 n[4];
        float rockiness[4], land[4];
        bool live[4];
        bool need_grass = false, need_rock = false, need_sand = false;
        for (int k = 0; k < 4; ++k) {
            const TerrainVaryings& in = q.in[k];
            live[k] = !q.is_helper(k) && !(Discard && glm::dot(glm::vec4(in.world, 1.0f), clip_plane) < 0.0f);
            n[k] = glm::normalize(in.normal);
            const float sin_theta = std::sqrt(std::max(0.0f, 1.0f - n[k].y * n[k].y));
            rockiness[k] = smoothstep(min_rock, min_rock + rock_margin, sin_theta);
            land[k] = std::clamp(in.world.y - (water_height + beach_margin), 0.0f, 1.0f);
            if (!live[k]) continue;
            need_sand = need_sand || land[k] < 1.0f;
            need_grass = need_grass || (land[k] > 0.0f && rockiness[k] < 1.0f);
            need_rock = need_rock || (land[k] > 0.0f && rockiness[k] > 0.0f);
        }
        // A texture whose weight in the mix below is exactly 0 is not read: mix(x, y, a) =
        // x·(1 − a) + y·a, and for a texel x ≥ 0 (finite) x·0 = +0 and +0 + y = y, so reading
        // it or taking 0 for it gives the same bits (no fused multiply-add is formed: the
        // build uses -ffp-contract=off). Most of the terrain is plain grass or plain rock
        // above the beach, where this reads one texture of three. Its quad's λ is needed only
        // when some lane reads it.
        const glm::ivec2 size(textures->grass.width(), textures->grass.height());
        const auto lambda = [&](const glm::vec2(&c)[4]) {
            return texture_lambda(sampler, lod_from_derivatives(size, dFdx(c), dFdy(c)));
        };
        // The lookup with the sampler's state known at compile time when it is the terrain's
        // (terrain_sampling.h: the same bits as texture_at_lambda).
        const bool fixed_state = repeat_trilinear(sampler);
        const auto read = [&](const Texture2D<glm::vec4>& tex, glm::vec2 st, float lod) {
            return glm::vec3(fixed_state ? terrain_texture(tex, st, lod) : texture_at_lambda(tex, sampler, st, lod));
        };
        const float lg = need_grass ? lambda(g) : 0.0f;
        const float lr = need_rock ? lambda(r) : 0.0f;
        const float ls = need_sand ? lambda(s) : 0.0f;
        for (int k = 0; k < 4; ++k) {
            if (q.is_helper(k)) continue;
            const TerrainVaryings& in = q.in[k];
            FragmentOut& o = out.lane[k];
            if (!live[k]) {
                o.discard();
                continue;
            }
            const bool upper = land[k] > 0.0f;
            const glm::vec3 grass = upper && rockiness[k] < 1.0f ? read(textures->grass, g[k], lg) : glm::vec3(0.0f);
            const glm::vec3 rock = upper && rockiness[k] > 0.0f ? read(textures->rock, r[k], lr) : glm::vec3(0.0f);
            const glm::vec3 sand = land[k] < 1.0f ? read(textures->sand, s[k], ls) : glm::vec3(0.0f);
            const glm::vec3 albedo = glm::mix(sand, glm::mix(grass, rock, rockiness[k]), land[k]);

            const float n_dot_l = glm::dot(n[k], -sun.direction);
            // Facing away from the sun, max(n·l, 0)·visibility is ±0 for any visibility in [0, 1]
            // (the sign is n·l's): the shadow map is not read there.
            const float visibility =
                n_dot_l > 0.0f
                    ? shadow_visibility(shadow->depth, shadow_sampler, 2, in.shadow_coord, shadow_bias(bias, n_dot_l))
                    : 1.0f;
            const glm::vec3 light =
                sun.irradiance * (std::max(n_dot_l, 0.0f) * visibility) + sun.ambient * (0.5f + 0.5f * n[k].y);
            const glm::vec3 lit = albedo * light;
            // Absorption: the camera ray's and the sun ray's submerged lengths.
            const float d_eye = underwater_length_to_eye(in.world, eye, water_height);
            const float d_sun = underwater_length_to_sun(in.world, -sun.direction, water_height);
            switch (output) {
                case TerrainOutput::absorbed:
                    o.color0 = glm::vec4(lit * transmittance(sigma_t, d_eye + d_sun), 1.0f);
                    break;
                case TerrainOutput::unabsorbed:
                    o.color0 = glm::vec4(lit, 1.0f);
                    break;
                case TerrainOutput::path_length:
                    o.color0 = glm::vec4(false_colour(d_eye + d_sun), 1.0f);
                    break;
            }
            o.extra_color[0] = glm::vec4(d_eye, d_sun, d_eye + d_sun, 1.0f);
        }
    }
};

// ---- Sky ------------------------------------------------------------------------------------------

// A triangle covering the viewport, given in clip space at z = w (window depth 1): drawn after
// the opaque geometry with depth test LEQUAL, it fills exactly the pixels nothing else covered.
struct SkyVertex {
    glm::vec2 ndc;
};
struct SkyVaryings {
    glm::vec2 ndc;
    static constexpr std::array<Interpolation, 2> interpolation = {Interpolation::noperspective,
                                                                   Interpolation::noperspective};
};
struct SkyVertexShader {
    using Varyings = SkyVaryings;
    void operator()(const SkyVertex& in, VertexOut<Varyings>& out) const {
        out.position = glm::vec4(in.ndc, 1.0f, 1.0f);
        out.varyings.ndc = in.ndc;
    }
};

struct SkyColors {
    glm::vec3 zenith{0.10f, 0.19f, 0.50f};   // linear; the figure's sky is about sRGB (95, 125, 190) high up
    glm::vec3 horizon{0.38f, 0.50f, 0.75f};  // and (165, 185, 225) at the horizon
    glm::vec3 sun{30.0f, 28.0f, 24.0f};
    float sun_cos_radius = 0.99996f;  // cos 0.5°
};

// The view ray through the pixel: the point at NDC (x, y, 1) taken back to world space by
// inverse(P·V) minus the eye. P and V are the camera's standard ones (an oblique P has the same
// x, y and w rows, so it would give the same ray, but its skewed far plane can put z = 1 behind
// the eye; the standard one is safe).
struct SkyShader {
    glm::mat4 inverse_view_projection;
    glm::vec3 eye;
    glm::vec3 toward_sun;
    SkyColors colors;
    void operator()(const SkyVaryings& in, const FragmentIn&, FragmentOut& out) const {
        const glm::vec3 far = dehomogenize(inverse_view_projection * glm::vec4(in.ndc, 1.0f, 1.0f));
        const glm::vec3 d = glm::normalize(far - eye);
        // Elevation: 0 at the horizon, 1 straight up; below the horizon the horizon colour.
        const float e = std::sqrt(std::clamp(d.y, 0.0f, 1.0f));
        glm::vec3 c = glm::mix(colors.horizon, colors.zenith, e);
        if (glm::dot(d, toward_sun) > colors.sun_cos_radius) c = colors.sun;
        out.color0 = glm::vec4(c, 1.0f);
    }
};

// ---- Water ----------------------------------------------------------------------------------------

// How the water looks the reflection up (texture_space.h, reflection_texture_matrix, derives
// that for flat water both give the same texture coordinate, up to rounding):
//   point      RVP_to_tex·(p, 1): the water point itself projected into the reflection map —
//              ignores the wave normal (the reflection does not ripple)
//   direction  RVP_to_tex·(r, 0): the reflected view direction as a point at infinity (the
//              sheet's variant) — follows the wave normal, bending the lookup by the same angle
//              whatever the distance of what is reflected
enum class ReflectionLookup : std::uint8_t { point, direction };

// What the water writes to draw buffer 0: the blended result, or one of its inputs for the
// figures. Draw buffers 1 and 2 (extra_color[0], [1]) always get (src0, R) and (src1, 1): the
// EXR's water.* channels, written in the same pass (rasterkit lets the extra draw buffers be
// written beside a dual-source blend; they are replaced, not blended).
enum class WaterOutput : std::uint8_t {
    blended,    // add_color, mul_color with (ONE, SRC1_COLOR) over the terrain
    fresnel,    // R as grey (no blending)
    add_color,  // src0 = R·reflected
    mul_color,  // src1 = (1 − R)·surface transmission colour
};

struct WaterVertex {
    glm::vec3 position;
};
struct WaterVaryings {
    glm::vec3 world;
};
struct WaterVertexShader {
    using Varyings = WaterVaryings;
    glm::mat4 view_projection;
    void operator()(const WaterVertex& in, VertexOut<Varyings>& out) const {
        out.position = view_projection * glm::vec4(in.position, 1.0f);
        out.varyings.world = in.position;
    }
};

struct WaterShader {
    const Image2D<glm::vec4>* reflection;  // the reflection map (float RGBA)
    Sampler sampler;                       // LINEAR, clamp to edge
    const TerrainTextures* textures;       // the wave normal map
    glm::mat4 rvp_to_tex;                  // T(½)·S(½)·P_oblique·V_reflected
    glm::vec3 eye;
    float water_height;
    float wave_strength;             // 0 = flat mirror
    glm::vec3 surface_transmission;  // (0.6, 0.8, 0.8)^1.5
    ReflectionLookup lookup;
    WaterOutput output;

    void operator()(const FragmentQuad<WaterVaryings>& q, FragmentQuadOut& out) const {
        glm::vec2 w[4];
        for (int k = 0; k < 4; ++k) w[k] = glm::vec2(q.in[k].world.x, q.in[k].world.z) / textures->wave_period;
        const float lw =
            texture_lambda(sampler_waves(),
                           lod_from_derivatives({textures->waves.width(), textures->waves.height()}, dFdx(w), dFdy(w)));
        for (int k = 0; k < 4; ++k) {
            if (q.is_helper(k)) continue;
            const glm::vec3 p = q.in[k].world;
            // sampler_waves() is the terrain's: terrain_texture is its lookup (terrain_sampling.h).
            const glm::vec3 t(terrain_texture(textures->waves, w[k], lw));
            // Tangent space (x, y, z-up) → world (x, z, y-up), tilted by wave_strength.
            const glm::vec3 n = glm::normalize(glm::vec3(wave_strength * t.x, t.z, wave_strength * t.y));
            const glm::vec3 v = glm::normalize(eye - p);  // towards the eye
            // Seen from below the water the surface's normal faces down.
            const glm::vec3 nv = eye.y >= water_height ? n : -n;
            const float cos_theta = std::clamp(glm::dot(nv, v), 0.0f, 1.0f);
            const float r = schlick_fresnel(cos_theta, water_fresnel_r0);
            const glm::vec3 dir = glm::reflect(-v, nv);
            const glm::vec4 h =
                lookup == ReflectionLookup::point ? rvp_to_tex * glm::vec4(p, 1.0f) : rvp_to_tex * glm::vec4(dir, 0.0f);
            const glm::vec2 st = glm::vec2(h) / h.w;
            const glm::vec3 reflected(sample_bilinear(*reflection, sampler, st));
            const glm::vec3 add = r * reflected;
            const glm::vec3 mul = (1.0f - r) * surface_transmission;
            FragmentOut& o = out.lane[k];
            o.extra_color[0] = glm::vec4(add, r);
            o.extra_color[1] = glm::vec4(mul, 1.0f);
            switch (output) {
                case WaterOutput::blended:
                    o.color0 = glm::vec4(add, 0.0f);
                    o.color1 = glm::vec4(mul, 1.0f);
                    break;
                case WaterOutput::fresnel:
                    o.color0 = glm::vec4(glm::vec3(r), 1.0f);
                    break;
                case WaterOutput::add_color:
                    o.color0 = glm::vec4(add, 1.0f);
                    break;
                case WaterOutput::mul_color:
                    o.color0 = glm::vec4(mul, 1.0f);
                    break;
            }
        }
    }
    static Sampler sampler_waves() { return terrain_sampler(); }
};

// ---- Clipping a shader in the fragment stage --------------------------------------------------------

// Wraps a quad shader whose varyings carry no world position (the particles' billboards) and
// discards its fragments behind `plane`, as TerrainShader<true> does: the fragment's world
// position is recovered from gl_FragCoord — window (x, y, z) back to NDC, then through
// inverse(P·V) and the division by w.
template <class Inner>
struct PlaneDiscard {
    static constexpr bool may_discard = true;
    static constexpr BlendPaths blend_paths = specialised_blend_paths<Inner>();  // the wrapped shader's
    Inner inner;
    glm::mat4 inverse_view_projection;
    glm::vec2 viewport_size;
    glm::vec4 plane;
    template <class V, class L>
        requires LaneShader<Inner, V>
    void operator()(const Lanes<V, L>& in, LaneOut<L>& out) const {
        inner(in, out);
        const Vec4<L>& fc = in.frag_coord;
        const Vec4<L> ndc(L(2.0f) * fc.x / L(viewport_size.x) - L(1.0f), L(2.0f) * fc.y / L(viewport_size.y) - L(1.0f),
                          L(2.0f) * fc.z - L(1.0f), L(1.0f));
        const Vec4<L> h = inverse_view_projection * ndc;
        const Vec3<L> world = xyz(h) / h.w;
        out.discard(dot(Vec4<L>(world, L(1.0f)), Vec4<L>(plane)) < L(0.0f));
    }
    template <class V>
        requires QuadShader<Inner, V>
    void operator()(const FragmentQuad<V>& q, FragmentQuadOut& out) const {
        inner(q, out);
        for (int k = 0; k < 4; ++k) {
            const glm::vec4 fc = q.frag_coord[k];
            const glm::vec4 ndc(2.0f * glm::vec2(fc) / viewport_size - 1.0f, 2.0f * fc.z - 1.0f, 1.0f);
            const glm::vec3 world = dehomogenize(inverse_view_projection * ndc);
            if (glm::dot(glm::vec4(world, 1.0f), plane) < 0.0f) out.lane[k].discard();
        }
    }
};

// ---- Rocket ---------------------------------------------------------------------------------------

struct LitVaryings {
    glm::vec3 normal;
};
struct LitVertexShader {
    using Varyings = LitVaryings;
    glm::mat4 view_projection;
    void operator()(const MeshVertex& in, VertexOut<Varyings>& out) const {
        out.position = view_projection * glm::vec4(in.position, 1.0f);
        out.varyings.normal = in.normal;
    }
};
// A diffuse body lit by the sun and the sky (no shadow lookup: the rocket is high in the air).
struct LitShader {
    glm::vec3 albedo;
    SunLight sun;
    glm::vec3 emission{0.0f};
    void operator()(const LitVaryings& in, const FragmentIn& frag, FragmentOut& out) const {
        glm::vec3 n = glm::normalize(in.normal);
        if (!frag.front_facing) n = -n;
        const glm::vec3 light = sun.irradiance * std::max(glm::dot(n, -sun.direction), 0.0f) + sun.ambient;
        out.color0 = glm::vec4(albedo * light + emission, 1.0f);
    }
};

}  // namespace rk
