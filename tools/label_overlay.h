// Captions over a rendered frame (the frame's FrameLabel list), for `rasterkit figures`: white
// text on a translucent dark box, rendered with stb_truetype (Debian libstb-dev) from the
// DejaVu Sans font of Debian's fonts-dejavu-core package.
#pragma once

#include "scenes/scene.h"

namespace rk::cli {

// The font file the captions are set in.
inline constexpr const char* label_font_path = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

// Draws frame.labels into frame.color (linear, premultiplied, bottom row first). Labels are
// clipped at the image border. Throws std::runtime_error when the font cannot be read.
void draw_labels(RenderedFrame& frame);

}  // namespace rk::cli
