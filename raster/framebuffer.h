// The framebuffer: the attachments a pass renders into (OpenGL 4.5 §9, framebuffer objects).
//
// Attachments are borrowed images, not owned: a pass can render into an image that is, or
// later becomes, a texture of another pass (a shadow map, a reflection map).
//   color  — linear float RGBA (GL_RGBA32F); may be null (depth-only passes).
//   color8 — or instead an 8-bit unorm RGBA target (GL_RGBA8; GL_SRGB8_ALPHA8 when srgb8):
//            blending clamps and rounds as GL does for fixed-point buffers (raster/blend.h).
//   depth  — 32-bit float window depth (GL_DEPTH_COMPONENT32F), cleared to 1; may be null.
//   extra_color — further float colour attachments (GL_COLOR_ATTACHMENT1..3 as draw buffers
//            1..3), written by a fragment shader's extra outputs (pipeline/shader.h); each
//            may be null. Clears and blending touch attachment 0 only.
//   samples — 1, or 2/4/8 for a multisample framebuffer (GL_TEXTURE_2D_MULTISAMPLE attachments,
//            §9.2.3): every attachment then holds `samples` values per pixel, interleaved — sample s
//            of pixel (x, y) is image texel (x·samples + s, y). The fragment stage writes the
//            covered samples of one pixel together, from one shader invocation, and the resolve
//            reads a pixel's samples together: interleaved, they share a cache line (4 float RGBA
//            samples are 64 bytes) where one plane per sample would touch `samples` lines.
//            width() is the width in pixels (the images are samples times as wide);
//            raster/multisample_resolve.h averages the samples into a single-sample image.
#pragma once

#include "raster/color.h"
#include "raster/image.h"
#include "raster/sample_pattern.h"

#include <glm/glm.hpp>

#include <array>
#include <stdexcept>

namespace rk {

struct Framebuffer {
    Image2D<glm::vec4>* color = nullptr;
    Image2D<float>* depth = nullptr;
    Image2D<Rgba8>* color8 = nullptr;
    bool srgb8 = false;  // color8 holds sRGB-encoded colour (GL_SRGB8_ALPHA8, GL_FRAMEBUFFER_SRGB on)
    int samples = 1;     // samples per pixel (raster/sample_pattern.h)
    static constexpr int max_extra_color = 3;  // = max_extra_draw_buffers (pipeline/shader.h)
    std::array<Image2D<glm::vec4>*, max_extra_color> extra_color{};

    // The number of extra attachment slots in use: one past the last non-null one.
    int extra_color_count() const {
        int n = 0;
        for (int i = 0; i < max_extra_color; ++i)
            if (extra_color[static_cast<std::size_t>(i)]) n = i + 1;
        return n;
    }
    int width() const {
        return first_size([](const auto& image) { return image.width; }) / samples;
    }
    int height() const {
        return first_size([](const auto& image) { return image.height; });
    }

    // Throws std::invalid_argument when there is no attachment, two colour attachments, or
    // attachments of different sizes.
    void validate() const {
        if (!color && !color8 && !depth && extra_color_count() == 0)
            throw std::invalid_argument("framebuffer has no attachment");
        if (color && color8) throw std::invalid_argument("framebuffer has both a float and an 8-bit colour attachment");
        if (!samples_supported(samples)) throw std::invalid_argument("framebuffer sample count must be 1, 2, 4 or 8");
        if (first_size([](const auto& image) { return image.width; }) % samples != 0)
            throw std::invalid_argument("multisample attachments must be samples times as wide as the framebuffer");
        const int w = width() * samples, h = height();  // the images' own width
        const auto differs = [&](const auto* image) { return image && (image->width != w || image->height != h); };
        bool bad = differs(color8) || differs(depth);
        for (const Image2D<glm::vec4>* e : extra_color) bad = bad || differs(e);
        if (bad) throw std::invalid_argument("framebuffer attachments differ in size");
    }

private:
    // The size of the first attachment present: colour, then depth, then the extra ones.
    template <class Size>
    int first_size(Size size) const {
        if (color) return size(*color);
        if (color8) return size(*color8);
        if (depth) return size(*depth);
        for (const Image2D<glm::vec4>* e : extra_color)
            if (e) return size(*e);
        return 0;
    }
};

// Owns a colour and a depth image of one size; fb() lends both as a Framebuffer.
struct RenderTarget {
    Image2D<glm::vec4> color;
    Image2D<float> depth;

    RenderTarget(int width, int height) : color(width, height, glm::vec4(0.0f)), depth(width, height, 1.0f) {}
    Framebuffer fb() { return Framebuffer{&color, &depth}; }
};

}  // namespace rk
