# tools/bench/: `rasterkit bench`. The library holds the workloads: W0–W4 on pipeline/ alone, the
# scene frames on the built-in scenes (scenes/). The command itself and its model and MSAA groups
# use the command line's options and frame source, so they are compiled into rasterkit_cli
# (tools/CMakeLists.txt takes BENCH_COMMAND_SOURCES).
set(BENCH_COMMAND_SOURCES bench_command.cpp bench_model.cpp bench_msaa.cpp)
list(TRANSFORM BENCH_COMMAND_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
set(BENCH_COMMAND_SOURCES ${BENCH_COMMAND_SOURCES} PARENT_SCOPE)
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM BENCH_SOURCES ${BENCH_COMMAND_SOURCES})
add_library(rasterkit_bench STATIC ${BENCH_SOURCES})
target_link_libraries(rasterkit_bench PUBLIC rasterkit_pipeline rasterkit_scenes)
