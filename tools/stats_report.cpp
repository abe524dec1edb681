#include "tools/stats_report.h"

#include <cstdio>

namespace rk::cli {

namespace {

void print_row(const char* name, const PassStats& s) {
    std::fprintf(stderr, "  %-13s %10llu %9llu %9llu %11llu  %11llu %10llu %10llu  %9.2f %9.2f\n", name,
                 (unsigned long long)s.triangles_submitted, (unsigned long long)s.triangles_clipped,
                 (unsigned long long)s.triangles_culled, (unsigned long long)s.triangles_rasterized,
                 (unsigned long long)s.fragments_shaded, (unsigned long long)s.fragments_depth_rejected,
                 (unsigned long long)s.fragments_written, s.geometry_ms, s.raster_ms);
}

}  // namespace

void print_stats(const std::string& title, const std::vector<PassReport>& passes, const StepTimes& times) {
    std::fprintf(stderr, "%s\n", title.c_str());
    std::fprintf(stderr, "  %-13s %10s %9s %9s %11s  %11s %10s %10s  %9s %9s\n", "pass", "triangles", "clipped", "culled",
                 "rasterized", "fragments", "depth-rej", "written", "geom ms", "raster ms");
    PassStats total;
    for (const PassReport& p : passes) {
        print_row(p.name.c_str(), p.stats);
        total += p.stats;
    }
    if (passes.size() > 1) print_row("total", total);
    if (total.draws_general_blend)
        std::fprintf(stderr, "  %llu draws took the general blend path (no fast path compiled for their shader and state)\n",
                     (unsigned long long)total.draws_general_blend);
    std::fprintf(stderr, "  time: load %.1f ms, render %.1f ms, write %.1f ms\n", times.load_ms, times.render_ms,
                 times.write_ms);
}

}  // namespace rk::cli
