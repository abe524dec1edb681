// The glTF 2.0 metallic-roughness BRDF (glTF 2.0 specification, Appendix B "BRDF Implementation").
//
// How the model renderer would use these (pipeline/techniques/pbr/):
//   per fragment, with n the shading normal, v the unit direction to the eye and the material's
//   MetallicRoughness (base colour × texture, metallic and roughness × the B and G channels):
//     colour  = Σ_lights gltf_brdf(m, n, v, l_i) · E_i · max(n·l_i, 0)     (punctual_light.h gives l_i, E_i)
//             + ibl_radiance(...)                                           (environment.h: irradiance,
//                                                                            prefiltered mips, split-sum table)
//             + emissive · emissive_strength
//     pixel   = tone_map(colour · exposure_scale(EV))                        (tone_mapping.h; PNG only — an EXR
//                                                                            output keeps the linear colour)
//   All functions are straight-line code, written once for one value (L = float, glm vectors) and for
//   lanes (L = Quad or Pack, raster/lane_vector.h: the same operations in glm's order, so both agree
//   bit for bit); the branches are selects. No allocation, no virtual calls.
//
// The maths (Appendix B.3, α = roughness², because perceptual roughness squared is what the
// microfacet distribution takes):
//   Trowbridge-Reitz / GGX distribution of microfacet normals h:
//       D(h) = α² χ⁺(n·h) / (π ((n·h)² (α² − 1) + 1)²)
//     normalised so that ∫ D(h) (n·h) dω_h = 1 over the hemisphere (the projected microfacet area is
//     the macro-surface's area).
//   Smith's height-correlated masking-shadowing G folded with the 1/(4 |n·l| |n·v|) of the
//   microfacet BRDF into the visibility term V = G / (4 |n·l| |n·v|):
//       G = 1/(1 + Λ(v) + Λ(l)),  Λ(ω) = (√(1 + α² tan²θ_ω) − 1)/2,  and |n·ω| √(1 + α² tan²θ_ω) =
//       √(α² + (1 − α²)(n·ω)²), hence
//       V = ½ χ⁺(h·l) χ⁺(h·v) / (|n·l| √(α² + (1 − α²)(n·v)²) + |n·v| √(α² + (1 − α²)(n·l)²))
//     (l = v = n gives G = 1, V = ¼).
//   so that the specular microfacet BRDF is D·V.
//   Schlick's Fresnel, with the weight s = (1 − v·h)⁵:  F(f0) = f0 + (1 − f0) s (../fresnel.h:
//   schlick_weight, schlick_mix; v·h > 0 wherever the BRDF is not zero).
// The material is a mix of two BRDFs (Appendix B.3.5/B.3.6):
//   dielectric = fresnel_mix(ior = 1.5, base = c/π, layer = D·V)
//              = (1 − Fd) c/π + Fd D V,   Fd = 0.04 + 0.96 s   (0.04 = ((1 − 1.5)/(1 + 1.5))²)
//   metal      = conductor_fresnel(f0 = c, D·V) = (c + (1 − c) s) D V
//   f          = mix(dielectric, metal, metallic)
// Expanding, the specular part is F·D·V with F0 = mix(0.04, c, metallic) exactly, and the diffuse
// part is (1 − metallic)(1 − Fd) c/π. Appendix B.3.6 also gives the common shorthand
//   f ≈ (1 − F) c_diff/π + F D V,   c_diff = mix(c, 0, metallic),
// which replaces (1 − Fd) by (1 − F); the two are equal at metallic 0 and 1 (gltf_brdf_shorthand).
#pragma once

#include "pipeline/techniques/fresnel.h"
#include "raster/lane_vector.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>

namespace rk::pbr {

inline constexpr float pi = 3.14159265358979323846f;
inline constexpr float dielectric_f0 = 0.04f;  // ((1 − ior)/(1 + ior))² for ior = 1.5

template <class L>
struct MetallicRoughnessOf {
    Vec3<L> base_color = Vec3<L>(L(1.0f));
    L metallic = L(1.0f);  // glTF defaults: metallicFactor = roughnessFactor = 1
    L roughness = L(1.0f);
    // KHR_materials_specular's specularFactor (white specularColor): the dielectric's Fresnel
    // becomes specular·Fd, i.e. F0 = 0.04·specular and F90 = specular; 1 is plain glTF.
    L specular = L(1.0f);
};
using MetallicRoughness = MetallicRoughnessOf<float>;

// std::clamp(x, 0, 1) as min(max(x, 0), 1): the same result, NaN and −0 included.
template <class L>
L clamp01(L x) {
    return min(max(x, L(0.0f)), L(1.0f));
}

// α = roughness²; the roughness is clamped to [0, 1] as the material factors are.
template <class L>
L ggx_alpha(L roughness) {
    const L r = clamp01(roughness);
    return r * r;
}

template <class L>
L ggx_distribution(L n_dot_h, L alpha) {
    const L a2 = alpha * alpha;
    const L d = n_dot_h * n_dot_h * (a2 - L(1.0f)) + L(1.0f);
    return select(n_dot_h <= L(0.0f), L(0.0f), a2 / (L(pi) * d * d));
}

// V = G/(4|n·l||n·v|) for the height-correlated Smith G of GGX; the χ⁺(h·l), χ⁺(h·v) factors are
// the caller's (gltf_brdf tests them once).
template <class L>
L smith_visibility(L n_dot_l, L n_dot_v, L alpha) {
    using std::sqrt;
    const L a2 = alpha * alpha;
    const L gv = n_dot_l * sqrt(a2 + (L(1.0f) - a2) * n_dot_v * n_dot_v);
    const L gl = n_dot_v * sqrt(a2 + (L(1.0f) - a2) * n_dot_l * n_dot_l);
    const L sum = gv + gl;
    return select(sum > L(0.0f), L(0.5f) / sum, L(0.0f));
}

// The local geometry of one light/view pair. The mask is false where the BRDF is zero: light or
// eye below the surface (n·l ≤ 0, n·v ≤ 0: a rasterizer shades only the front side) or a half
// vector facing away from l or v.
template <class L>
struct BrdfGeometryOf {
    L n_dot_l, n_dot_v, n_dot_h, v_dot_h;
};
using BrdfGeometry = BrdfGeometryOf<float>;

template <class L>
Mask<L> brdf_geometry(const Vec3<L>& n, const Vec3<L>& v, const Vec3<L>& l, BrdfGeometryOf<L>& g) {
    g.n_dot_l = dot(n, l);
    g.n_dot_v = dot(n, v);
    const Vec3<L> h = normalize(l + v);
    g.n_dot_h = dot(n, h);
    g.v_dot_h = dot(v, h);  // = l·h for the half vector
    const Mask<L> below = (g.n_dot_l <= L(0.0f)) | (g.n_dot_v <= L(0.0f));
    const Mask<L> away = !(g.v_dot_h > L(0.0f));
    return !(below | away);
}

// f(l, v) as Appendix B.3.6 combines it: mix(dielectric, metal, metallic). Unit vectors in.
template <class L>
Vec3<L> gltf_brdf(const MetallicRoughnessOf<L>& m, const Vec3<L>& n, const Vec3<L>& v, const Vec3<L>& l) {
    BrdfGeometryOf<L> g;
    const Mask<L> nonzero = brdf_geometry<L>(n, v, l, g);
    const L alpha = ggx_alpha(m.roughness);
    const L specular = ggx_distribution(g.n_dot_h, alpha) * smith_visibility(g.n_dot_l, g.n_dot_v, alpha);
    const L s = schlick_weight(g.v_dot_h);
    const L fd = m.specular * schlick_mix(L(dielectric_f0), s);  // fresnel_mix's weight for ior 1.5
    const L metallic = clamp01(m.metallic);
    const Vec3<L> dielectric = (L(1.0f) - fd) * m.base_color * L(1.0f / pi) + Vec3<L>(fd * specular);
    const Vec3<L> metal = schlick_mix(m.base_color, s) * specular;  // conductor_fresnel
    return select(nonzero, mix(dielectric, metal, metallic), Vec3<L>(L(0.0f)));
}
inline glm::vec3 gltf_brdf(const MetallicRoughness& m, glm::vec3 n, glm::vec3 v, glm::vec3 l) {
    return gltf_brdf<float>(m, n, v, l);
}

// The shorthand of Appendix B.3.6: (1 − F) c_diff/π + F D V with F0 = mix(0.04, c, metallic).
inline glm::vec3 gltf_brdf_shorthand(const MetallicRoughness& m, glm::vec3 n, glm::vec3 v, glm::vec3 l) {
    BrdfGeometry g;
    if (!brdf_geometry<float>(n, v, l, g)) return glm::vec3(0.0f);
    const float alpha = ggx_alpha(m.roughness);
    const float specular = ggx_distribution(g.n_dot_h, alpha) * smith_visibility(g.n_dot_l, g.n_dot_v, alpha);
    const float metallic = clamp01(m.metallic);
    const glm::vec3 f0 = glm::mix(glm::vec3(dielectric_f0), m.base_color, metallic);
    const glm::vec3 c_diff = glm::mix(m.base_color, glm::vec3(0.0f), metallic);
    const glm::vec3 f = schlick_mix(f0, schlick_weight(g.v_dot_h));
    return (1.0f - f) * c_diff * (1.0f / pi) + f * specular;
}

}  // namespace rk::pbr
