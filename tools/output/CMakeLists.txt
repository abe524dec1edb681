# tools/output/: what the command line writes. Frame encoders (PNG, EXR with AOVs, JPEG/TIFF/HDR;
# image_output.h) and files that appear whole or not at all (whole_files.h). The scenes read
# images (scenes/image_files/) but never write files.
add_library(rasterkit_output STATIC image_output.cpp whole_files.cpp)
target_link_libraries(rasterkit_output PUBLIC rasterkit_image_files rasterkit_raster glm::glm)
target_include_directories(rasterkit_output PUBLIC ${PROJECT_SOURCE_DIR})
