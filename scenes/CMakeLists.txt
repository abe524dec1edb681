# scenes/: built-in scenes, and model input (scenes/model_input/: glTF and OBJ to rk::Model).
file(GLOB SCENES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/model_input/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/landscape/*.cpp)
add_library(rasterkit_scenes STATIC ${SCENES_SOURCES})
add_subdirectory(image_files)
target_link_libraries(rasterkit_scenes PUBLIC rasterkit_pipeline glm::glm PRIVATE rasterkit_image_files)

# Model input: glTF JSON is parsed once with nlohmann::json and converted by our own code
# (scenes/model_input/gltf_*.cpp); OBJ is triangulated by tinyobjloader, a compiled library.
find_package(nlohmann_json 3 CONFIG REQUIRED)
find_package(tinyobjloader CONFIG REQUIRED)
target_link_libraries(rasterkit_scenes PRIVATE nlohmann_json::nlohmann_json
                      tinyobjloader::tinyobjloader)
