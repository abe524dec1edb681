// The camera pass's attachments at FrameRequest::samples samples per pixel (`--samples N`). With
// one sample a scene draws into the frame's images themselves (the course's figures); with 2, 4
// or 8 into multisample images (raster/framebuffer.h) resolved into the frame after the pass —
// colour averaged (resolve_box, as glBlitFramebuffer resolves), depth and other data channels
// taken from sample 0 (an average of depths or path lengths is none of the scene's).
#pragma once

#include "raster/framebuffer.h"
#include "raster/image.h"
#include "raster/multisample_resolve.h"

#include <glm/glm.hpp>

#include <type_traits>

namespace rk {

enum class Resolve { average, first_sample };

// The single-sample image of a multisample one (a copy of it when samples = 1).
template <class T>
Image2D<T> resolved(const Image2D<T>& image, int samples, Resolve resolve) {
    if (samples == 1) return image;
    Image2D<T> out(image.width / samples, image.height);
    if constexpr (std::is_same_v<T, glm::vec4>)
        if (resolve == Resolve::average) {
            resolve_box(image, samples, out);
            return out;
        }
    resolve_sample(image, samples, 0, out);
    return out;
}

// A frame's image as a pass attachment: itself with one sample, else a multisample image that
// starts as the image (each pixel in all its samples) and is resolved into it by resolve().
template <class T>
class SampledAttachment {
public:
    SampledAttachment(Image2D<T>& image, int samples, Resolve resolve)
        : image_(image), samples_(samples), resolve_(resolve) {
        if (samples_ == 1) return;
        multi_ = multisample_image(image.width, image.height, samples_, T{});
        for (int y = 0; y < image.height; ++y)
            for (int x = 0; x < image.width; ++x)
                for (int s = 0; s < samples_; ++s) multi_.at(x * samples_ + s, y) = image.at(x, y);
    }
    // What the pass draws into.
    Image2D<T>* target() { return samples_ == 1 ? &image_ : &multi_; }
    // After the pass: the image becomes the samples' resolve.
    void resolve() {
        if (samples_ > 1) image_ = resolved(multi_, samples_, resolve_);
    }

private:
    Image2D<T>& image_;
    int samples_;
    Resolve resolve_;
    Image2D<T> multi_;
};

// A framebuffer of colour attachment 0 and depth (either may be null) at `samples` per pixel.
inline Framebuffer multisample_framebuffer(Image2D<glm::vec4>* color, Image2D<float>* depth, int samples) {
    Framebuffer fb{color, depth};
    fb.samples = samples;
    return fb;
}

}  // namespace rk
