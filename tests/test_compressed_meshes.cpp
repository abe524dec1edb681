// Compressed glTF geometry: KHR_draco_mesh_compression and EXT_meshopt_compression decoded at load
// time by Draco and meshoptimizer (scenes/model/input/mesh_codecs.h). The files are a UV sphere
// as draco_encoder and gltfpack compress it, and its uncompressed twin (tests/data/make_compressed.py).
#include "scenes/model/model.h"
#include "scenes/model/model_renderer.h"

#include <doctest/doctest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <array>
#include <cmath>

using namespace rk;

namespace {

// Float rounding only: both files measured 3.6e-7 in colour (three float ulps at 1) and 6.0e-8 in
// depth (one ulp at 1); allowed one ulp more each.
constexpr float ulp_at_1 = 1.1920929e-7f;
constexpr float COLOR_TOLERANCE = 4 * ulp_at_1, DEPTH_TOLERANCE = 2 * ulp_at_1;

std::string file(const char* name) { return std::string(RASTERKIT_SOURCE_DIR) + "/tests/data/compressed/" + name; }

// The triangles a model draws as world-position triples, each rotated to start at its smallest corner
// (which keeps the winding) and sorted: equal for two files that describe the same surface with
// any vertex order or indexing.
using Triangle = std::array<std::array<float, 3>, 3>;
std::vector<Triangle> triangles(const Model& model) {
    std::vector<Triangle> out;
    for (const MeshInstance& instance : model.instances) {
        const Mesh& mesh = model.meshes[std::size_t(instance.mesh)];
        for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
            Triangle tri;
            for (int c = 0; c < 3; ++c) {
                const glm::vec3 p =
                    glm::vec3(instance.world * glm::vec4(mesh.positions[mesh.indices[t * 3 + std::size_t(c)]], 1.0f));
                tri[std::size_t(c)] = {p.x, p.y, p.z};
            }
            std::rotate(tri.begin(), std::min_element(tri.begin(), tri.end()), tri.end());
            out.push_back(tri);
        }
    }
    std::sort(out.begin(), out.end());
    return out;
}

// How two frames of the same triangles differ: the covered pixels (depth < 1) must be the same
// (coverage comes from the snapped integer edge functions, whatever the vertex order); colour and
// depth may differ by float rounding, because a triangle whose corners come in another order (Draco
// and gltfpack reorder vertices and rotate corners) has its attribute and depth planes set up from
// another first vertex.
struct FrameDifference {
    int coverage = 0;  // pixels covered in one frame only
    float color = 0.0f, depth = 0.0f;
};
FrameDifference difference(const RenderedFrame& a, const RenderedFrame& b) {
    FrameDifference d;
    for (std::size_t i = 0; i < a.depth.texels.size(); ++i) {
        d.coverage += (a.depth.texels[i] < 1.0f) != (b.depth.texels[i] < 1.0f);
        d.depth = std::max(d.depth, std::fabs(a.depth.texels[i] - b.depth.texels[i]));
        for (int c = 0; c < 4; ++c)
            d.color = std::max(d.color, std::fabs(a.color.texels[i][c] - b.color.texels[i][c]));
    }
    MESSAGE("coverage differs at ", d.coverage, " pixels; colour by ", d.color, ", depth by ", d.depth);
    return d;
}

RenderedFrame render(const Model& model);

// A decoded file against its uncompressed twin: the same triangles, the same covered pixels, colour
// and depth within rounding.
void check_same_surface(const Model& twin, const Model& decoded) {
    CHECK(triangles(decoded) == triangles(twin));
    const FrameDifference d = difference(render(twin), render(decoded));
    CHECK(d.coverage == 0);
    CHECK(d.color <= COLOR_TOLERANCE);
    CHECK(d.depth <= DEPTH_TOLERANCE);
}

// The largest coordinate error of a quantized file's triangles: each decoded triangle against the
// nearest source triangle (any corner rotation, the same winding).
float largest_error(const Model& twin, const Model& decoded) {
    const std::vector<Triangle> a = triangles(twin), b = triangles(decoded);
    REQUIRE(a.size() == b.size());
    float worst = 0.0f;
    for (const Triangle& t : b) {
        float nearest = INFINITY;
        for (const Triangle& u : a)
            for (int r = 0; r < 3; ++r) {
                float d = 0.0f;
                for (int c = 0; c < 3; ++c)
                    for (int k = 0; k < 3; ++k)
                        d = std::max(d, std::fabs(t[std::size_t(c)][std::size_t(k)] -
                                                  u[std::size_t((c + r) % 3)][std::size_t(k)]));
                nearest = std::min(nearest, d);
            }
        worst = std::max(worst, nearest);
    }
    return worst;
}

RenderedFrame render(const Model& model) {
    ModelView view;
    view.view = glm::lookAt(glm::vec3(1.5f, 1.2f, 2.5f), glm::vec3(0.0f), glm::vec3(0, 1, 0));
    view.projection = glm::perspective(0.8f, 1.0f, 0.5f, 10.0f);
    ModelRenderOptions options;
    options.background = glm::vec3(0.0f);
    return ModelRenderer(model).render(view, 96, 96, options);
}

std::string load_error(const char* name) {
    try {
        load_model(file(name));
    } catch (const ModelError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST_CASE("a losslessly Draco-compressed mesh decodes to its twin's triangles and renders the same pixels") {
    const Model twin = load_model(file("sphere.glb"));
    const Model draco = load_model(file("sphere_draco.glb"));
    REQUIRE(draco.meshes.size() == 1);
    CHECK(draco.meshes[0].normals.size() == draco.meshes[0].positions.size());
    CHECK(draco.meshes[0].texcoords.size() == draco.meshes[0].positions.size());
    check_same_surface(twin, draco);
}

TEST_CASE("a quantized Draco mesh: every decoded position within half an 11-bit step of the source") {
    // draco_encoder's default quantizes positions to 11 bits over the bounding cube (side 2):
    // a decoded coordinate is off by at most half a step, 2 / (2^11 − 1) / 2.
    const Model twin = load_model(file("sphere.glb"));
    const Model draco = load_model(file("sphere_draco_q.glb"));
    const float half_step = 2.0f / 2047.0f / 2.0f;
    const float worst = largest_error(twin, draco);
    MESSAGE("largest position error ", worst, " (half step ", half_step, ")");
    CHECK(worst <= half_step + 2.5e-7f);  // plus two float ulps at 1 (2^-23 each) for the dequantization
    CHECK(worst > 0.0f);  // it is quantized: not the lossless file by mistake
}

TEST_CASE("a gltfpack EXT_meshopt_compression file decodes to its twin's triangles and renders the same pixels") {
    const Model twin = load_model(file("sphere.glb"));
    check_same_surface(twin, load_model(file("sphere_meshopt.glb")));
}

TEST_CASE("gltfpack's default output: meshopt with KHR_mesh_quantization, positions within half a 14-bit step") {
    // gltfpack quantizes positions to 14 bits over the mesh's largest extent (2) and dequantizes
    // them by the node's scale: each coordinate within 2 / (2^14 − 1) / 2 of the source.
    const Model twin = load_model(file("sphere.glb"));
    const Model packed = load_model(file("sphere_meshopt_q.glb"));
    const float worst = largest_error(twin, packed);
    const float half_step = 2.0f / 16383.0f / 2.0f;
    MESSAGE("largest position error ", worst, " (half step ", half_step, ")");
    CHECK(worst <= half_step + 2.5e-7f);  // plus two float ulps at 1 (2^-23 each) for the dequantization
    CHECK(worst > 0.0f);
}

TEST_CASE("corrupt compressed payloads: one line that says which and why") {
    const std::string draco = load_error("sphere_draco_bad.glb");
    CHECK(draco.find("sphere_draco_bad.glb: mesh 'sphere' primitive 0 (KHR_draco_mesh_compression) cannot be "
                     "decoded: ") != std::string::npos);
    const std::string meshopt = load_error("sphere_meshopt_bad.glb");
    CHECK(meshopt.find("sphere_meshopt_bad.glb: buffer view 0 (EXT_meshopt_compression) cannot be decoded: "
                       "meshoptimizer cannot decode it (malformed or truncated data)") != std::string::npos);
    CHECK(draco.find('\n') == std::string::npos);
    CHECK(meshopt.find('\n') == std::string::npos);
}
