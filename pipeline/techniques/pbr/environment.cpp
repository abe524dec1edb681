// Image-based lighting: the derivations are in environment.h.
#include "pipeline/techniques/pbr/environment.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <stdexcept>

namespace rk::pbr {

namespace {

constexpr double dpi = 3.14159265358979323846;

std::atomic<std::uint64_t> prefilter_count{0};

Sampler environment_sampler() {
    Sampler s;
    s.wrap_s = Wrap::repeat;
    s.wrap_t = Wrap::clamp_to_edge;
    s.min_filter = Filter::linear_mipmap_linear;
    s.mag_filter = Filter::linear;
    return s;
}

// An orthonormal frame around n (Frisvad-style, with the sign trick of Duff et al. 2017).
void frame(glm::vec3 n, glm::vec3& t, glm::vec3& b) {
    const float sign = std::copysign(1.0f, n.z);
    const float a = -1.0f / (sign + n.z);
    const float c = n.x * n.y * a;
    t = glm::vec3(1.0f + sign * n.x * n.x * a, sign * c, -sign * n.x);
    b = glm::vec3(c, sign + n.y * n.y * a, -n.y);
}

// A GGX half vector around +z for the point u: cos²θ = (1 − u.x)/(1 + (α² − 1) u.x), φ = 2π u.y
// (the inverse of the CDF of D(h)(n·h)).
glm::vec3 ggx_half_vector(glm::vec2 u, float alpha) {
    const float a2 = alpha * alpha;
    const float c2 = (1.0f - u.x) / (1.0f + (a2 - 1.0f) * u.x);
    const float c = std::sqrt(c2), s = std::sqrt(std::max(0.0f, 1.0f - c2));
    const float phi = 2.0f * pi * u.y;
    return {s * std::cos(phi), s * std::sin(phi), c};
}

glm::vec3 bilinear_env(const Image2D<glm::vec4>& img, glm::vec3 d) {
    static const Sampler s = environment_sampler();
    return glm::vec3(sample_bilinear(img, s, equirect_st(d)));
}

Image2D<glm::vec4> prefilter_level(const Image2D<glm::vec4>& env, int width, int height, float roughness, int samples) {
    Image2D<glm::vec4> out(width, height);
    const float alpha = ggx_alpha(roughness);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const glm::vec3 r = equirect_direction({(x + 0.5f) / width, (y + 0.5f) / height});
            glm::vec3 t, b;
            frame(r, t, b);
            glm::vec3 sum(0.0f);
            float weight = 0.0f;
            for (int k = 0; k < samples; ++k) {
                const glm::vec3 hl = ggx_half_vector(hammersley(unsigned(k), unsigned(samples)), alpha);
                const glm::vec3 h = hl.x * t + hl.y * b + hl.z * r;
                const glm::vec3 l = 2.0f * glm::dot(r, h) * h - r;
                const float nl = glm::dot(r, l);
                if (nl <= 0.0f) continue;
                sum += bilinear_env(env, l) * nl;
                weight += nl;
            }
            out.at(x, y) = glm::vec4(weight > 0.0f ? sum / weight : glm::vec3(0.0f), 1.0f);
        }
    return out;
}

}  // namespace

glm::vec2 equirect_st(glm::vec3 d) {
    const float s = 0.5f + std::atan2(d.x, -d.z) / (2.0f * pi);
    const float t = 0.5f + std::asin(std::clamp(d.y, -1.0f, 1.0f)) / pi;
    return {s, t};
}

glm::vec3 equirect_direction(glm::vec2 st) {
    const float phi = (st.x - 0.5f) * 2.0f * pi;  // atan2(x, −z)
    const float lat = (st.y - 0.5f) * pi;         // asin(y)
    const float c = std::cos(lat);
    return {c * std::sin(phi), std::sin(lat), -c * std::cos(phi)};
}

std::array<float, 9> sh_basis(glm::vec3 d) {
    // Real SH normalisation constants: √(1/4π), √(3/4π), √(15/4π), √(5/16π), √(15/16π).
    const float c0 = 0.282094792f, c1 = 0.488602512f, c2 = 1.092548431f, c3 = 0.315391565f, c4 = 0.546274215f;
    return {c0,
            c1 * d.y,
            c1 * d.z,
            c1 * d.x,
            c2 * d.x * d.y,
            c2 * d.y * d.z,
            c3 * (3.0f * d.z * d.z - 1.0f),
            c2 * d.x * d.z,
            c4 * (d.x * d.x - d.y * d.y)};
}

std::array<glm::vec3, 9> project_sh(const Image2D<glm::vec4>& env) {
    // Each texel is taken as constant over its rectangle in (φ, latitude) and integrated with
    // sub × sub midpoint cells, each with its exact solid angle Δφ (sin lat₁ − sin lat₀): the
    // constant term is then exact, and the leakage of a constant into l = 2 (Y_lm evaluated at
    // cell centres, O(Δθ²)) drops by sub².
    constexpr int sub = 4;
    std::array<glm::dvec3, 9> acc{};
    const int w = env.width * sub, h = env.height * sub;
    const double dphi = 2.0 * dpi / w;
    for (int y = 0; y < h; ++y) {
        const double lat0 = (double(y) / h - 0.5) * dpi, lat1 = (double(y + 1) / h - 0.5) * dpi;
        const double domega = dphi * (std::sin(lat1) - std::sin(lat0));
        const glm::vec4* row = env.row(y / sub);
        for (int x = 0; x < w; ++x) {
            const glm::vec3 d = equirect_direction({float((x + 0.5) / w), float((y + 0.5) / h)});
            const std::array<float, 9> ylm = sh_basis(d);
            const glm::dvec3 l = glm::dvec3(glm::vec3(row[x / sub]));
            for (int i = 0; i < 9; ++i) acc[std::size_t(i)] += l * (double(ylm[std::size_t(i)]) * domega);
        }
    }
    std::array<glm::vec3, 9> sh;
    for (int i = 0; i < 9; ++i) sh[std::size_t(i)] = glm::vec3(acc[std::size_t(i)]);
    return sh;
}

glm::vec3 sh_irradiance(const std::array<glm::vec3, 9>& sh, glm::vec3 n) {
    const std::array<float, 9> y = sh_basis(n);
    const float a0 = pi, a1 = 2.0f * pi / 3.0f, a2 = pi / 4.0f;
    glm::vec3 e = a0 * sh[0] * y[0];
    for (int i = 1; i < 4; ++i) e += a1 * sh[std::size_t(i)] * y[std::size_t(i)];
    for (int i = 4; i < 9; ++i) e += a2 * sh[std::size_t(i)] * y[std::size_t(i)];
    return glm::max(e, glm::vec3(0.0f));  // order-2 ringing can dip below 0 under harsh lights
}

glm::vec2 hammersley(unsigned i, unsigned n) {
    unsigned bits = i;
    bits = (bits << 16u) | (bits >> 16u);
    bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
    bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
    bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
    bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
    return {float(i) / float(n), float(bits) * 2.3283064365386963e-10f};
}

Image2D<glm::vec2> compute_brdf_lut(int size, int samples) {
    Image2D<glm::vec2> lut(size, size);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const float nv = (x + 0.5f) / size, roughness = (y + 0.5f) / size, alpha = ggx_alpha(roughness);
            const glm::vec3 v(std::sqrt(1.0f - nv * nv), 0.0f, nv);
            double a = 0, b = 0;
            for (int k = 0; k < samples; ++k) {
                const glm::vec3 h = ggx_half_vector(hammersley(unsigned(k), unsigned(samples)), alpha);
                const float vh = glm::dot(v, h);
                const glm::vec3 l = 2.0f * vh * h - v;
                if (l.z <= 0.0f || vh <= 0.0f) continue;
                const float w = smith_visibility(l.z, nv, alpha) * 4.0f * l.z * vh / h.z;
                const float s = schlick_weight(vh);
                a += (1.0f - s) * w;
                b += s * w;
            }
            lut.at(x, y) = glm::vec2(float(a / samples), float(b / samples));
        }
    return lut;
}

glm::vec2 brdf_lut_lookup(const Image2D<glm::vec2>& lut, float n_dot_v, float roughness) {
    // Bilinear between cell centres, clamped at the edges.
    const float fx = std::clamp(n_dot_v * lut.width - 0.5f, 0.0f, float(lut.width - 1));
    const float fy = std::clamp(roughness * lut.height - 0.5f, 0.0f, float(lut.height - 1));
    const int x0 = int(fx), y0 = int(fy), x1 = std::min(x0 + 1, lut.width - 1), y1 = std::min(y0 + 1, lut.height - 1);
    const float ax = fx - x0, ay = fy - y0;
    const glm::vec2 top = glm::mix(lut.at(x0, y1), lut.at(x1, y1), ax);
    const glm::vec2 bottom = glm::mix(lut.at(x0, y0), lut.at(x1, y0), ax);
    return glm::mix(bottom, top, ay);
}

PrefilteredEnvironment prefilter_environment(const Image2D<glm::vec4>& env, int levels, int samples) {
    if (env.empty()) throw std::invalid_argument("environment map is empty");
    if (levels < 1 || samples < 1) throw std::invalid_argument("environment prefilter needs levels, samples >= 1");
    prefilter_count.fetch_add(1, std::memory_order_relaxed);
    PrefilteredEnvironment out;
    out.irradiance_sh = project_sh(env);
    out.specular.levels.push_back(env);
    for (int i = 1; i < levels; ++i) {
        const int w = std::max(1, env.width >> i), h = std::max(1, env.height >> i);
        out.specular.levels.push_back(prefilter_level(env, w, h, float(i) / float(levels - 1), samples));
    }
    for (const Image2D<glm::vec4>& level : out.specular.levels) {
        std::array<glm::vec4, 2> mean{glm::vec4(0.0f), glm::vec4(0.0f)};
        for (int x = 0; x < level.width; ++x) {
            mean[0] += level.at(x, 0);
            mean[1] += level.at(x, level.height - 1);
        }
        out.poles.push_back({mean[0] / float(level.width), mean[1] / float(level.width)});
    }
    out.brdf_lut = compute_brdf_lut();
    return out;
}

std::uint64_t prefilter_runs() { return prefilter_count.load(std::memory_order_relaxed); }

glm::vec3 prefiltered_radiance(const PrefilteredEnvironment& env, glm::vec3 r, float lod) {
    static const Sampler s = environment_sampler();
    const glm::vec2 st = equirect_st(r);
    const int levels = int(env.specular.level_count());
    if (env.poles.size() != std::size_t(levels) || levels == 0) return glm::vec3(texture_lod(env.specular, s, st, lod));
    const float l = std::clamp(lod, 0.0f, float(levels - 1));
    const int l0 = int(l), l1 = std::min(l0 + 1, levels - 1);
    const float weight = l - float(l0);
    // Half a row of a level: the band between its edge rows' centres and the poles.
    const auto band = [&](int level) { return 0.5f / float(env.specular.levels[std::size_t(level)].height); };
    const float widest = band(weight > 0.0f ? l1 : l0);
    if (st.y >= widest && st.y <= 1.0f - widest) return glm::vec3(texture_lod(env.specular, s, st, lod));
    const auto at_level = [&](int level) {
        const glm::vec4 v = sample_bilinear(env.specular.levels[std::size_t(level)], s, st);
        const float b = band(level);
        if (st.y > 1.0f - b) return glm::mix(v, env.poles[std::size_t(level)][1], (st.y - (1.0f - b)) / b);
        if (st.y < b) return glm::mix(v, env.poles[std::size_t(level)][0], (b - st.y) / b);
        return v;
    };
    const glm::vec4 v = weight > 0.0f ? (1.0f - weight) * at_level(l0) + weight * at_level(l1) : at_level(l0);
    return glm::vec3(v);
}

Image2D<glm::vec4> studio_environment(int width, int height) {
    Image2D<glm::vec4> img(width, height);
    const glm::vec3 key_dir = glm::normalize(glm::vec3(-0.5f, 0.7f, 0.5f));  // up, left, behind the camera
    const glm::vec3 fill_dir = glm::normalize(glm::vec3(0.8f, 0.3f, 0.3f));
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const glm::vec3 d = equirect_direction({(x + 0.5f) / width, (y + 0.5f) / height});
            // Grey ground 0.25, horizon 0.6, sky towards 0.9 at the zenith (smooth in elevation).
            const float up = d.y;
            const float sky = up >= 0.0f ? 0.6f + 0.3f * up : 0.25f + 0.35f * std::exp(8.0f * up);
            // Soft lights: exp(k (cos γ − 1)) lobes, k = 40 (key, ~13° wide) and 12 (fill).
            const float key = 12.0f * std::exp(40.0f * (glm::dot(d, key_dir) - 1.0f));
            const float fill = 2.0f * std::exp(12.0f * (glm::dot(d, fill_dir) - 1.0f));
            img.at(x, y) = glm::vec4(glm::vec3(sky + key + fill), 1.0f);
        }
    return img;
}

const PrefilteredEnvironment& default_studio_environment() {
    static const PrefilteredEnvironment env = prefilter_environment(studio_environment());
    return env;
}

glm::vec3 ibl_radiance(const PrefilteredEnvironment& env, const MetallicRoughness& m, glm::vec3 n, glm::vec3 v) {
    const float nv = std::clamp(glm::dot(n, v), 1e-4f, 1.0f);
    const glm::vec3 r = 2.0f * glm::dot(n, v) * n - v;
    const float roughness = std::clamp(m.roughness, 0.0f, 1.0f);
    const float metallic = std::clamp(m.metallic, 0.0f, 1.0f);
    const glm::vec2 ab = brdf_lut_lookup(env.brdf_lut, nv, roughness);
    // The dielectric's F0 and F90 scaled by the specular factor (KHR_materials_specular): the
    // integral of F = F0 + (F90 − F0)·s is F0·A + F90·B.
    const glm::vec3 f0 = glm::mix(glm::vec3(dielectric_f0 * m.specular), m.base_color, metallic);
    const float f90 = m.specular + (1.0f - m.specular) * metallic;
    const float lod = roughness * float(env.specular.level_count() - 1);
    const glm::vec3 prefiltered = prefiltered_radiance(env, r, lod);
    const glm::vec3 specular = prefiltered * (f0 * ab.x + ab.y * f90);
    const glm::vec3 diffuse = m.base_color * (1.0f - metallic) * (1.0f - m.specular * (dielectric_f0 * ab.x + ab.y)) *
                              sh_irradiance(env.irradiance_sh, n) * (1.0f / pi);
    return diffuse + specular;
}

}  // namespace rk::pbr
