#include "scenes/scene.h"

#include "scenes/basic_scene.h"
#include "scenes/fireplace_scene.h"
#include "scenes/landscape/landscape_scene.h"
#include "scenes/shadow_scene.h"

namespace rk {

std::vector<std::unique_ptr<Scene>> builtin_scenes() {
    std::vector<std::unique_ptr<Scene>> s;
    s.push_back(make_basic_scene());
    s.push_back(make_fireplace_scene());
    s.push_back(make_shadow_scene());
    s.push_back(make_landscape_scene());
    return s;
}

std::unique_ptr<Scene> find_scene(const std::string& name) {
    for (auto& s : builtin_scenes())
        if (s->name() == name) return std::move(s);
    return nullptr;
}

}  // namespace rk
