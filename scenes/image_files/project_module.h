// Finding and loading one of the project's shared modules (rasterkit_oiio.so, rasterkit_mesh_codecs.so):
// objects that link a heavy library and are opened with dlopen on first use, so that a run which
// needs none of them loads none of them. Each module exports one C function that returns its table
// of entry points; the caller checks the table's ABI version.
#pragma once

#include <string>

namespace rk {

struct LoadedModule {
    const void* table = nullptr;  // what the module's entry function returned, or null
    std::string failure;          // why it could not be loaded (when table is null)
};

// Looks for `file` at $`variable` if set, else next to the executable, in its parent folder (the
// build tree's tests) and in ../lib/rasterkit/ (an installation); opens it (never closed) and
// returns the address of its exported `entry` function, or null with `failure` saying why.
void* find_project_module_entry(const char* file, const char* variable, const char* entry, std::string& failure);

// The same, and calls `entry` (no arguments, returns a const Table*), through a pointer of the
// function's own type: calling it through another type is undefined (UBSan's -fsanitize=function).
template <class Table>
LoadedModule load_project_module(const char* file, const char* variable, const char* entry) {
    LoadedModule result;
    void* symbol = find_project_module_entry(file, variable, entry, result.failure);
    if (!symbol) return result;
    using Entry = const Table* (*)();
    result.table = reinterpret_cast<Entry>(symbol)();
    if (!result.table) result.failure = std::string(file) + " is not a module of this version of rasterkit";
    return result;
}

}  // namespace rk
