#include "tools/stats_report.h"

#include <cstdio>

namespace rk::cli {

namespace {

void print_row(const char* name, const PassStats& s) {
    std::fprintf(stderr, "  %-13s %10llu %9llu %9llu %11llu %9llu %4u %11llu %10llu %10llu  %9.2f %9.2f\n", name,
                 (unsigned long long)s.triangles_submitted, (unsigned long long)s.triangles_dropped,
                 (unsigned long long)s.triangles_culled, (unsigned long long)s.triangles_rasterized,
                 (unsigned long long)s.triangles_clipped, s.samples, (unsigned long long)s.fragments_shaded,
                 (unsigned long long)s.fragments_depth_rejected, (unsigned long long)s.fragments_written,
                 s.geometry_ms, s.raster_ms);
}

}  // namespace

void print_stats(const std::string& title, const std::vector<PassReport>& passes, const StepTimes& times) {
    std::fprintf(stderr, "%s\n", title.c_str());
    std::fprintf(stderr, "  %-13s %10s %9s %9s %11s %9s %4s %11s %10s %10s  %9s %9s\n", "pass", "triangles", "dropped",
                 "culled", "rasterized", "clipped", "spp", "shaded px", "depth-rej", "written", "geom ms",
                 "raster ms");
    PassStats total;
    for (const PassReport& p : passes) {
        print_row(p.name.c_str(), p.stats);
        total += p.stats;
    }
    if (passes.size() > 1) print_row("total", total);
    if (times.environment_ms > 0.0)
        std::fprintf(stderr, "  %-13s %*s%9.2f\n", times.environment_cached ? "env cached" : "env prefilter", 107, "",
                     times.environment_ms);
    std::fprintf(stderr,
                 "  triangles = dropped + culled + rasterized (dropped: outside the view, zero area or no sample "
                 "covered); clipped: those the clipper cut\n"
                 "  shaded px: fragment shader invocations, one per covered pixel; depth-rej and written count "
                 "samples, spp per pixel\n");
    if (total.draws_general_blend)
        std::fprintf(stderr, "  %llu draws took the general blend path (no fast path compiled for their shader and state)\n",
                     (unsigned long long)total.draws_general_blend);
    std::fprintf(stderr, "  time: load %.1f ms, environment %s %.1f ms, render %.1f ms, write %.1f ms\n", times.load_ms,
                 times.environment_cached ? "from the cache" : "prefilter", times.environment_ms, times.render_ms,
                 times.write_ms);
}

}  // namespace rk::cli
