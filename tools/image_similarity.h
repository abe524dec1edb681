// How alike two images are, for `rasterkit compare` (a frame against the course's result image):
// the mean absolute difference and the structural similarity (SSIM) of Wang, Bovik, Sheikh and
// Simoncelli, "Image quality assessment: from error visibility to structural similarity", IEEE
// Transactions on Image Processing 13(4), 2004, with that paper's constants. Both are computed on
// the 8-bit sRGB values the files hold, as a viewer sees them.
#pragma once

#include "scenes/image_files/png_codec.h"

namespace rk::cli {

struct Similarity {
    double mean_difference = 0.0;  // mean |a − b| over R, G, B of every pixel, in 0..255
    double ssim = 0.0;             // mean SSIM of the luma, 1 = identical structure
};

// The luma is Y = 0.299 R + 0.587 G + 0.114 B (Rec. 601 weights). SSIM per pixel from the
// means, variances and covariance in an 11×11 Gaussian window (σ = 1.5, normalised), with
// C1 = (0.01·255)², C2 = (0.03·255)², averaged over the pixels whose window lies inside both
// images. Throws std::invalid_argument when the sizes differ or an image is smaller than 11×11.
Similarity image_similarity(const DecodedImage& a, const DecodedImage& b);

}  // namespace rk::cli
