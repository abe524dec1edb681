# tools/: the rasterkit command line.
add_subdirectory(bench)
file(GLOB TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(rasterkit ${TOOL_SOURCES})
target_link_libraries(rasterkit PRIVATE rasterkit_scenes rasterkit_bench CLI11::CLI11)
set_target_properties(rasterkit PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
