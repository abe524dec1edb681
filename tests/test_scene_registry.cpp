// The built-in scenes' registry (scenes/scene_registry.cpp): find_scene constructs only the
// scene asked for, by the name in the registry's table, so each table name must be the name
// its scene reports, and the table must list every scene builtin_scenes() constructs.
#include "scenes/scene.h"

#include <doctest/doctest.h>

#include <string>
#include <vector>

using namespace rk;

TEST_CASE("each registered scene name finds the scene that reports that name") {
    const std::vector<std::string> names = builtin_scene_names();
    const auto all = builtin_scenes();
    REQUIRE(names.size() == all.size());
    for (std::size_t i = 0; i < names.size(); ++i) {
        CAPTURE(names[i]);
        CHECK(all[i]->name() == names[i]);
        const auto one = find_scene(names[i]);
        REQUIRE(one != nullptr);
        CHECK(one->name() == names[i]);
    }
}

TEST_CASE("an unknown scene name finds nothing") {
    CHECK(find_scene("no-such-scene") == nullptr);
    CHECK(find_scene("") == nullptr);
    CHECK(find_scene("Basic") == nullptr);  // names are case-sensitive
}
