// The MSAA group of `rasterkit bench`: one model frame at 1920×1080 rendered by the model renderer
// (scenes/model/model_renderer.h) at 1 and at 4 samples per pixel, so the cost of multisampling is
// measured on the frame it is meant for. The model is made here, not read: 64 UV spheres of
// 64×32 segments (262 144 triangles) in an 8×8 grid, with many silhouette edges. Its check: the
// 4-sample frame's mean colour lies within 1 % of the 1-sample frame's (anti-aliasing moves edge
// pixels only), and its alpha is 1 (opaque background) everywhere.
#include "tools/bench/bench_msaa.h"

#include "scenes/meshes.h"
#include "scenes/model/model.h"
#include "scenes/model/model_framing.h"
#include "scenes/model/model_renderer.h"

#include <cmath>
#include <memory>
#include <string>

namespace rk::cli {

namespace {

Model sphere_grid() {
    Model m;
    m.path = "(bench sphere grid)";
    m.meshes.push_back(mesh_from(make_sphere(0.45f, 64, 32), "sphere"));
    for (int j = 0; j < 8; ++j)
        for (int i = 0; i < 8; ++i) {
            MeshInstance inst;
            inst.mesh = 0;
            inst.world = glm::mat4(1.0f);
            inst.world[3] = glm::vec4(float(i) - 3.5f, float(j) - 3.5f, 0.0f, 1.0f);
            m.instances.push_back(inst);
        }
    m.update_bounds();
    return m;
}

glm::dvec4 mean_color(const Image2D<glm::vec4>& image) {
    glm::dvec4 sum(0.0);
    for (const glm::vec4& c : image.texels) sum += glm::dvec4(c);
    return sum / double(image.texels.size());
}

}  // namespace

bench::WorkloadGroup msaa_workload_group() {
    return {"MSAA", [](int threads) {
                struct Shared {
                    ModelRenderer renderer{sphere_grid()};
                    ModelView view;
                };
                auto shared = std::make_shared<Shared>();
                Camera camera;
                camera.eye = glm::vec3(0.0f, 0.0f, 9.0f);
                camera.fov_y_degrees = 50.0f;
                shared->view = look_at_view(camera, 1920.0f / 1080.0f);
                std::vector<bench::Measurement> out;
                for (int samples : {1, 4}) {
                    ModelRenderOptions opt;
                    opt.threads = threads;
                    opt.samples = samples;
                    bench::Measurement m;
                    m.id = "MSAA_model_1080p_" + std::to_string(samples) + "x";
                    m.frame = [shared, opt] { shared->renderer.render(shared->view, 1920, 1080, opt); };
                    m.work1 = 1920.0 * 1080.0 * samples / 1e6;
                    m.unit1 = "Msample/s";
                    m.work2 = 262144.0 / 1e6;
                    m.unit2 = "Mtri/s";
                    m.check = [shared, opt] {
                        ModelRenderOptions one = opt;
                        one.samples = 1;
                        const glm::dvec4 a = mean_color(shared->renderer.render(shared->view, 1920, 1080, opt).color);
                        const glm::dvec4 b = mean_color(shared->renderer.render(shared->view, 1920, 1080, one).color);
                        for (int c = 0; c < 3; ++c)
                            if (!(std::fabs(a[c] - b[c]) <= 0.01 * std::fabs(b[c])))
                                return std::string("mean colour differs from the 1-sample frame's by more than 1 %");
                        if (a.a != 1.0) return std::string("alpha is not 1 everywhere");
                        return std::string();
                    };
                    out.push_back(std::move(m));
                }
                return out;
            }};
}

}  // namespace rk::cli
