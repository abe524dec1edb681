// PNG in memory: encoding with stb_image_write and decoding (with BMP and GIF, the formats
// stb_image reads from a few hundred lines of code) with stb_image. Neither touches the
// file system: the bytes go to and come from memory, so that writing is checked in one place
// (whole_files.h) and a decoder's complaint becomes a one-line message instead of text on stderr.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace rk {

// How PNGs are compressed, chosen so that writing a frame costs less than rendering it. CPU ms
// to encode a 4096² frame (min of 3, stb_image_write, this 2-core machine under load):
//                          basic scene           fireplace scene
//   adaptive filter, 8     1169 ms  553,601 B    1361 ms  3,506,657 B   (stb's default)
//   adaptive filter, 5     1012 ms  553,984 B    1260 ms  3,589,148 B
//   Paeth filter, 5         770 ms  559,544 B     953 ms  3,600,609 B
//   Sub filter, 5           620 ms  556,404 B     848 ms  3,775,922 B   (chosen)
// stb raises any level below 5 to 5; trying all five filters on every row is what costs most.
// Rendering the basic scene at 4096² takes about 900 ms.
inline constexpr int png_compression_level = 5;
inline constexpr int png_filter = 1;  // PNG filter type 1, "Sub" (PNG spec §9.2)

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

// True if `encoded` starts with the signature of PNG, BMP or GIF.
bool stb_reads(std::span<const std::uint8_t> encoded);

// Decodes PNG, BMP or GIF (its first frame). 16-bit PNG channels are rounded to 8 bits
// (v·255/65535, to nearest). Grey is replicated to RGB; a missing alpha is 255. Returns false
// with a one-line reason.
bool decode_with_stb(std::span<const std::uint8_t> encoded, DecodedImage& out, std::string& error);

}  // namespace rk
