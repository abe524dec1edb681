#include "scenes/image_files/oiio_module.h"

#include "scenes/image_files/project_module.h"

#include <stdexcept>

namespace rk {

namespace {

struct Loaded {
    const RkOiioModule* module = nullptr;
    std::string failure;  // why it could not be loaded
};

Loaded load() {
    const LoadedModule found = load_project_module<RkOiioModule>(oiio_module_file, oiio_module_variable, "rasterkit_oiio_module");
    Loaded result{static_cast<const RkOiioModule*>(found.table), found.failure};
    if (result.module && result.module->abi_version != rk_oiio_abi_version) {
        result.module = nullptr;
        result.failure = std::string(oiio_module_file) + " is not a module of this version of rasterkit";
    }
    return result;
}

}  // namespace

const RkOiioModule& oiio_module(const std::string& path, const std::string& what) {
    static const Loaded loaded = load();  // C++ §6.7.4: initialised once, thread-safe
    if (!loaded.module)
        throw std::runtime_error(path + ": " + what + " needs the OpenImageIO module " + oiio_module_file +
                                 ", which cannot be loaded: " + loaded.failure);
    return *loaded.module;
}

}  // namespace rk
