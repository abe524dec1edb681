#include "scenes/model/input/mesh_codecs.h"

#include "scenes/image_files/project_module.h"

namespace rk::detail {

const RkMeshCodecs* mesh_codecs(std::string& failure) {
    static const LoadedModule loaded = [] {  // C++ §6.7.4: initialised once, thread-safe
        LoadedModule found = load_project_module<RkMeshCodecs>(mesh_codecs_file, mesh_codecs_variable, "rasterkit_mesh_codecs");
        if (found.table && static_cast<const RkMeshCodecs*>(found.table)->abi_version != rk_mesh_codecs_abi_version) {
            found.table = nullptr;
            found.failure = std::string(mesh_codecs_file) + " is not a module of this version of rasterkit";
        }
        return found;
    }();
    failure = loaded.failure;
    return static_cast<const RkMeshCodecs*>(loaded.table);
}

}  // namespace rk::detail
