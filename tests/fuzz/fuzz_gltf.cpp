// Fuzz target: the glTF loader, .glb (input starting with the "glTF" magic) and .gltf (anything
// else), through the public entry point that load_model calls, then the finishing checks. A
// ModelError is the expected answer to a bad file; any other exception, a crash or a sanitizer
// report is a bug. External URIs resolve against a folder that does not exist.
#include "scenes/model/model.h"

#include <cstdint>
#include <cstring>
#include <new>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const bool binary = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
    try {
        rk::Model model = rk::detail::load_gltf(binary ? "/nonexistent/fuzz.glb" : "/nonexistent/fuzz.gltf",
                                                std::vector<std::uint8_t>(data, data + size), binary);
        rk::detail::finish_model(model);
    } catch (const rk::ModelError&) {
    } catch (const std::bad_alloc&) {  // a header that asks for more than the fuzzer's memory limit
    }
    return 0;
}
