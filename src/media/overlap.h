// Overlaps at object boundaries (issue 13 "gaps and overlaps"): where two
// objects' washes meet, a hand does not stop exactly at the edge; each wash
// runs a little way over its neighbour's, and there the two pigments glaze
// (one Kubelka–Munk layer over the other), which reads as a darker seam, as in
// MNPR's gaps and overlaps (Montesdeoca et al. 2017). A layer's wash reaches
// overlap_width pixels past its object's boundary onto the pixels of other
// painted objects, with `overlap` × its thickness at the nearest pixel of its
// own wash. The glaze goes in the order of depth, as a painter works from
// the back: a farther wash runs under the nearer object's layer, a nearer
// wash over the farther object's (FrameGeometry::nearer; at one depth, under),
// so at a silhouette both sides show the far paint below the near one and a
// far wash never lies over a nearer object. Gaps, the opposite, are wobble's
// (wobble.h): at a silhouette the displaced wash pulls back and leaves bare paper.
#pragma once

#include "media/layer_buffer.h"

#include <cstdint>
#include <vector>

namespace limner {

// The glaze one layer lays over its neighbours: per pixel the thickness
// (0 where none), the pixel whose pigment it carries (−1 where none), and
// whether it lies over the pixel's own layer (its source is nearer) or under it.
struct OverlapGlaze {
  std::vector<float> thickness;
  std::vector<int> from;
  std::vector<uint8_t> over;

  bool empty() const { return thickness.empty(); }
};

// `painted[object]`: whether an object's pixels are mixed by the media passes
// (an overlap lands only on paint, never on bare paper). Empty when no paint
// of the layer overlaps. Deterministic: the nearest source pixel, ties broken
// in scan order.
OverlapGlaze overlap_glaze(const LayerBuffer& layer, const FrameGeometry& geometry, float pixel_scale,
                           const std::vector<bool>& painted);

}  // namespace limner
