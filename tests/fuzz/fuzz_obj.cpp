// Fuzz target: the OBJ loader with its MTL file. The input is "<obj>\0<mtl>": the part after the
// first NUL byte is written as fuzz.mtl beside the OBJ (which names it with `mtllib fuzz.mtl` in
// the seeds), so that material parsing and texture lookup are reached too.
#include "scenes/model/model.h"

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <new>
#include <string>
#include <unistd.h>

namespace {

std::string folder() {
    static const std::string dir = [] {
        char name[] = "/tmp/rk-fuzz-obj-XXXXXX";
        return std::string(::mkdtemp(name) ? name : "/tmp");
    }();
    return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto* nul = static_cast<const std::uint8_t*>(std::memchr(data, 0, size));
    const std::size_t obj_size = nul ? std::size_t(nul - data) : size;
    const std::string dir = folder();
    const std::string mtl_path = dir + "/fuzz.mtl";
    if (FILE* f = std::fopen(mtl_path.c_str(), "wb")) {
        if (nul) std::fwrite(nul + 1, 1, size - obj_size - 1, f);
        std::fclose(f);
    }
    try {
        rk::Model model = rk::detail::load_obj(dir + "/fuzz.obj", std::vector<std::uint8_t>(data, data + obj_size));
        rk::detail::finish_model(model);
    } catch (const rk::ModelError&) {
    } catch (const std::bad_alloc&) {
    }
    return 0;
}
