// The pixel sampler's positions: unbiased for every sample count.
#include "render/pixel_sampler.h"

#include <gtest/gtest.h>

#include <cmath>

namespace limner {
namespace {

// With a box filter of half-width 1/2 the offsets are uniform over the pixel,
// so over many pixels their mean is 0 on both axes and their mean square
// 1/12, whatever spp is. A grid with more strata than samples (3 spp on
// 2 × 2) leaves strata empty and fails this by far more than the noise.
TEST(PixelSampler, UnbiasedForEverySampleCount) {
  for (int spp = 1; spp <= 40; ++spp) {
    const PixelSampler sampler(spp, 7, 0, PixelFilter::Box, 0.5f);
    double sum_x = 0, sum_y = 0, square_x = 0, square_y = 0;
    int count = 0;
    for (int y = 0; y < 40; ++y)
      for (int x = 0; x < 50; ++x)
        for (int s = 0; s < spp; ++s) {
          const Vec2f offset = sampler.offset(x, y, s);
          ASSERT_LE(std::fabs(offset.x()), 0.5f);
          ASSERT_LE(std::fabs(offset.y()), 0.5f);
          sum_x += offset.x(), sum_y += offset.y();
          square_x += offset.x() * offset.x(), square_y += offset.y() * offset.y();
          ++count;
        }
    EXPECT_NEAR(sum_x / count, 0.0, 0.02) << spp << " spp";
    EXPECT_NEAR(sum_y / count, 0.0, 0.02) << spp << " spp";
    EXPECT_NEAR(square_x / count, 1.0 / 12.0, 0.01) << spp << " spp";
    EXPECT_NEAR(square_y / count, 1.0 / 12.0, 0.01) << spp << " spp";
  }
}

}  // namespace
}  // namespace limner
