// The image distances the adaptive sampling bench reports, on images whose
// answer is known.
#include "io/image_comparison.h"

#include "core/check.h"

#include <gtest/gtest.h>

#include <cmath>

namespace limner {
namespace {

ImageBuffer gradient(int width, int height, float offset) {
  ImageBuffer image(width, height, {"R", "G", "B", "A"});
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      for (int c = 0; c < 3; ++c) image.at(x, y, c) = float(x) / float(width) * 0.5f + offset;
  return image;
}

TEST(ImageComparison, KnownDistances) {
  const ImageBuffer a = gradient(32, 16, 0.0f), b = gradient(32, 16, 0.1f);
  EXPECT_EQ(rgba_rmse(a, a), 0.0);
  EXPECT_DOUBLE_EQ(luminance_ssim(a, a), 1.0);
  // RGB off by 0.1, alpha equal: sqrt(3/4 · 0.01).
  EXPECT_NEAR(rgba_rmse(a, b), std::sqrt(0.0075), 1e-6);
  // A constant offset keeps the structure: only the luminance term drops.
  const double similarity = luminance_ssim(a, b);
  EXPECT_LT(similarity, 1.0);
  EXPECT_GT(similarity, 0.8);
  EXPECT_THROW(rgba_rmse(a, gradient(16, 16, 0.0f)), InvariantViolation);  // a caller's mistake, not bad input
}

}  // namespace
}  // namespace limner
