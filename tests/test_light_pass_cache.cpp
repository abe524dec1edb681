// Reusing a light pass across frames (pipeline/techniques/light_pass_cache.h):
//   - the cache renders again exactly when the light or a caster changes;
//   - a model turntable reuses its shadow map from the second frame on, says so in its pass
//     report, and every frame is bit-identical to the same frame rendered without reuse.
#include "pipeline/techniques/light_pass_cache.h"
#include "scenes/model/model_renderer.h"

#include <doctest/doctest.h>

#include <glm/gtc/matrix_transform.hpp>

using namespace rk;

TEST_CASE("the light pass cache renders again when the light or a caster changes, and only then") {
    const std::vector<glm::vec3> vertices(3, glm::vec3(0.0f));
    const std::vector<std::uint32_t> indices = {0, 1, 2};
    const auto key_for = [&](const glm::mat4& view, const glm::mat4& model, int size) {
        LightPassKey k;
        k.size = size;
        k.view = view;
        k.add_caster(std::span<const glm::vec3>(vertices), std::span<const std::uint32_t>(indices), model);
        return k;
    };
    LightPassCache cache;
    int renders = 0;
    const auto render = [&] {
        ++renders;
        return make_shadow_map(4, LightMatrices{});
    };
    bool reused = true;
    const glm::mat4 moved = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, 1e-3f));
    cache.find_or_render(key_for(glm::mat4(1.0f), glm::mat4(1.0f), 4), render, &reused);
    CHECK((renders == 1 && !reused));
    cache.find_or_render(key_for(glm::mat4(1.0f), glm::mat4(1.0f), 4), render, &reused);
    CHECK((renders == 1 && reused));
    cache.find_or_render(key_for(glm::mat4(1.0f), moved, 4), render, &reused);  // a caster moved
    CHECK((renders == 2 && !reused));
    cache.find_or_render(key_for(moved, moved, 4), render, &reused);  // the light moved
    CHECK((renders == 3 && !reused));
    cache.find_or_render(key_for(moved, moved, 8), render, &reused);  // another map size
    CHECK((renders == 4 && !reused));
    LightPassKey other = key_for(moved, moved, 8);
    other.casters.push_back(other.casters.front());  // one more caster
    cache.find_or_render(other, render, &reused);
    CHECK((renders == 5 && !reused));
}

namespace {

// A unit box floating at height 1..2 over the stage's ground: it throws a shadow on it.
Model floating_box() {
    const Mesh box = mesh_from(make_box({-0.5f, 1.0f, -0.5f}, {0.5f, 2.0f, 0.5f}), "box", 0);
    Mesh marker;  // far off, at y = 0: it sets the ground height
    marker.positions = {{3, 0, 3}, {3.01f, 0, 3}, {3.01f, 0, 2.99f}, {3, 0, 2.99f}};
    marker.normals.assign(4, glm::vec3(0, 1, 0));
    marker.indices = {0, 1, 2, 0, 2, 3};
    Model m;
    m.meshes = {box, marker};
    m.materials = {Material{}};
    for (std::size_t i = 0; i < m.meshes.size(); ++i) m.instances.push_back({int(i), glm::mat4(1.0f)});
    m.update_bounds();
    return m;
}

}  // namespace

TEST_CASE("a turntable reuses its shadow map, and its frames equal frames rendered without reuse") {
    const Model m = floating_box();
    ModelRenderOptions options;
    options.stage = true;
    options.threads = 2;
    ModelView start;
    start.view = glm::lookAt(glm::vec3(6.0f, 7.0f, 6.0f), glm::vec3(0.0f, 1.0f, 0.0f), glm::vec3(0, 1, 0));
    start.projection = glm::perspective(glm::radians(45.0f), 1.0f, 1.0f, 40.0f);
    const ModelRenderer sequence(m);  // renders the frames one after the other, as --frames does
    Image2D<glm::vec4> first;
    for (int frame = 0; frame < 3; ++frame) {
        CAPTURE(frame);
        const ModelView view = orbit(start, glm::vec3(0.0f), 0.4f * float(frame));
        const RenderedFrame reused = sequence.render(view, 96, 96, options);
        const RenderedFrame fresh = ModelRenderer(m).render(view, 96, 96, options);  // a new cache
        REQUIRE(reused.passes.size() == fresh.passes.size());
        CHECK(fresh.passes[0].name == "shadow map");
        CHECK(fresh.passes[0].stats.triangles_submitted == 14);  // the box's 12 and the marker's 2
        if (frame == 0) {
            CHECK(reused.passes[0].name == "shadow map");
            first = reused.color;
        } else {
            CHECK(reused.passes[0].name == "shadow reused");
            CHECK(reused.passes[0].stats.triangles_submitted == 0);  // no work done for it
            CHECK(reused.color.texels != first.texels);             // the camera did move
        }
        CHECK(reused.color.texels == fresh.color.texels);
        CHECK(reused.depth.texels == fresh.depth.texels);
    }
    // The stage (ground, sun and the box's shadow, which test_model_render finds on the ground)
    // is in these frames: without it they differ.
    ModelRenderOptions no_stage = options;
    no_stage.stage = false;
    CHECK(ModelRenderer(m).render(start, 96, 96, no_stage).color.texels != first.texels);
}
