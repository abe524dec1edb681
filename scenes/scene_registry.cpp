#include "scenes/scene.h"

#include "scenes/basic_scene.h"
#include "scenes/fireplace_scene.h"
#include "scenes/landscape/landscape_scene.h"
#include "scenes/raster_stages_scene.h"
#include "scenes/shadow_scene.h"

namespace rk {

std::vector<std::unique_ptr<Scene>> builtin_scenes() {
    std::vector<std::unique_ptr<Scene>> s;
    s.push_back(make_basic_scene());
    s.push_back(make_fireplace_scene());
    s.push_back(make_shadow_scene());
    s.push_back(make_landscape_scene());
    s.push_back(make_raster_stages_scene());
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
    for (auto& s : builtin_scenes())
        if (s->name() == name) return std::move(s);
    return nullptr;
}

std::vector<NamedItem> camera_items(std::span<const NamedCamera> cameras) {
    std::vector<NamedItem> items;
    for (const NamedCamera& c : cameras) items.push_back({c.name, c.description});
    return items;
}

}  // namespace rk
