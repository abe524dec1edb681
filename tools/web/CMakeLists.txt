# The WebAssembly build (Debian's emscripten: tools/web/build.sh runs emcmake cmake here through the
# top-level CMakeLists.txt): raster/, pipeline/ and the built-in scenes, the page's API
# (web_api.h) and the frame writer the bit-identity test runs under node (frame_dump.cpp).
# No OpenImageIO, no libjpeg and no model loader: the page renders the built-in scenes, PNG goes
# through stb. The lane type is raster/pack.h's portable Pack (no AVX2 in WebAssembly);
# -ffp-contract=off comes from the top level, so every float operation is the native build's.
option(RASTERKIT_WEB_THREADS "Build with pthreads (SharedArrayBuffer: the page must be cross-origin isolated)" OFF)

# emcc's sysroot leaves out /usr/include: Debian's header-only libraries come in through a folder
# that holds only them (all of /usr/include would bring glibc's headers).
set(web_include ${CMAKE_BINARY_DIR}/web-include)
file(MAKE_DIRECTORY ${web_include})
foreach(dir glm stb)
  file(CREATE_LINK /usr/include/${dir} ${web_include}/${dir} SYMBOLIC)
endforeach()
add_library(glm::glm INTERFACE IMPORTED)
target_include_directories(glm::glm SYSTEM INTERFACE ${web_include})
add_library(Threads::Threads INTERFACE IMPORTED)
if(RASTERKIT_WEB_THREADS)
  add_compile_options(-pthread)
  add_link_options(-pthread)
endif()
add_compile_options(-msimd128)
# C++ exceptions as WebAssembly's own (emcc's default ignores them: a throw would abort): the
# scenes report a bad request by throwing std::invalid_argument, which rk_render turns into rk_error().
add_compile_options(-fwasm-exceptions)
add_link_options(-fwasm-exceptions)

add_subdirectory(${PROJECT_SOURCE_DIR}/raster ${CMAKE_BINARY_DIR}/raster)
add_subdirectory(${PROJECT_SOURCE_DIR}/pipeline ${CMAKE_BINARY_DIR}/pipeline)
file(GLOB web_scene_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenes/*.cpp
     ${PROJECT_SOURCE_DIR}/scenes/landscape/*.cpp)
add_library(rasterkit_scenes STATIC ${web_scene_sources})
target_link_libraries(rasterkit_scenes PUBLIC rasterkit_pipeline glm::glm)
# Writing frames (PNG only: EXR's OpenImageIO module cannot be loaded here and says so).
set(web_image_sources scenes/image_files/png_codec scenes/image_files/oiio_module scenes/image_files/project_module
    tools/output/image_output tools/output/whole_files)
list(TRANSFORM web_image_sources PREPEND ${PROJECT_SOURCE_DIR}/)
list(TRANSFORM web_image_sources APPEND .cpp)
add_library(rasterkit_image_files STATIC ${web_image_sources})
target_link_libraries(rasterkit_image_files PUBLIC rasterkit_raster glm::glm)

# The page's module: rasterkit.js + rasterkit.wasm (createRasterkit(), web_api.h's functions).
set(web_exports _rk_catalog _rk_render _rk_error _rk_width _rk_height _rk_pixels _rk_color _rk_depth _rk_png
    _rk_png_size _rk_frame_ms _malloc _free)
list(JOIN web_exports "," web_exports)
set(web_link_options -sMODULARIZE=1 -sEXPORT_NAME=createRasterkit -sALLOW_MEMORY_GROWTH=1 -sINITIAL_MEMORY=128MB
    -sEXPORTED_FUNCTIONS=${web_exports} -sEXPORTED_RUNTIME_METHODS=ccall,UTF8ToString,HEAPU8,HEAPF32
    -sENVIRONMENT=web,worker,node -sEXIT_RUNTIME=0)
if(RASTERKIT_WEB_THREADS)
  # The workers are started with the module: a thread created later would wait for the page's
  # main thread, which waits for the frame. The page renders with up to 4 threads; the landscape
  # keeps seven passes (each a pool of threads − 1 workers) between frames, the others start
  # theirs per frame: 24 covers both.
  list(APPEND web_link_options -sPTHREAD_POOL_SIZE=24 -sMAXIMUM_MEMORY=2GB)
endif()
add_executable(rasterkit_web web_api.cpp)
target_link_libraries(rasterkit_web PRIVATE rasterkit_scenes rasterkit_image_files)
target_link_options(rasterkit_web PRIVATE ${web_link_options})
set_target_properties(rasterkit_web PROPERTIES OUTPUT_NAME rasterkit SUFFIX .js RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
