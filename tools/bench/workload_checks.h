// How the benchmark workloads compare a frame with the OpenGL reference benchmark's check values
// (bench/workloads.h): fragment counts exactly, mean colours and depths to the printed digits;
// and the render states they share.
#pragma once

#include "pipeline/render_pass.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <functional>
#include <initializer_list>
#include <string>
#include <type_traits>

namespace rk::bench {

// The reference's check values are printed with 5 decimals (depth with 6): a mean matches when
// it rounds to the same printed value, i.e. lies within half a unit of the last printed digit.
inline constexpr double mean_tolerance = 0.5e-5;
inline constexpr double depth_mean_tolerance = 0.5e-6;

// The per-channel mean of an image (RGBA8 texels as byte / 255).
template <class Texel>
glm::dvec4 mean_of(const Image2D<Texel>& image) {
    glm::dvec4 sum(0.0);
    for (const Texel& t : image.texels) {
        if constexpr (std::is_same_v<Texel, Rgba8>)
            sum += glm::dvec4(t.r, t.g, t.b, t.a) / 255.0;
        else
            sum += glm::dvec4(t);
    }
    return sum / double(image.texels.size());
}

// Empty when `mean` matches the reference's printed `want` (within `extra` more), else what differs.
std::string check_mean(const char* what, const glm::dvec4& mean, const glm::dvec4& want, double extra = 0.0);
// Likewise for a depth image's mean, printed with 6 decimals.
std::string check_depth_mean(const char* what, const Image2D<float>& depth, double want);
// Empty when equal (or within `tolerance`), else what differs.
std::string check_count(const char* what, std::uint64_t got, std::uint64_t want, std::uint64_t tolerance = 0);
// Empty when a texture's FNV-1a checksum is the reference's, else what differs.
std::string check_checksum(const char* what, std::uint32_t got, std::uint32_t want);
// Runs the checks in order and returns the first failure.
std::string first_failure(std::initializer_list<std::string> results);

// The counters of one frame.
PassStats frame_stats(RenderPass& pass, const std::function<void()>& frame);

// The render states the workloads share: depth test LESS with writes; blending
// dst = src + dst·(1 − src.a) (ONE, ONE_MINUS_SRC_ALPHA for colour and alpha, depth test off).
RenderState depth_less();
RenderState premultiplied_over();

}  // namespace rk::bench
