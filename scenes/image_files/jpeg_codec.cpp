#include "scenes/image_files/jpeg_codec.h"

#include "scenes/image_files/declared_size.h"

#include <csetjmp>
#include <cstdio>  // jpeglib.h needs FILE and size_t declared first
#include <cstring>
#include <limits>
#include <new>

#include <jpeglib.h>

namespace rk {

namespace {

// libjpeg reports errors through its error manager: error_exit must not return, so it jumps
// back to decode_jpeg's setjmp (no C++ object with a destructor lives between the two).
struct JpegErrors {
    jpeg_error_mgr pub;
    std::jmp_buf jump;
    char message[JMSG_LENGTH_MAX];
};

[[noreturn]] void fail(j_common_ptr cinfo) {
    auto* errors = reinterpret_cast<JpegErrors*>(cinfo->err);
    (*cinfo->err->format_message)(cinfo, errors->message);
    std::longjmp(errors->jump, 1);
}

// Every message of level −1 is a warning about corrupt data ("Premature end of JPEG file",
// "Corrupt JPEG data: bad Huffman code"): treated as an error. Trace messages (level ≥ 0) are
// dropped; nothing is printed.
void on_message(j_common_ptr cinfo, int level) {
    if (level < 0) fail(cinfo);
}

// A progressive JPEG may hold any number of scans, each a pass over the whole image; corrupt
// files with thousands of tiny scans take minutes (libjpeg-turbo's own fuzzers stop at 500, as
// TurboJPEG's scan limit does). Real encoders write about 10.
constexpr int max_scans = 500;

struct ScanLimit {
    jpeg_progress_mgr pub;
    JpegErrors* errors;
};

void count_scans(j_common_ptr cinfo) {
    const auto* d = reinterpret_cast<j_decompress_ptr>(cinfo);
    if (d->is_decompressor && d->input_scan_number > max_scans) {
        auto* errors = reinterpret_cast<ScanLimit*>(cinfo->progress)->errors;
        std::snprintf(errors->message, sizeof errors->message, "more than %d progressive scans", max_scans);
        std::longjmp(errors->jump, 1);
    }
}

// Adobe's CMYK JPEGs store inverted ink values (255 = no ink), which libjpeg returns as they
// are: R = C·K/255 for inverted C and K (rounded to nearest), likewise G from M and B from Y.
std::uint8_t ink(unsigned inverted_ink, unsigned inverted_black) {
    return static_cast<std::uint8_t>((inverted_ink * inverted_black + 127u) / 255u);
}

// The part that may jump back: only C objects and plain values here. Returns 0 on success,
// 1 when libjpeg failed (message in errors), 2 when the declared size is refused, 3 when the
// pixel buffer could not be allocated.
int decompress(jpeg_decompress_struct& cinfo, JpegErrors& errors, ScanLimit& scans, const std::uint8_t* data,
               unsigned long size, DecodedImage& out, std::uint64_t& declared_pixels) {
    if (setjmp(errors.jump)) return 1;
    jpeg_mem_src(&cinfo, data, size);
    jpeg_read_header(&cinfo, TRUE);
    declared_pixels = std::uint64_t(cinfo.image_width) * cinfo.image_height;
    if (cinfo.image_width > unsigned(max_decoded_side) || cinfo.image_height > unsigned(max_decoded_side) ||
        declared_pixels > max_encodable_pixels(EncodedFormat::jpeg, size))
        return 2;
    const bool cmyk = cinfo.num_components == 4;
    cinfo.out_color_space = cmyk ? JCS_CMYK : JCS_EXT_RGBA;
    cinfo.progress = &scans.pub;
    jpeg_start_decompress(&cinfo);
    const std::size_t w = cinfo.output_width, h = cinfo.output_height;
    // The buffer is sized before the first row is decoded; an allocation failure is returned,
    // not thrown, across libjpeg's frames.
    try {
        out.rgba8.assign(w * h * 4, 0);
    } catch (const std::bad_alloc&) {
        return 3;
    }
    out.width = static_cast<int>(w);
    out.height = static_cast<int>(h);
    while (cinfo.output_scanline < cinfo.output_height) {
        JSAMPROW row = out.rgba8.data() + std::size_t(cinfo.output_scanline) * w * 4;
        jpeg_read_scanlines(&cinfo, &row, 1);
        if (cmyk)
            for (std::size_t x = 0; x < w; ++x) {
                std::uint8_t* p = row + 4 * x;
                const unsigned k = p[3];
                p[0] = ink(p[0], k), p[1] = ink(p[1], k), p[2] = ink(p[2], k), p[3] = 255;
            }
    }
    jpeg_finish_decompress(&cinfo);
    return 0;
}

}  // namespace

bool is_jpeg(std::span<const std::uint8_t> b) { return b.size() >= 3 && b[0] == 0xFF && b[1] == 0xD8 && b[2] == 0xFF; }

bool decode_jpeg(std::span<const std::uint8_t> encoded, DecodedImage& out, std::string& error) {
    if (encoded.size() > std::numeric_limits<unsigned long>::max() / 2) {
        error = "the image is too large";
        return false;
    }
    jpeg_decompress_struct cinfo{};
    JpegErrors errors{};
    cinfo.err = jpeg_std_error(&errors.pub);
    errors.pub.error_exit = fail;
    errors.pub.emit_message = on_message;
    ScanLimit scans{};
    scans.pub.progress_monitor = count_scans;
    scans.errors = &errors;
    if (setjmp(errors.jump)) {  // jpeg_create_decompress failed (out of memory)
        jpeg_destroy_decompress(&cinfo);
        throw std::bad_alloc();
    }
    jpeg_create_decompress(&cinfo);
    std::uint64_t declared = 0;
    const int result = decompress(cinfo, errors, scans, encoded.data(), encoded.size(), out, declared);
    const unsigned width = cinfo.image_width, height = cinfo.image_height;
    jpeg_destroy_decompress(&cinfo);
    switch (result) {
        case 0: return true;
        case 1:
            // libjpeg's messages are one line ("Bogus Huffman table definition", "Premature end
            // of JPEG file"); the ones that do not say it is a JPEG get the format named.
            error = "cannot decode the image: ";
            if (!std::strstr(errors.message, "JPEG")) error += "JPEG: ";
            error += errors.message;
            break;
        case 2:
            error = "cannot decode the image: its header declares " + std::to_string(width) + "x" +
                    std::to_string(height) + " pixels, more than a JPEG file of " + std::to_string(encoded.size()) +
                    " bytes can hold";
            if (width > unsigned(max_decoded_side) || height > unsigned(max_decoded_side))
                error = "unsupported image size " + std::to_string(width) + "x" + std::to_string(height);
            break;
        default: throw std::bad_alloc();
    }
    out = DecodedImage{};
    return false;
}

}  // namespace rk
