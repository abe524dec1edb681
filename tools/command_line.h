// The command line as a value: every command's flags registered with CLI11, parsed, and run.
// main() is these three steps; the argument-parser fuzz target (tests/fuzz) drives the first two.
#pragma once

#include "tools/commands.h"

#include <CLI/CLI.hpp>

#include <optional>
#include <ostream>

namespace rk::cli {

struct CommandLine {
    CLI::App app{"rasterkit — a CPU rasterizer that follows OpenGL 4.5's conventions", "rasterkit"};
    RenderArgs render_args;
    FiguresArgs figures_args;
    InfoArgs info_args;
    BenchArgs bench_args;
    MatricesArgs matrices_args;
    CompareArgs compare_args;
    CLI::App* render = nullptr;
    CLI::App* scenes = nullptr;
    CLI::App* figures = nullptr;
    CLI::App* info = nullptr;
    CLI::App* bench = nullptr;
    CLI::App* matrices = nullptr;
    CLI::App* compare = nullptr;

    CommandLine();
    CommandLine(const CommandLine&) = delete;
    CommandLine& operator=(const CommandLine&) = delete;
};

// Parses argv. Returns the exit status when the process is done (help or version printed on
// `out`: 0; a usage error printed as one line on `err`: 2), or nothing when a command is to run.
// An unknown flag or command is reported first, with the closest valid name.
std::optional<int> parse_command_line(CommandLine& cl, int argc, const char* const* argv, std::ostream& out,
                                      std::ostream& err);

// Runs the parsed command; returns its exit status (errors printed as one line on `err`).
int run_command_line(const CommandLine& cl, std::ostream& err);

}  // namespace rk::cli
