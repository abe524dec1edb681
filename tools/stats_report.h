// --stats: what each pass of a frame did, stage by stage, and where the time went — printed to
// stderr as a table (stdout stays free for a command's real output).
#pragma once

#include "scenes/scene.h"  // PassReport

#include <string>
#include <vector>

namespace rk::cli {

// Wall-clock times of the command's own steps, in milliseconds.
struct StepTimes {
    double load_ms = 0.0;         // reading and preparing the model (0 for built-in scenes)
    double environment_ms = 0.0;  // prefiltering a model's environment (first frame only)
    bool environment_cached = false;  // environment_ms read it from the cache instead
    double render_ms = 0.0;  // all passes of the frame
    double write_ms = 0.0;   // encoding and writing the files
};

// `title` heads the table (e.g. "frame 3, t = 0.125 s").
void print_stats(const std::string& title, const std::vector<PassReport>& passes, const StepTimes& times);

}  // namespace rk::cli
