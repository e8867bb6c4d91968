#include "lines/silhouette_distance.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace limner {

namespace {

constexpr float kFar = std::numeric_limits<float>::infinity();

float distance_to_segment(const Vec2f& p, const Vec2f& a, const Vec2f& b) {
  const Vec2f ab = b - a;
  const float length_squared = ab.squaredNorm();
  const float t = length_squared > 0.0f ? std::clamp((p - a).dot(ab) / length_squared, 0.0f, 1.0f) : 0.0f;
  return (a + t * ab - p).norm();
}

}  // namespace

SilhouetteDistanceField::SilhouetteDistanceField(int width, int height, float reach)
    : width_(std::max(0, width)), height_(std::max(0, height)), reach_(std::max(0.0f, reach)) {}

void SilhouetteDistanceField::add_segment(const Vec2f& a, const Vec2f& b) {
  if (!a.allFinite() || !b.allFinite() || width_ == 0 || height_ == 0) return;
  // Pixel (x, y) has its centre at (x + ½, y + ½).
  const int x_lo = std::max(0, int(std::floor(std::min(a.x(), b.x()) - reach_ - 0.5f)));
  const int y_lo = std::max(0, int(std::floor(std::min(a.y(), b.y()) - reach_ - 0.5f)));
  const int x_hi = std::min(width_ - 1, int(std::ceil(std::max(a.x(), b.x()) + reach_ - 0.5f)));
  const int y_hi = std::min(height_ - 1, int(std::ceil(std::max(a.y(), b.y()) + reach_ - 0.5f)));
  if (x_lo > x_hi || y_lo > y_hi) return;
  if (distances_.empty()) {
    x0_ = x_lo, y0_ = y_lo, columns_ = x_hi - x_lo + 1, rows_ = y_hi - y_lo + 1;
    distances_.assign(size_t(columns_) * size_t(rows_), kFar);
  } else if (x_lo < x0_ || y_lo < y0_ || x_hi >= x0_ + columns_ || y_hi >= y0_ + rows_) {
    // Grow the window to hold the new segment's neighbourhood.
    const int nx0 = std::min(x0_, x_lo), ny0 = std::min(y0_, y_lo);
    const int ncolumns = std::max(x0_ + columns_, x_hi + 1) - nx0, nrows = std::max(y0_ + rows_, y_hi + 1) - ny0;
    std::vector<float> grown(size_t(ncolumns) * size_t(nrows), kFar);
    for (int y = 0; y < rows_; ++y)
      std::copy_n(&distances_[size_t(y) * size_t(columns_)], columns_,
                  &grown[size_t(y + y0_ - ny0) * size_t(ncolumns) + size_t(x0_ - nx0)]);
    distances_.swap(grown);
    x0_ = nx0, y0_ = ny0, columns_ = ncolumns, rows_ = nrows;
  }
  for (int y = y_lo; y <= y_hi; ++y)
    for (int x = x_lo; x <= x_hi; ++x) {
      const float d = distance_to_segment(Vec2f(float(x) + 0.5f, float(y) + 0.5f), a, b);
      if (d > reach_) continue;
      float& kept = distances_[size_t(y - y0_) * size_t(columns_) + size_t(x - x0_)];
      kept = std::min(kept, d);
    }
}

float SilhouetteDistanceField::pixel_value(int x, int y) const {
  x = std::clamp(x, 0, width_ - 1), y = std::clamp(y, 0, height_ - 1);
  if (x < x0_ || y < y0_ || x >= x0_ + columns_ || y >= y0_ + rows_) return kFar;
  return distances_[size_t(y - y0_) * size_t(columns_) + size_t(x - x0_)];
}

float SilhouetteDistanceField::at(const Vec2f& film) const {
  if (distances_.empty() || !film.allFinite()) return kFar;
  const float fx = film.x() - 0.5f, fy = film.y() - 0.5f;
  const int x = int(std::floor(fx)), y = int(std::floor(fy));
  const float tx = fx - float(x), ty = fy - float(y);
  const float d00 = pixel_value(x, y), d10 = pixel_value(x + 1, y), d01 = pixel_value(x, y + 1),
              d11 = pixel_value(x + 1, y + 1);
  // Beyond the reach on any corner: the nearest corner decides (no blend with infinity).
  if (!std::isfinite(d00) || !std::isfinite(d10) || !std::isfinite(d01) || !std::isfinite(d11)) {
    const int nx = tx < 0.5f ? x : x + 1, ny = ty < 0.5f ? y : y + 1;
    return pixel_value(nx, ny);
  }
  return (1.0f - ty) * ((1.0f - tx) * d00 + tx * d10) + ty * ((1.0f - tx) * d01 + tx * d11);
}

}  // namespace limner
