// Points and lines of a model (scenes/model/model_lines.h): glTF modes POINTS, LINES, LINE_LOOP and
// LINE_STRIP drawn by GL's rules with the depth test, and --wireframe's edges
// (tests/data/animated/lines.gltf, written by tests/data/make_animated.py).
#include "scenes/model/model_scene.h"

#include <doctest/doctest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

using namespace rk;

namespace {

constexpr int size = 100;

// Looking down −z at the unit square [0, 1]², which exactly fills the frame: pixel (x, y) sees
// the point ((x + ½)/100, (y + ½)/100).
RenderedFrame render(const Model& model, bool wireframe) {
    ModelView view;
    view.view = glm::lookAt(glm::vec3(0.5f, 0.5f, 5.0f), glm::vec3(0.5f, 0.5f, 0.0f), glm::vec3(0, 1, 0));
    view.projection = glm::ortho(-0.5f, 0.5f, -0.5f, 0.5f, 1.0f, 10.0f);
    view.orthographic = true;
    ModelRenderOptions options;
    options.background = glm::vec3(0.0f);
    ModelScene scene(model, options, wireframe);
    scene.set_view(view, glm::vec3(0.5f));
    scene.set_turntable(0.0f, glm::vec3(0, 1, 0));
    FrameRequest request;
    request.width = request.height = size;
    return scene.render(request);
}

glm::vec3 rgb(const RenderedFrame& f, int x, int y) { return glm::vec3(f.color.at(x, y)); }

}  // namespace

TEST_CASE("glTF's point and line modes are drawn, each in its material's colour") {
    const Model model = load_model(std::string(RASTERKIT_SOURCE_DIR) + "/tests/data/animated/lines.gltf");
    REQUIRE(model.line_meshes.size() == 4);
    CHECK(model.line_meshes[0].points);
    CHECK(model.line_meshes[1].indices.size() == 4);   // LINES: 2 segments
    CHECK(model.line_meshes[2].indices.size() == 8);   // LINE_LOOP of 4: 4 segments, the last closing it
    CHECK(model.line_meshes[3].indices.size() == 4);   // LINE_STRIP of 3: 2 segments
    const RenderedFrame f = render(model, false);
    // Every vertex is at a pixel centre (k + ½)/100. POINTS: the pixels (10, 10), (20, 10), (30, 10).
    for (int x : {10, 20, 30}) CHECK(rgb(f, x, 10) == glm::vec3(1, 1, 0));
    CHECK(rgb(f, 15, 10) == glm::vec3(0));
    // LINES: two horizontal segments in rows 30 and 35 from column 10's centre to column 89's:
    // the diamond-exit rule gives columns 10..88, the start pixel but not the end pixel.
    int row30 = 0;
    for (int x = 0; x < size; ++x) row30 += rgb(f, x, 30) == glm::vec3(0, 1, 1);
    CHECK(row30 == 79);
    CHECK(rgb(f, 10, 30) == glm::vec3(0, 1, 1));
    CHECK(rgb(f, 89, 30) == glm::vec3(0));
    CHECK(rgb(f, 50, 35) == glm::vec3(0, 1, 1));
    // LINE_LOOP: the rectangle's closing edge from (20, 70) down to (20, 50) is drawn (column 20).
    CHECK(rgb(f, 20, 60) == glm::vec3(1, 0, 1));
    // Its right part lies behind the red quad at z = 0.5: hidden by the depth test.
    CHECK(rgb(f, 80, 60) == glm::vec3(1, 0, 0));
    CHECK(rgb(f, 70, 50) == glm::vec3(1, 0, 0));
    CHECK(rgb(f, 40, 50) == glm::vec3(1, 0, 1));
    // LINE_STRIP: the zigzag's middle vertex (50, 80), drawn by the second segment, and no
    // segment back to its start.
    CHECK(rgb(f, 50, 80) == glm::vec3(1, 1, 1));
    CHECK(rgb(f, 50, 90) == glm::vec3(0));
}

TEST_CASE("--wireframe: the quad's edges and diagonal, nothing inside, the lines as before") {
    const Model model = load_model(std::string(RASTERKIT_SOURCE_DIR) + "/tests/data/animated/lines.gltf");
    const RenderedFrame f = render(model, true);
    CHECK(rgb(f, 88, 52) == glm::vec3(0));        // inside the quad: not filled
    CHECK(rgb(f, 95, 60) == glm::vec3(1, 0, 0));  // its right edge (column 95)
    CHECK(rgb(f, 75, 45) == glm::vec3(1, 0, 0));  // its bottom edge (row 45)
    // The diagonal from (60.5, 45.5) to (95.5, 75.5): at column 80's centre y = 45.5 + 30·20/35.
    const int diagonal_row = int(std::floor(45.5f + 30.0f * 20.0f / 35.0f));
    CHECK(rgb(f, 80, diagonal_row) == glm::vec3(1, 0, 0));
    // The rectangle's right part is no longer hidden: the quad is not filled.
    CHECK(rgb(f, 80, 60) == glm::vec3(1, 0, 1));
    CHECK(rgb(f, 70, 50) == glm::vec3(1, 0, 1));
}
