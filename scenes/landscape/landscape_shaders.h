// The landscape's shaders: terrain (vertex displacement, slope/height texturing, sun with shadow
// map, Beer's-law absorption), water (Schlick Fresnel, reflection map through RVP_to_tex,
// dual-source output), sky (gradient and sun disk) and the rocket. Lane shaders (pipeline/shader.h):
// one body for the reference quad and the eight wide lanes, no virtual calls, no allocation.
#pragma once

#include "pipeline/blend_path.h"
#include "pipeline/shader.h"
#include "pipeline/techniques/absorption.h"
#include "pipeline/techniques/fresnel.h"
#include "pipeline/techniques/shadow_bias.h"
#include "pipeline/techniques/shadow_pass.h"
#include "pipeline/techniques/texture_space.h"
#include "pipeline/world_position_shader.h"
#include "raster/lane_bilinear.h"
#include "raster/lane_texture.h"
#include "raster/shadow_sampler.h"
#include "raster/texture.h"
#include "scenes/landscape/heightfield.h"
#include "scenes/landscape/terrain_patches.h"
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
// For one value (L = float) or lanes: stop k = min(⌊t⌋, 3) (t ≥ 0: int(t) = ⌊t⌋), picked by selects.
template <class L>
Vec3<L> false_colour(L s) {
    using std::floor;  // lanes find theirs by argument-dependent lookup
    const L t = min(max(s / L(60.0f), L(0.0f)), L(1.0f)) * L(4.0f);  // std::clamp(s / 60, 0, 1) · 4
    const glm::vec3 stops[5] = {{0, 0, 0.4f}, {0, 0.5f, 1}, {0, 0.8f, 0}, {1, 0.9f, 0}, {1, 0, 0}};
    const L k = min(floor(t), L(3.0f));
    Vec3<L> lo(stops[0]), hi(stops[1]);
    for (int i = 1; i < 4; ++i) {
        const Mask<L> at = k == L(static_cast<float>(i));
        lo = select(at, Vec3<L>(stops[i]), lo);
        hi = select(at, Vec3<L>(stops[i + 1]), hi);
    }
    return mix(lo, hi, t - k);
}

template <class L>
struct TerrainVaryingsOf {
    Vec3<L> world;
    Vec3<L> normal;
    Vec4<L> shadow_coord;
};
using TerrainVaryings = TerrainVaryingsOf<float>;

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

// GLSL smoothstep(e0, e1, x), for one value or lanes (std::clamp(v, 0, 1) = min(max(v, 0), 1)).
template <class L>
L smoothstep(float e0, float e1, L x) {
    const L t = min(max((x - L(e0)) / L(e1 - e0), L(0.0f)), L(1.0f));
    return t * t * (L(3.0f) - L(2.0f) * t);
}

// The shadow map's lookup: 2×2 PCF, i.e. one LINEAR compare (shadow_pcf with n = 2), LEQUAL,
// CLAMP_TO_BORDER with border depth 1 (outside the light's frustum is lit).
using TerrainShadowSampler =
    FixedShadowSampler<Filter::linear, Wrap::clamp_to_border, Wrap::clamp_to_border, CompareFunc::lequal>;

// The terrain's material and light. The three textures are read with texture(), the LOD from the
// quad's derivatives of their coordinates (world xz / period), as GLSL does.
// Discard = true: the reflection pass's "clip in the fragment shader" variant, which throws away
// every fragment with dot((world, 1), clip_plane) < 0 (slide "Clipping im Fragment Shader?").
template <bool Discard>
struct TerrainShader {
    static constexpr bool may_discard = Discard;
    static constexpr bool multisample = !Discard;  // the camera pass, --samples
    const TerrainTextures* textures;
    TerrainSampler sampler;
    const ShadowMap* shadow;
    TerrainShadowSampler shadow_sampler;
    ShadowBias bias;  // the receiver's depth bias (pipeline/techniques/shadow_bias.h)
    SunLight sun;
    float water_height;
    float min_rock = 0.5f, rock_margin = 0.25f;  // sin θ where rock starts, and the blend width
    float beach_margin = 2.0f;                   // sand up to water_height + this, fading over 1 unit
    glm::vec3 eye;                               // the real camera (absorption's d_eye)
    glm::vec3 sigma_t;
    TerrainOutput output;
    glm::vec4 clip_plane{0.0f};

    template <class L>
    void operator()(const Lanes<TerrainVaryings, L>& in, LaneOut<L>& out) const {
        const L zero(0.0f), one(1.0f);
        const Vec3<L>& world = in.v.world;
        Mask<L> live = mask_from_bits<L>(~0u);
        if constexpr (Discard) {
            const Mask<L> behind = dot(Vec4<L>(world, one), Vec4<L>(clip_plane)) < zero;
            out.discard(behind);
            live = !behind;
        }
        // The material weights first. Slope: cos θ = n·y, sin θ = √(1 − cos²θ); grass below
        // min_rock, rock above min_rock + margin, smoothstep between. Sand up to water_height +
        // beach_margin, then linearly within one unit to grass/rock.
        const Vec3<L> n = normalize(in.v.normal);
        const L sin_theta = sqrt(max(zero, one - n.y * n.y));
        const L rockiness = smoothstep(min_rock, min_rock + rock_margin, sin_theta);
        const L land = min(max(world.y - L(water_height + beach_margin), zero), one);
        const Mask<L> upper = land > zero;
        // A texture whose weight in the mix below is exactly 0 is not read: mix(x, y, a) =
        // x·(1 − a) + y·a, and for a texel x ≥ 0 (finite) x·0 = +0 and +0 + y = y, so reading
        // it or taking 0 for it gives the same bits (no fused multiply-add is formed: the
        // build uses -ffp-contract=off). Most of the terrain is plain grass or plain rock
        // above the beach, where this reads one texture of three. A group of lanes reads a
        // texture when one of its lanes that is not discarded needs it; every lane that does
        // not takes 0.
        const PackVec2<L> xz(world.x, world.z);
        const auto read = [&](const Texture2D<glm::vec4>& tex, float period, Mask<L> weighted) {
            if (!any(weighted & live)) return Vec3<L>(zero);
            return select(weighted, xyz(texture(tex, sampler, xz / L(period))), Vec3<L>(zero));
        };
        const Vec3<L> grass = read(textures->grass, textures->grass_period, upper & (rockiness < one));
        const Vec3<L> rock = read(textures->rock, textures->rock_period, upper & (rockiness > zero));
        const Vec3<L> sand = read(textures->sand, textures->sand_period, land < one);
        const Vec3<L> albedo = mix(sand, mix(grass, rock, rockiness), land);

        const L n_dot_l = dot(n, Vec3<L>(-sun.direction));
        // Facing away from the sun, max(n·l, 0)·visibility is ±0 for any visibility in [0, 1]
        // (the sign is n·l's): the shadow map is not read there.
        const Mask<L> facing = n_dot_l > zero;
        L visibility = one;
        if (any(facing & live))
            visibility = select(
                facing, shadow_visibility(shadow->depth, shadow_sampler, in.v.shadow_coord, shadow_bias(bias, n_dot_l)),
                one);
        const Vec3<L> light = Vec3<L>(sun.irradiance) * (max(n_dot_l, zero) * visibility) +
                              Vec3<L>(sun.ambient) * (L(0.5f) + L(0.5f) * n.y);
        const Vec3<L> lit = albedo * light;
        // Absorption: the camera ray's and the sun ray's submerged lengths.
        const L d_eye = underwater_length_to_eye(world, eye, water_height);
        const L d_sun = underwater_length_to_sun(world, -sun.direction, water_height);
        switch (output) {
            case TerrainOutput::absorbed:
                out.color0 = Vec4<L>(lit * transmittance(sigma_t, d_eye + d_sun), one);
                break;
            case TerrainOutput::unabsorbed:
                out.color0 = Vec4<L>(lit, one);
                break;
            case TerrainOutput::path_length:
                out.color0 = Vec4<L>(false_colour(d_eye + d_sun), one);
                break;
        }
        out.extra_color[0] = Vec4<L>(d_eye, d_sun, d_eye + d_sun, one);
    }
};

// ---- Sky ------------------------------------------------------------------------------------------

// A triangle covering the viewport, given in clip space at z = w (window depth 1): drawn after
// the opaque geometry with depth test LEQUAL, it fills exactly the pixels nothing else covered.
struct SkyVertex {
    glm::vec2 ndc;
};
template <class L>
struct SkyVaryingsOf {
    Vec2<L> ndc;
    static constexpr std::array<Interpolation, 2> interpolation = {Interpolation::noperspective,
                                                                   Interpolation::noperspective};
};
using SkyVaryings = SkyVaryingsOf<float>;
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
    static constexpr bool multisample = true;  // --samples
    glm::mat4 inverse_view_projection;
    glm::vec3 eye;
    glm::vec3 toward_sun;
    SkyColors colors;
    template <class L>
    void operator()(const Lanes<SkyVaryings, L>& in, LaneOut<L>& out) const {
        const L zero(0.0f), one(1.0f);
        const Vec4<L> h = inverse_view_projection * Vec4<L>(in.v.ndc.x, in.v.ndc.y, one, one);
        const Vec3<L> far = xyz(h) / h.w;  // dehomogenize
        const Vec3<L> d = normalize(far - Vec3<L>(eye));
        // Elevation: 0 at the horizon, 1 straight up; below the horizon the horizon colour.
        const L e = sqrt(min(max(d.y, zero), one));
        const Vec3<L> sky = mix(Vec3<L>(colors.horizon), Vec3<L>(colors.zenith), e);
        const Mask<L> sun_disk = dot(d, Vec3<L>(toward_sun)) > L(colors.sun_cos_radius);
        out.color0 = Vec4<L>(select(sun_disk, Vec3<L>(colors.sun), sky), one);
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

// The water plane's vertices are in world space (pipeline/world_position_shader.h).
using WaterVertex = WorldPositionVertex;
using WaterVaryings = WorldPositionVaryings;
using WaterVertexShader = WorldPositionVertexShader;

// The reflection map's sampler: LINEAR, clamp to edge (one level: a render target).
using ReflectionSampler = BilinearSampler<Wrap::clamp_to_edge, Wrap::clamp_to_edge>;

struct WaterShader {
    static constexpr bool multisample = true;  // --samples
    const Image2D<glm::vec4>* reflection;  // the reflection map (float RGBA)
    ReflectionSampler sampler;
    const TerrainTextures* textures;       // the wave normal map
    glm::mat4 rvp_to_tex;                  // T(½)·S(½)·P_oblique·V_reflected
    glm::vec3 eye;
    float water_height;
    float wave_strength;             // 0 = flat mirror
    glm::vec3 surface_transmission;  // (0.6, 0.8, 0.8)^1.5
    ReflectionLookup lookup;
    WaterOutput output;
    float fresnel_r0;  // Schlick's R0 (water: water_fresnel_r0)

    template <class L>
    void operator()(const Lanes<WaterVaryings, L>& in, LaneOut<L>& out) const {
        const L zero(0.0f), one(1.0f);
        const Vec3<L>& p = in.v.world;
        // The waves with the terrain's sampler (trilinear, repeat), LOD from the quad.
        const Vec4<L> t = texture(textures->waves, sampler_waves(), PackVec2<L>(p.x, p.z) / L(textures->wave_period));
        // Tangent space (x, y, z-up) → world (x, z, y-up), tilted by wave_strength.
        const L strength(wave_strength);
        const Vec3<L> n = normalize(Vec3<L>(strength * t.x, t.z, strength * t.y));
        const Vec3<L> v = normalize(Vec3<L>(eye) - p);  // towards the eye
        // Seen from below the water the surface's normal faces down.
        const Vec3<L> nv = eye.y >= water_height ? n : -n;
        const L cos_theta = min(max(dot(nv, v), zero), one);  // std::clamp(·, 0, 1)
        const L r = schlick_fresnel(cos_theta, fresnel_r0);
        const Vec3<L> dir = -v - nv * dot(nv, -v) * L(2.0f);  // glm::reflect(I, N) = I − N·dot(N, I)·2
        const Vec4<L> h =
            lookup == ReflectionLookup::point ? rvp_to_tex * Vec4<L>(p, one) : rvp_to_tex * Vec4<L>(dir, zero);
        const PackVec2<L> st = PackVec2<L>(h.x, h.y) / h.w;
        const Vec3<L> reflected = xyz(sample_bilinear(*reflection, sampler, st));
        const Vec3<L> add = r * reflected;
        const Vec3<L> mul = (one - r) * Vec3<L>(surface_transmission);
        out.extra_color[0] = Vec4<L>(add, r);
        out.extra_color[1] = Vec4<L>(mul, one);
        switch (output) {
            case WaterOutput::blended:
                out.color0 = Vec4<L>(add, zero);
                out.color1 = Vec4<L>(mul, one);
                break;
            case WaterOutput::fresnel:
                out.color0 = Vec4<L>(Vec3<L>(r), one);
                break;
            case WaterOutput::add_color:
                out.color0 = Vec4<L>(add, one);
                break;
            case WaterOutput::mul_color:
                out.color0 = Vec4<L>(mul, one);
                break;
        }
    }
    static TerrainSampler sampler_waves() { return terrain_sampler(); }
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
    static constexpr bool multisample = multisample_shader<Inner>();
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

template <class L>
struct LitVaryingsOf {
    Vec3<L> normal;
};
using LitVaryings = LitVaryingsOf<float>;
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
    static constexpr bool multisample = true;  // --samples
    glm::vec3 albedo;
    SunLight sun;
    glm::vec3 emission{0.0f};
    template <class L>
    void operator()(const Lanes<LitVaryings, L>& in, LaneOut<L>& out) const {
        Vec3<L> n = normalize(in.v.normal);
        if (!in.front_facing) n = -n;
        const Vec3<L> light =
            Vec3<L>(sun.irradiance) * max(dot(n, Vec3<L>(-sun.direction)), L(0.0f)) + Vec3<L>(sun.ambient);
        out.color0 = Vec4<L>(Vec3<L>(albedo) * light + Vec3<L>(emission), L(1.0f));
    }
};

}  // namespace rk
