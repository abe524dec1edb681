// How many pixels an image file of a given size can hold, per format: a bound on the work a
// decoder may be asked to do before it sees whether the data is there. A small file declaring
// a large image (a "decompression bomb") otherwise costs the whole declared image: stb_image
// allocates and fills it, and decodes a JPEG's missing entropy data as zeros, so a 300-byte
// JPEG header declaring 16384 × 16384 makes it run the inverse DCT 4 million times.
//
// Each bound is the best compression the format's coding allows, so every real file passes:
//   PNG   deflate codes at most 258 bytes with a 1-bit literal/length code and a 1-bit distance
//         code, so the inflated stream is at most 1032 × its size (RFC 1951 §3.2.5); each row
//         holds at least w/8 bytes (1-bit pixels) and a filter byte:  w·h ≤ 8 · 1032 · bytes.
//   JPEG  every 8 × 8 block of the full-resolution component has its DC difference coded by a
//         Huffman code of at least 1 bit (ITU T.81 §F.1.2.1; also in a progressive DC scan):
//         w·h / 64 ≤ 8 · bytes.
//   GIF   each LZW code adds at most one string to a table of 4096, one pixel longer than a
//         string already there, so no code stands for more than 4096 pixels; once codes are
//         that long they are 12 bits wide (a code's width grows with the table): at most 4096
//         pixels per 1.5 bytes, and stb fills the whole logical screen however small the first
//         frame is:  w·h ≤ 2731 · bytes.
//   BMP   stb reads uncompressed rows of at least 1 bit per pixel:  w·h ≤ 8 · bytes.
//   HDR   Radiance RGBE: a scanline is flat (4 bytes per pixel) or run-length coded per
//         component, where a run of at most 127 equal bytes takes 2 bytes: 4 · 2 bytes per 127
//         pixels (OpenImageIO's reader knows no older run coding):  w·h ≤ 16 · bytes.
//   EXR   the codec that compresses most is DWAA/DWAB's: one half-float DC value (2 bytes) per
//         8 × 8 block of a channel, deflated (≤ 1032:1, as PNG), the AC coefficients of a flat
//         block costing less (ZIP: 2 bytes per pixel deflated; RLE, PIZ, B44 compress less):
//         w·h ≤ 64 · 1032 / 2 · bytes = 33024 · bytes.
#pragma once

#include <cstddef>
#include <cstdint>

namespace rk {

enum class EncodedFormat : std::uint8_t { png, jpeg, gif, bmp, hdr, exr };

// The most pixels a `format` file of `bytes` bytes can encode (see above).
constexpr std::uint64_t max_encodable_pixels(EncodedFormat format, std::size_t bytes) {
    const auto n = static_cast<std::uint64_t>(bytes);
    switch (format) {
        case EncodedFormat::png: return 8u * 1032u * n;
        case EncodedFormat::jpeg: return 64u * 8u * n;
        case EncodedFormat::gif: return 2731u * n;
        case EncodedFormat::bmp: return 8u * n;
        case EncodedFormat::hdr: return 16u * n;
        case EncodedFormat::exr: return 33024u * n;
    }
    return 0;
}

}  // namespace rk
