// The glTF container: the GLB's chunks (glTF 2.0 §4.4), the resources a URI names (data: URIs,
// RFC 2397, and files relative to the .gltf, §2.8), and the buffers they fill (§3.6.1).
#include "scenes/model_input/gltf_document.h"

#include <bit>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>

namespace rk::detail::gltf {
namespace {

static_assert(std::endian::native == std::endian::little,
              "glTF buffers are little-endian (glTF 2.0 §3.6.1.1); reading them with memcpy "
              "needs a little-endian host");

constexpr std::uint32_t glb_magic = 0x46546C67;       // "glTF"
constexpr std::uint32_t glb_chunk_json = 0x4E4F534A;  // "JSON"
constexpr std::uint32_t glb_chunk_bin = 0x004E4942;   // "BIN\0"

std::uint32_t read_u32(const std::uint8_t* p) {
    return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 | std::uint32_t(p[3]) << 24;
}

std::string hex32(std::uint32_t v) {
    char text[16];
    std::snprintf(text, sizeof text, "0x%08X", v);
    return text;
}

// RFC 3986 percent-decoding of a relative URI path (glTF 2.0 §2.8).
std::optional<std::string> percent_decode(std::string_view uri) {
    std::string out;
    for (std::size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] != '%') {
            out += uri[i];
            continue;
        }
        if (i + 2 >= uri.size() || !std::isxdigit(static_cast<unsigned char>(uri[i + 1])) ||
            !std::isxdigit(static_cast<unsigned char>(uri[i + 2])))
            return std::nullopt;
        out += static_cast<char>(std::stoi(std::string(uri.substr(i + 1, 2)), nullptr, 16));
        i += 2;
    }
    return out;
}

// "http:", "file:" and the like: glTF only requires relative paths and data: URIs (§2.8).
bool has_uri_scheme(std::string_view uri) {
    const std::size_t colon = uri.find(':');
    if (colon == std::string_view::npos || colon == 0) return false;
    if (!std::isalpha(static_cast<unsigned char>(uri[0]))) return false;
    for (std::size_t i = 1; i < colon; ++i) {
        const char c = uri[i];
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '+' && c != '-' && c != '.') return false;
    }
    return true;
}

// Decodes RFC 4648 base64; returns the offset of the first bad character on failure.
bool decode_base64(std::string_view text, std::vector<std::uint8_t>& out, std::size_t& bad_at) {
    auto value = [](char c) -> int {
        if (c >= 'A' && c <= 'Z') return c - 'A';
        if (c >= 'a' && c <= 'z') return c - 'a' + 26;
        if (c >= '0' && c <= '9') return c - '0' + 52;
        if (c == '+') return 62;
        if (c == '/') return 63;
        return -1;
    };
    std::size_t end = text.size();
    while (end > 0 && text[end - 1] == '=' && text.size() - end < 2) --end;
    out.clear();
    out.reserve(end * 3 / 4);
    std::uint32_t bits = 0;
    int bit_count = 0;
    for (std::size_t i = 0; i < end; ++i) {
        const int v = value(text[i]);
        if (v < 0) {
            bad_at = i;
            return false;
        }
        bits = (bits << 6) | std::uint32_t(v);
        bit_count += 6;
        if (bit_count >= 8) {
            bit_count -= 8;
            out.push_back(static_cast<std::uint8_t>(bits >> bit_count));
        }
    }
    if (end % 4 == 1) {  // one dangling character cannot encode a byte
        bad_at = end - 1;
        return false;
    }
    return true;
}

}  // namespace

Container split_container(const std::vector<std::uint8_t>& bytes, bool binary, Diagnostics& diagnostics) {
    Container container;
    // A .gltf that is really a GLB (some tools get the extension wrong) is read as one.
    if (!binary && bytes.size() >= 4 && read_u32(bytes.data()) == glb_magic) {
        diagnostics.warn("the file is a binary GLB despite its .gltf extension");
        binary = true;
    }
    container.binary = binary;
    if (!binary) {
        container.json_text = {reinterpret_cast<const char*>(bytes.data()), bytes.size()};
        return container;
    }
    const std::size_t size = bytes.size();
    if (size < 12)
        diagnostics.fail("truncated GLB: the file has " + std::to_string(size) +
                         " bytes, less than the 12-byte header (glTF 2.0 §4.4.2)");
    const std::uint32_t magic = read_u32(&bytes[0]);
    const std::uint32_t version = read_u32(&bytes[4]);
    const std::uint32_t length = read_u32(&bytes[8]);
    if (magic != glb_magic)
        diagnostics.fail("not a GLB file: it does not start with the magic 'glTF' (glTF 2.0 §4.4.2)");
    if (version != 2)
        diagnostics.fail("GLB container version " + std::to_string(version) +
                         " is not supported (only version 2, glTF 2.0 §4.4.2)");
    if (length > size)
        diagnostics.fail("truncated GLB: the header declares " + std::to_string(length) +
                         " bytes but the file has only " + std::to_string(size));
    if (length < size)
        diagnostics.warn("the GLB header declares " + std::to_string(length) + " bytes; ignoring " +
                         std::to_string(size - length) + " trailing bytes");

    std::string_view json_chunk;
    bool have_json = false;
    std::size_t offset = 12;
    for (int chunk = 0; offset < length; ++chunk) {
        if (length - offset < 8)
            diagnostics.fail("truncated GLB: chunk " + std::to_string(chunk) + " header at byte " +
                             std::to_string(offset) + " is cut off (glTF 2.0 §4.4.3.1)");
        const std::uint32_t chunk_length = read_u32(&bytes[offset]);
        const std::uint32_t chunk_type = read_u32(&bytes[offset + 4]);
        const std::size_t data = offset + 8;
        const std::string name = chunk_type == glb_chunk_json  ? "JSON"
                                 : chunk_type == glb_chunk_bin ? "BIN"
                                                               : hex32(chunk_type);
        if (chunk_length > length - data)
            diagnostics.fail("truncated GLB: chunk " + std::to_string(chunk) + " (" + name + ") declares " +
                             std::to_string(chunk_length) + " bytes but only " + std::to_string(length - data) +
                             " remain");
        if (chunk == 0 && chunk_type != glb_chunk_json)
            diagnostics.fail("the first GLB chunk must be JSON, found type " + hex32(chunk_type) +
                             " (glTF 2.0 §4.4.3.2)");
        if (chunk_length % 4 != 0)
            diagnostics.warn("GLB chunk " + std::to_string(chunk) + " (" + name +
                             ") is not padded to a multiple of 4 bytes (glTF 2.0 §4.4.3.1)");
        if (chunk == 0) {
            json_chunk = std::string_view(reinterpret_cast<const char*>(bytes.data() + data), chunk_length);
            have_json = true;
        } else if (chunk_type == glb_chunk_json) {
            diagnostics.fail("the GLB has a second JSON chunk (chunk " + std::to_string(chunk) + ")");
        } else if (chunk_type == glb_chunk_bin) {
            if (chunk != 1)
                diagnostics.fail("the GLB BIN chunk must be the second chunk, found it as chunk " +
                                 std::to_string(chunk) + " (glTF 2.0 §4.4.3.3)");
            container.bin = std::span<const std::uint8_t>(bytes.data() + data, chunk_length);
            container.have_bin = true;
        }
        // Chunks of other types are ignored, as glTF 2.0 §4.4.3.1 requires.
        offset = data + chunk_length;
    }
    if (!have_json) diagnostics.fail("truncated GLB: no JSON chunk after the header");
    container.json_text = json_chunk;
    return container;
}

bool decode_data_uri(const std::string& uri, std::vector<std::uint8_t>& out, std::string& media_type,
                     std::string& error) {
    const std::size_t comma = uri.find(',');
    if (comma == std::string::npos) {
        error = "data: URI without a ',' before its payload";
        return false;
    }
    std::string header = uri.substr(5, comma - 5);
    constexpr std::string_view base64_suffix = ";base64";
    if (header.size() < base64_suffix.size() ||
        header.compare(header.size() - base64_suffix.size(), base64_suffix.size(), base64_suffix) != 0) {
        error = "data: URI is not base64-encoded";
        return false;
    }
    media_type = header.substr(0, header.size() - base64_suffix.size());
    std::size_t bad_at = 0;
    if (!decode_base64(std::string_view(uri).substr(comma + 1), out, bad_at)) {
        error = "data: URI has invalid base64 at payload character " + std::to_string(bad_at);
        return false;
    }
    return true;
}

bool read_uri_file(const std::string& gltf_path, const std::string& uri, std::vector<std::uint8_t>& out,
                   std::string& resolved, std::string& error) {
    const std::string quoted = quoted_name(uri);
    if (has_uri_scheme(uri)) {
        error = quoted + " is neither a relative path nor a data: URI";
        return false;
    }
    const auto decoded = percent_decode(uri);
    if (!decoded) {
        error = quoted + " has a malformed percent-escape";
        return false;
    }
    resolved = (!decoded->empty() && decoded->front() == '/') ? *decoded : directory_of(gltf_path) + *decoded;
    std::error_code ec;
    const auto status = std::filesystem::status(resolved, ec);
    if (status.type() == std::filesystem::file_type::not_found || decoded->empty()) {
        error = quoted + ": file not found (looked for " + resolved + ")";
        return false;
    }
    if (status.type() != std::filesystem::file_type::regular) {
        error = quoted + " is not a regular file";
        return false;
    }
    std::ifstream in(resolved, std::ios::binary);
    if (!in) {
        error = quoted + " cannot be opened: " + std::strerror(errno);
        return false;
    }
    out.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    if (in.bad()) {
        error = quoted + ": read error";
        return false;
    }
    return true;
}

std::vector<std::vector<std::uint8_t>> load_buffers(const json& doc, const Container& container,
                                                    Diagnostics& diagnostics) {
    std::vector<std::vector<std::uint8_t>> buffers;
    if (!doc.contains("buffers")) return buffers;
    const json& all = doc["buffers"];
    for (std::size_t i = 0; i < all.size(); ++i) {
        const json& buffer = all[i];
        const std::string where = "buffers[" + std::to_string(i) + "]";
        const std::size_t byte_length = buffer["byteLength"].get<std::size_t>();
        std::vector<std::uint8_t> data;
        std::string source;
        if (!buffer.contains("uri")) {
            // glTF 2.0 §3.6.1.2: only the first buffer of a GLB may omit its uri; it is the BIN chunk.
            if (!container.binary || i != 0)
                diagnostics.fail(where +
                                 " has no uri (only the first buffer of a .glb may omit it, "
                                 "glTF 2.0 §3.6.1.2)");
            if (!container.have_bin)
                diagnostics.fail(where + " refers to the GLB BIN chunk, but the file has none (glTF 2.0 §3.6.1.2)");
            if (container.bin.size() < byte_length)
                diagnostics.fail(where + " has byteLength " + std::to_string(byte_length) +
                                 ", but the GLB BIN chunk holds only " + std::to_string(container.bin.size()) +
                                 " bytes");
            if (container.bin.size() > byte_length + 3)
                diagnostics.warn(where + ": the GLB BIN chunk (" + std::to_string(container.bin.size()) +
                                 " bytes) is more than 3 bytes longer than byteLength " + std::to_string(byte_length) +
                                 " (glTF 2.0 §3.6.1.2)");
            data.assign(container.bin.begin(), container.bin.begin() + std::ptrdiff_t(byte_length));
            source = "the GLB BIN chunk";
        } else {
            const std::string uri = buffer["uri"];
            std::string error;
            if (starts_with(uri, "data:")) {
                std::string media_type;
                if (!decode_data_uri(uri, data, media_type, error)) diagnostics.fail(where + ".uri: " + error);
                if (media_type != "application/octet-stream" && media_type != "application/gltf-buffer")
                    diagnostics.warn(where + ".uri has media type '" + one_line(media_type, 40) +
                                     "' (glTF 2.0 §3.6.1.1 expects application/octet-stream or "
                                     "application/gltf-buffer)");
                source = "its data: URI";
            } else {
                std::string resolved;
                if (!read_uri_file(diagnostics.path(), uri, data, resolved, error))
                    diagnostics.fail(where + ".uri " + error);
                source = quoted_name(uri);
            }
            // glTF 2.0 §3.6.1.1: the resource must hold at least byteLength bytes.
            if (data.size() < byte_length)
                diagnostics.fail(where + " has byteLength " + std::to_string(byte_length) + ", but " + source +
                                 " holds only " + std::to_string(data.size()) + " bytes");
            data.resize(byte_length);
        }
        buffers.push_back(std::move(data));
    }
    return buffers;
}

}  // namespace rk::detail::gltf
