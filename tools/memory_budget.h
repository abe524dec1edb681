// Refusing a frame that would not fit in memory — with a message naming the size needed —
// instead of being killed by the kernel's out-of-memory killer halfway through a render.
#pragma once

#include <cstdint>
#include <string>

namespace rk::cli {

// The bytes a frame of width × height needs while it is rendered and written, per pixel:
// colour RGBA32F (16 B) + depth (4 B) + 4 B per AOV channel, plus what the writers hold:
// 3 B (PNG rows) or 4 B per EXR channel (interleaved floats), and the encoded file, at most
// as large as those. Measured peaks (docs/robustness.md) stay below this estimate + 64 MiB.
std::uint64_t frame_bytes(int width, int height, int aov_channels, bool exr);

// What the process may still allocate: the smallest of the kernel's MemAvailable
// (/proc/meminfo), the cgroup's memory.max − memory.current (cgroup v2), and the address-space
// limit (RLIMIT_AS, `ulimit -v`) minus what is mapped already. 0 if none is known.
std::uint64_t available_bytes();

// Throws std::runtime_error "--size WxH: the frame needs about N GiB of memory, but only M GiB
// are available" when `needed` exceeds `available` (0 = unknown: no check).
void check_fits(const std::string& size_text, std::uint64_t needed, std::uint64_t available);

}  // namespace rk::cli
