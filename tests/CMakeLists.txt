# tests/: doctest unit tests per stage (test_<stage>.cpp, one executable each),
# the OpenGL oracle (tests/oracle, Mesa llvmpipe through EGL surfaceless), and the
# command-line tests (tests/cli).
find_package(doctest CONFIG REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)

file(GLOB ORACLE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/oracle/*.cpp)
add_library(rasterkit_oracle STATIC ${ORACLE_SOURCES})
target_include_directories(rasterkit_oracle PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rasterkit_oracle PUBLIC glm::glm PRIVATE OpenGL::EGL OpenGL::OpenGL)

add_library(rasterkit_doctest_main OBJECT doctest_main.cpp)
target_link_libraries(rasterkit_doctest_main PUBLIC doctest::doctest)

file(GLOB TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src} $<TARGET_OBJECTS:rasterkit_doctest_main>)
  # OpenImageIO directly: the tests read back the EXRs the module writes. The command line's
  # library (tools/) only where a test calls it (below), so a tree that builds a few tests
  # alone (the TSan one) does not compile it.
  target_link_libraries(${name} PRIVATE rasterkit_scenes rasterkit_image_files rasterkit_output rasterkit_oracle doctest::doctest
                        OpenImageIO::OpenImageIO)
  target_include_directories(${name} SYSTEM PRIVATE ${STB_INCLUDE_DIR})
  add_dependencies(${name} rasterkit_oiio rasterkit_mesh_codecs)
  target_compile_definitions(${name} PRIVATE
    RASTERKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" RASTERKIT_BINARY_DIR="${PROJECT_BINARY_DIR}")
  add_test(NAME ${name} COMMAND ${name})
  # No test reads or fills the user's environment cache: those that test it name their own.
  set_tests_properties(${name} PROPERTIES TIMEOUT 300 ENVIRONMENT RASTERKIT_CACHE_DIR=none)
endforeach()

# Command-line tests: each tests/cli/*.sh runs the real executable.
file(GLOB CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
foreach(script ${CLI_TESTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME cli_${name} COMMAND bash ${script} $<TARGET_FILE:rasterkit> ${CMAKE_CURRENT_BINARY_DIR}/cli_${name})
  set_tests_properties(cli_${name} PROPERTIES TIMEOUT 300 ENVIRONMENT RASTERKIT_CACHE_DIR=none)
endforeach()

target_link_libraries(test_cli_output PRIVATE rasterkit_cli)
target_link_libraries(test_environment_cache PRIVATE rasterkit_cli)
target_link_libraries(test_image_similarity PRIVATE rasterkit_cli)
if(TARGET test_explain)
  target_link_libraries(test_explain PRIVATE rasterkit_cli)
  # Every scene's every frame explained at random pixels: traced renders run the reference lanes.
  set_tests_properties(test_explain PROPERTIES TIMEOUT 1200)
endif()

# Coverage is checked on the benchmark's W3 triangles against GL; the lane paths on its workloads;
# the benchmark's scene frames and their check.
foreach(t test_coverage test_lane_paths test_bench_scene_frames)
  if(TARGET ${t})
    target_link_libraries(${t} PRIVATE rasterkit_bench)
  endif()
endforeach()
# The CLI's depth-oracle test runs the real executable.
if(TARGET test_cli_depth_oracle)
  target_compile_definitions(test_cli_depth_oracle PRIVATE RASTERKIT_EXE="$<TARGET_FILE:rasterkit>")
  add_dependencies(test_cli_depth_oracle rasterkit)
endif()

# The figures test runs the real executable (`rasterkit figures`: every figure of docs/figures,
# about 18 s wall and 4.5 s CPU in Release on 2 busy cores) and compares with docs/figures. Only
# in the Release tree: the figures were made by a Release build, and the sanitizer trees (another
# compiler, many times slower) would pay most of a minute for a check of the docs, not of memory.
if(TARGET test_figures)
  if(RASTERKIT_SANITIZE OR RASTERKIT_FUZZ)
    set_tests_properties(test_figures PROPERTIES DISABLED TRUE)
  endif()
  target_compile_definitions(test_figures PRIVATE RASTERKIT_EXE="$<TARGET_FILE:rasterkit>")
  add_dependencies(test_figures rasterkit)
endif()

# The longest tests start first under `ctest -j` (COST: higher starts earlier), so that no long
# test runs alone at the end. A fresh tree has no timing data of its own (Testing/Temporary/
# CTestCostData.txt), hence this table. Data: test name, then its COST in seconds, as a CI run
# timed it under ASan + UBSan -O1 (the slowest tree) on 2 cores, two tests at a time; only the
# order matters. Tests not listed took under 10 s there.
set(RASTERKIT_TEST_COSTS
    test_lane_paths 137 test_landscape 70 cli_model_look 66 cli_commands 40 test_fireplace 27 cli_bad_flags 21
    cli_bad_models 20 cli_output_safety 18 test_adversarial 15 test_shadow 14 test_model_loading 13
    cli_bench_frames 21)
while(RASTERKIT_TEST_COSTS)
  list(POP_FRONT RASTERKIT_TEST_COSTS name cost)
  if(TEST ${name})
    set_tests_properties(${name} PROPERTIES COST ${cost})
  endif()
endwhile()
add_subdirectory(web)
