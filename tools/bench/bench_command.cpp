// rasterkit bench: the benchmark workloads W0–W6 (tools/bench/workloads.h), the MSAA frames, the
// final frame of every built-in scene (tools/bench/scene_workloads.h) and, with --model, a model
// file's frame (tools/bench/bench_model.h), timed the way the
// OpenGL reference benchmark times them on llvmpipe — warm-up frames, then timed frames, the
// median, min and max wall time, the median process CPU time, throughput and page faults — and
// printed in its machine-readable RESULT format, so tools/bench_vs_glbench.sh can put the two
// side by side. A workload whose check values differ from the reference's fails the command.
#include "tools/bench/cpu_pairing.h"
#include "tools/bench/scene_workloads.h"
#include "tools/bench/workloads.h"
#include "tools/bench/bench_model.h"
#include "tools/bench/bench_msaa.h"
#include "tools/cli_errors.h"
#include "tools/cli_options.h"
#include "tools/commands.h"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace rk::cli {

namespace {

double wall_ms() {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

double cpu_ms() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) * 1e3 + double(t.tv_nsec) * 1e-6;
}

long minor_faults() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return u.ru_minflt;
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct Timing {
    double median_ms, min_ms, max_ms, cpu_ms, faults_per_frame;
};

Timing time_frames(const std::function<void()>& frame, int warmup, int frames) {
    for (int i = 0; i < warmup; ++i) frame();
    std::vector<double> wall, cpu;
    const long faults0 = minor_faults();
    for (int i = 0; i < frames; ++i) {
        const double c0 = cpu_ms(), t0 = wall_ms();
        frame();
        const double t1 = wall_ms(), c1 = cpu_ms();
        wall.push_back(t1 - t0);
        cpu.push_back(c1 - c0);
    }
    const long faults1 = minor_faults();
    return {median(wall), *std::min_element(wall.begin(), wall.end()), *std::max_element(wall.begin(), wall.end()),
            median(cpu), double(faults1 - faults0) / frames};
}

}  // namespace

CLI::App* add_bench_command(CLI::App& app, BenchArgs& a) {
    CLI::App* cmd = app.add_subcommand(
        "bench", "time the benchmark workloads W0-W6, MSAA, the scenes' final frames and a model's, and verify them");
    cmd->add_option("--threads", a.threads, "worker threads (default 0 = one per core)")->check(CLI::NonNegativeNumber);
    cmd->add_option("--only", a.only,
                    "comma-separated groups: W0,W1,W1_8,W1_general,W2,W3,W4,W5,W6,MSAA,CPU, scenes (all\n"
                    "built-in scenes) or one scene by name (basic, fireplace, shadow, landscape, raster-stages), model (default all)");
    cmd->add_option("--frames", a.frames, "timed frames per measurement (default 30)")->check(CLI::PositiveNumber);
    cmd->add_option("--warmup", a.warmup, "untimed frames first (default 3)")->check(CLI::NonNegativeNumber);
    cmd->add_option("--model", a.model,
                    "model file (.gltf, .glb, .obj) for the group model, framed and lit as\n"
                    "`render --model` does; without it that group is skipped")
        ->type_name("FILE");
    // Hidden (no group): the scene and model frames at one other size, so a test stays fast.
    cmd->add_option("--size", a.size, "scene and model frames at WIDTHxHEIGHT only")->group("");
    cmd->footer(
        "\nPrints one line per measurement and a machine-readable line\n"
        "RESULT,<id>,<threads>,<median_ms>,<min_ms>,<max_ms>,<cpu_ms>,<thr1>,<unit1>,<thr2>,<unit2>,<faults>\n"
        "Scene frames S_<scene>_<frame>_<512|1080> and model frames M_<file>_<512|1080> must equal the\n"
        "reference path's frame bit for bit. Exit status 1 when a check fails.");
    return cmd;
}

namespace {

bool selected(const std::vector<std::string>& only, const bench::WorkloadGroup& g) {
    return only.empty() || std::find(only.begin(), only.end(), g.name) != only.end() ||
           (!g.family.empty() && std::find(only.begin(), only.end(), g.family) != only.end());
}

}  // namespace

void run_bench(const BenchArgs& a) {
    const std::vector<std::string> only = split_list(a.only);
    std::vector<bench::FrameSize> sizes = bench::standard_frame_sizes();
    if (!a.size.empty()) {
        const auto [w, h] = parse_size(a.size);
        sizes = {bench::custom_frame_size(w, h)};
    }
    std::vector<bench::WorkloadGroup> groups = bench::bench_workloads();
    groups.push_back(msaa_workload_group());  // after the reference's W0–W6
    groups.push_back(bench::cpu_pairing_group());
    for (bench::WorkloadGroup& g : bench::scene_workload_groups(sizes)) groups.push_back(std::move(g));
    const bool model_wanted = only.empty() || std::find(only.begin(), only.end(), "model") != only.end();
    std::string names;
    for (const bench::WorkloadGroup& g : groups) {
        if (!g.family.empty() && names.find(", " + g.family) == std::string::npos) names += ", " + g.family;
        names += ", " + g.name;
    }
    names = names.substr(2) + ", model";
    for (const std::string& name : only)
        if (name != "model" && std::none_of(groups.begin(), groups.end(),
                                            [&](const auto& g) { return g.name == name || g.family == name; }))
            throw UsageError("bench: unknown workload '" + name + "' (workloads: " + names + ")");
    if (!a.model.empty()) {
        // Loaded before anything is timed: a missing or broken file fails at once.
        groups.push_back(model_workload_group(a.model, sizes));
    } else if (!only.empty() && model_wanted) {
        throw UsageError("bench: --only model needs --model FILE (e.g. tests/data/models/features.glb)");
    }
    const int threads = a.threads > 0 ? a.threads : std::max(1, int(std::thread::hardware_concurrency()));
    std::printf("rasterkit bench: threads = %d, frames = %d (median reported), warmup = %d\n", threads, a.frames,
                a.warmup);
    std::fflush(stdout);
    std::vector<std::string> failures;
    for (const bench::WorkloadGroup& g : groups) {
        if (!selected(only, g)) continue;
        for (bench::Measurement& m : g.make(threads)) {
            if (m.prepare) m.prepare(m);
            const Timing t = time_frames(m.frame, a.warmup, a.frames);
            const double thr1 = m.work1 / (t.median_ms * 1e-3), thr2 = m.work2 / (t.median_ms * 1e-3);
            const std::string check = m.check();
            std::printf("  %-28s median %9.3f ms  [min %9.3f max %9.3f]  cpu %9.3f ms/frame  %10.2f %s", m.id.c_str(),
                        t.median_ms, t.min_ms, t.max_ms, t.cpu_ms, thr1, m.unit1.c_str());
            if (m.work2 > 0) std::printf("  %10.2f %s", thr2, m.unit2.c_str());
            std::printf("  (%.0f page faults/frame)  check %s\n", t.faults_per_frame, check.empty() ? "ok" : "FAILED");
            std::printf("RESULT,%s,%d,%.4f,%.4f,%.4f,%.4f,%.3f,%s,%.3f,%s,%.1f\n", m.id.c_str(), threads, t.median_ms,
                        t.min_ms, t.max_ms, t.cpu_ms, thr1, m.unit1.c_str(), m.work2 > 0 ? thr2 : 0.0,
                        m.work2 > 0 ? m.unit2.c_str() : "-", t.faults_per_frame);
            std::fflush(stdout);
            if (!check.empty()) failures.push_back(m.id + ": " + check);
        }
    }
    if (a.model.empty() && model_wanted)
        std::printf(
            "  model: skipped (add --model FILE to time a model's frame, e.g. "
            "--model tests/data/models/features.glb)\n");
    if (!failures.empty()) {
        std::string all = failures.front();
        if (failures.size() > 1) all += " (and " + std::to_string(failures.size() - 1) + " more failed checks)";
        throw std::runtime_error("bench: check values differ: " + all);
    }
}

}  // namespace rk::cli
