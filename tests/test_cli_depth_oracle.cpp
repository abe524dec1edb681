// The command line end to end against OpenGL: a glTF model with a camera of its own is
// rendered by the rasterkit executable (`render --model … --camera … --aov depth`, EXR), and
// its depth channel Z is compared with the depth buffer Mesa's llvmpipe produces for the same
// triangles. The test builds the clip-space vertices on the CPU from the camera's parameters
// as written into the file (glm::perspective · inverse(node matrix)), independently of
// rasterkit's own camera code, so a wrong view or projection in the CLI shows up here.
//
// Both renders are single-sampled (`--samples 1`; a model's default is 4, whose depth is
// sample 0's, tests/test_multisample.cpp), so pixel centres are compared with GL's.
// Pass criteria, each the observed value (Mesa 22.3 llvmpipe, Debian 12) plus a stated margin:
// coverage identical at every pixel, silhouettes included (observed: 0 differences in both tests;
// margin 0, as coverage is exact integer arithmetic on snapped vertices with llvmpipe's fill
// rule); depth within 2^-20 where both drew (observed at most 0.69 × 2^-20; margin ×1.45).
#include "oracle/gl_oracle.h"
#include "scenes/meshes.h"

#include <doctest/doctest.h>
#include <OpenImageIO/imageio.h>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using rk::oracle::GlDraw;
using rk::oracle::GlFrameSpec;
using rk::oracle::GlOracle;

namespace {

fs::path scratch() {
    const fs::path dir = fs::path(RASTERKIT_BINARY_DIR) / "cli_depth_oracle";
    fs::create_directories(dir);
    return dir;
}

// One node of the test model: a mesh placed by translation · rotation · scale.
struct Placed {
    std::string name;
    rk::TriangleMesh mesh;
    glm::vec3 translation{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
    glm::vec3 scale{1.0f};
    bool double_sided = false;
    bool normals = true;  // false: the file has none (rasterkit makes flat normals)

    glm::mat4 world() const {
        return glm::translate(glm::mat4(1.0f), translation) * glm::mat4_cast(rotation) *
               glm::scale(glm::mat4(1.0f), scale);
    }
    bool mirrored() const { return scale.x * scale.y * scale.z < 0.0f; }
};

// The camera node of the file.
struct FileCamera {
    glm::vec3 translation{0.0f, 1.6f, 6.5f};
    glm::quat rotation = glm::angleAxis(glm::radians(-12.0f), glm::vec3(1, 0, 0)) *
                         glm::angleAxis(glm::radians(8.0f), glm::vec3(0, 1, 0));
    float yfov = 0.75f, znear = 0.5f, zfar = 30.0f;
};

std::vector<Placed> test_objects() {
    std::vector<Placed> p;
    p.push_back({"Torus", rk::make_torus(1.0f, 0.35f, 48, 24), {-1.2f, 1.0f, 0.0f},
                 glm::angleAxis(glm::radians(60.0f), glm::normalize(glm::vec3(1, 0.3f, 0)))});
    // Non-uniform scale: the sphere becomes an ellipsoid.
    p.push_back({"Ellipsoid", rk::make_sphere(0.8f, 40, 20), {1.4f, 0.9f, -0.5f}, {1, 0, 0, 0}, {1.0f, 1.4f, 0.7f}});
    // A mirrored box (negative determinant: the front face flips to clockwise).
    p.push_back({"MirroredBox", rk::make_box({-0.6f, 0.0f, -0.6f}, {0.6f, 0.9f, 0.6f}), {0.2f, 0.0f, 1.6f},
                 glm::angleAxis(glm::radians(25.0f), glm::vec3(0, 1, 0)), {-1.0f, 1.0f, 1.0f}});
    // A double-sided wall seen partly from behind, without normals in the file.
    rk::TriangleMesh wall;
    wall.vertices = {{{-2.5f, 0, 0}, {0, 0, 1}}, {{2.5f, 0, 0}, {0, 0, 1}}, {{2.5f, 2.5f, 0}, {0, 0, 1}}, {{-2.5f, 2.5f, 0}, {0, 0, 1}}};
    wall.indices = {0, 2, 1, 0, 3, 2};  // clockwise from the camera: its back faces it
    Placed w{"Wall", wall, {0.0f, 0.0f, -2.0f}, glm::angleAxis(glm::radians(-20.0f), glm::vec3(0, 1, 0))};
    w.double_sided = true;
    w.normals = false;
    p.push_back(w);
    // A floor running through the near plane and beyond the frame: clipping.
    rk::TriangleMesh floor;
    floor.vertices = {{{-12, 0, 12}, {0, 1, 0}}, {{12, 0, 12}, {0, 1, 0}}, {{12, 0, -12}, {0, 1, 0}}, {{-12, 0, -12}, {0, 1, 0}}};
    floor.indices = {0, 1, 2, 0, 2, 3};
    p.push_back({"Floor", floor});
    return p;
}

// 9 significant digits: a float survives the round trip through the text exactly.
std::string json_num(float v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", v);
    return buf;
}
std::string json_vec(const float* v, int n) {
    std::string s = "[";
    for (int i = 0; i < n; ++i) {
        if (i) s += ',';
        s += json_num(v[i]);
    }
    return s + "]";
}

// Writes model.gltf + model.bin: one mesh per object (POSITION, NORMAL unless left out, u32
// indices), one node each, and the camera node "Main".
fs::path write_model(const std::vector<Placed>& objects, const FileCamera& cam) {
    std::vector<char> bin;
    std::string views, accessors, meshes, nodes, materials;
    int view_count = 0;
    const auto add_view = [&](const void* data, std::size_t bytes) {
        while (bin.size() % 4) bin.push_back(0);
        views += std::string(view_count ? "," : "") + "{\"buffer\":0,\"byteOffset\":" + std::to_string(bin.size()) +
                 ",\"byteLength\":" + std::to_string(bytes) + "}";
        bin.insert(bin.end(), static_cast<const char*>(data), static_cast<const char*>(data) + bytes);
        return view_count++;
    };
    for (std::size_t i = 0; i < objects.size(); ++i) {
        const Placed& o = objects[i];
        std::vector<float> pos, nrm;
        glm::vec3 lo(1e30f), hi(-1e30f);
        for (const rk::MeshVertex& v : o.mesh.vertices) {
            pos.insert(pos.end(), {v.position.x, v.position.y, v.position.z});
            nrm.insert(nrm.end(), {v.normal.x, v.normal.y, v.normal.z});
            lo = glm::min(lo, v.position);
            hi = glm::max(hi, v.position);
        }
        const std::string count = std::to_string(o.mesh.vertices.size());
        const int a = static_cast<int>(3 * i);
        const auto sep = [](const std::string& s) { return std::string(s.empty() ? "" : ","); };
        accessors += sep(accessors) + "{\"bufferView\":" + std::to_string(add_view(pos.data(), pos.size() * 4)) +
                     ",\"componentType\":5126,\"type\":\"VEC3\",\"count\":" + count + ",\"min\":" + json_vec(&lo.x, 3) +
                     ",\"max\":" + json_vec(&hi.x, 3) + "}";
        accessors += ",{\"bufferView\":" + std::to_string(add_view(nrm.data(), nrm.size() * 4)) +
                     ",\"componentType\":5126,\"type\":\"VEC3\",\"count\":" + count + "}";
        accessors += ",{\"bufferView\":" +
                     std::to_string(add_view(o.mesh.indices.data(), o.mesh.indices.size() * 4)) +
                     ",\"componentType\":5125,\"type\":\"SCALAR\",\"count\":" + std::to_string(o.mesh.indices.size()) + "}";
        const std::string attributes = "{\"POSITION\":" + std::to_string(a) +
                                       (o.normals ? ",\"NORMAL\":" + std::to_string(a + 1) : std::string()) + "}";
        materials += sep(materials) + "{\"doubleSided\":" + (o.double_sided ? "true" : "false") + "}";
        meshes += sep(meshes) + "{\"name\":\"" + o.name + "\",\"primitives\":[{\"attributes\":" + attributes +
                  ",\"indices\":" + std::to_string(a + 2) + ",\"material\":" + std::to_string(i) + "}]}";
        nodes += sep(nodes) + "{\"name\":\"" + o.name + "\",\"mesh\":" + std::to_string(i) +
                 ",\"translation\":" + json_vec(&o.translation.x, 3) + ",\"rotation\":" +
                 json_vec(&o.rotation.x, 4) + ",\"scale\":" + json_vec(&o.scale.x, 3) + "}";
    }
    // glm::quat stores x, y, z, w — glTF's order.
    nodes += ",{\"name\":\"Main\",\"camera\":0,\"translation\":" + json_vec(&cam.translation.x, 3) +
             ",\"rotation\":" + json_vec(&cam.rotation.x, 4) + "}";
    std::string scene_nodes;
    for (std::size_t i = 0; i <= objects.size(); ++i) {
        if (i) scene_nodes += ',';
        scene_nodes += std::to_string(i);
    }
    const std::string gltf =
        "{\"asset\":{\"version\":\"2.0\"},\"scene\":0,\"scenes\":[{\"nodes\":[" + scene_nodes + "]}],\"nodes\":[" + nodes +
        "],\"meshes\":[" + meshes + "],\"materials\":[" + materials + "],\"accessors\":[" + accessors +
        "],\"bufferViews\":[" + views + "],\"buffers\":[{\"uri\":\"model.bin\",\"byteLength\":" +
        std::to_string(bin.size()) + "}],\"cameras\":[{\"name\":\"Main\",\"type\":\"perspective\",\"perspective\":{\"yfov\":" +
        json_num(cam.yfov) + ",\"znear\":" + json_num(cam.znear) + ",\"zfar\":" + json_num(cam.zfar) + "}}]}";
    const fs::path dir = scratch();
    std::ofstream(dir / "model.bin", std::ios::binary).write(bin.data(), static_cast<std::streamsize>(bin.size()));
    std::ofstream(dir / "model.gltf") << gltf;
    return dir / "model.gltf";
}

// Runs the executable; returns its exit status.
int run_rasterkit(const std::string& arguments) {
    const std::string command = std::string("\"") + RASTERKIT_EXE + "\" " + arguments;
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Channel Z of an EXR, in GL row order (row 0 = bottom).
std::vector<float> read_depth(const fs::path& exr, int& width, int& height) {
    auto in = OIIO::ImageInput::open(exr.string());
    REQUIRE(in);
    const OIIO::ImageSpec spec = in->spec();
    width = spec.width;
    height = spec.height;
    int z = -1;
    for (int c = 0; c < spec.nchannels; ++c)
        if (spec.channelnames[std::size_t(c)] == "Z") z = c;
    REQUIRE(z >= 0);
    std::vector<float> file(std::size_t(width) * height);
    REQUIRE(in->read_image(0, 0, z, z + 1, OIIO::TypeDesc::FLOAT, file.data()));
    std::vector<float> gl(file.size());
    for (int y = 0; y < height; ++y)
        std::copy_n(&file[std::size_t(height - 1 - y) * width], width, &gl[std::size_t(y) * width]);
    return gl;
}

// The same triangles in clip space, with the same culling, drawn by OpenGL.
std::vector<float> oracle_depth(const std::vector<Placed>& objects, const glm::mat4& view_projection, int width,
                                int height) {
    std::vector<GlDraw> draws;
    for (const Placed& o : objects) {
        GlDraw d;
        d.depth_test = true;
        d.cull = !o.double_sided;
        d.front_face = o.mirrored() ? 0x0900 : 0x0901;  // GL_CW : GL_CCW
        const glm::mat4 world = o.world();
        for (std::uint32_t i : o.mesh.indices) {
            rk::oracle::GlVertex v;
            // Two products, as the vertex shader forms them: VP · (M · p).
            v.position = view_projection * (world * glm::vec4(o.mesh.vertices[i].position, 1.0f));
            d.vertices.push_back(v);
        }
        draws.push_back(std::move(d));
    }
    GlFrameSpec spec;
    spec.width = width;
    spec.height = height;
    return GlOracle::instance().render(spec, draws).depth;
}

struct DepthComparison {
    int covered_gl = 0, covered_rk = 0;
    int coverage_differs = 0;      // anywhere, silhouettes included (must be 0)
    int depth_over_tolerance = 0;  // both drew, |Δz| > 2^-20 (must be 0)
    double max_depth_difference = 0.0;
};

DepthComparison compare(const std::vector<float>& rk_depth, const std::vector<float>& gl_depth, int w, int h) {
    DepthComparison c;
    const auto covered = [&](const std::vector<float>& d, int x, int y) { return d[std::size_t(y) * w + x] < 1.0f; };
    constexpr double tolerance = 1.0 / (1 << 20);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const bool a = covered(rk_depth, x, y), b = covered(gl_depth, x, y);
            c.covered_rk += a;
            c.covered_gl += b;
            if (a != b) {
                ++c.coverage_differs;
            } else if (a) {
                const double d = std::abs(double(rk_depth[std::size_t(y) * w + x]) - gl_depth[std::size_t(y) * w + x]);
                c.max_depth_difference = std::max(c.max_depth_difference, d);
                if (d > tolerance) ++c.depth_over_tolerance;
            }
        }
    return c;
}

void check(const DepthComparison& c, int w, int h) {
    MESSAGE("covered: rasterkit ", c.covered_rk, ", GL ", c.covered_gl, " of ", w * h, "; coverage differs at ",
            c.coverage_differs, "; max |dz| ",
            c.max_depth_difference, " (", c.max_depth_difference * (1 << 20), " x 2^-20), ", c.depth_over_tolerance,
            " over 2^-20");
    CHECK(c.covered_gl > w * h / 4);  // the model fills a good part of the frame
    CHECK(c.coverage_differs == 0);
    CHECK(c.depth_over_tolerance == 0);
}

}  // namespace

TEST_CASE("render --model --camera: the depth AOV equals OpenGL's depth buffer") {
    const std::vector<Placed> objects = test_objects();
    const FileCamera cam;
    const fs::path model = write_model(objects, cam);
    const fs::path exr = scratch() / "camera.exr";
    fs::remove(exr);
    constexpr int w = 384, h = 256;
    REQUIRE(run_rasterkit("render --model \"" + model.string() +
                          "\" --camera Main --size 384x256 --samples 1 --aov depth --out \"" + exr.string() + "\"") == 0);
    int fw = 0, fh = 0;
    const std::vector<float> rk_depth = read_depth(exr, fw, fh);
    REQUIRE(fw == w);
    REQUIRE(fh == h);

    // glTF 2.0 §3.10: view = inverse(camera node's world matrix), projection = perspective(yfov,
    // aspect of the image, znear, zfar).
    const glm::mat4 camera_world = glm::translate(glm::mat4(1.0f), cam.translation) * glm::mat4_cast(cam.rotation);
    const glm::mat4 vp = glm::perspective(cam.yfov, float(w) / float(h), cam.znear, cam.zfar) * glm::inverse(camera_world);
    check(compare(rk_depth, oracle_depth(objects, vp, w, h), w, h), w, h);
}

TEST_CASE("render --model --eye --target --up --fov --near --far: glm::lookAt and glm::perspective") {
    const std::vector<Placed> objects = test_objects();
    const fs::path model = write_model(objects, FileCamera{});
    const fs::path exr = scratch() / "look_at.exr";
    fs::remove(exr);
    constexpr int w = 256, h = 320;  // portrait: aspect < 1
    REQUIRE(run_rasterkit("render --model \"" + model.string() +
                          "\" --eye -3,2.5,5 --target 0.3,0.8,0 --up 0.1,1,0 --fov 50 --near 1.5 --far 20 --size 256x320 "
                          "--samples 1 --out \"" + exr.string() + "\"") == 0);
    int fw = 0, fh = 0;
    const std::vector<float> rk_depth = read_depth(exr, fw, fh);
    REQUIRE(fw == w);
    REQUIRE(fh == h);
    const glm::mat4 vp = glm::perspective(glm::radians(50.0f), float(w) / float(h), 1.5f, 20.0f) *
                         glm::lookAt(glm::vec3(-3, 2.5f, 5), glm::vec3(0.3f, 0.8f, 0), glm::vec3(0.1f, 1, 0));
    check(compare(rk_depth, oracle_depth(objects, vp, w, h), w, h), w, h);
}
