// rasterkit matrices --scene NAME [--camera NAME] [--size WxH]: the matrices and planes a scene's
// passes use for one camera (for the landscape: V, P, the mirror R, V_reflected, P_oblique,
// RVP_to_tex and the water plane in world and in the mirrored camera's view space), printed row
// by row as they multiply column vectors (M · v), the way the slides write them.
#include "scenes/scene.h"
#include "tools/cli_errors.h"
#include "tools/cli_options.h"
#include "tools/commands.h"

#include <cmath>
#include <cstdio>

namespace rk::cli {

namespace {

// %10.5g, with −0 and float noise below 1e-7 shown as 0.
void print_number(float v) { std::printf(" %12.6g", std::abs(v) < 1e-7f ? 0.0 : double(v)); }

}  // namespace

CLI::App* add_matrices_command(CLI::App& app, MatricesArgs& a) {
    CLI::App* cmd = app.add_subcommand("matrices", "print the matrices a scene's passes use for one camera");
    cmd->add_option("--scene", a.scene, "built-in scene (see `rasterkit scenes`)")->required();
    cmd->add_option("--camera", a.camera, "one of the scene's cameras (default: its first)");
    cmd->add_option("--size", a.size, "image size WIDTHxHEIGHT (the projection's aspect ratio)")->capture_default_str();
    cmd->footer("\nExample: rasterkit matrices --scene landscape --camera underwater");
    return cmd;
}

void run_matrices(const MatricesArgs& a) {
    const auto [width, height] = parse_size(a.size);
    const std::unique_ptr<Scene> scene = find_scene(a.scene);
    if (!scene) throw UsageError("--scene " + a.scene + ": no such scene (see `rasterkit scenes`)");
    FrameRequest request;
    request.camera = a.camera;
    request.width = width;
    request.height = height;
    std::vector<NamedMatrix> list;
    try {
        list = scene->matrices(request);
    } catch (const std::invalid_argument& e) {
        throw UsageError(e.what());
    }
    if (list.empty()) throw UsageError("scene '" + a.scene + "' has no matrices to show");
    for (const NamedMatrix& m : list) {
        std::printf("%s — %s\n", m.name.c_str(), m.description.c_str());
        if (m.is_vector) {
            std::printf(" ");
            for (int i = 0; i < 4; ++i) print_number(m.vector[i]);
            std::printf("\n");
            continue;
        }
        for (int row = 0; row < 4; ++row) {  // glm is column-major: m[column][row]
            std::printf(" ");
            for (int col = 0; col < 4; ++col) print_number(m.matrix[col][row]);
            std::printf("\n");
        }
    }
}

}  // namespace rk::cli
