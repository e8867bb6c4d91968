// Wet-in-wet bleeding (issue 13): pigment of a layer spreads over
// bleeding_radius pixels, across the boundaries of its own region and into
// neighbouring objects' wet paint, but not across a depth step larger than
// bleeding_depth × the pixel's distance, so a near object never bleeds into a
// far one (or the far one into it). A separable tent filter over the pigment
// amounts t, t·K, t·S (the pigments mix as in one wet layer), blended with
// the layer by `bleeding`. Pixels without the layer neither give nor take.
#pragma once

#include "media/layer_buffer.h"

namespace limner {

// In place; `pixel_scale` converts the radius to this image's pixels.
void bleed_layer(LayerBuffer& layer, const FrameGeometry& geometry, float pixel_scale);

}  // namespace limner
