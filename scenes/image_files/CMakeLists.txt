# scenes/image_files/: reading image files (textures, environments) and the codecs beneath them.
# A library of its own below the scenes and the command line (whose frame writing is
# tools/output/), depending only on raster/. OpenImageIO lives in a
# module of its own (rasterkit_oiio.so, oiio_module.h), loaded on first use, never linked.
add_library(rasterkit_image_files STATIC float_image_reading.cpp input_file.cpp jpeg_codec.cpp png_codec.cpp
            texture_decoding.cpp oiio_module.cpp project_module.cpp)
target_link_libraries(rasterkit_image_files PUBLIC rasterkit_raster glm::glm PRIVATE ${CMAKE_DL_LIBS} ${JPEG_STATIC_LIBRARY})
target_include_directories(rasterkit_image_files SYSTEM PRIVATE ${STB_INCLUDE_DIR} ${JPEG_INCLUDE_DIR})

add_library(rasterkit_oiio MODULE oiio_plugin.cpp)
target_link_libraries(rasterkit_oiio PRIVATE OpenImageIO::OpenImageIO)
target_include_directories(rasterkit_oiio PRIVATE ${PROJECT_SOURCE_DIR})
# No "lib" prefix; next to the executable, where oiio_module() looks first.
set_target_properties(rasterkit_oiio PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}
                      CXX_VISIBILITY_PRESET hidden)
install(TARGETS rasterkit_oiio LIBRARY DESTINATION lib/rasterkit)
