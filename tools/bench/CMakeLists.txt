# tools/bench/: the benchmark workloads of `rasterkit bench`: W0–W4 on pipeline/ alone, the scene
# frames on the built-in scenes (scenes/).
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(rasterkit_bench STATIC ${BENCH_SOURCES})
target_include_directories(rasterkit_bench PUBLIC ${PROJECT_SOURCE_DIR}/tools)
target_link_libraries(rasterkit_bench PUBLIC rasterkit_pipeline rasterkit_scenes)
