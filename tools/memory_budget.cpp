#include "tools/memory_budget.h"

#include <cstdio>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>
#include <sys/resource.h>

namespace rk::cli {

namespace {

constexpr std::uint64_t unknown = std::numeric_limits<std::uint64_t>::max();
constexpr std::uint64_t slack = 64ull << 20;  // code, scene data, stacks

std::uint64_t read_number(const char* path) {
    std::ifstream in(path);
    std::string text;
    if (!(in >> text) || text == "max") return unknown;
    try {
        return std::stoull(text);
    } catch (const std::exception&) {
        return unknown;
    }
}

std::uint64_t meminfo_available() {
    std::ifstream in("/proc/meminfo");
    std::string key;
    std::uint64_t kib = 0;
    std::string unit;
    while (in >> key >> kib >> unit)
        if (key == "MemAvailable:") return kib * 1024;
    return unknown;
}

std::uint64_t mapped_bytes() {
    std::ifstream in("/proc/self/statm");
    std::uint64_t pages = 0;
    in >> pages;
    return pages * 4096;
}

std::string gib(std::uint64_t bytes) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f GiB", double(bytes) / double(1ull << 30));
    return buf;
}

}  // namespace

std::uint64_t frame_bytes(int width, int height, int aov_channels, bool exr) {
    const std::uint64_t pixels = std::uint64_t(width) * std::uint64_t(height);
    const std::uint64_t render = 16 + 4 + 4 * std::uint64_t(aov_channels);
    const std::uint64_t writer = exr ? 4 * (5 + std::uint64_t(aov_channels)) : 3;
    return pixels * (render + 2 * writer) + slack;
}

std::uint64_t address_space_left() {
    rlimit as{};
    if (::getrlimit(RLIMIT_AS, &as) != 0 || as.rlim_cur == RLIM_INFINITY) return 0;
    const std::uint64_t mapped = mapped_bytes();
    return as.rlim_cur > mapped ? as.rlim_cur - mapped : 1;  // 1: none left (0 means no limit)
}

std::uint64_t available_bytes() {
    std::uint64_t best = meminfo_available();
    const std::uint64_t max = read_number("/sys/fs/cgroup/memory.max");
    const std::uint64_t current = read_number("/sys/fs/cgroup/memory.current");
    if (max != unknown && current != unknown) best = std::min(best, max > current ? max - current : 0);
    if (const std::uint64_t left = address_space_left()) best = std::min(best, left);
    return best == unknown ? 0 : best;
}

void check_module_fits(const std::string& path, const std::string& what, std::uint64_t left) {
    if (left == 0 || left >= oiio_module_address_space) return;
    const auto mib = [](std::uint64_t bytes) { return std::to_string(bytes >> 20) + " MiB"; };
    throw std::runtime_error(path + ": " + what + " needs the OpenImageIO module, which maps about " +
                             mib(oiio_module_address_space) +
                             " of address space, but the memory limit (ulimit -v) leaves " + mib(left));
}

void check_fits(const std::string& size_text, std::uint64_t needed, std::uint64_t available) {
    if (available == 0 || needed <= available) return;
    throw std::runtime_error("--size " + size_text + ": the frame needs about " + gib(needed) +
                             " of memory, but only " + gib(available) + " are available");
}

}  // namespace rk::cli
