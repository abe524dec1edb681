// `rasterkit explain`'s result: one pixel's history through a frame (docs/explain.md), and its
// text, JSON and magnified-crop forms. The frame is rendered with a pixel trace active
// (pipeline/pixel_trace.h): first for the pixel, then — when its fragments looked into another
// pass (a shadow map, a reflection map) — again with those passes' texels traced too.
#pragma once

#include "pipeline/pixel_trace.h"
#include "scenes/scene.h"

#include <nlohmann/json_fwd.hpp>

#include <functional>
#include <memory>
#include <optional>
#include <string>

namespace rk::cli {

struct PixelHistory {
    std::string source;     // "scene landscape, frame final, camera ..." or "model FILE"
    int width = 0, height = 0;
    int x = 0, y = 0;       // image coordinates, top-left origin (as the PNG shows)
    int window_y = 0;       // the same row in window coordinates (y up, GL's)
    RenderedFrame frame;    // the traced render (bit-identical to the normal one)
    std::unique_ptr<PixelTrace> trace;
    glm::vec4 frame_color{0.0f};  // the frame's colour at the pixel
    // The last traced pass whose colour attachment holds the frame's colour at the pixel after it
    // (direct), else the last that wrote colour there; −1: none.
    int final_pass = -1;
    glm::vec4 final_color{0.0f};  // that pass's colour at the pixel
    // The frame's colour is a pass's colour at the pixel; false: made after the passes (a
    // composite of panels, a visualisation of depth), or no traced pass drew there.
    bool direct = false;
};

// Throws UsageError when (x, y) (image coordinates) is outside a width × height frame.
void check_pixel_in_frame(int x, int y, int width, int height);

// Renders `render` (a fresh scene each time: a scene may keep passes between frames) with the
// pixel (x, y) in image coordinates traced. Throws UsageError when (x, y) is outside the frame.
PixelHistory explain_pixel(const std::function<RenderedFrame()>& render, const std::string& source, int width,
                           int height, int x, int y);

std::string history_text(const PixelHistory& h);
nlohmann::json history_json(const PixelHistory& h);
// The frame around the pixel, `radius` pixels each way, each pixel `zoom`×`zoom`, the pixel
// outlined; 8-bit sRGB PNG. Throws std::runtime_error when the file cannot be written.
void write_crop(const PixelHistory& h, const std::string& path, int radius = 16, int zoom = 8);

// GL's names for the state the history prints.
std::string blend_calls(const BlendState& b);  // "glEnable(GL_BLEND); glBlendFuncSeparate(...); ..."
const char* compare_name(CompareFunc f);         // "GL_LESS", ...

}  // namespace rk::cli
