// The OpenImageIO module (rasterkit_oiio.so): the only code of rasterkit that links
// OpenImageIO. Interface and reasons in oiio_module.h. Both directions work in memory through
// OpenImageIO's I/O proxies, so OpenImageIO opens no file of its own (and leaves no temporary).
#include "scenes/image_files/oiio_module.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

namespace {

void set_error(char* error, std::size_t size, const std::string& text) {
    if (!error || size == 0) return;
    std::string line = text.empty() ? std::string("OpenImageIO failed without a message") : text;
    std::replace(line.begin(), line.end(), '\n', ' ');
    const std::size_t n = std::min(line.size(), size - 1);
    std::memcpy(error, line.data(), n);
    error[n] = '\0';
}

int encode_exr(const RkExrImage* image, RkByteSink* sink, char* error, std::size_t error_size) {
    try {
        const int nc = image->channels;
        OIIO::ImageSpec spec(image->width, image->height, nc, OIIO::TypeDesc::FLOAT);
        spec.channelnames.assign(image->names, image->names + nc);
        spec.channelformats.resize(static_cast<std::size_t>(nc));
        for (int i = 0; i < nc; ++i)
            spec.channelformats[std::size_t(i)] = image->half[i] ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::FLOAT;
        spec.alpha_channel = image->alpha_channel;
        spec.z_channel = image->z_channel;
        spec.attribute("compression", image->compression ? image->compression : "zip");
        // The EXR standard attributes worldToCamera and worldToNDC (ImfStandardAttributes.h).
        // OpenImageIO writes its "worldtocamera" as worldToCamera, but its "worldtoscreen" as
        // worldToScreen, not the standard's name: worldToNDC is passed by that name, as a
        // matrix attribute OpenImageIO writes as given.
        if (image->world_to_camera) spec.attribute("worldtocamera", OIIO::TypeMatrix44, image->world_to_camera);
        if (image->world_to_ndc) spec.attribute("worldToNDC", OIIO::TypeMatrix44, image->world_to_ndc);
        // OpenImageIO writes its DateTime as the EXR attribute capDate (the time of writing when
        // none is given): a fixed one makes the file's bytes depend on the image alone.
        if (image->date_time) spec.attribute("DateTime", image->date_time);

        std::vector<unsigned char> bytes;
        OIIO::Filesystem::IOVecOutput proxy(bytes);
        auto out = OIIO::ImageOutput::create("memory.exr");
        if (!out) {
            set_error(error, error_size, OIIO::geterror());
            return 0;
        }
        if (!out->supports("ioproxy") || !out->set_ioproxy(&proxy)) {
            set_error(error, error_size, "this OpenImageIO's EXR writer cannot write to memory");
            return 0;
        }
        const bool ok = out->open("memory.exr", spec) && out->write_image(OIIO::TypeDesc::FLOAT, image->pixels) &&
                        out->close();
        if (!ok) {
            set_error(error, error_size, out->geterror());
            return 0;
        }
        out.reset();
        if (!sink->append(sink->context, bytes.data(), bytes.size())) {
            set_error(error, error_size, "out of memory");
            return 0;
        }
        return 1;
    } catch (const std::exception& e) {
        set_error(error, error_size, e.what());
        return 0;
    }
}

int alpha_channel_of(const OIIO::ImageSpec& spec) {
    if (spec.alpha_channel >= 0) return spec.alpha_channel;
    if (spec.nchannels == 2 || spec.nchannels == 4) return spec.nchannels - 1;
    return -1;
}

// The bytes of an image held in memory, for OpenImageIO's readers. OpenImageIO 2.4's IOMemReader
// trusts the offsets it is given: a corrupt EXR's chunk offset table makes OpenEXR seek before the
// buffer's start, and IOMemReader::pread copies from there (found by fuzz_env: AddressSanitizer,
// a read 2 bytes before the input). This reader copies nothing from outside the buffer; a read
// there returns 0 bytes, which the decoder reports as the end of the file.
class BoundedMemReader final : public OIIO::Filesystem::IOMemReader {
public:
    using IOMemReader::IOMemReader;
    std::size_t read(void* buf, std::size_t size) override {
        const std::size_t n = pread(buf, size, m_pos);
        m_pos += static_cast<std::int64_t>(n);
        return n;
    }
    std::size_t pread(void* buf, std::size_t size, std::int64_t offset) override {
        const auto length = static_cast<std::int64_t>(m_buf.size());
        if (offset < 0 || offset >= length) return 0;
        const std::size_t n = std::min(size, static_cast<std::size_t>(length - offset));
        std::memcpy(buf, m_buf.data() + offset, n);
        return n;
    }
};

// Opens the image held in memory (`name`'s extension picks the format; opening reads the
// header only) and returns use(reader), or 0 with a message in `error` if it cannot be opened
// or `use` throws.
template <class Use>
int with_image_in_memory(const unsigned char* data, std::size_t size, const char* name, bool straight_alpha,
                         char* error, std::size_t error_size, Use&& use) {
    try {
        BoundedMemReader reader(data, size);
        // (OpenImageIO 2.4 ignores open()'s proxy argument when a config is given; the
        // "oiio:ioproxy" attribute is honoured either way.)
        OIIO::ImageSpec config;
        if (straight_alpha) config.attribute("oiio:UnassociatedAlpha", 1);
        OIIO::Filesystem::IOProxy* proxy = &reader;
        config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
        auto in = OIIO::ImageInput::open(name, &config);
        if (!in) {
            set_error(error, error_size, OIIO::geterror());
            return 0;
        }
        // A tiled file is read a tile at a time, into a buffer of the tile's declared size: a
        // 641-byte EXR of 16 × 16 pixels declaring 65544 × 2560 tiles took 2.1 GB (found by
        // fuzz_env). A tile larger than the image and than 1M pixels is refused.
        const OIIO::ImageSpec& spec = in->spec();
        const std::uint64_t tile = std::uint64_t(std::max(spec.tile_width, 0)) *
                                   std::uint64_t(std::max(spec.tile_height, 1)) *
                                   std::uint64_t(std::max(spec.tile_depth, 1));
        const std::uint64_t image = std::uint64_t(std::max(spec.width, 0)) * std::uint64_t(std::max(spec.height, 0));
        if (tile > std::max<std::uint64_t>(image, 1u << 20)) {
            set_error(error, error_size,
                      "its tiles of " + std::to_string(spec.tile_width) + "x" + std::to_string(spec.tile_height) +
                          " pixels are larger than the image (" + std::to_string(spec.width) + "x" +
                          std::to_string(spec.height) + ")");
            return 0;
        }
        return use(*in);
    } catch (const std::exception& e) {
        set_error(error, error_size, e.what());
        return 0;
    }
}

int read_header(const unsigned char* data, std::size_t size, const char* name, RkImageHeader* header, char* error,
                std::size_t error_size) {
    return with_image_in_memory(data, size, name, false, error, error_size, [&](OIIO::ImageInput& in) {
        const OIIO::ImageSpec& spec = in.spec();
        *header = RkImageHeader{spec.width, spec.height, spec.nchannels};
        in.close();
        return 1;
    });
}

// Decodes an image held in memory to RGBA of T (unsigned char: the values as encoded, sRGB; float:
// linear), through the sink's allocate. Grey is spread to RGB; a missing alpha is opaque. With
// `straight_alpha` OpenImageIO is told not to premultiply (textures hold straight alpha).
template <class T, class Sink>
int decode_rgba(const unsigned char* data, std::size_t size, const char* name, int max_side, Sink* sink,
                bool straight_alpha, char* error, std::size_t error_size) {
    return with_image_in_memory(data, size, name, straight_alpha, error, error_size, [&](OIIO::ImageInput& image) {
        OIIO::ImageInput* in = &image;
        const OIIO::ImageSpec spec = in->spec();
        if (spec.width <= 0 || spec.height <= 0 || spec.width > max_side || spec.height > max_side ||
            spec.nchannels <= 0 || spec.nchannels > 64) {
            set_error(error, error_size,
                      "unsupported image size " + std::to_string(spec.width) + "x" + std::to_string(spec.height) +
                          " with " + std::to_string(spec.nchannels) + " channels");
            return 0;
        }
        const std::size_t pixels = std::size_t(spec.width) * std::size_t(spec.height);
        const int channels = spec.nchannels;
        std::vector<T> raw(pixels * std::size_t(channels));
        // OpenImageIO converts any stored type to T.
        const OIIO::TypeDesc type = std::is_same_v<T, float> ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8;
        if (!in->read_image(0, 0, 0, channels, type, raw.data())) {
            set_error(error, error_size, in->geterror());
            return 0;
        }
        in->close();
        T* out = sink->allocate(sink->context, spec.width, spec.height);
        if (!out) {
            set_error(error, error_size, "out of memory");
            return 0;
        }
        const T opaque = std::is_same_v<T, float> ? T(1) : T(255);
        const int alpha = alpha_channel_of(spec);
        const bool gray = channels <= 2;
        for (std::size_t i = 0; i < pixels; ++i) {
            const T* src = &raw[i * std::size_t(channels)];
            T* dst = out + i * 4;
            for (int c = 0; c < 3; ++c) dst[c] = gray ? src[0] : src[std::min(c, channels - 1)];
            dst[3] = alpha >= 0 ? src[alpha] : opaque;
        }
        return 1;
    });
}

int decode_rgba8(const unsigned char* data, std::size_t size, const char* name, int max_side, RkPixelSink* sink,
                 char* error, std::size_t error_size) {
    return decode_rgba<unsigned char>(data, size, name, max_side, sink, true, error, error_size);
}

int decode_rgba_float(const unsigned char* data, std::size_t size, const char* name, int max_side, RkFloatSink* sink,
                      char* error, std::size_t error_size) {
    return decode_rgba<float>(data, size, name, max_side, sink, false, error, error_size);
}

int encode_image(const RkPlainImage* image, const char* name, RkByteSink* sink, char* error, std::size_t error_size) {
    try {
        const OIIO::TypeDesc type = image->floats ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8;
        OIIO::ImageSpec spec(image->width, image->height, image->channels, type);
        if (image->channels == 4) spec.alpha_channel = 3;
        std::vector<unsigned char> bytes;
        OIIO::Filesystem::IOVecOutput proxy(bytes);
        auto out = OIIO::ImageOutput::create(name);
        if (!out) {
            set_error(error, error_size, OIIO::geterror());
            return 0;
        }
        if (!out->supports("ioproxy") || !out->set_ioproxy(&proxy)) {
            set_error(error, error_size, std::string("this OpenImageIO cannot write ") + name + " to memory");
            return 0;
        }
        const void* pixels = image->floats ? static_cast<const void*>(image->floats) : image->bytes;
        const bool ok = out->open(name, spec) && out->write_image(type, pixels) && out->close();
        if (!ok) {
            set_error(error, error_size, out->geterror());
            return 0;
        }
        out.reset();
        if (!sink->append(sink->context, bytes.data(), bytes.size())) {
            set_error(error, error_size, "out of memory");
            return 0;
        }
        return 1;
    } catch (const std::exception& e) {
        set_error(error, error_size, e.what());
        return 0;
    }
}

const RkOiioModule module{rk_oiio_abi_version, encode_exr, decode_rgba8, decode_rgba_float, read_header, encode_image};

}  // namespace

extern "C" __attribute__((visibility("default"))) const RkOiioModule* rasterkit_oiio_module(void) { return &module; }
