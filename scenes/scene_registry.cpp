#include "scenes/scene.h"

#include "scenes/basic_scene.h"
#include "scenes/fireplace_scene.h"
#include "scenes/landscape/landscape_scene.h"
#include "scenes/raster_stages_scene.h"
#include "scenes/shadow_scene.h"

#include <array>

namespace rk {

namespace {

// The built-in scenes by name, so that a run builds only the scene it renders: constructing a
// scene builds its assets (the fireplace's noise textures, the landscape's terrain, the shadow
// scene's meshes), which cost far more than a small frame of another scene. Each name must be
// the one its scene's name() returns (tests/test_scene_registry.cpp checks it).
struct SceneEntry {
    const char* name;
    std::unique_ptr<Scene> (*make)();
};
constexpr std::array scene_table{
    SceneEntry{"basic", make_basic_scene},
    SceneEntry{"fireplace", make_fireplace_scene},
    SceneEntry{"shadow", make_shadow_scene},
    SceneEntry{"landscape", make_landscape_scene},
    SceneEntry{"raster-stages", make_raster_stages_scene},
};

}  // namespace

std::vector<std::string> builtin_scene_names() {
    std::vector<std::string> names;
    for (const SceneEntry& e : scene_table) names.emplace_back(e.name);
    return names;
}

std::vector<std::unique_ptr<Scene>> builtin_scenes() {
    std::vector<std::unique_ptr<Scene>> s;
    for (const SceneEntry& e : scene_table) s.push_back(e.make());
    return s;
}

std::size_t find_named(std::span<const NamedItem> items, const std::string& name, const char* kind,
                       const std::string& scene) {
    if (name.empty() && !items.empty()) return 0;
    for (std::size_t i = 0; i < items.size(); ++i)
        if (items[i].name == name) return i;
    std::string list;
    for (const NamedItem& item : items) list += (list.empty() ? "" : ", ") + item.name;
    throw std::invalid_argument("scene '" + scene + "' has no " + kind + " '" + name + "' (" + kind + "s: " + list +
                                ")");
}

std::unique_ptr<Scene> find_scene(const std::string& name) {
    for (const SceneEntry& e : scene_table)
        if (name == e.name) return e.make();
    return nullptr;
}

std::vector<SceneParameter> Scene::parameters(const std::string& frame) const {
    find_named(frames(), frame, "frame", name());
    return {};
}

std::vector<NamedItem> camera_items(std::span<const NamedCamera> cameras) {
    std::vector<NamedItem> items;
    for (const NamedCamera& c : cameras) items.push_back({c.name, c.description});
    return items;
}

}  // namespace rk
