#include "tools/environment_cache.h"

#include "scenes/image_files/input_file.h"
#include "scenes/model/model.h"
#include "tools/output/whole_files.h"

#include <xxhash.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iterator>
#include <memory>
#include <new>
#include <stdexcept>
#include <system_error>
#include <type_traits>

namespace rk::cli {

namespace {

constexpr char magic[6] = {'R', 'K', 'E', 'N', 'V', 'C'};
constexpr std::size_t key_bytes = 16;
// magic, format (u32), key, payload size (u64), payload hash
constexpr std::size_t header_bytes = sizeof magic + 4 + key_bytes + 8 + 16;

std::string hex(const XXH128_hash_t& h) {
    XXH128_canonical_t c;
    XXH128_canonicalFromHash(&c, h);
    static const char digits[] = "0123456789abcdef";
    std::string s;
    for (const unsigned char b : c.digest) {
        s += digits[b >> 4];
        s += digits[b & 15];
    }
    return s;
}

template <class T>
void put(std::vector<std::uint8_t>& out, const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* p = reinterpret_cast<const std::uint8_t*>(&v);
    out.insert(out.end(), p, p + sizeof v);
}

template <class T>
void put_array(std::vector<std::uint8_t>& out, const T* data, std::size_t count) {
    const auto* p = reinterpret_cast<const std::uint8_t*>(data);
    out.insert(out.end(), p, p + count * sizeof(T));
}

// Reads from a byte range, failing (not throwing) once it runs out.
struct Reader {
    const std::uint8_t* at;
    const std::uint8_t* end;
    bool ok = true;

    template <class T>
    T get() {
        T v{};
        get_array(&v, 1);
        return v;
    }
    template <class T>
    void get_array(T* data, std::size_t count) {
        if (!ok || count > std::size_t(end - at) / sizeof(T)) {
            ok = false;
            return;
        }
        std::memcpy(static_cast<void*>(data), at, count * sizeof(T));
        at += count * sizeof(T);
    }
};

// An image's size from the payload: within what the remaining bytes can hold.
bool usable_size(Reader& r, int& w, int& h, std::size_t texel_size) {
    w = r.get<std::int32_t>();
    h = r.get<std::int32_t>();
    if (!r.ok || w < 1 || h < 1 || w > max_image_size || h > max_image_size) return false;
    return std::uint64_t(w) * std::uint64_t(h) <= std::uint64_t(r.end - r.at) / texel_size;
}

template <class T>
bool get_image(Reader& r, Image2D<T>& image) {
    int w = 0, h = 0;
    if (!usable_size(r, w, h, sizeof(T))) return false;
    image = Image2D<T>(w, h);
    r.get_array(image.texels.data(), image.texels.size());
    return r.ok;
}

template <class T>
void put_image(std::vector<std::uint8_t>& out, const Image2D<T>& image) {
    put(out, std::int32_t(image.width));
    put(out, std::int32_t(image.height));
    put_array(out, image.texels.data(), image.texels.size());
}

std::string cache_warning(const std::string& why) {
    return detail::one_line("environment cache: " + why + " (the environment is prefiltered each run)", 1000);
}

}  // namespace

std::string environment_cache_folder(const std::string& flag) {
    const auto env = [](const char* name) -> std::string {
        const char* v = std::getenv(name);
        return v ? v : "";
    };
    std::string folder = flag;
    if (folder.empty()) folder = env("RASTERKIT_CACHE_DIR");
    if (folder.empty() && !env("XDG_CACHE_HOME").empty()) folder = env("XDG_CACHE_HOME") + "/rasterkit";
    if (folder.empty() && !env("HOME").empty()) folder = env("HOME") + "/.cache/rasterkit";
    return folder == "none" ? "" : folder;
}

namespace {

// The name of the result of prefiltering what `data` holds: a file's bytes (kind 0) or the
// studio's texels (kind 1).
std::string cache_name(std::int32_t kind, const void* data, std::size_t size, const PrefilterSettings& settings) {
    const std::unique_ptr<XXH3_state_t, decltype(&XXH3_freeState)> state(XXH3_createState(), &XXH3_freeState);
    if (!state) throw std::bad_alloc();
    XXH3_128bits_reset(state.get());
    const std::int32_t inputs[] = {kind,
                                   std::int32_t(environment_cache_format),
                                   std::int32_t(pbr::prefilter_version),
                                   settings.max_width,
                                   settings.levels,
                                   settings.samples,
                                   pbr::brdf_lut_size,
                                   std::int32_t(sizeof(glm::vec4))};
    XXH3_128bits_update(state.get(), inputs, sizeof inputs);
    XXH3_128bits_update(state.get(), data, size);
    return "env-" + hex(XXH3_128bits_digest(state.get())) + ".rkenv";
}

// The result named `name` from `folder`, else compute() stored there.
template <class Compute>
CachedEnvironment cached(const std::string& folder, const std::string& name, Compute compute) {
    CachedEnvironment out;
    const std::string path = folder + "/" + name;
    if (!folder.empty()) {
        std::vector<std::uint8_t> bytes;
        if (!read_input_file(path, bytes))  // a missing or unreadable file is a miss
            if (std::optional<pbr::PrefilteredEnvironment> env = decode_prefiltered(bytes, name)) {
                out.environment = std::move(*env);
                out.hit = true;
                return out;
            }
    }
    out.environment = compute();
    if (folder.empty()) return out;
    std::error_code error;
    std::filesystem::create_directories(folder, error);
    if (error) {
        out.warning = cache_warning(folder + ": " + error.message());
        return out;
    }
    try {
        write_whole_file(path, encode_prefiltered(out.environment, name));
    } catch (const std::exception& e) {
        out.warning = cache_warning(e.what());
    }
    return out;
}

}  // namespace

std::string environment_cache_name(const EnvironmentFile& file, const PrefilterSettings& settings) {
    return cache_name(0, file.bytes.data(), file.bytes.size(), settings);
}

std::vector<std::uint8_t> encode_prefiltered(const pbr::PrefilteredEnvironment& env, const std::string& key_name) {
    std::vector<std::uint8_t> payload;
    put_array(payload, env.irradiance_sh.data(), env.irradiance_sh.size());
    put(payload, std::int32_t(env.specular.level_count()));
    for (const Image2D<glm::vec4>& level : env.specular.levels) put_image(payload, level);
    put(payload, std::int32_t(env.poles.size()));
    put_array(payload, env.poles.data(), env.poles.size());
    put_image(payload, env.brdf_lut);
    return cache_file_bytes(payload, key_name);
}

std::vector<std::uint8_t> cache_file_bytes(const std::vector<std::uint8_t>& payload, const std::string& key_name) {
    const XXH128_hash_t key = XXH3_128bits(key_name.data(), key_name.size());
    const XXH128_hash_t sum = XXH3_128bits(payload.data(), payload.size());
    std::vector<std::uint8_t> out(std::begin(magic), std::end(magic));
    out.reserve(header_bytes + payload.size());
    put(out, environment_cache_format);
    put(out, key);
    put(out, std::uint64_t(payload.size()));
    put(out, sum);
    out.insert(out.end(), payload.begin(), payload.end());
    return out;
}

std::optional<pbr::PrefilteredEnvironment> decode_prefiltered(const std::vector<std::uint8_t>& bytes,
                                                              const std::string& key_name) {
    Reader r{bytes.data(), bytes.data() + bytes.size()};
    char m[sizeof magic];
    r.get_array(m, sizeof m);
    const auto format = r.get<std::uint32_t>();
    const auto key = r.get<XXH128_hash_t>();
    const auto size = r.get<std::uint64_t>();
    const auto sum = r.get<XXH128_hash_t>();
    if (!r.ok || std::memcmp(m, magic, sizeof m) != 0 || format != environment_cache_format ||
        !XXH128_isEqual(key, XXH3_128bits(key_name.data(), key_name.size())) || size != std::uint64_t(r.end - r.at) ||
        !XXH128_isEqual(sum, XXH3_128bits(r.at, std::size_t(size))))
        return std::nullopt;

    pbr::PrefilteredEnvironment env;
    r.get_array(env.irradiance_sh.data(), env.irradiance_sh.size());
    const auto levels = r.get<std::int32_t>();
    if (!r.ok || levels < 1 || levels > 32) return std::nullopt;
    env.specular.levels.resize(std::size_t(levels));
    for (Image2D<glm::vec4>& level : env.specular.levels)
        if (!get_image(r, level)) return std::nullopt;
    const auto poles = r.get<std::int32_t>();
    if (!r.ok || poles != levels) return std::nullopt;
    env.poles.resize(std::size_t(poles));
    r.get_array(env.poles.data(), env.poles.size());
    if (!r.ok || !get_image(r, env.brdf_lut) || r.at != r.end) return std::nullopt;
    return env;
}

CachedEnvironment prefiltered_environment(const EnvironmentFile& file, const std::string& folder,
                                          const PrefilterSettings& settings) {
    return cached(folder, folder.empty() ? "" : environment_cache_name(file, settings), [&] {
        return pbr::prefilter_environment(bounded_environment(read_environment(file), settings.max_width),
                                          settings.levels, settings.samples);
    });
}

std::string studio_cache_name() {
    const Image2D<glm::vec4> studio = pbr::studio_environment();
    PrefilterSettings settings;
    settings.max_width = studio.width;  // not bounded
    return cache_name(1, studio.texels.data(), studio.texels.size() * sizeof(glm::vec4), settings);
}

CachedEnvironment prefiltered_studio(const std::string& folder) {
    return cached(folder, folder.empty() ? "" : studio_cache_name(), [] {
        const PrefilterSettings settings;
        return pbr::prefilter_environment(pbr::studio_environment(), settings.levels, settings.samples);
    });
}

}  // namespace rk::cli
