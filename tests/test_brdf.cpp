// The glTF metallic-roughness BRDF (pipeline/techniques/pbr/brdf.h): D's normalisation, the
// energy bound by numerical integration over the hemisphere, reciprocity, the limits, and the
// float code against independent double-precision formulas (Smith G written through Λ).
#include "pipeline/techniques/pbr/brdf.h"
#include "random_draws.h"

#include <doctest/doctest.h>

#include <cmath>
#include <random>

using namespace rk::pbr;
using rk::test::random_vec;

namespace {

constexpr double dpi = 3.14159265358979323846;

// Double-precision reference: D, G = 1/(1 + Λ(v) + Λ(l)), f = mix(dielectric, metal, metallic).
double ref_d(double nh, double a) {
    const double a2 = a * a, d = nh * nh * (a2 - 1) + 1;
    return nh > 0 ? a2 / (dpi * d * d) : 0.0;
}
double ref_lambda(double c, double a) {
    const double tan2 = (1 - c * c) / (c * c);
    return (std::sqrt(1 + a * a * tan2) - 1) / 2;
}
double ref_f(double c, double metallic, double roughness, glm::dvec3 n, glm::dvec3 v, glm::dvec3 l) {
    const double nl = glm::dot(n, l), nv = glm::dot(n, v);
    if (nl <= 0 || nv <= 0) return 0;
    const glm::dvec3 h = glm::normalize(l + v);
    const double a = roughness * roughness, vh = glm::dot(v, h);
    const double g = 1 / (1 + ref_lambda(nv, a) + ref_lambda(nl, a));
    const double spec = ref_d(glm::dot(n, h), a) * g / (4 * nl * nv);
    const double s = std::pow(1 - vh, 5);
    const double fd = 0.04 + 0.96 * s;
    const double dielectric = (1 - fd) * c / dpi + fd * spec;
    const double metal = (c + (1 - c) * s) * spec;
    return (1 - metallic) * dielectric + metallic * metal;
}

glm::vec3 dir(double cos_theta, double phi) {
    const double s = std::sqrt(std::max(0.0, 1 - cos_theta * cos_theta));
    return glm::vec3(glm::dvec3(s * std::cos(phi), s * std::sin(phi), cos_theta));
}

// Directional albedo ∫ f(l, v)(n·l) dω_l of channel 0 for n = +z, by stratified midpoints (N×N
// cells) of two strategies combined with the balance heuristic: cosine-distributed l (pdf (n·l)/π)
// and l reflected about GGX-distributed half vectors (pdf D(h)(n·h)/(4 v·h) in l). Each sample is
// weighted by f·(n·l)/(pdf₁ + pdf₂), so the sum over both strategies estimates the integral.
double albedo(const MetallicRoughness& m, double cos_v, int N) {
    const glm::vec3 n(0, 0, 1), v = dir(cos_v, 0.0);
    const double a = double(m.roughness) * m.roughness;
    double sum = 0;
    // Mixture importance sampling (balance heuristic) of the two pdfs in l.
    auto pdf_cos = [&](glm::dvec3 l) { return std::max(0.0, l.z) / dpi; };
    auto pdf_ggx = [&](glm::dvec3 l) {
        const glm::dvec3 h = glm::normalize(l + glm::dvec3(v));
        const double vh = glm::dot(glm::dvec3(v), h);
        return vh > 0 ? ref_d(h.z, a) * h.z / (4 * vh) : 0.0;
    };
    for (int i = 0; i < N; ++i)
        for (int j = 0; j < N; ++j) {
            const double u1 = (i + 0.5) / N, u2 = (j + 0.5) / N, phi = 2 * dpi * u2;
            // cosine-distributed l
            const glm::dvec3 lc = glm::dvec3(dir(std::sqrt(u1), phi));
            // GGX-distributed h: cos²θ_h = (1 − u)/(1 + (α² − 1)u), l = reflect(−v, h)
            const double ch = std::sqrt((1 - u1) / (1 + (a * a - 1) * u1));
            const glm::dvec3 h = glm::dvec3(dir(ch, phi));
            const glm::dvec3 lg = 2 * glm::dot(glm::dvec3(v), h) * h - glm::dvec3(v);
            for (const glm::dvec3& l : {lc, lg}) {
                if (l.z <= 0) continue;
                const double p = pdf_cos(l) + pdf_ggx(l);  // mixture pdf × 2
                const double f = gltf_brdf(m, n, v, glm::vec3(l)).x;
                sum += f * l.z / p;
            }
        }
    return sum / (double(N) * N);
}

}  // namespace

TEST_CASE("GGX D is normalised: ∫ D(h)(n·h) dω_h = 1") {
    // With x = (n·h)², dω_h = 2π sinθ dθ and (n·h) sinθ dθ = dx/2: ∫ π D dx over x ∈ [0, 1].
    for (float roughness : {0.2f, 0.35f, 0.5f, 0.75f, 1.0f}) {
        const float a = ggx_alpha(roughness);
        const int n = 400000;
        double sum = 0;
        for (int i = 0; i < n; ++i) {
            const double x = (i + 0.5) / n;
            sum += dpi * ggx_distribution(float(std::sqrt(x)), a);
        }
        sum /= n;
        INFO("roughness " << roughness << " integral " << sum);
        // Observed |sum − 1| ≤ 2e-5 (at roughness 0.2, midpoint rule on the narrow peak); margin ×5.
        CHECK(std::abs(sum - 1.0) < 1e-4);
    }
}

TEST_CASE("the float BRDF matches independent double formulas (Smith G through Λ)") {
    std::mt19937 rng(12);
    std::uniform_real_distribution<double> u(0, 1);
    double worst = 0;
    for (int k = 0; k < 4000; ++k) {
        const double c = u(rng), metallic = u(rng), roughness = 0.05 + 0.95 * u(rng);
        const glm::dvec2 rv = random_vec<2>(u, rng), rl = random_vec<2>(u, rng);
        const glm::dvec3 v = glm::dvec3(dir(0.02 + 0.98 * rv.x, 2 * dpi * rv.y));
        const glm::dvec3 l = glm::dvec3(dir(0.02 + 0.98 * rl.x, 2 * dpi * rl.y));
        const MetallicRoughness m{glm::vec3(float(c)), float(metallic), float(roughness)};
        const double ref = ref_f(float(c), float(metallic), float(roughness), {0, 0, 1}, v, l);
        const double got = gltf_brdf(m, {0, 0, 1}, glm::vec3(v), glm::vec3(l)).x;
        worst = std::max(worst, std::abs(got - ref) / std::max(ref, 1e-3));
    }
    INFO("worst relative error " << worst);
    // Observed worst 7.0e-5 relative (float rounding near grazing, n·l, n·v ≥ 0.02); margin ×3.
    CHECK(worst < 2e-4);
}

TEST_CASE("white furnace: ∫ f(l, v)(n·l) dω_l ≤ 1 for conductors; the spec's dielectric exceeds it at grazing view") {
    // The quadrature (256² cells, two strategies) is checked against the closed form at α = 1,
    // l-independent D = 1/π and V = ½/(n·l + n·v): at n·v = 1 the albedo is ∫₀¹ μ/(1 + μ) dμ = 1 − ln 2.
    const double closed = albedo({glm::vec3(1.0f), 1.0f, 1.0f}, 1.0, 256);
    CHECK(closed == doctest::Approx(1.0 - std::log(2.0)).epsilon(1e-4));  // observed 0.306879 vs 0.306853
    for (float roughness : {0.1f, 0.3f, 0.5f, 0.8f, 1.0f})
        for (double cos_v : {1.0, 0.7, 0.3, 0.1}) {
            const double metal = albedo({glm::vec3(1.0f), 1.0f, roughness}, cos_v, 256);
            const double dielectric = albedo({glm::vec3(1.0f), 0.0f, roughness}, cos_v, 256);
            INFO("roughness " << roughness << " cos_v " << cos_v << " metal " << metal << " dielectric " << dielectric);
            // Quadrature error observed ≤ 5.1e-4 (1.00051 at roughness 0.1, normal view); margin ×2.
            CHECK(metal <= 1.0 + 1e-3);
            CHECK(metal > 0.3);  // single scattering loses energy (0.307 at roughness 1), never most of it
            // Dielectric, white base colour: observed ≤ 1.00004 at normal view.
            if (cos_v == 1.0) CHECK(dielectric <= 1.0 + 1e-3);
        }
    // Appendix B's fresnel_mix weights the diffuse base by 1 − F(v·h) per light direction, not by
    // 1 − (the specular lobe's albedo), so a white dielectric seen at grazing angles reflects more
    // than it receives: observed 1.5347 at roughness 0.1, n·v = 0.1 (and 1.2838 at roughness 0.3).
    // This is the specification's model, kept as written; the test pins the known overshoot so a
    // change of the combination is noticed.
    const double grazing = albedo({glm::vec3(1.0f), 0.0f, 0.1f}, 0.1, 256);
    CHECK(grazing == doctest::Approx(1.5347).epsilon(1e-3));
}

TEST_CASE("white Lambert limit: metallic 0 is ≈ 1 − (Fresnel loss); a black conductor reflects only Fresnel") {
    // Metallic 1, white base colour: F = 1 everywhere, so the albedo is ∫ D V (n·l) — the GGX
    // single-scatter energy: exactly the known ~1 at low roughness, less at roughness 1.
    const double smooth_metal = albedo({glm::vec3(1.0f), 1.0f, 0.1f}, 1.0, 256);
    CHECK(smooth_metal == doctest::Approx(1.0).epsilon(5e-3));  // observed 0.9996; margin 5e-3
    // Roughness → 0: the specular lobe becomes a mirror, so the albedo of a dielectric at view
    // angle θ tends to Fresnel(θ) + the diffuse part. With base colour 0 only Fresnel remains.
    for (double cos_v : {1.0, 0.5, 0.2}) {
        const double e = albedo({glm::vec3(0.0f), 0.0f, 0.1f}, cos_v, 256);
        const double fresnel = 0.04 + 0.96 * std::pow(1 - cos_v, 5);
        INFO("cos_v " << cos_v << " albedo " << e << " Schlick " << fresnel);
        CHECK(e == doctest::Approx(fresnel).epsilon(0.05));  // observed within 2 % (α = 0.01 lobe); margin 5 %
    }
}

TEST_CASE("reciprocity f(l, v) = f(v, l)") {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0, 1);
    double worst = 0;
    for (int k = 0; k < 2000; ++k) {
        const MetallicRoughness m{glm::vec3(random_vec<3>(u, rng)), float(u(rng)),
                                  float(0.05 + 0.95 * u(rng))};
        const glm::dvec2 rv = random_vec<2>(u, rng), rl = random_vec<2>(u, rng);
        const glm::vec3 v = dir(0.05 + 0.95 * rv.x, 2 * dpi * rv.y);
        const glm::vec3 l = dir(0.05 + 0.95 * rl.x, 2 * dpi * rl.y);
        const glm::vec3 a = gltf_brdf(m, {0, 0, 1}, v, l), b = gltf_brdf(m, {0, 0, 1}, l, v);
        for (int i = 0; i < 3; ++i) worst = std::max(worst, double(std::abs(a[i] - b[i]) / std::max(a[i], 1e-3f)));
    }
    INFO("worst relative asymmetry " << worst);
    CHECK(worst < 1e-5);  // observed ≤ 1e-6 (rounding of v·h against l·h); margin ×10
}

TEST_CASE("normal incidence values and the shorthand form") {
    // l = v = n: D = 1/(π α²), V = ¼, F = F0, s = 0.
    const glm::vec3 n(0, 0, 1);
    const float r = 0.5f, a = r * r;
    const MetallicRoughness dielectric{glm::vec3(0.5f, 0.25f, 1.0f), 0.0f, r};
    const glm::vec3 f = gltf_brdf(dielectric, n, n, n);
    const float spec = 1.0f / (pi * a * a) * 0.25f;
    CHECK(f.x == doctest::Approx(0.96f * 0.5f / pi + 0.04f * spec).epsilon(1e-6));
    CHECK(f.z == doctest::Approx(0.96f * 1.0f / pi + 0.04f * spec).epsilon(1e-6));
    const MetallicRoughness metal{glm::vec3(0.9f, 0.6f, 0.3f), 1.0f, r};
    const glm::vec3 g = gltf_brdf(metal, n, n, n);
    CHECK(g.y == doctest::Approx(0.6f * spec).epsilon(1e-6));
    // Below the horizon nothing is reflected.
    CHECK(gltf_brdf(metal, n, n, glm::vec3(0, 0.6f, -0.8f)) == glm::vec3(0.0f));
    // Shorthand = spec combination at metallic 0 and 1, differs in between (diffuse weight 1 − F vs 1 − Fd).
    const glm::vec3 v = dir(0.3, 0.0), l = dir(0.8, 2.0);
    for (float metallic : {0.0f, 1.0f}) {
        const MetallicRoughness m{glm::vec3(0.7f, 0.2f, 0.4f), metallic, 0.6f};
        const glm::vec3 x = gltf_brdf(m, n, v, l), y = gltf_brdf_shorthand(m, n, v, l);
        for (int i = 0; i < 3; ++i) CHECK(x[i] == doctest::Approx(y[i]).epsilon(1e-6));
    }
    const MetallicRoughness half{glm::vec3(0.7f, 0.2f, 0.4f), 0.5f, 0.6f};
    CHECK(gltf_brdf(half, n, v, l).y != doctest::Approx(gltf_brdf_shorthand(half, n, v, l).y).epsilon(1e-3));
}
