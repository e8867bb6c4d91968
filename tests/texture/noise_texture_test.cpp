// Object-space noise texture: scale invariance, the seed-0 reference, seeds, range.
#include "texture/noise_texture.h"

#include "core/error.h"
#include "texture/perlin_noise.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace limner {
namespace {

std::vector<Vec3f> sample_points() {
  std::vector<Vec3f> points;
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 12; ++j)
      for (int k = 0; k < 6; ++k) points.emplace_back(0.137f * i - 0.8f, 0.093f * j + 0.02f, 0.211f * k - 0.6f);
  return points;
}

TEST(NoiseTexture, ScaleInvariance) {
  // Sampling at p / noise_scale: (2p, 2s) is the same point as (p, s).
  for (int octaves : {1, 3})
    for (uint32_t seed : {0u, 7u}) {
      const NoiseTexture small({0.3f, octaves, seed}), large({0.6f, octaves, seed});
      for (const Vec3f& p : sample_points()) EXPECT_FLOAT_EQ(small.evaluate(p), large.evaluate(2.0f * p));
    }
}

TEST(NoiseTexture, SeedZeroOneOctaveIsReferenceNoise) {
  const NoiseTexture texture({0.25f, 1, 0});
  for (const Vec3f& p : sample_points()) {
    const Vec3f q = p / 0.25f;
    EXPECT_NEAR(texture.evaluate(p), 0.5 + 0.5 * perlin_noise(double(q.x()), double(q.y()), double(q.z())), 1e-6)
        << p.transpose();
  }
  // Reference value (Perlin 2002): noise(1.5, 2.25, 3.75) = −0.23534488677978516, at scale 1.
  EXPECT_NEAR(NoiseTexture({1.0f, 1, 0}).evaluate(Vec3f(1.5f, 2.25f, 3.75f)), 0.5 + 0.5 * -0.23534488677978516,
              1e-7);
}

TEST(NoiseTexture, DifferentSeedsDiffer) {
  const NoiseTexture a({0.25f, 1, 1}), b({0.25f, 1, 2}), reference({0.25f, 1, 0});
  double difference_ab = 0.0, difference_reference = 0.0;
  int count = 0;
  for (const Vec3f& p : sample_points()) {
    difference_ab += std::abs(a.evaluate(p) - b.evaluate(p));
    difference_reference += std::abs(a.evaluate(p) - reference.evaluate(p));
    ++count;
  }
  // Independent noises differ by a sizeable mean amount, not by rounding.
  EXPECT_GT(difference_ab / count, 0.02);
  EXPECT_GT(difference_reference / count, 0.02);
}

TEST(NoiseTexture, SameParametersSameValues) {
  const NoiseTexture a({0.4f, 3, 11}), b({0.4f, 3, 11});
  for (const Vec3f& p : sample_points()) EXPECT_EQ(a.evaluate(p), b.evaluate(p));
}

TEST(NoiseTexture, OutputInUnitInterval) {
  for (int octaves : {1, 2, 4, 8})
    for (uint32_t seed : {0u, 3u, 12345u}) {
      const NoiseTexture texture({0.1f, octaves, seed});
      float lowest = 1.0f, highest = 0.0f;
      for (const Vec3f& p : sample_points()) {
        const float v = texture.evaluate(p);
        ASSERT_GE(v, 0.0f);
        ASSERT_LE(v, 1.0f);
        lowest = std::min(lowest, v);
        highest = std::max(highest, v);
      }
      EXPECT_LT(lowest, 0.35f) << octaves << " octaves, seed " << seed;  // not a constant
      EXPECT_GT(highest, 0.65f) << octaves << " octaves, seed " << seed;
    }
}

TEST(NoiseTexture, MoreOctavesAddDetail) {
  const NoiseTexture one({0.25f, 1, 5}), four({0.25f, 4, 5});
  double difference = 0.0;
  int count = 0;
  for (const Vec3f& p : sample_points()) {
    difference += std::abs(one.evaluate(p) - four.evaluate(p));
    ++count;
  }
  EXPECT_GT(difference / count, 0.01);
}

TEST(NoiseTexture, RejectsBadParameters) {
  EXPECT_THROW(NoiseTexture({0.0f, 1, 0}), Error);
  EXPECT_THROW(NoiseTexture({-1.0f, 1, 0}), Error);
  EXPECT_THROW(NoiseTexture({NAN, 1, 0}), Error);
  EXPECT_THROW(NoiseTexture({INFINITY, 1, 0}), Error);
  EXPECT_THROW(NoiseTexture({0.25f, 0, 0}), Error);
  EXPECT_THROW(NoiseTexture({0.25f, NoiseTexture::kMaxOctaves + 1, 0}), Error);
  try {
    NoiseTexture({0.25f, 0, 0}, SourceLocation{"scene.json", 4, 9, "styles.wc.layers[0].octaves"});
    FAIL() << "no error";
  } catch (const Error& error) {
    EXPECT_EQ(error.kind(), ErrorKind::BadInput);
    EXPECT_EQ(error.where().line, 4);
  }
}

}  // namespace
}  // namespace limner
