#include "scenes/particles.h"

#include "scenes/noise.h"

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cstddef>
#include <utility>

namespace rk {

using noise::fbm;
using noise::hash01;
using noise::hash_u32;

namespace {

float smoothstep01(float e0, float e1, float x) {
    const float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
    return t * t * (3.0f - 2.0f * t);
}

float fract(double x) { return static_cast<float>(x - std::floor(x)); }

// A point given in the emitter's frame, in world space (see simulate_particles).
glm::vec3 place(const ParticleEmitter& e, const glm::vec3& local) {
    const glm::vec3& d = e.direction;
    const glm::vec3 c = glm::cross(d, glm::vec3(0.0f, 0.0f, 1.0f));
    const glm::vec3 a = glm::dot(c, c) > 0.0f ? glm::normalize(c) : glm::vec3(1.0f, 0.0f, 0.0f);
    const glm::vec3 b = glm::cross(a, d);
    return e.position + (a * local.x + d * local.y + b * local.z);
}

// The random numbers of one particle: channel k of particle `index`.
struct ParticleDice {
    std::uint32_t seed, index;
    float operator()(std::uint32_t k) const { return hash01(seed, index, k); }
};

// Fire (the exercise: "fire hot/orange near the logs"): short-lived puffs born in a disc over the logs,
// rising faster as they go (buoyancy), drawn in towards the axis (the flame narrows), shrinking,
// fading, and cooling — heat stays exactly 1 for the first 30 % of the life, then falls to 0,
// so in the premultiplied draw the upper part of the flame turns into smoke.
Particle fire_particle(const ParticleEmitter& e, std::uint32_t i, double t) {
    const ParticleDice r{e.seed, i};
    const float life = 1.0f + 0.8f * r(0);   // seconds
    const float s = fract(t / life + r(1));  // normalised age
    // Born in an ellipse over the logs, wider than deep: mostly behind the front logs.
    const float radius = std::sqrt(r(2)), phi = glm::two_pi<float>() * r(3);
    const glm::vec2 spawn(5.0f * radius * std::cos(phi), 3.0f * radius * std::sin(phi));
    const float y0 = 2.5f + 1.5f * r(4);
    const float rise = 9.5f + 5.5f * r(5);  // height gained over the life
    const float swirl = glm::two_pi<float>() * (1.3f * s + r(6));
    const glm::vec2 xz = spawn * (1.0f - 0.7f * s) + 1.8f * s * glm::vec2(std::cos(swirl), std::sin(swirl));

    Particle p;
    p.position = place(e, glm::vec3(xz.x, y0 + rise * (0.75f * s + 0.25f * s * s), xz.y));
    p.size = (0.6f + 0.5f * r(7)) * (1.1f - 0.5f * s);
    p.angle = glm::two_pi<float>() * r(8) + 2.0f * (r(9) - 0.5f) * s;
    p.alpha = (0.12f + 0.15f * r(10)) * smoothstep01(0.0f, 0.2f, s) * std::pow(1.0f - s, 1.5f);
    p.heat = 1.0f - smoothstep01(0.3f, 0.95f, s);
    p.shade = 0.5f + 0.3f * r(11);  // soot: what a flame cools into is darker than plain smoke
    p.variant = static_cast<float>(hash_u32(e.seed ^ (i * 0x9e3779b9u)) & 3u);
    p.id = i;
    return p;
}

// Smoke: long-lived puffs rising at a steady speed, drifting apart and growing a lot, so the
// column widens and thins out upwards, as in the figure's left pile.
Particle smoke_particle(const ParticleEmitter& e, std::uint32_t i, double t) {
    const ParticleDice r{e.seed, i};
    const float life = 5.0f + 2.0f * r(0);
    const float s = fract(t / life + r(1));
    const float radius = 3.0f * std::sqrt(r(2)), phi = glm::two_pi<float>() * r(3);
    const glm::vec2 spawn(radius * std::cos(phi), radius * std::sin(phi));
    const glm::vec2 drift = 7.0f * glm::vec2(r(4) - 0.5f, r(5) - 0.5f);
    const glm::vec2 wind(-3.0f, 0.0f);  // a light breeze to −x over the life, as in the figure
    const glm::vec2 xz = spawn * (1.0f + 1.0f * s) + (drift + wind) * s;

    Particle p;
    p.position = place(e, glm::vec3(xz.x, 1.0f + 1.5f * r(6) + (13.0f + 5.0f * r(7)) * s, xz.y));
    p.size = (1.6f + 0.6f * r(8)) * (1.0f + 1.3f * s);
    p.angle = glm::two_pi<float>() * r(9) + 1.5f * (r(10) - 0.5f) * s;
    p.alpha = (0.08f + 0.07f * r(11)) * smoothstep01(0.0f, 0.2f, s) * std::pow(1.0f - s, 1.5f);
    p.heat = 0.0f;
    // Puffs differ in brightness, and thin and darken as they age: smoke of varying colour, so
    // alpha blending's result depends on the draw order (identical colours would commute).
    p.shade = (0.75f + 0.5f * r(12)) * (1.2f - 0.4f * s);
    p.variant = static_cast<float>(hash_u32(e.seed ^ (i * 0x9e3779b9u)) & 3u);
    p.id = i;
    return p;
}

}  // namespace

void simulate_particles(const ParticleEmitter& e, double t, std::vector<Particle>& out) {
    out.reserve(out.size() + static_cast<std::size_t>(std::max(e.count, 0)));
    for (int i = 0; i < e.count; ++i) {
        const auto id = static_cast<std::uint32_t>(i);
        out.push_back(e.kind == ParticleKind::fire ? fire_particle(e, id, t) : smoke_particle(e, id, t));
    }
}

void sort_back_to_front(std::vector<Particle>& particles, const glm::mat4& view) {
    // View space looks down −Z: the most distant particle has the most negative z.
    std::vector<std::pair<float, std::size_t>> keys(particles.size());
    for (std::size_t i = 0; i < particles.size(); ++i) {
        const glm::vec3& p = particles[i].position;
        const float z = view[0][2] * p.x + view[1][2] * p.y + view[2][2] * p.z + view[3][2];
        keys[i] = {z, i};
    }
    // Sorting (z, input index) pairs is a stable sort by z.
    std::sort(keys.begin(), keys.end());
    std::vector<Particle> sorted;
    sorted.reserve(particles.size());
    for (const auto& k : keys) sorted.push_back(particles[k.second]);
    particles = std::move(sorted);
}

void build_billboards(std::span<const Particle> particles, std::vector<ParticleVertex>& vertices,
                      std::vector<std::uint32_t>& indices) {
    vertices.clear();
    indices.clear();
    vertices.reserve(particles.size() * 4);
    indices.reserve(particles.size() * 6);
    constexpr glm::vec2 corners[4] = {{-1.0f, -1.0f}, {1.0f, -1.0f}, {1.0f, 1.0f}, {-1.0f, 1.0f}};
    for (const Particle& p : particles) {
        const auto base = static_cast<std::uint32_t>(vertices.size());
        for (const glm::vec2& c : corners)
            vertices.push_back({p.position, c, p.size, p.angle, p.alpha, p.heat, p.shade, p.variant});
        // (−1,−1), (1,−1), (1,1) and (−1,−1), (1,1), (−1,1): counter-clockwise seen from the
        // camera, since right × up points at the viewer.
        for (std::uint32_t k : {0u, 1u, 2u, 0u, 2u, 3u}) indices.push_back(base + k);
    }
}

Texture2D<glm::vec4> make_puff_texture(int size, std::uint32_t seed) {
    Image2D<glm::vec4> image(size, size);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            // Texel centre in [0, 1]², radius r: 0 at the centre, 1 on the inscribed circle.
            const glm::vec2 st((static_cast<float>(x) + 0.5f) / static_cast<float>(size),
                               (static_cast<float>(y) + 0.5f) / static_cast<float>(size));
            const float r = 2.0f * glm::length(st - 0.5f);
            const float falloff = 1.0f - smoothstep01(0.15f, 1.0f, r);
            glm::vec4 texel(0.0f);
            for (int k = 0; k < 4; ++k) {
                const float n = fbm(st * 6.0f + glm::vec2(17.0f * k, 31.0f * k), 6, seed + 97u * k);
                // Lumps: the noise is sharpened around its median and weighted more at the rim
                // than in the middle, so puffs are dense inside and ragged at the edge.
                const float lumps = smoothstep01(0.3f, 0.75f, n + 0.35f * (falloff - 0.5f));
                texel[k] = falloff * lumps;
            }
            image.at(x, y) = texel;
        }
    Texture2D<glm::vec4> tex;
    tex.levels.push_back(std::move(image));
    generate_mipmaps(tex);
    return tex;
}
}  // namespace rk
