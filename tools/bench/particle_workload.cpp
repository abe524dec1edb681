#include "tools/bench/particle_workload.h"

#include "tools/bench/procedural_textures.h"
#include "tools/bench/workload_checks.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <memory>

namespace rk::bench {

namespace {

struct Particle {
    glm::vec3 center;
    float size;
    glm::vec4 color;
};

// Random number k (0..15) of particle i.
float particle_random(int i, int k) { return hash_f01(0x5EED0000u + static_cast<std::uint32_t>(16 * i + k)); }

}  // namespace

SpriteField w5_sprites() {
    SpriteField field;
    std::vector<Particle> particles(w5_particle_count);
    for (int i = 0; i < w5_particle_count; ++i) {
        const float t = particle_random(i, 0);  // 0 = the base of the fire, 1 = the top of the smoke
        const float spread = 0.35f + 2.4f * t * t;
        Particle& p = particles[std::size_t(i)];
        p.center.x = spread * (2.0f * particle_random(i, 1) - 1.0f) + 0.8f * t * t;  // drifts right as it rises
        p.center.y = 4.2f * t - 0.5f;
        p.center.z = spread * (2.0f * particle_random(i, 2) - 1.0f);
        const float u4 = particle_random(i, 4), u5 = particle_random(i, 5);
        if (particle_random(i, 3) < 0.2f) {  // a spark: tiny and bright
            p.size = 0.012f + 0.03f * u4;
            p.color = {1.0f, 0.75f, 0.35f, 1.0f};
            ++field.sparks;
        } else {  // a puff: fire low down, smoke higher up
            p.size = (0.055f + 0.42f * t) * (0.4f + 0.8f * u4);
            const float fire = std::min(1.0f, std::max(0.0f, 1.0f - 2.5f * t));
            p.color.r = 0.30f + (1.00f - 0.30f) * fire;
            p.color.g = 0.29f + (0.42f - 0.29f) * fire;
            p.color.b = 0.28f + (0.08f - 0.28f) * fire;
            p.color.a = (0.35f + 0.45f * u5) * (1.0f - 0.75f * t);
        }
    }
    // Back to front: the camera looks down −z.
    std::stable_sort(particles.begin(), particles.end(),
                     [](const Particle& a, const Particle& b) { return a.center.z < b.center.z; });
    field.vertices.reserve(particles.size() * 4);
    field.indices.reserve(particles.size() * 6);
    for (const Particle& p : particles) {
        const auto first = static_cast<std::uint32_t>(field.vertices.size());
        for (const glm::vec2 corner : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)})
            field.vertices.push_back({p.center, corner, p.size, p.color});
        field.indices.insert(field.indices.end(), {first, first + 1, first + 2, first, first + 2, first + 3});
    }
    field.view = glm::lookAt(glm::vec3(0.0f, 1.8f, 6.0f), glm::vec3(0.0f, 1.8f, 0.0f), glm::vec3(0, 1, 0));
    field.projection = glm::perspective(glm::radians(50.0f), float(frame_width) / frame_height, 0.1f, 100.0f);
    return field;
}

void draw_sprites(RenderPass& pass, const SpriteField& field, const Texture2D<glm::vec4>& puff) {
    pass.draw(std::span<const SpriteVertex>(field.vertices), std::span<const std::uint32_t>(field.indices),
              SpriteVS{field.view, field.projection}, SpriteFS{&puff, {}}, premultiplied_over());
}

std::vector<Measurement> w5_measurements(int threads) {
    static constexpr std::uint64_t fragments = 31603397;
    const MipChain8 puff8 = puff_texture();
    auto puff = std::make_shared<Texture2D<glm::vec4>>(to_texture(puff8));
    auto field = std::make_shared<SpriteField>(w5_sprites());
    auto image = std::make_shared<Image2D<glm::vec4>>(frame_width, frame_height);
    Framebuffer fb;
    fb.color = image.get();
    auto pass = std::make_shared<RenderPass>(fb, threads);
    Measurement m;
    m.id = "W5_particles_trilinear";
    m.frame = [pass, field, puff] {
        pass->clear_color(glm::vec4(0.0f));
        draw_sprites(*pass, *field, *puff);
        pass->finish();
    };
    m.work1 = double(fragments) / 1e6;
    m.unit1 = "Mfrag/s";
    m.check = [pass, image, f = m.frame, checksum = fnv1a(puff8)] {
        const PassStats s = frame_stats(*pass, f);
        return first_failure({check_checksum("puff", checksum, 0xc8368dc3u),
                              check_count("fragments", s.fragments_shaded, fragments),
                              check_mean("colour", mean_of(*image), {0.07396, 0.06547, 0.05899, 0.24529})});
    };
    return {m};
}

}  // namespace rk::bench
