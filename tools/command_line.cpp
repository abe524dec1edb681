#include "tools/command_line.h"

#include "scenes/image_files/whole_files.h"
#include "tools/cli_errors.h"
#include "tools/flag_suggestion.h"
#include "tools/rasterkit_main.h"

#include <iostream>

#include <new>

namespace rk::cli {

namespace {

const char* const main_footer = R"(
Examples:
  rasterkit render --out out/default.png --out out/default.exr
  rasterkit render --model model.glb --stage --size 1280x720 --out model.png
  rasterkit info model.glb
  rasterkit scenes
  rasterkit bench --only W1,W4
Run `rasterkit COMMAND --help` for a command's flags. Exit status: 0 success, 1 input/output
error, 2 usage error, 128+N stopped by signal N; errors are one line on stderr.
Guide: docs/command-line.md)";

// The name of the command a parse error belongs to, for "rasterkit render: ..." messages.
std::string command_name(const CLI::App& app) {
    for (const CLI::App* sub : app.get_subcommands()) return "rasterkit " + sub->get_name();
    return "rasterkit";
}

// CLI11's messages quote the arguments as given, and an argument may hold a newline or another
// control character: the message stays one line (found by tests/fuzz/fuzz_cli).
std::string one_line(std::string s) {
    for (char& c : s)
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
    return s;
}

}  // namespace

CommandLine::CommandLine() {
    app.footer(main_footer);
    app.require_subcommand(1);
    app.set_version_flag("--version", "rasterkit 0.1");
    render = add_render_command(app, render_args);
    scenes = add_scenes_command(app);
    figures = add_figures_command(app, figures_args);
    info = add_info_command(app, info_args);
    bench = add_bench_command(app, bench_args);
    matrices = add_matrices_command(app, matrices_args);
}

std::optional<int> parse_command_line(CommandLine& cl, int argc, const char* const* argv, std::ostream& out,
                                      std::ostream& err) {
    if (argc <= 1) {
        err << "rasterkit: a command is needed: render, scenes, figures, info, matrices or bench (see rasterkit --help)\n";
        return exit_usage_error;
    }
    try {
        cl.app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return cl.app.exit(e, out, err);  // --help: the help text on stdout, exit 0
    } catch (const CLI::CallForAllHelp& e) {
        return cl.app.exit(e, out, err);
    } catch (const CLI::CallForVersion& e) {
        return cl.app.exit(e, out, err);
    } catch (const CLI::ParseError& e) {
        // A typo in a flag's name explains most other parse errors ("--ot x.png" → "--out is
        // required"): it is reported first.
        if (const std::optional<std::string> unknown = find_unknown_argument(cl.app, argc, argv)) {
            err << *unknown << "\n";
        } else {
            const std::string where = command_name(cl.app);
            err << where << ": " << one_line(e.what()) << " (see " << where << " --help)\n";
        }
        return exit_usage_error;
    }
    return std::nullopt;
}

int run_command_line(const CommandLine& cl, std::ostream& err) {
    try {
        if (*cl.render) run_render(cl.render_args);
        if (*cl.scenes) run_scenes();
        if (*cl.figures) run_figures(cl.figures_args);
        if (*cl.info) run_info(cl.info_args);
        if (*cl.bench) run_bench(cl.bench_args);
        if (*cl.matrices) run_matrices(cl.matrices_args);
        return exit_success;
    } catch (const UsageError& e) {
        err << "rasterkit: " << e.what() << "\n";
        return exit_usage_error;
    } catch (const std::bad_alloc&) {
        err << "rasterkit: out of memory (a smaller --size may fit)\n";
        return exit_io_error;
    } catch (const std::exception& e) {
        // rk::ModelError, image output errors: what() is "<file>: <what is wrong>".
        err << "rasterkit: " << e.what() << "\n";
        return exit_io_error;
    }
}

int rasterkit_main(int argc, char** argv) {
    remove_temporaries_on_interrupt();
    CommandLine cl;
    if (const std::optional<int> done = parse_command_line(cl, argc, argv, std::cout, std::cerr)) return *done;
    return run_command_line(cl, std::cerr);
}

}  // namespace rk::cli
