# tools/: the rasterkit command line. Everything but main() is a library, so that the tests and
# the argument-parser fuzz target (tests/fuzz) use the same code the executable runs.
add_subdirectory(bench)
add_subdirectory(output)
file(GLOB TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM TOOL_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(rasterkit_cli STATIC ${TOOL_SOURCES} ${BENCH_COMMAND_SOURCES})
# The files that use CLI11 (header-only: each file that includes it compiles most of it again)
# are compiled as one unit.
set(CLI11_SOURCES bench/bench_command bench/bench_model camera_options command_line compare_command figures_command flag_suggestion frame_source
    info_command matrices_command render_command scenes_command explain_command)
list(TRANSFORM CLI11_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
list(TRANSFORM CLI11_SOURCES APPEND .cpp)
set_source_files_properties(${CLI11_SOURCES} PROPERTIES UNITY_GROUP cli11)
set_target_properties(rasterkit_cli PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
target_link_libraries(rasterkit_cli PUBLIC rasterkit_scenes rasterkit_image_files rasterkit_output rasterkit_bench CLI11::CLI11)
find_package(nlohmann_json 3 CONFIG REQUIRED)
target_link_libraries(rasterkit_cli PUBLIC nlohmann_json::nlohmann_json)
# The environment cache's keys and checksums (tools/environment_cache.cpp): XXH3-128 of
# libxxhash, linked statically as libjpeg is, so that the executable names no library of its own.
find_path(XXHASH_INCLUDE_DIR xxhash.h REQUIRED)
find_library(XXHASH_STATIC_LIBRARY NAMES libxxhash.a REQUIRED)
target_include_directories(rasterkit_cli SYSTEM PRIVATE ${XXHASH_INCLUDE_DIR})
target_link_libraries(rasterkit_cli PRIVATE ${XXHASH_STATIC_LIBRARY})

add_executable(rasterkit main.cpp)
target_link_libraries(rasterkit PRIVATE rasterkit_cli)
set_target_properties(rasterkit PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# Start-up (docs/performance.md, "Start-up"): the C++ runtime linked statically, so the dynamic
# loader maps and relocates only libc and libm (about 1,980 -> 320 relocations, no lazy PLT
# fixups with -z now); --as-needed drops libraries nothing calls. The OpenImageIO module keeps
# its own shared libstdc++: its interface is C (scenes/image_files/oiio_module.h). Sanitizer
# runtimes want the shared C++ runtime, so those builds keep it.
if(NOT RASTERKIT_SANITIZE AND NOT RASTERKIT_FUZZ)
  target_link_options(rasterkit PRIVATE -static-libstdc++ -static-libgcc LINKER:-O1,--as-needed,-z,now,--hash-style=gnu)
endif()
# EXR files need the OpenImageIO module beside the executable (scenes/image_files/oiio_module.h).
add_dependencies(rasterkit rasterkit_oiio rasterkit_mesh_codecs)
install(TARGETS rasterkit RUNTIME DESTINATION bin)
