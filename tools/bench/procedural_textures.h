// The procedural textures of the benchmark workloads W5 and W6 (docs/performance.md): 256×256
// RGBA8 images made of tileable value-noise fBm with float32 + − × ÷ only (every operation rounded,
// no contraction), so they have the same bytes as the OpenGL reference benchmark's, which their
// FNV-1a checksums confirm; each level below the base is the 2×2 box filter of the one above in
// integers, (a + b + c + d + 2) >> 2 per channel, as the reference uploads them (not
// raster/texture.h's generate_mipmaps, which averages float texels and so keeps fractions the
// 8-bit levels round away).
#pragma once

#include "raster/texture.h"

#include <cstdint>
#include <vector>

namespace rk::bench {

// The top 24 bits of the lowbias32 hash of key (scenes/noise.h's hash_u32) as a float in [0, 1).
float hash_f01(std::uint32_t key);

// Tileable value noise over a P × P lattice (P a power of two ≤ 256): lattice value
// hash_f01(seed·65536 + iy·256 + ix), ix and iy mod P, smoothstep-weighted bilinear interpolation.
float value_noise(float u, float v, int period, std::uint32_t seed);

struct Octave {
    int period;
    float amplitude;
    std::uint32_t seed;
};
// fBm at texel (x, y) of a 256² texture: Σ amplitude · value_noise((x + ½)·P/256, (y + ½)·P/256).
float fbm_texel(int x, int y, const std::vector<Octave>& octaves);

// An 8-bit RGBA mip chain: levels[l] is (256 >> l)² texels, row-major, row 0 at t ≈ 0.
struct MipChain8 {
    std::vector<std::vector<std::uint8_t>> levels;
    int size(std::size_t level) const { return procedural_texture_size >> level; }
    static constexpr int procedural_texture_size = 256, level_count = 9;
};
// Appends levels 1..8 to a chain holding level 0, each the integer box filter of the one above.
void build_box_mips(MipChain8& chain);
// 32-bit FNV-1a over the bytes of every level, level 0 first.
std::uint32_t fnv1a(const MipChain8& chain);
// The chain as an RGBA32F texture: each byte b becomes b / 255 (unorm8), every level kept.
Texture2D<glm::vec4> to_texture(const MipChain8& chain);

// W5's smoke/fire puff, premultiplied: alpha = (1 − r²)² (0.3 + 0.7 n), rgb = alpha (0.7 + 0.3 n).
MipChain8 puff_texture();

// W6's opaque tileable albedo textures: rgb = base · (lo + span · n), alpha 1.
enum class Albedo { grass, rock, sand };
MipChain8 albedo_texture(Albedo which);

}  // namespace rk::bench
