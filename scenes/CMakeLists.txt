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

# Compressed glTF geometry (KHR_draco_mesh_compression, EXT_meshopt_compression) is decoded by
# Draco and meshoptimizer in a module of their own, rasterkit_mesh_codecs.so
# (scenes/model/input/mesh_codecs.h), opened with dlopen on the first compressed file: neither
# library is linked into the executable.
find_package(draco CONFIG REQUIRED)
find_package(meshoptimizer CONFIG REQUIRED)
add_library(rasterkit_mesh_codecs MODULE model/input/codecs/mesh_codecs_plugin.cpp)
target_link_libraries(rasterkit_mesh_codecs PRIVATE draco::draco meshoptimizer::meshoptimizer)
target_include_directories(rasterkit_mesh_codecs PRIVATE ${PROJECT_SOURCE_DIR})
set_target_properties(rasterkit_mesh_codecs PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}
                      CXX_VISIBILITY_PRESET hidden)
add_dependencies(rasterkit_scenes rasterkit_mesh_codecs)
install(TARGETS rasterkit_mesh_codecs LIBRARY DESTINATION lib/rasterkit)
