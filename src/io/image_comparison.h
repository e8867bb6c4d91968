// How far one image is from another of the same size: what the adaptive
// sampling bench and tests measure against a reference render.
#pragma once

#include "io/image_buffer.h"

namespace limner {

// Root-mean-square difference over the first four channels (linear RGBA).
double rgba_rmse(const ImageBuffer& a, const ImageBuffer& b);

// Mean structural similarity (Wang et al. 2004, with their constants
// C1 = 0.01², C2 = 0.03²) of the Rec. 709 luminance, over 8 × 8 windows
// every 4 pixels.
double luminance_ssim(const ImageBuffer& a, const ImageBuffer& b);

}  // namespace limner
