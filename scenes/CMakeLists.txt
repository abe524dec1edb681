# scenes/: built-in scenes; scenes/model/: the model subsystem (scenes/model/input/: glTF and OBJ to rk::Model).
file(GLOB SCENES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/model/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/model/input/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/landscape/*.cpp)
add_library(rasterkit_scenes STATIC ${SCENES_SOURCES})
add_subdirectory(image_files)
target_link_libraries(rasterkit_scenes PUBLIC rasterkit_pipeline glm::glm PRIVATE rasterkit_image_files)

# Model input: tinygltf parses a glTF file once (header-only: scenes/model/input/gltf_parse.cpp
# compiles its implementation with the switches below; the TinyGLTF package's prebuilt library is
# not linked, so that only this configuration exists; its JSON is nlohmann::json). Our code checks
# and converts the result (scenes/model/input/gltf_*.cpp). OBJ is read by tinyobjloader, whose
# implementation is compiled from its header likewise (scenes/model/input/obj_parse.cpp): its
# shared library is not linked, so a run that reads no OBJ does not load it.
find_package(TinyGLTF CONFIG REQUIRED)  # for its header: TinyGLTF::TinyGLTF is not linked
get_target_property(TINYGLTF_INCLUDE_DIR TinyGLTF::TinyGLTF INTERFACE_INCLUDE_DIRECTORIES)
find_package(nlohmann_json 3 CONFIG REQUIRED)
find_package(tinyobjloader CONFIG REQUIRED)  # for its header: tinyobjloader::tinyobjloader is not linked
get_target_property(TINYOBJLOADER_INCLUDE_DIR tinyobjloader::tinyobjloader INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(rasterkit_scenes SYSTEM PRIVATE ${TINYGLTF_INCLUDE_DIR} ${TINYOBJLOADER_INCLUDE_DIR})
target_compile_definitions(rasterkit_scenes PRIVATE TINYGLTF_NO_STB_IMAGE TINYGLTF_NO_STB_IMAGE_WRITE)
target_link_libraries(rasterkit_scenes PRIVATE nlohmann_json::nlohmann_json)
# Sanitizer and fuzz builds leave tinyobjloader's own code uninstrumented, as its prebuilt
# library was: the checks under test are ours (obj_loader.cpp, instrumented as everything else).
if(RASTERKIT_SANITIZE OR RASTERKIT_FUZZ)
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/model/input/obj_parse.cpp PROPERTIES COMPILE_OPTIONS
                              -fno-sanitize=all)
endif()
