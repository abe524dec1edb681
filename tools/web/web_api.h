// The web page's interface to the renderer: plain C functions over the built-in scenes
// (scenes/scene.h), exported from the WebAssembly module (tools/web/CMakeLists.txt) and called
// from tools/web/rasterkit.js; the same file compiles natively for the bit-identity test
// (tests/web/frame_dump.cpp), so both builds answer one request through the same code.
//
// One frame at a time: rk_render keeps its result until the next call, and the rk_* accessors
// read it. The scenes are constructed on first use and kept (their assets are built once).
#pragma once

#include <cstdint>

extern "C" {

// Every built-in scene as JSON: [{"name", "description", "cameras": [{"name", "description"}],
// "frames": [{"name", "description", "parameters": [{"name", "description", "value", "min", "max",
// "step", "choices"}]}]}, ...], in `rasterkit scenes`' order (scenes/scene_parameters.h).
const char* rk_catalog();

// Renders `frame` of `scene` from `camera` ("" = the frame's own) at width × height with `parameters`
// ("name=value,name=value", as `rasterkit render --set name=value`; "" for the frame as named), FrameRequest's fields
// (threads 0 = every hardware thread). Returns 0, or 1 with rk_error() saying why in one line (an unknown scene or
// frame, a bad size); the previous frame is kept then.
int rk_render(const char* scene, const char* frame, const char* camera, int width, int height, double time,
              const char* parameters, int threads);
const char* rk_error();

int rk_width();
int rk_height();
// The frame as `rasterkit render --out x.png` writes it: sRGB 8-bit, rows top first, RGBA with
// alpha 255 (a canvas's ImageData).
const std::uint8_t* rk_pixels();
// The frame's linear, premultiplied RGBA floats and its depth buffer, rows bottom first
// (rk_depth: null for a frame without one).
const float* rk_color();
const float* rk_depth();
// The frame's PNG file (the bytes `rasterkit render` writes), encoded on call.
const std::uint8_t* rk_png();
int rk_png_size();
// Wall-clock milliseconds of the last rk_render: the scene's render() and the sRGB encoding.
double rk_frame_ms();
}
