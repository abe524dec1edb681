// rasterkit — the command line.
//   rasterkit render   [--scene NAME | --model FILE] [camera] --out FILE...   a frame or a sequence
//   rasterkit scenes                                                          the built-in scenes
//   rasterkit figures  --out DIR                                              every named frame
//   rasterkit info     FILE                                                   what a model holds
//   rasterkit matrices --scene NAME [--camera NAME]                           a scene's matrices
// Exit status: 0 success, 1 input/output error, 2 usage error (tools/cli_errors.h). Errors are
// one line on stderr; success prints nothing but what a command is asked to show.
#include "scenes/model.h"
#include "tools/cli_errors.h"
#include "tools/commands.h"

#include <CLI/CLI.hpp>

#include <iostream>
#include <new>

namespace {

const char* const main_footer = R"(
Examples:
  rasterkit render --out out/default.png --out out/default.exr
  rasterkit render --model model.glb --stage --size 1280x720 --out model.png
  rasterkit info model.glb
  rasterkit scenes
Run `rasterkit COMMAND --help` for a command's flags. Exit status: 0 success, 1 input/output
error, 2 usage error; errors are one line on stderr. Guide: docs/command-line.md)";

// The name of the command a parse error belongs to, for "rasterkit render: ..." messages.
std::string command_name(const CLI::App& app) {
    for (const CLI::App* sub : app.get_subcommands()) return "rasterkit " + sub->get_name();
    return "rasterkit";
}

}  // namespace

int main(int argc, char** argv) {
    using namespace rk::cli;
    CLI::App app{"rasterkit — a CPU rasterizer that follows OpenGL 4.5's conventions", "rasterkit"};
    app.footer(main_footer);
    app.require_subcommand(1);
    app.set_version_flag("--version", "rasterkit 0.1");

    RenderArgs render_args;
    FiguresArgs figures_args;
    InfoArgs info_args;
    CLI::App* render = add_render_command(app, render_args);
    CLI::App* scenes = add_scenes_command(app);
    CLI::App* figures = add_figures_command(app, figures_args);
    CLI::App* info = add_info_command(app, info_args);
    MatricesArgs matrices_args;
    CLI::App* matrices = add_matrices_command(app, matrices_args);

    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);  // --help: the help text on stdout, exit 0
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        const std::string where = command_name(app);
        const std::string first = argc > 1 ? argv[1] : "";
        if (argc == 1)
            std::cerr << "rasterkit: a command is needed: render, scenes, figures, info or matrices (see rasterkit --help)\n";
        else if (app.get_subcommands().empty() && !first.starts_with("-"))
            std::cerr << "rasterkit: unknown command '" << first << "' (commands: render, scenes, figures, info, matrices)\n";
        else
            std::cerr << where << ": " << e.what() << " (see " << where << " --help)\n";
        return exit_usage_error;
    }

    try {
        if (*render) run_render(render_args);
        if (*scenes) run_scenes();
        if (*figures) run_figures(figures_args);
        if (*info) run_info(info_args);
        if (*matrices) run_matrices(matrices_args);
        return exit_success;
    } catch (const UsageError& e) {
        std::cerr << "rasterkit: " << e.what() << "\n";
        return exit_usage_error;
    } catch (const std::bad_alloc&) {
        std::cerr << "rasterkit: out of memory (a smaller --size may fit)\n";
        return exit_io_error;
    } catch (const std::exception& e) {
        // rk::ModelError, image output errors: what() is "<file>: <what is wrong>".
        std::cerr << "rasterkit: " << e.what() << "\n";
        return exit_io_error;
    }
}
