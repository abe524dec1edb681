// Image files: PNG is sRGB 8-bit with the top row first; EXR is linear float with the raw depth
// buffer as channel Z; a write is whole or absent (checked writes, a full disk, symbolic links,
// read-only files); texture decoding; sizes are bounded.
#include "raster/framebuffer.h"
#include "scenes/image_files/declared_size.h"
#include "scenes/image_files/file_extension.h"
#include "tools/output/image_output.h"
#include "scenes/image_files/float_image_reading.h"
#include "scenes/image_files/png_codec.h"
#include "scenes/image_files/texture_decoding.h"
#include "tools/output/whole_files.h"

#include <doctest/doctest.h>
#include <OpenImageIO/imageio.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sys/mount.h>
#include <sys/stat.h>

using namespace rk;
namespace fs = std::filesystem;

namespace {

fs::path fresh_dir(const std::string& name) {
    const fs::path dir = fs::path(RASTERKIT_BINARY_DIR) / "test_image_output" / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

std::vector<float> read_image(const fs::path& p, OIIO::ImageSpec& spec) {
    auto in = OIIO::ImageInput::open(p.string());
    REQUIRE(in);
    spec = in->spec();
    std::vector<float> px(static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels);
    REQUIRE(in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, px.data()));
    return px;
}

std::vector<std::string> listing(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

// A committed input of the image fuzzer's regression corpus, whole.
std::vector<std::uint8_t> corpus_file(const std::string& name) {
    std::ifstream in(std::string(RASTERKIT_SOURCE_DIR) + "/tests/fuzz/corpus/image/" + name, std::ios::binary);
    REQUIRE(in);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string read_text(const fs::path& p) {
    std::ifstream in(p);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The sRGB encoding written independently of raster/color.h, in double (IEC 61966-2-1):
// 12.92·L below 0.0031308, else 1.055·L^(1/2.4) − 0.055; then to 8 bits, to nearest.
int srgb8_reference(double linear) {
    const double s = linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
    return static_cast<int>(std::lround(std::clamp(s, 0.0, 1.0) * 255.0));
}

Image2D<glm::vec4> gradient(int w, int h) {
    Image2D<glm::vec4> img(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) img.at(x, y) = glm::vec4(float(x) / w, float(y) / h, 0.5f, 1.0f);
    return img;
}

}  // namespace

TEST_CASE("PNG: sRGB-encoded (checked against the formula in double), top row first") {
    Image2D<glm::vec4> img(3, 2, glm::vec4(0));
    img.at(0, 0) = glm::vec4(1, 0, 0, 1);             // bottom-left in GL order
    img.at(2, 1) = glm::vec4(0.5f, 0.002f, 0.2f, 1);  // top-right; 0.002 is on the linear segment
    const fs::path p = fresh_dir("order") / "order.png";
    write_png(p.string(), img);
    OIIO::ImageSpec spec;
    const auto px = read_image(p, spec);
    CHECK(spec.width == 3);
    CHECK(spec.height == 2);
    CHECK(spec.nchannels == 3);
    // File row 0 is the top row: pixel (2, 0) of the file is GL's (2, 1).
    const auto at = [&](int x, int y, int c) {
        return int(std::lround(px[std::size_t((y * 3 + x) * 3 + c)] * 255.0f));
    };
    CHECK(at(2, 0, 0) == srgb8_reference(0.5));    // 188
    CHECK(at(2, 0, 1) == srgb8_reference(0.002));  // 7
    CHECK(at(2, 0, 2) == srgb8_reference(0.2));    // 124
    CHECK(at(0, 1, 0) == 255);
    CHECK(at(0, 0, 0) == 0);
}

TEST_CASE("PNG round trip through the texture decoder; 16-bit and grey PNGs") {
    const Image2D<glm::vec4> img = gradient(17, 5);
    const std::vector<std::uint8_t> png = encode_png(img);
    DecodedImage d;
    std::string error;
    REQUIRE(decode_image_rgba8(png, d, error));
    CHECK(d.width == 17);
    CHECK(d.height == 5);
    // Row 0 of the decoded image is the file's top row = GL row 4.
    CHECK(int(d.rgba8[(0 * 17 + 3) * 4 + 0]) == srgb8_reference(double(3.0f / 17)));
    CHECK(int(d.rgba8[(0 * 17 + 3) * 4 + 1]) == srgb8_reference(double(4.0f / 5)));
    CHECK(int(d.rgba8[3]) == 255);

    // A 16-bit grey PNG written by OpenImageIO: 0x8080 → 128, 65535 → 255 (v·255/65535 rounded).
    const fs::path p = fresh_dir("sixteen") / "g16.png";
    {
        auto out = OIIO::ImageOutput::create(p.string());
        REQUIRE(out);
        const std::uint16_t values[2] = {0x8080, 0xFFFF};
        REQUIRE(out->open(p.string(), OIIO::ImageSpec(2, 1, 1, OIIO::TypeDesc::UINT16)));
        REQUIRE(out->write_image(OIIO::TypeDesc::UINT16, values));
        REQUIRE(out->close());
    }
    REQUIRE(read_image_file_rgba8(p.string(), d, error));
    CHECK(d.width == 2);
    CHECK(std::vector<int>(d.rgba8.begin(), d.rgba8.end()) == std::vector<int>{128, 128, 128, 255, 255, 255, 255, 255});
}

TEST_CASE("PNG: empty IDAT chunks add nothing (they are dropped before stb reads the file)") {
    const Image2D<glm::vec4> img = gradient(17, 5);
    const std::vector<std::uint8_t> png = encode_png(img);
    DecodedImage plain, with_empty;
    std::string error;
    REQUIRE(decode_image_rgba8(png, plain, error));
    // The same file with an empty IDAT chunk (length 0, its CRC of the type alone) before the
    // first IDAT and another before IEND: PNG allows them, and the image is the same.
    const std::uint8_t empty_idat[12] = {0, 0, 0, 0, 'I', 'D', 'A', 'T', 0x35, 0xAF, 0x06, 0x1E};
    std::vector<std::uint8_t> edited(png.begin(), png.begin() + 33);  // signature + IHDR
    edited.insert(edited.end(), std::begin(empty_idat), std::end(empty_idat));
    edited.insert(edited.end(), png.begin() + 33, png.end() - 12);
    edited.insert(edited.end(), std::begin(empty_idat), std::end(empty_idat));
    edited.insert(edited.end(), png.end() - 12, png.end());  // IEND
    REQUIRE(decode_image_rgba8(edited, with_empty, error));
    CHECK(with_empty.width == plain.width);
    CHECK(with_empty.rgba8 == plain.rgba8);
    // Found by fuzzing under UBSan: an empty first IDAT made stb call memcpy(nullptr, p, 0)
    // (tests/fuzz/corpus/image/crash-png-empty-first-idat.png, whose later chunks are cut off).
    const std::vector<std::uint8_t> crash = corpus_file("crash-png-empty-first-idat.png");
    REQUIRE(crash.size() == 51);
    CHECK_FALSE(decode_image_rgba8(crash, plain, error));
    CHECK(error.find("cannot decode the image: ") == 0);
}

TEST_CASE("a truncated or foreign image is refused with one line, nothing printed") {
    std::vector<std::uint8_t> png = encode_png(gradient(8, 8));
    png.resize(40);  // inside IHDR's chunk
    DecodedImage d;
    std::string error;
    CHECK_FALSE(decode_image_rgba8(png, d, error));
    CHECK(error.find('\n') == std::string::npos);
    CHECK(error.find("cannot decode") != std::string::npos);
    // Found by fuzzing: an unknown critical chunk whose type bytes hold a newline; stb's
    // message would carry it (tests/fuzz/corpus/image/crash-unknown-chunk-type-newline.png).
    const std::vector<std::uint8_t> chunk = corpus_file("crash-unknown-chunk-type-newline.png");
    REQUIRE(chunk.size() == 301);
    CHECK_FALSE(decode_image_rgba8(chunk, d, error));
    CHECK(error.find('\n') == std::string::npos);
    CHECK(error.find("cannot decode the image: ") == 0);
    // Found by fuzzing the stb JPEG reader rasterkit used before libjpeg-turbo: a DHT segment
    // declaring more than 256 codes (stb wrote past a table), and Huffman data whose symbol
    // index stb took from outside its table. libjpeg-turbo refuses both with one line.
    for (const char* name : {"crash-jpeg-dht-over-256-codes.jpg", "crash-jpeg-huffman-symbol-out-of-bounds.jpg"}) {
        CAPTURE(name);
        const std::vector<std::uint8_t> bad = corpus_file(name);
        REQUIRE(bad.size() > 500);
        CHECK_FALSE(decode_image_rgba8(bad, d, error));
        CHECK(error.find("cannot decode the image: ") == 0);
        CHECK(error.find("JPEG") != std::string::npos);
        CHECK(error.find('\n') == std::string::npos);
    }
    // Found by fuzzing (slow: 10 s, 1.3 GB under ASan): a 31-byte BMP whose truncated header
    // stb's size query rejects but its decoder reads as 12801 × 11541 pixels. Refused before decoding.
    const std::vector<std::uint8_t> truncated = corpus_file("slow-bmp-truncated-header-12801x11541.bmp");
    REQUIRE(truncated.size() == 31);
    CHECK_FALSE(decode_image_rgba8(truncated, d, error));
    CHECK(error.find("cannot decode the image: ") == 0);
    CHECK(d.rgba8.empty());
    // A valid JPEG still decodes.
    const std::vector<std::uint8_t> grad = corpus_file("grad.jpg");
    CHECK(decode_image_rgba8(grad, d, error));
    CHECK(d.width == 9);
    const std::vector<std::uint8_t> text{'h', 'e', 'l', 'l', 'o'};
    CHECK_FALSE(decode_image_rgba8(text, d, error));
    CHECK(error == "not a PNG, JPEG, BMP, GIF or WebP image");
}

TEST_CASE("JPEG: decoded by libjpeg-turbo exactly as OpenImageIO decodes it; truncated files refused") {
    // OpenImageIO reads JPEG with the same libjpeg-turbo and its defaults (integer IDCT, fancy
    // upsampling), so its 8-bit pixels are the reference, byte for byte: colour (4:2:0, as
    // OpenImageIO writes by default), progressive, and grey.
    const fs::path dir = fresh_dir("jpeg");
    struct Case {
        const char* name;
        int channels;
        bool progressive;
    };
    for (const Case c : {Case{"rgb.jpg", 3, false}, Case{"progressive.jpg", 3, true}, Case{"grey.jpg", 1, false}}) {
        CAPTURE(c.name);
        const int w = 37, h = 23;  // not multiples of the 16×16 MCU
        std::vector<std::uint8_t> px(std::size_t(w) * h * c.channels);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                for (int k = 0; k < c.channels; ++k)
                    px[(std::size_t(y) * w + x) * c.channels + k] =
                        std::uint8_t((x * 7 + y * 11 + k * 50 + x * y) % 256);
        const fs::path p = dir / c.name;
        {
            auto out = OIIO::ImageOutput::create(p.string());
            REQUIRE(out);
            OIIO::ImageSpec spec(w, h, c.channels, OIIO::TypeDesc::UINT8);
            spec.attribute("Compression", "jpeg:90");
            if (c.progressive) spec.attribute("jpeg:progressive", 1);
            REQUIRE(out->open(p.string(), spec));
            REQUIRE(out->write_image(OIIO::TypeDesc::UINT8, px.data()));
            REQUIRE(out->close());
        }
        std::vector<std::uint8_t> reference(std::size_t(w) * h * c.channels);
        {
            auto in = OIIO::ImageInput::open(p.string());
            REQUIRE(in);
            REQUIRE(in->spec().nchannels == c.channels);
            REQUIRE(in->read_image(0, 0, 0, c.channels, OIIO::TypeDesc::UINT8, reference.data()));
        }
        DecodedImage d;
        std::string error;
        REQUIRE(read_image_file_rgba8(p.string(), d, error));
        REQUIRE(d.width == w);
        REQUIRE(d.height == h);
        int differing = 0;
        for (std::size_t i = 0; i < std::size_t(w) * h; ++i) {
            for (int k = 0; k < 3; ++k)
                differing += d.rgba8[4 * i + k] != reference[i * c.channels + (c.channels == 1 ? 0 : k)];
            differing += d.rgba8[4 * i + 3] != 255;
        }
        CHECK(differing == 0);
        // The same file cut short: libjpeg would fill the rest with grey and warn; refused.
        std::ifstream in(p, std::ios::binary);
        std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
        bytes.resize(bytes.size() * 2 / 3);
        CHECK_FALSE(decode_image_rgba8(bytes, d, error));
        CHECK(error == "cannot decode the image: Premature end of JPEG file");
    }
}

TEST_CASE("a header declaring more pixels than its file can hold is refused before decoding") {
    // Found by fuzzing (slow, not crashing): small files whose headers declare large images.
    // stb_image allocates and fills the declared image whatever data follows; a JPEG's missing
    // entropy data it decodes as zeros. Before the bound, decoding each took (ASan build, fuzz
    // target, loaded machine) the times in docs/robustness.md ("Decoding textures").
    const auto read = corpus_file;
    struct Bomb {
        const char* file;
        std::size_t size;
        const char* declared;
    };
    for (const Bomb& b : {Bomb{"bomb-jpeg-16384.jpg", 144, "16384x16384 pixels, more than a JPEG file of 144 bytes"},
                          Bomb{"bomb-gif-16384.gif", 35, "16384x16384 pixels, more than a GIF file of 35 bytes"},
                          Bomb{"bomb-bmp-8192.bmp", 54, "8192x8192 pixels, more than a BMP file of 54 bytes"},
                          Bomb{"bomb-png-16384.png", 74, "16384x16384 pixels, more than a PNG file of 74 bytes"}}) {
        CAPTURE(b.file);
        const std::vector<std::uint8_t> bytes = read(b.file);
        REQUIRE(bytes.size() == b.size);
        DecodedImage d;
        std::string error;
        CHECK_FALSE(decode_image_rgba8(bytes, d, error));
        CHECK(error == std::string("cannot decode the image: its header declares ") + b.declared + " can hold");
    }
    // Found by fuzz_image (a timeout of 24 s): a 2 × 2 PNG whose IDAT chunk declares 1.9 GB;
    // stb allocates that much before it reads the data. A chunk must fit in the file.
    {
        const std::vector<std::uint8_t> bytes = read("timeout-png-idat-1.9gb.png");
        REQUIRE(bytes.size() == 50);
        DecodedImage d;
        std::string error;
        CHECK_FALSE(decode_image_rgba8(bytes, d, error));
        CHECK(error ==
              "cannot decode the image: Corrupt PNG (a chunk declares 1912605973 bytes, more than the file holds)");
    }
    // The bounds are the formats' best compression, so real files pass with room: a flat grey
    // 2048² PNG (stb's encoder, level 5, filter Sub) and the corpus's small images decode.
    const std::vector<std::uint8_t> grey(2048 * 2048, 128);
    const std::vector<std::uint8_t> flat = encode_png(2048, 2048, 1, grey.data());
    MESSAGE("a flat 2048² grey PNG takes " << flat.size() << " bytes: " << 2048.0 * 2048.0 / double(flat.size())
                                           << " pixels per byte (the bound allows 8256)");
    CHECK(2048u * 2048u < max_encodable_pixels(EncodedFormat::png, flat.size()));
    DecodedImage d;
    std::string error;
    CHECK(decode_image_rgba8(flat, d, error));
    CHECK(d.width == 2048);
    for (const char* name :
         {"check.bmp", "check.gif", "checker.png", "grad.jpg", "gray.png", "rgb16.png", "rgba.png"}) {
        CAPTURE(name);
        CHECK(decode_image_rgba8(read(name), d, error));
    }
    // Each bound at its edge: one pixel more than a file of that size can hold is refused.
    CHECK(max_encodable_pixels(EncodedFormat::jpeg, 100) == 51200);
    CHECK(max_encodable_pixels(EncodedFormat::gif, 3) == 8193);
    CHECK(max_encodable_pixels(EncodedFormat::bmp, 54) == 432);
    CHECK(max_encodable_pixels(EncodedFormat::png, 1) == 8256);
}

TEST_CASE("EXR: linear float RGBA and the raw depth as Z") {
    Image2D<glm::vec4> color(4, 4, glm::vec4(0.25f, 0.5f, 2.0f, 1.0f));  // > 1 survives: linear float
    Image2D<float> depth(4, 4, 1.0f);
    depth.at(1, 3) = 0.123456789f;
    const fs::path p = fresh_dir("exr") / "frame.exr";
    const ExrChannel z{"Z", &depth};
    write_exr(p.string(), &color, std::span<const ExrChannel>(&z, 1));
    OIIO::ImageSpec spec;
    const auto px = read_image(p, spec);
    REQUIRE(spec.nchannels == 5);
    CHECK(spec.channelnames[4] == "Z");
    CHECK(spec.channelformat(4) == OIIO::TypeDesc::FLOAT);
    CHECK(px[2] == 2.0f);
    // GL's (1, 3) is file row 0.
    CHECK(px[static_cast<std::size_t>(1 * 5 + 4)] == 0.123456789f);
    CHECK(listing(p.parent_path()) == std::vector<std::string>{"frame.exr"});  // no temporary of OIIO's either
}

TEST_CASE("half EXR keeps Z in full float") {
    Image2D<glm::vec4> color(2, 2, glm::vec4(0.1f));
    Image2D<float> depth(2, 2, 0.999999f);
    const fs::path p = fresh_dir("half") / "half.exr";
    const ExrChannel z{"Z", &depth};
    write_exr(p.string(), &color, std::span<const ExrChannel>(&z, 1), true);
    OIIO::ImageSpec spec;
    const auto px = read_image(p, spec);
    CHECK(spec.channelformat(0) == OIIO::TypeDesc::HALF);
    CHECK(spec.channelformat(4) == OIIO::TypeDesc::FLOAT);
    CHECK(px[4] == 0.999999f);
}

TEST_CASE("without the OpenImageIO module EXR is a one-line error naming the file; PNG needs none") {
    // The module is located on first use; this process has not used it in this test case's
    // child, so the check runs in a child process with the variable pointing nowhere.
    const fs::path dir = fresh_dir("no_module");
    const std::string exe = fs::read_symlink("/proc/self/exe").string();
    const std::string cmd = "RASTERKIT_OIIO_MODULE=/nonexistent/rk.so '" + exe + "' -tc='*module*child*' > '" +
                            (dir / "log").string() + "' 2>&1";
    if (std::getenv("RK_TEST_CHILD") == nullptr) {
        CHECK(std::system(("RK_TEST_CHILD=1 " + cmd).c_str()) == 0);
        CHECK(read_text(dir / "log").find("SUCCESS") != std::string::npos);
    }
}

TEST_CASE("module child: EXR without the module") {
    if (std::getenv("RK_TEST_CHILD") == nullptr) return;  // run by the test case above
    const fs::path dir = fs::path(RASTERKIT_BINARY_DIR) / "test_image_output" / "no_module";
    Image2D<glm::vec4> img(2, 2, glm::vec4(1));
    CHECK_THROWS_WITH_AS(write_exr((dir / "x.exr").string(), &img),
                         doctest::Contains("x.exr: writing EXR needs the OpenImageIO module rasterkit_oiio.so, which "
                                           "cannot be loaded: not found at /nonexistent/rk.so"),
                         std::runtime_error);
    CHECK_NOTHROW(write_png((dir / "x.png").string(), img));
}

TEST_CASE("a failed write throws, names the user's path, and leaves nothing behind") {
    Image2D<glm::vec4> img(2, 2, glm::vec4(1));
    const fs::path dir = fresh_dir("failed");
    CHECK_THROWS_WITH_AS(write_png((dir / "no-such-folder" / "x.png").string(), img),
                         doctest::Contains("no-such-folder/x.png: cannot write: folder"), std::runtime_error);
    fs::create_directories(dir / "a-folder.png");
    CHECK_THROWS_WITH_AS(write_png((dir / "a-folder.png").string(), img),
                         doctest::Contains("a-folder.png: cannot write: it is a folder"), std::runtime_error);
    CHECK(listing(dir) == std::vector<std::string>{"a-folder.png"});
}

TEST_CASE("an injected failing disk: the error names the path and the errno text, no file is left") {
    const fs::path dir = fresh_dir("injected");
    const std::vector<std::uint8_t> bytes(100000, 7);
    for (const int err : {ENOSPC, EIO}) {
        long calls = 0;
        // The first write succeeds partly, the second fails: a disk that fills up mid-file.
        set_write_function_for_testing([&](int, const void*, std::size_t size) -> long {
            if (++calls == 1) return long(size / 2);
            errno = err;
            return -1;
        });
        const std::string expected = (dir / "f.png").string() + ": cannot write: " + std::strerror(err);
        std::string message;
        try {
            write_whole_file((dir / "f.png").string(), bytes);
        } catch (const std::runtime_error& e) {
            message = e.what();
        }
        CHECK(message == expected);
        set_write_function_for_testing(nullptr);
        CHECK(calls == 2);
        CHECK(listing(dir).empty());
    }
    // A write(2) that stores nothing is a full disk too, not an endless loop.
    set_write_function_for_testing([](int, const void*, std::size_t) -> long { return 0; });
    CHECK_THROWS_WITH_AS(write_whole_file((dir / "g.png").string(), bytes),
                         doctest::Contains("No space left on device"), std::runtime_error);
    set_write_function_for_testing(nullptr);
    CHECK(listing(dir).empty());
}

TEST_CASE("a real full disk (a 64 KiB tmpfs, where mounting is allowed)") {
    const fs::path dir = fresh_dir("tmpfs");
    if (::mount("tmpfs", dir.c_str(), "tmpfs", 0, "size=64k") != 0) {
        MESSAGE("cannot mount a tmpfs here (" << std::strerror(errno) << "): covered by the injected writer");
        return;
    }
    // 1 MiB of noise does not fit in 64 KiB.
    std::vector<std::uint8_t> bytes(1 << 20);
    std::uint32_t state = 1;
    for (auto& b : bytes) b = static_cast<std::uint8_t>((state = state * 1664525u + 1013904223u) >> 24);
    CHECK_THROWS_WITH_AS(write_whole_file((dir / "big.png").string(), bytes),
                         doctest::Contains("big.png: cannot write: No space left on device"), std::runtime_error);
    CHECK(listing(dir).empty());
    // An old file survives a failed replacement whole.
    const std::vector<std::uint8_t> small(1000, 1);
    write_whole_file((dir / "old.png").string(), small);
    CHECK_THROWS_AS(write_whole_file((dir / "old.png").string(), bytes), std::runtime_error);
    CHECK(fs::file_size(dir / "old.png") == 1000);
    CHECK(listing(dir) == std::vector<std::string>{"old.png"});
    ::umount(dir.c_str());
}

TEST_CASE("a symbolic link is followed: its target is replaced, the link stays") {
    const fs::path dir = fresh_dir("symlink");
    fs::create_directories(dir / "real");
    write_whole_file((dir / "real" / "a.png").string(), {1, 2, 3});
    fs::create_symlink("real/a.png", dir / "link.png");
    write_whole_file((dir / "link.png").string(), {4, 5, 6, 7});
    CHECK(fs::is_symlink(dir / "link.png"));
    CHECK(fs::file_size(dir / "real" / "a.png") == 4);
    CHECK(listing(dir / "real") == std::vector<std::string>{"a.png"});
    // A dangling link creates its target, as cp does.
    fs::create_symlink("real/new.png", dir / "dangling.png");
    write_whole_file((dir / "dangling.png").string(), {1});
    CHECK(fs::is_regular_file(dir / "real" / "new.png"));
}

TEST_CASE("a read-only file is refused (even for root), and the mode of a replaced file is kept") {
    const fs::path dir = fresh_dir("readonly");
    write_whole_file((dir / "ro.png").string(), {1, 2, 3});
    fs::permissions(dir / "ro.png", fs::perms::owner_read | fs::perms::group_read);
    CHECK_THROWS_WITH_AS(write_whole_file((dir / "ro.png").string(), {9}),
                         doctest::Contains("ro.png: cannot write: the file is read-only"), std::runtime_error);
    CHECK(fs::file_size(dir / "ro.png") == 3);
    write_whole_file((dir / "rw.png").string(), {1});
    fs::permissions(dir / "rw.png", fs::perms::owner_read | fs::perms::owner_write);
    write_whole_file((dir / "rw.png").string(), {1, 2});
    CHECK((fs::status(dir / "rw.png").permissions() & fs::perms::all) ==
          (fs::perms::owner_read | fs::perms::owner_write));
}

TEST_CASE("image sizes are bounded by 16384 with a clear error") {
    CHECK_NOTHROW(check_image_size(16384, 1));
    CHECK_THROWS_WITH_AS(Image2D<float>(16385, 16), doctest::Contains("16385x16"), std::invalid_argument);
    CHECK_THROWS_AS(Image2D<float>(0, 16), std::invalid_argument);
    CHECK_THROWS_AS(Image2D<float>(-5, 16), std::invalid_argument);
    CHECK_THROWS_AS(RenderTarget(100000, 100000), std::invalid_argument);
}

TEST_CASE("declared size: the HDR and EXR bounds hold for the best-compressed real files") {
    // A flat image is what each codec compresses most: OpenImageIO's run-length coded RGBE and
    // EXR's DWAA (one DC value per 8 × 8 block, deflated) and ZIP.
    const Image2D<glm::vec4> flat(2048, 1024, glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
    const std::vector<std::uint8_t> hdr = encode_plain_image("flat.hdr", flat);
    MESSAGE("a flat 2048x1024 HDR takes " << hdr.size() << " bytes: " << 2048.0 * 1024.0 / double(hdr.size())
                                          << " pixels per byte (the bound allows 16)");
    CHECK(2048u * 1024u <= max_encodable_pixels(EncodedFormat::hdr, hdr.size()));
    for (const char* compression : {"dwaa", "zip"}) {
        ExrOptions options;
        options.compression = compression;
        const std::vector<std::uint8_t> exr = encode_exr("flat.exr", &flat, {}, true, options);
        MESSAGE("a flat 2048x1024 half EXR (" << std::string(compression) << ") takes " << exr.size()
                                              << " bytes: " << 2048.0 * 1024.0 / double(exr.size())
                                              << " pixels per byte (the bound allows 33024)");
        CHECK(2048u * 1024u <= max_encodable_pixels(EncodedFormat::exr, exr.size()));
        ImageHeader header;
        std::string error;
        REQUIRE(read_float_image_header("flat.exr", exr, header, error));
        CHECK(header.width == 2048);
        CHECK(header.height == 1024);
        CHECK(header.channels == 4);
    }
    CHECK(max_encodable_pixels(EncodedFormat::hdr, 423) == 6768);  // the 423-byte bomb declared 16384²
}

TEST_CASE("EXR header: an attribute larger than the file is refused before OpenEXR allocates it") {
    // Found by fuzz_env (a timeout under load): a 760-byte EXR whose first attribute declares
    // 1,677,983,744 bytes, which OpenEXR 3.1 allocates before it finds the file too short.
    std::ifstream in(std::string(RASTERKIT_SOURCE_DIR) + "/tests/fuzz/corpus/env/timeout-exr-attribute-1.7gb.exr",
                     std::ios::binary);
    const std::vector<std::uint8_t> bomb{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    REQUIRE(bomb.size() == 760);
    ImageHeader header;
    std::string error;
    CHECK_FALSE(read_float_image_header("bomb.exr", bomb, header, error));
    CHECK(error == "its header attribute 'Exif:Imompression' declares 1677983744 bytes, more than the file holds");
    Image2D<glm::vec4> image;
    CHECK_FALSE(read_float_image("bomb.exr", bomb, image, error));
    CHECK(error == "its header attribute 'Exif:Imompression' declares 1677983744 bytes, more than the file holds");
    // The same file as a model's texture (a map_Kd or a glTF image file) is refused the same way.
    const std::string texture = std::string(RASTERKIT_BINARY_DIR) + "/tests/bomb_texture.exr";
    std::ofstream(texture, std::ios::binary).write(reinterpret_cast<const char*>(bomb.data()), std::streamsize(bomb.size()));
    DecodedImage decoded;
    CHECK_FALSE(read_image_file_rgba8(texture, decoded, error));
    CHECK(error == "its header attribute 'Exif:Imompression' declares 1677983744 bytes, more than the file holds");
    // A whole file's header passes, and one cut inside its header is "truncated".
    const Image2D<glm::vec4> flat(16, 8, glm::vec4(0.25f));
    const std::vector<std::uint8_t> exr = encode_exr("flat.exr", &flat);
    CHECK(read_float_image_header("flat.exr", exr, header, error));
    const std::vector<std::uint8_t> cut(exr.begin(), exr.begin() + 20);
    CHECK_FALSE(read_float_image_header("cut.exr", cut, header, error));
    CHECK(error.find("it is truncated") != std::string::npos);
}

TEST_CASE("EXR tiles larger than the image are refused before a tile buffer is allocated") {
    // Found by fuzz_env (out of memory under ASan): a 641-byte 16 × 16 EXR declaring tiles of
    // 65544 × 2560 pixels, for which OpenEXR allocated 2.1 GB.
    std::ifstream in(std::string(RASTERKIT_SOURCE_DIR) + "/tests/fuzz/corpus/env/oom-exr-tiles-65544x2560.exr",
                     std::ios::binary);
    const std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    REQUIRE(bytes.size() == 641);
    Image2D<glm::vec4> image;
    std::string error;
    CHECK_FALSE(read_float_image("tiles.exr", bytes, image, error));
    CHECK(error == "its tiles of 65544x2560 pixels are larger than the image");
}
