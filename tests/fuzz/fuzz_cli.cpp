// Fuzz target: the command line's argument parser. The input is split at NUL bytes into up to
// 24 arguments after "rasterkit"; they are parsed as the executable parses them (help and
// errors go to a discarded stream), and a parsed render command's flag values go through the
// value parsers. Nothing is rendered or written.
#include "tools/cli_errors.h"
#include "tools/cli_options.h"
#include "tools/command_line.h"

#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::vector<std::string> args{"rasterkit"};
    std::string current;
    for (std::size_t i = 0; i < size && args.size() < 25; ++i) {
        if (data[i] == 0) {
            args.push_back(current);
            current.clear();
        } else {
            current += static_cast<char>(data[i]);
        }
    }
    if (args.size() < 25) args.push_back(current);
    std::vector<const char*> argv;
    for (const std::string& a : args) argv.push_back(a.c_str());

    rk::cli::CommandLine cl;
    std::ostringstream out, err;
    const auto done = rk::cli::parse_command_line(cl, int(argv.size()), argv.data(), out, err);
    if (done) {
        // A usage error is exactly one line.
        const std::string e = err.str();
        if (*done != 0 && (e.empty() || e.find('\n') != e.size() - 1)) __builtin_trap();
        return 0;
    }
    if (!*cl.render) return 0;
    const rk::cli::RenderArgs& a = cl.render_args;
    try {
        if (!a.size.empty()) rk::cli::parse_size(a.size);
        if (!a.frames.empty()) rk::cli::parse_frame_list(a.frames);
        rk::cli::split_list(a.aov);
        if (!a.camera.eye.empty()) rk::cli::parse_vec3("--eye", a.camera.eye);
        for (const std::string& o : a.outputs)
            if (rk::cli::has_frame_pattern(o)) rk::cli::expand_frame_pattern(o, 123456);
    } catch (const rk::cli::UsageError&) {
    }
    return 0;
}
