// The prefiltered environment of an `--env` file (or of the built-in studio), kept between
// processes in a cache folder.
//
// Prefiltering (pipeline/techniques/pbr/environment.h) costs a few hundred milliseconds for a
// large environment, the same every run. A process prefilters its environment once (every frame
// of a sequence lights from that one result); this keeps the result in a file named after its
// key, so that the next process reads it instead:
//
//   key = XXH3-128 of the environment file's bytes and every input of the result — the
//         prefilter's settings (bound width, levels, samples, the split-sum table's size), the
//         prefilter's code version (pbr::prefilter_version) and this file format's version.
//   file = <folder>/env-<key in hex>.rkenv: a header (magic "RKENVC", format version, key, the
//          payload's size and XXH3-128) and the payload (the SH irradiance, each specular level's
//          size and texels, the poles, the split-sum table), floats as the machine holds them.
//
// A file is written to a temporary and renamed over its name (tools/output/whole_files.h),
// so that another process sees it whole or not at all, and two processes writing the same key at
// once each write all of it. Reading checks the size, magic, version, key and the payload's hash:
// a file that fails any check (corrupt, truncated, from another version) is ignored and the
// result computed again, as a cold cache; a cache that cannot be read or written costs at most one
// warning, never the render. A hit gives the very floats a prefilter would: frames are identical.
#pragma once

#include "pipeline/techniques/pbr/environment.h"
#include "scenes/model/model_environment.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace rk::cli {

inline constexpr std::uint32_t environment_cache_format = 1;  // bump when the file's layout changes

// What a prefilter's result depends on besides the file (its defaults are the renderer's).
struct PrefilterSettings {
    int max_width = 1024;  // bounded_environment
    int levels = 6;        // prefilter_environment
    int samples = 128;
};

// Where the cache lives: `flag` (--env-cache) if given, else $RASTERKIT_CACHE_DIR, else
// $XDG_CACHE_HOME/rasterkit, else $HOME/.cache/rasterkit. "none" (as the flag or the variable),
// or no HOME, gives "": no cache.
std::string environment_cache_folder(const std::string& flag);

// The cache file's name for `file` under `settings` (within the folder): env-<key>.rkenv.
std::string environment_cache_name(const EnvironmentFile& file, const PrefilterSettings& settings = {});

// A prefiltered environment as the cache file's bytes, and back; decode returns nullopt for
// bytes that are not a whole, valid cache file of `key_name` (environment_cache_name).
std::vector<std::uint8_t> encode_prefiltered(const pbr::PrefilteredEnvironment& env, const std::string& key_name);
std::optional<pbr::PrefilteredEnvironment> decode_prefiltered(const std::vector<std::uint8_t>& bytes,
                                                              const std::string& key_name);
// A payload in a valid header of `key_name` (what encode_prefiltered wraps its payload in; the
// fuzz target wraps its inputs, so that they reach the payload's parser past the hashes).
std::vector<std::uint8_t> cache_file_bytes(const std::vector<std::uint8_t>& payload, const std::string& key_name);

struct CachedEnvironment {
    pbr::PrefilteredEnvironment environment;
    bool hit = false;     // read from the cache, not prefiltered
    std::string warning;  // the cache could not be written (one line); empty if it could
};

// The file decoded, bounded and prefiltered — or read from `folder` when it holds a valid
// result, and stored there after a prefilter. `folder` "" = no cache. Throws what
// read_environment throws for a file that cannot be decoded (never for the cache).
CachedEnvironment prefiltered_environment(const EnvironmentFile& file, const std::string& folder,
                                          const PrefilterSettings& settings = {});

// The same for the built-in studio (pbr::studio_environment(), the light without --env), the
// result pbr::default_studio_environment() holds. Its key hashes the studio's texels in place of
// a file's bytes, so a change to the studio is a new key.
std::string studio_cache_name();
CachedEnvironment prefiltered_studio(const std::string& folder);

}  // namespace rk::cli
