#include "render/pixel_sampler.h"

namespace limner {

PixelSampler::PixelSampler(int spp, uint64_t seed, uint32_t frame, PixelFilter filter, float filter_radius)
    : spp_(spp), seed_(seed), frame_(frame), filter_(filter), radius_(filter_radius) {
  // columns × rows = spp exactly, as square as spp allows (a square spp keeps
  // its √spp × √spp grid): a grid with more strata than samples would leave
  // its last row part empty and pull every pixel's samples up and left.
  columns_ = int(std::ceil(std::sqrt(double(spp)) - 1e-9));
  while (spp % columns_ != 0) ++columns_;
  rows_ = spp / columns_;
}

// Maps a uniform u ∈ [0,1) to an offset distributed as the filter.
float PixelSampler::warp(float u) const {
  if (filter_ == PixelFilter::Box) return (2.0f * u - 1.0f) * radius_;
  // Tent of half-width r: inverse of its CDF.
  return u < 0.5f ? radius_ * (std::sqrt(2.0f * u) - 1.0f) : radius_ * (1.0f - std::sqrt(2.0f - 2.0f * u));
}

Vec2f PixelSampler::offset(int x, int y, int index) const {
  const uint64_t h = hash_values({seed_, uint64_t(uint32_t(x)), uint64_t(uint32_t(y)), frame_, uint64_t(index)});
  const float jitter_x = unit_float(h);
  const float jitter_y = unit_float(mix64(h));
  const int column = index % columns_;
  const int row = (index / columns_) % rows_;
  const float u = (float(column) + jitter_x) / float(columns_);
  const float v = (float(row) + jitter_y) / float(rows_);
  return Vec2f(warp(u), warp(v));
}

}  // namespace limner
