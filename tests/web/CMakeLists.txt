# The web page's tests (docs/web.md): the WebAssembly build's frames against the native build's
# (test_wasm_frames.sh), and the page in headless Chromium (test_web_page.py). Both skip, saying
# why, when emscripten or Chromium is not installed (tools/setup.sh web installs them).
add_executable(web_frame_dump frame_dump.cpp ${PROJECT_SOURCE_DIR}/tools/web/web_api.cpp)
target_link_libraries(web_frame_dump PRIVATE rasterkit_scenes rasterkit_output rasterkit_image_files)

add_test(NAME web_wasm_frames COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_wasm_frames.sh $<TARGET_FILE:rasterkit>
         $<TARGET_FILE:web_frame_dump> ${CMAKE_CURRENT_BINARY_DIR}/wasm_frames)
add_test(NAME web_page COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_web_page.py $<TARGET_FILE:rasterkit>
         ${CMAKE_CURRENT_BINARY_DIR}/web_page)
# 77: the tool it needs is missing (printed); it builds the WebAssembly module first.
set_tests_properties(web_wasm_frames web_page PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 1500 RUN_SERIAL ON)
