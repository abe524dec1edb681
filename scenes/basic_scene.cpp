#include "scenes/basic_scene.h"

#include "pipeline/render_pass.h"
#include "scenes/sampled_attachment.h"
#include "raster/framebuffer.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <stdexcept>

namespace rk {

namespace {

struct ColoredVertex {
    glm::vec3 position;
    glm::vec3 normal;
    glm::vec3 color;
};

template <class L>
struct ColorVaryingsOf {
    Vec3<L> color;
};
using ColorVaryings = ColorVaryingsOf<float>;

// Gouraud shading: a directional light plus ambient, evaluated per vertex.
struct LitVertexShader {
    using Varyings = ColorVaryings;
    glm::mat4 view_projection;
    glm::vec3 light_dir;  // towards the light, normalised
    void operator()(const ColoredVertex& in, VertexOut<Varyings>& out) const {
        out.position = view_projection * glm::vec4(in.position, 1.0f);
        const float lambert = std::max(glm::dot(in.normal, light_dir), 0.0f);
        out.varyings.color = in.color * (0.15f + 0.85f * lambert);
    }
};

struct ColorFragmentShader {
    static constexpr bool multisample = true;  // --samples
    template <class L>
    void operator()(const Lanes<ColorVaryings, L>& in, LaneOut<L>& out) const {
        out.color0 = Vec4<L>(in.v.color, L(1.0f));
    }
};

void add_quad(std::vector<ColoredVertex>& v, std::vector<std::uint32_t>& idx, glm::vec3 p0, glm::vec3 p1, glm::vec3 p2,
              glm::vec3 p3, glm::vec3 color) {
    const glm::vec3 n = glm::normalize(glm::cross(p1 - p0, p2 - p0));
    const auto base = static_cast<std::uint32_t>(v.size());
    for (const glm::vec3& p : {p0, p1, p2, p3}) v.push_back({p, n, color});
    for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) idx.push_back(base + i);
}

class BasicScene final : public Scene {
public:
    BasicScene() {
        // Ground: 20×20 unit quads, checkered, counter-clockwise seen from above.
        for (int i = -10; i < 10; ++i)
            for (int j = -10; j < 10; ++j) {
                const float x = float(i), z = float(j);
                const glm::vec3 c = ((i + j) & 1) ? glm::vec3(0.8f) : glm::vec3(0.35f, 0.4f, 0.45f);
                add_quad(vertices_, indices_, {x, 0, z + 1}, {x + 1, 0, z + 1}, {x + 1, 0, z}, {x, 0, z}, c);
            }
        // Unit cube standing on the ground, one colour per face, outward counter-clockwise.
        const glm::vec3 lo(-0.5f, 0.0f, -0.5f), hi(0.5f, 1.0f, 0.5f);
        const auto P = [&](int x, int y, int z) {
            return glm::vec3(x ? hi.x : lo.x, y ? hi.y : lo.y, z ? hi.z : lo.z);
        };
        add_quad(vertices_, indices_, P(1, 0, 0), P(1, 1, 0), P(1, 1, 1), P(1, 0, 1), {0.9f, 0.2f, 0.2f});  // +x
        add_quad(vertices_, indices_, P(0, 0, 1), P(0, 1, 1), P(0, 1, 0), P(0, 0, 0), {0.2f, 0.9f, 0.9f});  // −x
        add_quad(vertices_, indices_, P(0, 1, 1), P(1, 1, 1), P(1, 1, 0), P(0, 1, 0), {0.2f, 0.9f, 0.2f});  // +y
        add_quad(vertices_, indices_, P(0, 0, 0), P(1, 0, 0), P(1, 0, 1), P(0, 0, 1), {0.9f, 0.2f, 0.9f});  // −y
        add_quad(vertices_, indices_, P(0, 0, 1), P(1, 0, 1), P(1, 1, 1), P(0, 1, 1), {0.2f, 0.2f, 0.9f});  // +z
        add_quad(vertices_, indices_, P(1, 0, 0), P(0, 0, 0), P(0, 1, 0), P(1, 1, 0), {0.9f, 0.9f, 0.2f});  // −z
    }

    std::string name() const override { return "basic"; }
    std::string description() const override {
        return "a lit cube on a checkered ground plane (depth test, culling, clipping)";
    }
    std::vector<NamedItem> frames() const override { return {{"default", "the cube on the ground, lit"}}; }
    std::vector<NamedItem> cameras() const override {
        return {{"default", "looking down at the cube from the front right"},
                {"low", "close to the ground: the plane crosses the near plane"}};
    }

    std::vector<SceneParameter> parameters(const std::string& frame) const override {
        find_named(frames(), frame, "frame", name());
        return orbit_parameters();
    }

    RenderedFrame render(const FrameRequest& req) const override {
        check_parameters(req.parameters, parameters(req.frame), name());
        Camera cam;
        if (req.custom_camera) {
            cam = *req.custom_camera;
        } else if (find_named(cameras(), req.camera, "camera", name()) == 0) {  // default
            cam.eye = {3.0f, 2.5f, 4.0f};
            cam.target = {0.0f, 0.5f, 0.0f};
        } else {  // low
            cam.eye = {0.6f, 0.05f, 2.5f};
            cam.target = {0.0f, 0.4f, 0.0f};
            cam.near_plane = 0.2f;
        }
        // Orbit the camera about the vertical axis with time (10° per second).
        const float angle = static_cast<float>(req.time) * glm::radians(10.0f);
        const glm::mat4 orbit = glm::rotate(glm::mat4(1.0f), angle, glm::vec3(0, 1, 0));
        cam.eye = glm::vec3(orbit * glm::vec4(cam.eye - cam.target, 0.0f)) + cam.target;
        cam = orbit_camera(cam, req.parameters);

        RenderedFrame f;
        f.color = Image2D<glm::vec4>(req.width, req.height, glm::vec4(0.0f));
        f.depth = Image2D<float>(req.width, req.height, 1.0f);
        SampledAttachment<glm::vec4> color(f.color, req.samples, Resolve::average);
        SampledAttachment<float> depth(f.depth, req.samples, Resolve::first_sample);
        RenderPass pass(multisample_framebuffer(color.target(), depth.target(), req.samples), req.threads);
        pass.clear(glm::vec4(0.05f, 0.05f, 0.08f, 1.0f), 1.0f);
        RenderState state;
        state.depth.test = true;
        state.raster.cull = CullFace::back;
        const LitVertexShader vs{cam.projection(float(req.width) / float(req.height)) * cam.view(),
                                 glm::normalize(glm::vec3(0.5f, 1.0f, 0.3f))};
        pass.draw(std::span<const ColoredVertex>(vertices_), std::span<const std::uint32_t>(indices_), vs,
                  ColorFragmentShader{}, state);
        pass.finish();
        f.passes.push_back({"colour", pass.stats()});
        color.resolve();
        depth.resolve();
        return f;
    }

private:
    std::vector<ColoredVertex> vertices_;
    std::vector<std::uint32_t> indices_;
};

}  // namespace

std::unique_ptr<Scene> make_basic_scene() { return std::make_unique<BasicScene>(); }

}  // namespace rk
