# rasterkit — a pure-CPU software rasterizer that follows OpenGL 4.5's conventions.
# Layers (dependencies flow one way): tools → scenes → pipeline → raster.
cmake_minimum_required(VERSION 3.25)
project(rasterkit VERSION 0.1 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(RASTERKIT_NATIVE "Compile for this machine's CPU (-march=native)" ON)
option(RASTERKIT_TESTS "Build the tests (needs doctest, EGL and GL for the oracle)" ON)
set(RASTERKIT_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined")
option(RASTERKIT_FUZZ "Build the libFuzzer targets of tests/fuzz (needs clang; sanitizes everything)" OFF)
option(RASTERKIT_WERROR "Treat compiler warnings as errors (tools/test.sh's release part turns it on)" OFF)

add_compile_options(-Wall -Wextra)
if(RASTERKIT_WERROR)
  add_compile_options(-Werror)
endif()
# No silent fused multiply-adds: g++ contracts a*b+c into an FMA wherever it inlines, so the
# same formula could round differently in two code paths (early vs late depth, one draw vs
# another). Every result must be reproducible from the formula in the code.
add_compile_options(-ffp-contract=off)
# The WebAssembly build (emcmake cmake, tools/web/build.sh): raster/, pipeline/ and the built-in
# scenes for the browser page (docs/web.md), nothing else.
if(EMSCRIPTEN)
  add_subdirectory(tools/web)
  return()
endif()
if(RASTERKIT_NATIVE)
  add_compile_options(-march=native)
endif()
if(RASTERKIT_SANITIZE)
  # Every report stops the run: a sanitizer finding must fail CI, not scroll past.
  add_compile_options(-fsanitize=${RASTERKIT_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${RASTERKIT_SANITIZE})
endif()
if(RASTERKIT_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(glm CONFIG REQUIRED)
# OpenImageIO: Debian 12's CMake package names /usr/include/opencv4 in its interface (a
# path that exists only with libopencv-dev installed), so use its pkg-config file instead.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OpenImageIO REQUIRED IMPORTED_TARGET OpenImageIO)
add_library(OpenImageIO::OpenImageIO ALIAS PkgConfig::OpenImageIO)
find_package(Threads REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_path(STB_INCLUDE_DIR stb/stb_image_write.h REQUIRED)
# libjpeg-turbo's static library: JPEG textures are decoded in-process, and runs that read no
# JPEG load no JPEG library (scenes/image_files/jpeg_codec.h).
find_path(JPEG_INCLUDE_DIR jpeglib.h REQUIRED)
find_library(JPEG_STATIC_LIBRARY NAMES libjpeg.a REQUIRED)

add_subdirectory(raster)
add_subdirectory(pipeline)
add_subdirectory(scenes)
add_subdirectory(tools)
if(RASTERKIT_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(RASTERKIT_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
