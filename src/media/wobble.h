// Wobbly wash boundaries (issue 13): each layer's thickness is read from a
// point displaced by up to `wobble` pixels, the displacement two Perlin
// noises of wobble_scale pixels in the image plane (so, like the paper, it
// stays put while the camera moves), as an unsteady hand paints. Thickness is
// read only from the same object: at a silhouette the wash pulls back and
// leaves a gap of bare paper.
#pragma once

#include "core/preparation_cache.h"
#include "media/layer_buffer.h"

namespace limner {

// In place; each pixel's layer seed picks its own noise, kept in `cache`
// (kind "wobble", by image size, scale and seed) when it is not null.
void wobble_layer(LayerBuffer& layer, const FrameGeometry& geometry, float pixel_scale, PreparationCache* cache = nullptr);

}  // namespace limner
