// Deterministic sample positions: sample i of pixel (x, y) in frame f depends
// only on (seed, x, y, f, i), never on threads or tile order (DESIGN.md §5).
// Samples are stratified on a grid of columns × rows = spp (columns the
// smallest divisor of spp from √spp up) with a hashed jitter in each stratum,
// then warped by the pixel filter (filter importance sampling, so every
// sample has weight 1 and pixels need no neighbours).
#pragma once

#include "core/math.h"
#include "core/random.h"
#include "scene/scene_desc.h"

#include <cmath>
#include <cstdint>

namespace limner {

class PixelSampler {
 public:
  PixelSampler(int spp, uint64_t seed, uint32_t frame, PixelFilter filter, float filter_radius);

  // Offset of sample `index` from the pixel's centre, in pixels.
  Vec2f offset(int x, int y, int index) const;

 private:
  float warp(float u) const;
  int spp_;
  int columns_;
  int rows_;
  uint64_t seed_;
  uint32_t frame_;
  PixelFilter filter_;
  float radius_;
};

}  // namespace limner
