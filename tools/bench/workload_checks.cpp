#include "tools/bench/workload_checks.h"

#include <cmath>
#include <cstdio>

namespace rk::bench {

namespace {

std::string format_mean(const glm::dvec4& m) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "(%.5f, %.5f, %.5f, %.5f)", m.r, m.g, m.b, m.a);
    return buf;
}

}  // namespace

std::string check_mean(const char* what, const glm::dvec4& mean, const glm::dvec4& want, double extra) {
    for (int k = 0; k < 4; ++k)
        if (!(std::fabs(mean[k] - want[k]) <= mean_tolerance + extra))
            return std::string(what) + " mean " + format_mean(mean) + ", the reference has " + format_mean(want);
    return {};
}

std::string check_depth_mean(const char* what, const Image2D<float>& depth, double want) {
    const double mean = mean_of(depth).x;
    if (std::fabs(mean - want) <= depth_mean_tolerance) return {};
    char buf[128];
    std::snprintf(buf, sizeof buf, " mean depth %.6f, the reference has %.6f", mean, want);
    return what + std::string(buf);
}

std::string check_count(const char* what, std::uint64_t got, std::uint64_t want, std::uint64_t tolerance) {
    if ((got > want ? got - want : want - got) <= tolerance) return {};
    std::string s = std::string(what) + " " + std::to_string(got) + ", the reference has " + std::to_string(want);
    if (tolerance > 0) s += " (± " + std::to_string(tolerance) + " allowed)";
    return s;
}

std::string check_checksum(const char* what, std::uint32_t got, std::uint32_t want) {
    if (got == want) return {};
    char buf[96];
    std::snprintf(buf, sizeof buf, " texture FNV-1a %08x, the reference has %08x", got, want);
    return what + std::string(buf);
}

std::string first_failure(std::initializer_list<std::string> results) {
    for (const std::string& r : results)
        if (!r.empty()) return r;
    return {};
}

PassStats frame_stats(RenderPass& pass, const std::function<void()>& frame) {
    const PassStats before = pass.stats();
    frame();
    PassStats s = pass.stats();
    s.fragments_shaded -= before.fragments_shaded;
    s.fragments_depth_rejected -= before.fragments_depth_rejected;
    s.fragments_written -= before.fragments_written;
    s.triangles_rasterized -= before.triangles_rasterized;
    return s;
}

RenderState depth_less() {
    RenderState s;
    s.depth.test = true;
    s.depth.func = CompareFunc::less;
    s.depth.write = true;
    return s;
}

RenderState premultiplied_over() {
    RenderState s;
    s.blend.enabled = true;
    s.blend.src_factor_rgb = s.blend.src_factor_alpha = BlendFactor::one;
    s.blend.dst_factor_rgb = s.blend.dst_factor_alpha = BlendFactor::one_minus_src_alpha;
    return s;
}

}  // namespace rk::bench
