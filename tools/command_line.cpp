#include "tools/command_line.h"

#include "tools/output/whole_files.h"
#include "tools/cli_errors.h"
#include "tools/flag_suggestion.h"
#include "tools/rasterkit_main.h"

#include "scenes/model/model.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <new>
#include <sys/stat.h>
#include <unistd.h>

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

// Every message is one line: a flag value or a path it quotes may hold a newline or another
// control character (found by tests/fuzz/fuzz_cli), so the whole message goes through the
// function that keeps model files' messages on one line.
std::string one_line(const std::string& message) { return detail::one_line(message, 2000); }

}  // namespace

void check_standard_output() {
    errno = 0;
    std::cout.flush();  // (synchronised with stdio: a flush of stdout, which sets errno if it fails)
    int err = errno;
    const bool flushed = std::fflush(stdout) == 0;
    if (err == 0) err = errno;
    if (flushed && !std::ferror(stdout) && std::cout.good()) return;
    // A write that failed before (a buffer filled mid-command) left no errno: a closed stdout
    // still tells why.
    struct stat st {};
    if (err == 0 && ::fstat(STDOUT_FILENO, &st) != 0) err = errno;
    throw std::runtime_error(std::string("standard output: cannot write: ") +
                             (err != 0 ? std::strerror(err) : "write error"));
}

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
    compare = add_compare_command(app, compare_args);
}

std::optional<int> parse_command_line(CommandLine& cl, int argc, const char* const* argv, std::ostream& out,
                                      std::ostream& err) {
    if (argc <= 1) {
        err << "rasterkit: a command is needed: render, scenes, figures, info, matrices, compare or bench (see rasterkit --help)\n";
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
            err << one_line(*unknown) << "\n";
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
        if (*cl.compare) run_compare(cl.compare_args);
        check_standard_output();
        return exit_success;
    } catch (const UsageError& e) {
        err << "rasterkit: " << one_line(e.what()) << "\n";
        return exit_usage_error;
    } catch (const std::bad_alloc&) {
        err << "rasterkit: out of memory (a smaller --size may fit)\n";
        return exit_io_error;
    } catch (const std::exception& e) {
        // rk::ModelError, image output errors: what() is "<file>: <what is wrong>".
        err << "rasterkit: " << one_line(e.what()) << "\n";
        return exit_io_error;
    }
}

int rasterkit_main(int argc, char** argv) {
    remove_temporaries_on_interrupt();
    CommandLine cl;
    if (const std::optional<int> done = parse_command_line(cl, argc, argv, std::cout, std::cerr)) {
        if (*done != exit_success) return *done;
        try {  // --help, --version: their text was asked for
            check_standard_output();
        } catch (const std::runtime_error& e) {
            std::cerr << "rasterkit: " << e.what() << "\n";
            return exit_io_error;
        }
        return *done;
    }
    return run_command_line(cl, std::cerr);
}

}  // namespace rk::cli
