// PNG in memory: encoding with stb_image_write and decoding (with JPEG, BMP and GIF, the
// formats stb_image reads from a few hundred lines of code) with stb_image. Neither touches the
// file system: the bytes go to and come from memory, so that writing is checked in one place
// (whole_files.h) and a decoder's complaint becomes a one-line message instead of text on stderr.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace rk {

// zlib level of written PNGs. Measured on a 4096² frame of the basic scene: level 8 (stb's
// default) took 1.16 s to write, more than the 0.9 s of rendering it; see docs/robustness.md
// for the table behind this choice.
inline constexpr int png_compression_level = 2;

// 8-bit PNG of `channels` (1 grey, 3 RGB, 4 RGBA) interleaved channels, rows top first.
// Throws std::bad_alloc when the encoder runs out of memory.
std::vector<std::uint8_t> encode_png(int width, int height, int channels, const std::uint8_t* pixels);

// A decoded image: 8-bit RGBA, straight alpha, rows top first as stored in the file.
struct DecodedImage {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba8;
};

// The largest side of an image that is decoded (16384² RGBA8 is already 1 GiB; anything
// larger is a corrupt header, not a texture).
inline constexpr int max_decoded_side = 16384;

// True if `encoded` starts with the signature of PNG, JPEG, BMP or GIF.
bool stb_reads(std::span<const std::uint8_t> encoded);

// Decodes PNG, JPEG, BMP or GIF (its first frame). 16-bit PNG channels are rounded to 8 bits
// (v·255/65535, to nearest). Grey is replicated to RGB; a missing alpha is 255. Returns false
// with a one-line reason.
bool decode_with_stb(std::span<const std::uint8_t> encoded, DecodedImage& out, std::string& error);

}  // namespace rk
