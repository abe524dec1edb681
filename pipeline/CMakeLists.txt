# pipeline/: draw calls, shaders, binning, passes and matrices on top of raster/.
file(GLOB_RECURSE PIPELINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(rasterkit_pipeline STATIC ${PIPELINE_SOURCES})
target_link_libraries(rasterkit_pipeline PUBLIC rasterkit_raster Threads::Threads)
