#include "io/image_comparison.h"

#include "core/check.h"
#include "core/error.h"

#include <cmath>

namespace limner {

namespace {

void check_comparable(const ImageBuffer& a, const ImageBuffer& b) {
  LIMNER_CHECK(a.width() == b.width() && a.height() == b.height() && a.channel_count() >= 4 && b.channel_count() >= 4,
               "images of different sizes, or without RGBA, cannot be compared");
}

double luminance(const ImageBuffer& image, int x, int y) {
  return 0.2126 * image.at(x, y, 0) + 0.7152 * image.at(x, y, 1) + 0.0722 * image.at(x, y, 2);
}

}  // namespace

double rgba_rmse(const ImageBuffer& a, const ImageBuffer& b) {
  check_comparable(a, b);
  double sum = 0.0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x)
      for (int c = 0; c < 4; ++c) sum += std::pow(double(a.at(x, y, c)) - double(b.at(x, y, c)), 2.0);
  return std::sqrt(sum / (double(a.width()) * a.height() * 4.0));
}

double luminance_ssim(const ImageBuffer& a, const ImageBuffer& b) {
  check_comparable(a, b);
  constexpr int kWindow = 8, kStep = 4;
  const double c1 = 0.01 * 0.01, c2 = 0.03 * 0.03, n = kWindow * kWindow;
  double total = 0.0;
  int windows = 0;
  for (int y0 = 0; y0 + kWindow <= a.height(); y0 += kStep)
    for (int x0 = 0; x0 + kWindow <= a.width(); x0 += kStep) {
      double mean_a = 0, mean_b = 0;
      for (int y = y0; y < y0 + kWindow; ++y)
        for (int x = x0; x < x0 + kWindow; ++x) mean_a += luminance(a, x, y), mean_b += luminance(b, x, y);
      mean_a /= n, mean_b /= n;
      double variance_a = 0, variance_b = 0, covariance = 0;
      for (int y = y0; y < y0 + kWindow; ++y)
        for (int x = x0; x < x0 + kWindow; ++x) {
          const double da = luminance(a, x, y) - mean_a, db = luminance(b, x, y) - mean_b;
          variance_a += da * da, variance_b += db * db, covariance += da * db;
        }
      variance_a /= n - 1, variance_b /= n - 1, covariance /= n - 1;
      total += ((2 * mean_a * mean_b + c1) * (2 * covariance + c2)) /
               ((mean_a * mean_a + mean_b * mean_b + c1) * (variance_a + variance_b + c2));
      ++windows;
    }
  return windows > 0 ? total / windows : 1.0;
}

}  // namespace limner
