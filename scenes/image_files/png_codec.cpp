#include "scenes/image_files/png_codec.h"

#include "scenes/image_files/declared_size.h"

#include <algorithm>
#include <cstring>
#include <limits>
#include <new>
#include <optional>
#include <string>

// stb_image: only the formats it is used for, only from memory, with its own size limit set to
// the one rasterkit accepts (stb checks it before allocating).
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#define STBI_ONLY_BMP
#define STBI_ONLY_GIF
#define STBI_NO_STDIO
#define STBI_FAILURE_USERMSG  // "Corrupt PNG" rather than "bad IHDR len"
#define STBI_MAX_DIMENSIONS 16384
// stb's internal consistency asserts are off in every build, as in the release build (NDEBUG):
// a corrupt file must end in a decode error, not an abort. Memory errors are still caught by the
// sanitizers. (JPEG is not read by stb: jpeg_codec.h says why.)
#define STBI_ASSERT(x) ((void)0)
#include <stb/stb_image.h>

#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STBI_WRITE_NO_STDIO
#include <stb/stb_image_write.h>

namespace rk {

namespace {

// stb_image_write calls this with each piece of the encoded file; a failed allocation is
// remembered (an exception must not cross stb's C frames, which would leak its buffers).
struct PngSink {
    std::vector<std::uint8_t> bytes;
    bool out_of_memory = false;
};

void append_to_sink(void* context, void* data, int size) {
    auto* sink = static_cast<PngSink*>(context);
    if (sink->out_of_memory || size <= 0) return;
    try {
        const auto* p = static_cast<const std::uint8_t*>(data);
        sink->bytes.insert(sink->bytes.end(), p, p + size);
    } catch (const std::bad_alloc&) {
        sink->out_of_memory = true;
    }
}

bool starts_with(std::span<const std::uint8_t> b, std::initializer_list<std::uint8_t> magic) {
    return b.size() >= magic.size() && std::equal(magic.begin(), magic.end(), b.begin());
}

// stb_image makes room for a PNG's IDAT chunk as its length field declares — up to 2³¹ − 1
// bytes — before it reads the data, so a 50-byte file declaring a 1.9 GB chunk costs a 2 GB
// allocation (5 to 24 s under AddressSanitizer; found by fuzz_image). A chunk is its 4-byte
// length, 4-byte type, the data and a 4-byte CRC (PNG §5.3): every chunk up to IEND must fit
// in the file, or stb fails anyway once it runs out of data — reading zeros past the end as a
// chunk of type 0, "unknown PNG chunk type", which blames the file's content for its being cut
// short. Returns why the chunks do not fit the file, or nothing.
std::optional<std::string> png_chunks_problem(std::span<const std::uint8_t> b) {
    std::size_t i = 8;  // after the signature
    while (i + 8 <= b.size()) {
        const std::size_t length = std::size_t(b[i]) << 24 | std::size_t(b[i + 1]) << 16 |
                                   std::size_t(b[i + 2]) << 8 | std::size_t(b[i + 3]);
        if (length > b.size() - i - 8)
            return "a chunk declares " + std::to_string(std::max<std::size_t>(length, 1)) +
                   " bytes, more than the file holds";
        if (b[i + 4] == 'I' && b[i + 5] == 'E' && b[i + 6] == 'N' && b[i + 7] == 'D') return std::nullopt;
        i += 12 + length;
    }
    return std::string("the file ends before its IEND chunk: it is truncated");
}

// stb_image appends each IDAT chunk to its buffer with memcpy; for an empty first IDAT that is
// memcpy(nullptr, p, 0), undefined behaviour although nothing is copied (found by fuzz_image under
// UBSan, stb_image.h:1663). An empty IDAT adds nothing (PNG §10.1: the compressed stream is the
// concatenation of all IDAT chunks' data), so such chunks are left out of a copy of the file that
// stb reads instead. Returns false, leaving `out` alone, when the file has none. Runs after
// png_chunks_problem, so every chunk up to IEND lies within the file.
bool drop_empty_idat(std::span<const std::uint8_t> b, std::vector<std::uint8_t>& out) {
    const auto length_at = [&](std::size_t i) {
        return std::size_t(b[i]) << 24 | std::size_t(b[i + 1]) << 16 | std::size_t(b[i + 2]) << 8 | std::size_t(b[i + 3]);
    };
    const auto is_type = [&](std::size_t i, const char* t) { return std::memcmp(&b[i + 4], t, 4) == 0; };
    bool any = false;
    for (std::size_t i = 8; i + 8 <= b.size() && !is_type(i, "IEND"); i += 12 + length_at(i))
        any |= length_at(i) == 0 && is_type(i, "IDAT");
    if (!any) return false;
    out.assign(b.begin(), b.begin() + 8);
    std::size_t i = 8;
    for (; i + 8 <= b.size() && !is_type(i, "IEND"); i += 12 + length_at(i)) {
        const std::size_t end = std::min(b.size(), i + 12 + length_at(i));
        if (!(length_at(i) == 0 && is_type(i, "IDAT"))) out.insert(out.end(), b.begin() + i, b.begin() + end);
    }
    if (i < b.size()) out.insert(out.end(), b.begin() + i, b.end());  // IEND and what follows
    return true;
}

}  // namespace

std::vector<std::uint8_t> encode_png(int width, int height, int channels, const std::uint8_t* pixels) {
    PngSink sink;
    stbi_write_png_compression_level = png_compression_level;
    stbi_write_force_png_filter = png_filter;
    const int ok = stbi_write_png_to_func(append_to_sink, &sink, width, height, channels, pixels, width * channels);
    // stb returns 0 only when its own malloc failed.
    if (!ok || sink.out_of_memory) throw std::bad_alloc();
    return std::move(sink.bytes);
}

bool stb_reads(std::span<const std::uint8_t> b) {
    return starts_with(b, {0x89, 0x50, 0x4E, 0x47, 0x0D, 0x0A, 0x1A, 0x0A}) || starts_with(b, {'B', 'M'}) || starts_with(b, {'G', 'I', 'F', '8'});
}

bool decode_with_stb(std::span<const std::uint8_t> encoded, DecodedImage& out, std::string& error) {
    if (encoded.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
        error = "the image is larger than 2 GiB";
        return false;
    }
    if (starts_with(encoded, {0x89, 'P'})) {
        if (const std::optional<std::string> problem = png_chunks_problem(encoded)) {
            error = "cannot decode the image: Corrupt PNG (" + *problem + ")";
            return false;
        }
    }
    std::vector<std::uint8_t> without_empty_idat;
    if (starts_with(encoded, {0x89, 'P'}) && drop_empty_idat(encoded, without_empty_idat)) encoded = without_empty_idat;
    const auto* data = encoded.data();
    const int size = static_cast<int>(encoded.size());
    int w = 0, h = 0, channels_in_file = 0;
    // A header declaring more pixels than the file can encode is refused before the decoder
    // allocates and fills them (declared_size.h).
    // A header stb cannot read is refused here rather than left to the decoder: stb's BMP reader
    // reports no size for some truncated headers yet decodes the image they declare (a 31-byte
    // BMP declaring 12801 × 11541, found by fuzz_image: 10 s and 1.3 GB under ASan), which would
    // pass by the bound below.
    if (!stbi_info_from_memory(data, size, &w, &h, &channels_in_file) || w <= 0 || h <= 0) {
        std::string why = stbi_failure_reason() ? stbi_failure_reason() : "unreadable header";
        for (char& c : why)
            if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
        error = "cannot decode the image: " + why;
        return false;
    }
    {
        const EncodedFormat format = starts_with(encoded, {0x89, 'P'}) ? EncodedFormat::png
                                     : starts_with(encoded, {'G', 'I'}) ? EncodedFormat::gif
                                                                        : EncodedFormat::bmp;
        const std::uint64_t pixels = std::uint64_t(w) * std::uint64_t(h);
        if (pixels > max_encodable_pixels(format, encoded.size())) {
            static constexpr const char* names[] = {"PNG", "JPEG", "GIF", "BMP"};
            error = "cannot decode the image: its header declares " + std::to_string(w) + "x" + std::to_string(h) +
                    " pixels, more than a " + names[static_cast<int>(format)] + " file of " +
                    std::to_string(encoded.size()) + " bytes can hold";
            return false;
        }
    }
    const bool sixteen = stbi_is_16_bit_from_memory(data, size);
    void* pixels = sixteen ? static_cast<void*>(stbi_load_16_from_memory(data, size, &w, &h, &channels_in_file, 4))
                           : static_cast<void*>(stbi_load_from_memory(data, size, &w, &h, &channels_in_file, 4));
    if (!pixels) {
        // Without STBI_FAILURE_USERMSG, stb puts the raw bytes of an unknown chunk's type into
        // its message (a newline, a NUL — found by fuzzing): a message is kept printable anyway.
        std::string why = stbi_failure_reason() ? stbi_failure_reason() : "unknown error";
        for (char& c : why)
            if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
        error = "cannot decode the image: " + why;
        return false;
    }
    if (w <= 0 || h <= 0 || w > max_decoded_side || h > max_decoded_side) {
        stbi_image_free(pixels);
        error = "unsupported image size " + std::to_string(w) + "x" + std::to_string(h);
        return false;
    }
    try {
        const std::size_t n = std::size_t(w) * std::size_t(h) * 4;
        out.width = w;
        out.height = h;
        out.rgba8.resize(n);
        if (sixteen) {
            // To nearest: (v·255 + 32767) / 65535, the rounding of a UNORM16 → UNORM8 conversion.
            const auto* p16 = static_cast<const std::uint16_t*>(pixels);
            for (std::size_t i = 0; i < n; ++i)
                out.rgba8[i] = static_cast<std::uint8_t>((std::uint32_t(p16[i]) * 255u + 32767u) / 65535u);
        } else {
            std::memcpy(out.rgba8.data(), pixels, n);
        }
    } catch (...) {
        stbi_image_free(pixels);
        throw;
    }
    stbi_image_free(pixels);
    return true;
}

}  // namespace rk
