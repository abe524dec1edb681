// Fuzz target: reading an environment cache file (tools/environment_cache.h), which another
// process, a crash or a full disk may have left in any state. The input is read once as a whole
// cache file, and once as a payload wrapped in a valid header (its key and hash right), so that
// it reaches the payload's parser past the hashes. Either is a valid prefiltered environment
// (that encodes back to the very bytes it was read from) or nullopt: never a crash, a hang or
// an allocation beyond what the input's size can hold.
#include "tools/environment_cache.h"

#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

const std::string key_name = "env-00000000000000000000000000000000.rkenv";

void read_back(const std::vector<std::uint8_t>& file) {
    const std::optional<rk::pbr::PrefilteredEnvironment> env = rk::cli::decode_prefiltered(file, key_name);
    if (env && rk::cli::encode_prefiltered(*env, key_name) != file) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::vector<std::uint8_t> bytes(data, data + size);
    read_back(bytes);
    read_back(rk::cli::cache_file_bytes(bytes, key_name));
    return 0;
}
