#include "scenes/image_files/oiio_module.h"

#include <cstdlib>
#include <dlfcn.h>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <vector>

namespace rk {

namespace {

namespace fs = std::filesystem;

struct Loaded {
    const RkOiioModule* module = nullptr;
    std::string failure;  // why it could not be loaded
};

std::vector<fs::path> candidates() {
    if (const char* forced = std::getenv(oiio_module_variable)) return {fs::path(forced)};
    std::error_code ec;
    const fs::path exe_dir = fs::read_symlink("/proc/self/exe", ec).parent_path();
    if (ec) return {fs::path(oiio_module_file)};
    return {exe_dir / oiio_module_file, exe_dir.parent_path() / oiio_module_file,
            exe_dir.parent_path() / "lib" / "rasterkit" / oiio_module_file};
}

Loaded load() {
    Loaded result;
    const std::vector<fs::path> places = candidates();
    std::string tried;
    for (const fs::path& place : places) {
        std::error_code ec;
        if (!fs::exists(place, ec)) {
            tried += (tried.empty() ? "" : ", ") + place.string();
            continue;
        }
        // The handle is never closed: the module stays for the life of the process.
        void* handle = ::dlopen(place.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!handle) {
            const char* why = ::dlerror();
            result.failure = why ? why : place.string() + ": dlopen failed";
            // The loader's words for an mmap(2) refused under a memory limit (ulimit -v).
            if (result.failure.find("failed to map segment") != std::string::npos ||
                result.failure.find("cannot allocate memory") != std::string::npos ||
                result.failure.find("Cannot allocate memory") != std::string::npos)
                result.failure +=
                    " (out of memory: the module and its libraries need more address space than "
                    "the memory limit leaves)";
            return result;
        }
        using Entry = const RkOiioModule* (*)();
        auto entry = reinterpret_cast<Entry>(::dlsym(handle, "rasterkit_oiio_module"));
        const RkOiioModule* module = entry ? entry() : nullptr;
        if (!module || module->abi_version != rk_oiio_abi_version) {
            result.failure = place.string() + " is not a module of this version of rasterkit";
            return result;
        }
        result.module = module;
        return result;
    }
    result.failure = "not found at " + tried;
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
