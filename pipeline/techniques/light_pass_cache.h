// Reusing a light pass across the frames of a sequence. A shadow map depends only on the light
// (its view and projection, the map's size, the pass's polygon offset and culling) and on the
// casters (their geometry, model matrices and, for cut-out casters, their materials). A turntable
// moves the camera, not the light or the model, so every frame would render the same map again
// (most of such a frame's time). The cache keeps the last map with the key it was rendered for
// and hands it out again while the key is unchanged — the same depth texels, so frames are
// bit-identical with and without reuse.
//
// Casters are named by their storage (the address and length of their vertex and index data):
// the caller promises that geometry it keys this way is not changed in place between frames.
//
//   LightPassKey key;  key.size = size;  key.view = light.view;  key.projection = light.projection;
//   key.add_caster(mesh.vertices, mesh.indices, world, material);
//   auto map = cache.find_or_render(key, [&] { return render_the_map(); }, &reused);
#pragma once

#include "pipeline/techniques/shadow_pass.h"

#include <cstdint>
#include <memory>
#include <mutex>
#include <span>
#include <vector>

namespace rk {

struct LightPassKey {
    struct Caster {
        const void* vertices = nullptr;
        std::size_t vertex_bytes = 0;
        const void* indices = nullptr;
        std::size_t index_count = 0;
        glm::mat4 model{1.0f};
        int variant = 0;  // e.g. the material of a cut-out caster, or its alpha mode
        bool operator==(const Caster&) const = default;
    };

    int size = 0;
    glm::mat4 view{1.0f}, projection{1.0f};
    bool offset_enabled = false;  // the light pass's PolygonOffset
    float offset_factor = 0.0f, offset_units = 0.0f, offset_clamp = 0.0f;
    int cull = 0;  // its CullFace
    std::vector<Caster> casters;  // in drawing order

    template <class Vertex>
    void add_caster(std::span<const Vertex> vertices, std::span<const std::uint32_t> indices, const glm::mat4& model,
                    int variant = 0) {
        casters.push_back({vertices.data(), vertices.size_bytes(), indices.data(), indices.size(), model, variant});
    }
    bool operator==(const LightPassKey&) const = default;
};

class LightPassCache {
public:
    // The map rendered for `key`: the stored one when the last key equals it (*reused = true),
    // otherwise render() (returning a ShadowMap) runs and its map is stored for the next frame.
    template <class Render>
    std::shared_ptr<const ShadowMap> find_or_render(const LightPassKey& key, Render&& render, bool* reused = nullptr) {
        std::lock_guard lock(mutex_);
        const bool hit = map_ && key == key_;
        if (reused) *reused = hit;
        if (!hit) {
            map_ = std::make_shared<const ShadowMap>(render());
            key_ = key;
        }
        return map_;
    }
    void clear() {
        std::lock_guard lock(mutex_);
        map_.reset();
    }

private:
    std::mutex mutex_;
    LightPassKey key_;
    std::shared_ptr<const ShadowMap> map_;
};

}  // namespace rk
