# scenes/: built-in scenes and the model loaders.
file(GLOB SCENES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/landscape/*.cpp)
add_library(rasterkit_scenes STATIC ${SCENES_SOURCES})
target_link_libraries(rasterkit_scenes PUBLIC rasterkit_pipeline glm::glm)

# Model loaders. tinygltf is used header-only: scenes/tinygltf_impl.cpp compiles its
# implementation once with the switches below (the TinyGLTF package's prebuilt shared library
# is not linked, so that only this configuration exists). tinyobjloader is a compiled library.
find_package(TinyGLTF CONFIG REQUIRED)  # for its header: TinyGLTF::TinyGLTF is not linked
get_target_property(TINYGLTF_INCLUDE_DIR TinyGLTF::TinyGLTF INTERFACE_INCLUDE_DIRECTORIES)
find_package(nlohmann_json 3 CONFIG REQUIRED)
find_package(tinyobjloader CONFIG REQUIRED)
target_include_directories(rasterkit_scenes SYSTEM PRIVATE ${TINYGLTF_INCLUDE_DIR})
target_compile_definitions(rasterkit_scenes PRIVATE
  TINYGLTF_NO_STB_IMAGE TINYGLTF_NO_STB_IMAGE_WRITE TINYGLTF_NO_EXTERNAL_IMAGE TINYGLTF_NO_FS)
target_link_libraries(rasterkit_scenes PRIVATE nlohmann_json::nlohmann_json
                      tinyobjloader::tinyobjloader OpenImageIO::OpenImageIO)
