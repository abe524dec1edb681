// Multisample images and their resolve into a single-sample image — what glBlitFramebuffer
// from a multisample to a single-sample framebuffer does (OpenGL 4.5 §18.3.1: "the samples
// corresponding to each pixel location in the source are converted to a single sample before
// being written"; how is left to the implementation).
//
// Layout (raster/framebuffer.h): sample s of pixel (x, y) is texel (x·samples + s, y).
//
// Colour: a box filter, the average of the pixel's samples. Float (RGBA32F): summed in sample
// order in float, then multiplied by 1/samples (a power of two, so exact) — for dyadic inputs
// whose sum is representable the result is the exact mean. RGBA8: each sample converted to float
// (c/255, §2.3.5.1), averaged the same way, converted back rounding to nearest (§2.3.5.2) —
// what Mesa's resolve shader does (texel fetch as normalized float, average, store); a different
// summation could move a result by 1 LSB. sRGB8_ALPHA8: decoded to linear, averaged, encoded.
// Depth and the other AOVs are not averaged (a mean of depths or ids is no surface's value):
// resolve_sample copies one sample, sample 0.
// The resolve is per pixel, in a fixed order: deterministic, independent of the thread count.
#pragma once

#include "raster/color.h"
#include "raster/image.h"
#include "raster/sample_pattern.h"

#include <glm/glm.hpp>

#include <stdexcept>

namespace rk {

// A width × height image of `samples` values per pixel (stored samples times as wide; the
// limit max_image_size applies to width and height in pixels).
template <class T>
Image2D<T> multisample_image(int width, int height, int samples, const T& fill) {
    check_image_size(width, height);
    if (!samples_supported(samples)) throw std::invalid_argument("sample count must be 1, 2, 4 or 8");
    Image2D<T> image;
    image.width = width * samples;
    image.height = height;
    image.texels.assign(static_cast<std::size_t>(image.width) * static_cast<std::size_t>(height), fill);
    return image;
}

// The box resolve of float colour.
void resolve_box(const Image2D<glm::vec4>& samples_image, int samples, Image2D<glm::vec4>& out);
// The box resolve of 8-bit colour (srgb: the samples are sRGB-encoded, averaged in linear).
void resolve_box(const Image2D<Rgba8>& samples_image, int samples, bool srgb, Image2D<Rgba8>& out);

// Sample s of every pixel.
template <class T>
void resolve_sample(const Image2D<T>& samples_image, int samples, int s, Image2D<T>& out) {
    if (out.width * samples != samples_image.width || out.height != samples_image.height)
        throw std::invalid_argument("resolve target size differs from the multisample image");
    for (int y = 0; y < out.height; ++y) {
        const T* src = samples_image.row(y);
        T* dst = out.row(y);
        for (int x = 0; x < out.width; ++x) dst[x] = src[x * samples + s];
    }
}

}  // namespace rk
