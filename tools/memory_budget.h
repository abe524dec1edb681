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

// The address space the OpenImageIO module maps when it is loaded: its libraries (OpenImageIO
// and the 260 it links: OpenVDB, GDAL, ICU's data, codecs) take 0.43 GiB on Debian 12
// (docs/robustness.md), so 0.5 GiB with a margin. Under an address-space limit (`ulimit -v`)
// with less left, dlopen fails to map a library — or a library's initialiser crashes.
inline constexpr std::uint64_t oiio_module_address_space = 512ull << 20;

// RLIMIT_AS minus what is mapped already; 0 if there is no such limit.
std::uint64_t address_space_left();

// Throws std::runtime_error "<path>: <what> needs the OpenImageIO module, which maps about 512 MiB
// ..." when an address-space limit leaves less than oiio_module_address_space.
void check_module_fits(const std::string& path, const std::string& what, std::uint64_t left);

// Throws std::runtime_error "--size WxH: the frame needs about N GiB of memory, but only M GiB
// are available" when `needed` exceeds `available` (0 = unknown: no check).
void check_fits(const std::string& size_text, std::uint64_t needed, std::uint64_t available);

}  // namespace rk::cli
