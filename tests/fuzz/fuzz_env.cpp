// Fuzz target: the environment map path (`render --env`): the header checks, then decoding
// through the OpenImageIO module (built next to the fuzz targets' folder, where oiio_module()
// looks). The input is read as an EXR when it starts with OpenEXR's magic number, else as a
// Radiance HDR. Either it decodes to an image of the declared size with finite, non-negative
// radiance, or it fails with a one-line std::runtime_error.
#include "scenes/model/model_environment.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <new>
#include <stdexcept>
#include <string>

namespace {

// What the memory check before rendering would allow the fuzzer's process (its -rss_limit_mb
// is 2560): a header declaring more is refused by the command line before it is decoded.
constexpr std::uint64_t decoding_budget = 256ull << 20;

bool one_line(const char* text) { return text[0] != '\0' && std::strchr(text, '\n') == nullptr; }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const bool exr = size >= 4 && std::memcmp(data, "\x76\x2f\x31\x01", 4) == 0;
    const std::string path = exr ? "fuzz.exr" : "fuzz.hdr";
    try {
        const rk::EnvironmentFile file = rk::environment_from_bytes(path, {data, data + size});
        if (file.decoding_bytes() > decoding_budget) return 0;
        const rk::Image2D<glm::vec4> env = rk::read_environment(file);
        if (env.width != file.header.width || env.height != file.header.height) std::abort();
        for (const glm::vec4& t : env.texels)
            for (int c = 0; c < 4; ++c)
                if (!std::isfinite(t[c]) || t[c] < 0.0f) std::abort();
    } catch (const std::bad_alloc&) {
    } catch (const std::runtime_error& e) {
        if (!one_line(e.what())) std::abort();
    }
    return 0;
}
