# tools/bench/: the benchmark workloads of `rasterkit bench` (on pipeline/ only).
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(rasterkit_bench STATIC ${BENCH_SOURCES})
target_include_directories(rasterkit_bench PUBLIC ${PROJECT_SOURCE_DIR}/tools)
target_link_libraries(rasterkit_bench PUBLIC rasterkit_pipeline)
