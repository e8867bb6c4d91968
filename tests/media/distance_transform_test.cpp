// The distance transform against distances measured directly.
#include "media/distance_transform.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace limner {
namespace {

TEST(DistanceTransform, IsTheEuclideanDistanceToTheNearestSeed) {
  const int w = 37, h = 23;
  std::vector<uint8_t> seeds(size_t(w) * h, 0);
  const int sx[3] = {3, 30, 17}, sy[3] = {4, 2, 20};
  for (int k = 0; k < 3; ++k) seeds[size_t(sy[k]) * w + sx[k]] = 1;
  for (const float cap : {1e9f, 5.5f, 2.0f}) {
    const std::vector<float> d = distance_to_seeds(seeds, w, h, cap);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        double nearest = 1e9;
        for (int k = 0; k < 3; ++k) nearest = std::min(nearest, std::hypot(double(x - sx[k]), double(y - sy[k])));
        if (nearest <= cap)
          ASSERT_NEAR(d[size_t(y) * w + x], nearest, 1e-5) << x << "," << y << " cap " << cap;
        else
          ASSERT_EQ(d[size_t(y) * w + x], std::numeric_limits<float>::infinity()) << x << "," << y << " cap " << cap;
      }
  }
}

TEST(DistanceTransform, WithoutSeedsEverythingIsInfinitelyFar) {
  const std::vector<float> d = distance_to_seeds(std::vector<uint8_t>(12, 0), 4, 3, 100.0f);
  for (float value : d) EXPECT_EQ(value, std::numeric_limits<float>::infinity());
}

}  // namespace
}  // namespace limner
