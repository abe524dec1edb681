// --double-sided and --smooth-normals (scenes/model/model_adjustments.h) on small models built here.
#include "scenes/model/model_adjustments.h"
#include "scenes/model/model_renderer.h"

#include <doctest/doctest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

using namespace rk;

namespace {

Model model_with(Mesh mesh) {
    Model m;
    m.meshes.push_back(std::move(mesh));
    m.instances.push_back({0, glm::mat4(1.0f)});
    m.update_bounds();
    return m;
}

Mesh without_normals(const TriangleMesh& t) {
    Mesh m = mesh_from(t, "m");
    m.normals.clear();
    return m;
}

}  // namespace

TEST_CASE("--smooth-normals: a sphere comes out smooth, a cube keeps its faces at 60° and rounds at 100°") {
    // The sphere: the smoothed normal at each vertex against the exact one, p/|p|.
    Model sphere = model_with(without_normals(make_sphere(1.0f, 24, 12)));
    REQUIRE(smooth_normals(sphere, 60.0f) == 1);
    const Mesh& s = sphere.meshes[0];
    REQUIRE(s.normals.size() == s.positions.size());
    float worst = 1.0f;
    glm::vec3 at(0.0f);
    for (std::size_t i = 0; i < s.positions.size(); ++i) {
        const float d = glm::dot(s.normals[i], glm::normalize(s.positions[i]));
        if (d < worst) { worst = d; at = s.positions[i]; }
    }
    MESSAGE("sphere: smallest cos(smoothed, exact) " << worst << " at " << at.x << ", " << at.y << ", " << at.z);
    CHECK(worst > 0.9999f);  // observed 0.999945 (15° facets)

    // The cube: 90° edges are sharper than 60°, so every corner keeps its face's normal.
    Model cube = model_with(without_normals(make_box(glm::vec3(-1.0f), glm::vec3(1.0f))));
    smooth_normals(cube, 60.0f);
    const Mesh& c = cube.meshes[0];
    for (std::size_t t = 0; t < c.triangle_count(); ++t) {
        const glm::vec3 a = c.positions[c.indices[3 * t]], b = c.positions[c.indices[3 * t + 1]],
                        d = c.positions[c.indices[3 * t + 2]];
        const glm::vec3 face = glm::normalize(glm::cross(b - a, d - a));
        for (int k = 0; k < 3; ++k) CHECK(glm::dot(c.normals[c.indices[3 * t + std::size_t(k)]], face) > 0.99999f);
    }
    // At 100° the three faces at a corner are smoothed together: the normal points along the
    // diagonal, (±1, ±1, ±1)/√3 (each face's corner angle there is 90°, so they weigh alike).
    Model round = model_with(without_normals(make_box(glm::vec3(-1.0f), glm::vec3(1.0f))));
    smooth_normals(round, 100.0f);
    const Mesh& r = round.meshes[0];
    for (std::size_t i = 0; i < r.positions.size(); ++i)
        CHECK(glm::dot(r.normals[i], glm::normalize(r.positions[i])) == doctest::Approx(1.0f).epsilon(1e-5));
    // A mesh that has normals is left alone.
    Model given = model_with(mesh_from(make_box(glm::vec3(-1.0f), glm::vec3(1.0f)), "given"));
    CHECK(smooth_normals(given, 100.0f) == 0);
}

TEST_CASE("--double-sided: a triangle facing away is drawn, lit from its side") {
    // Clockwise seen from +z, the default material: culled unless double-sided.
    Mesh m;
    m.name = "away";
    m.positions = {{0.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}, {1.0f, 0.0f, 0.0f}};
    m.indices = {0, 1, 2};
    Model model = model_with(m);
    ModelView view;
    view.view = glm::lookAt(glm::vec3(0.3f, 0.3f, 5.0f), glm::vec3(0.3f, 0.3f, 0.0f), glm::vec3(0, 1, 0));
    view.projection = glm::ortho(-1.0f, 1.0f, -1.0f, 1.0f, 1.0f, 10.0f);
    view.orthographic = true;
    ModelRenderOptions options;
    options.background_alpha = 0.0f;
    const auto covered = [&](const Model& md) {
        const RenderedFrame f = ModelRenderer(md).render(view, 32, 32, options);
        int n = 0;
        for (const glm::vec4& c : f.color.texels) n += c.a > 0.0f;
        return n;
    };
    CHECK(covered(model) == 0);
    make_double_sided(model);
    REQUIRE(model.meshes[0].material >= 0);
    CHECK(model.materials[std::size_t(model.meshes[0].material)].double_sided);
    CHECK(covered(model) > 50);  // half of a 16×16-pixel square
}
