// The distance on the film, in pixels, from a point to the nearest visible
// silhouette line of an object: what painterly's broken edge is measured
// from when it follows the lines (`underpainting.edge: "lines"`,
// docs/painterly.md) instead of Pal's V·N angle. Computed once per frame,
// exactly (distance to each segment), up to a reach in pixels; farther
// points read as infinitely far.
#pragma once

#include "core/math.h"

#include <vector>

namespace limner {

class SilhouetteDistanceField {
 public:
  SilhouetteDistanceField() = default;
  // A field over a `width`×`height` film knowing distances up to `reach` pixels.
  SilhouetteDistanceField(int width, int height, float reach);

  // Adds the segment a–b (film coordinates): each pixel centre within reach
  // keeps the least distance to any segment added.
  void add_segment(const Vec2f& a, const Vec2f& b);
  // The distance at a film point, bilinear between pixel centres; infinity
  // beyond the reach or where no segment was added.
  float at(const Vec2f& film) const;
  bool empty() const { return distances_.empty(); }

 private:
  float pixel_value(int x, int y) const;
  int width_ = 0, height_ = 0;
  float reach_ = 0.0f;
  // Over the bounds of the segments added, grown by the reach (lazily, as segments come).
  int x0_ = 0, y0_ = 0, columns_ = 0, rows_ = 0;
  std::vector<float> distances_;
};

}  // namespace limner
