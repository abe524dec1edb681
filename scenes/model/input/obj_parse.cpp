// tinyobjloader's implementation, compiled into rasterkit from Debian's header (as tinygltf's is
// in gltf_parse.cpp) rather than linked as its shared library: the shared library would be
// loaded and relocated by every run, also by the many that read no OBJ file. The header's
// defaults are those of Debian's libtinyobjloader.so (float real_t: no TINYOBJLOADER_USE_DOUBLE;
// no mapbox earcut), so obj_loader.cpp sees the same parser. obj_loader.cpp holds our code.
#define TINYOBJLOADER_IMPLEMENTATION  // once, here
#include <tiny_obj_loader.h>
