# tests/fuzz/: libFuzzer targets (configure with clang and -DRASTERKIT_FUZZ=ON; see
# tests/fuzz/run.sh and docs/robustness.md). Every library below is compiled with
# -fsanitize=fuzzer-no-link,address,undefined by the top-level CMakeLists.txt.
set(FUZZ_TARGETS gltf obj image raster cli env env_cache)
foreach(t ${FUZZ_TARGETS})
  add_executable(fuzz_${t} fuzz_${t}.cpp)
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz_${t} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
endforeach()
target_link_libraries(fuzz_gltf PRIVATE rasterkit_scenes)
add_dependencies(fuzz_gltf rasterkit_mesh_codecs)  # compressed meshes decode through the module
target_link_libraries(fuzz_obj PRIVATE rasterkit_scenes)
target_link_libraries(fuzz_image PRIVATE rasterkit_image_files)
target_link_libraries(fuzz_raster PRIVATE rasterkit_pipeline)
target_include_directories(fuzz_raster PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(fuzz_cli PRIVATE rasterkit_cli)
target_link_libraries(fuzz_env_cache PRIVATE rasterkit_cli)
target_link_libraries(fuzz_env PRIVATE rasterkit_scenes)
add_dependencies(fuzz_env rasterkit_oiio)  # decodes through the module
list(TRANSFORM FUZZ_TARGETS PREPEND fuzz_)
add_custom_target(fuzz_all DEPENDS ${FUZZ_TARGETS})
