#include "scenes/image_files/project_module.h"

#include <cstdlib>
#include <dlfcn.h>
#include <filesystem>
#include <vector>

namespace rk {

namespace {

namespace fs = std::filesystem;

std::vector<fs::path> candidates(const char* file, const char* variable) {
    if (const char* forced = std::getenv(variable)) return {fs::path(forced)};
    std::error_code ec;
    const fs::path exe_dir = fs::read_symlink("/proc/self/exe", ec).parent_path();
    if (ec) return {fs::path(file)};
    return {exe_dir / file, exe_dir.parent_path() / file, exe_dir.parent_path() / "lib" / "rasterkit" / file};
}

}  // namespace

void* find_project_module_entry(const char* file, const char* variable, const char* entry, std::string& failure) {
    std::string tried;
    for (const fs::path& place : candidates(file, variable)) {
        std::error_code ec;
        if (!fs::exists(place, ec)) {
            tried += (tried.empty() ? "" : ", ") + place.string();
            continue;
        }
        // The handle is never closed: the module stays for the life of the process.
        void* handle = ::dlopen(place.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!handle) {
            const char* why = ::dlerror();
            failure = why ? why : place.string() + ": dlopen failed";
            // The loader's words for an mmap(2) refused under a memory limit (ulimit -v).
            if (failure.find("failed to map segment") != std::string::npos ||
                failure.find("cannot allocate memory") != std::string::npos ||
                failure.find("Cannot allocate memory") != std::string::npos)
                failure +=
                    " (out of memory: the module and its libraries need more address space than "
                    "the memory limit leaves)";
            return nullptr;
        }
        void* symbol = ::dlsym(handle, entry);
        if (!symbol) failure = place.string() + " is not a module of this version of rasterkit";
        return symbol;
    }
    failure = "not found at " + tried;
    return nullptr;
}

}  // namespace rk
