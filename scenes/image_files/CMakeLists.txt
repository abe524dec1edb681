# scenes/image_files/: reading and writing image files. A library of its own below the scenes
# (textures) and the command line (frames), depending only on raster/. OpenImageIO lives in a
# module of its own (rasterkit_oiio.so, oiio_module.h), loaded on first use, never linked.
add_library(rasterkit_image_files STATIC image_output.cpp png_codec.cpp texture_decoding.cpp whole_files.cpp
            oiio_module.cpp)
target_link_libraries(rasterkit_image_files PUBLIC rasterkit_raster glm::glm PRIVATE ${CMAKE_DL_LIBS})
target_include_directories(rasterkit_image_files SYSTEM PRIVATE ${STB_INCLUDE_DIR})

add_library(rasterkit_oiio MODULE oiio_plugin.cpp)
target_link_libraries(rasterkit_oiio PRIVATE OpenImageIO::OpenImageIO)
target_include_directories(rasterkit_oiio PRIVATE ${PROJECT_SOURCE_DIR})
# No "lib" prefix; next to the executable, where oiio_module() looks first.
set_target_properties(rasterkit_oiio PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}
                      CXX_VISIBILITY_PRESET hidden)
install(TARGETS rasterkit_oiio LIBRARY DESTINATION lib/rasterkit)

# Debian 12's stb_image (v2.27, git 2022-09-08) lets its JPEG bit reader's count go negative on
# corrupt entropy-coded data (a marker found while refilling leaves fewer bits than the fast AC
# path then takes), and the next refill shifts by 33: undefined, found by fuzz_image; the same
# report as stb's issue #1293, closed as fixed in stb's development branch. On corrupt data only
# garbage bits in the bit buffer result (the shift's value is discarded into a corrupt image);
# memory accesses stay bounded, and ASan keeps checking them. Only this shift check is turned
# off, only in the one file that compiles stb (docs/robustness.md, "Fuzzing").
if(RASTERKIT_SANITIZE OR RASTERKIT_FUZZ)
  set_source_files_properties(png_codec.cpp PROPERTIES COMPILE_OPTIONS "-fno-sanitize=shift-exponent")
endif()
