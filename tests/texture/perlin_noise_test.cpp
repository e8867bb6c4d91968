// Improved Perlin noise against Perlin's reference values and its invariants.
#include "support/test_paths.h"
#include "texture/perlin_noise.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

namespace limner {
namespace {

constexpr double kReferenceTolerance = 1e-12;

TEST(PerlinNoise, MatchesReferenceFile) {
  const std::filesystem::path file = testing::source_dir() / "tests/data/perlin_improved.json";
  std::ifstream stream(file);
  const nlohmann::json document = nlohmann::json::parse(stream);
  const auto& values = document.at("values");
  ASSERT_FALSE(values.empty());
  for (const auto& entry : values) {
    const auto& p = entry.at("p");
    const double x = p.at(0), y = p.at(1), z = p.at(2);
    EXPECT_NEAR(perlin_noise(x, y, z), entry.at("noise").get<double>(), kReferenceTolerance)
        << "at (" << x << ", " << y << ", " << z << ")";
  }
}

// Two reference values hard-coded so the check cannot pass silently without the file.
TEST(PerlinNoise, MatchesReferenceValues) {
  EXPECT_NEAR(perlin_noise(3.14, 42.0, 7.0), 0.13691995878400012, kReferenceTolerance);
  EXPECT_NEAR(perlin_noise(1.5, 2.25, 3.75), -0.23534488677978516, kReferenceTolerance);
}

TEST(PerlinNoise, PermutationHoldsEachByteOnce) {
  std::array<int, 256> count{};
  for (uint8_t v : perlin_permutation()) ++count[v];
  for (int v = 0; v < 256; ++v) EXPECT_EQ(count[v], 1) << "value " << v;
  EXPECT_EQ(perlin_permutation()[0], 151);  // the table's published first and last entries
  EXPECT_EQ(perlin_permutation()[255], 180);
}

TEST(PerlinNoise, ZeroAtLatticePoints) {
  for (int x = -3; x <= 3; ++x)
    for (int y = -3; y <= 3; ++y)
      for (int z = -3; z <= 3; ++z) EXPECT_EQ(perlin_noise(x, y, z), 0.0) << x << " " << y << " " << z;
  EXPECT_EQ(perlin_noise(255.0, 256.0, 1000.0), 0.0);
}

TEST(PerlinNoise, PeriodicWith256) {
  for (double t = 0.05; t < 3.0; t += 0.37) {
    const double x = 1.3 * t, y = -0.7 * t + 0.2, z = 2.1 * t;
    EXPECT_NEAR(perlin_noise(x + 256, y, z), perlin_noise(x, y, z), 1e-12);
    EXPECT_NEAR(perlin_noise(x, y - 256, z + 512), perlin_noise(x, y, z), 1e-12);
  }
}

TEST(PerlinNoise, Continuous) {
  // Small steps give small changes, also across cell faces (x = 3) and at negative coordinates.
  const double h = 1e-6;
  for (double t = -5.0; t < 5.0; t += 0.0131) {
    const double x = t, y = 0.37 * t + 0.11, z = -0.61 * t + 0.5;
    const double n = perlin_noise(x, y, z);
    EXPECT_LT(std::abs(perlin_noise(x + h, y, z) - n), 1e-4);
    EXPECT_LT(std::abs(perlin_noise(x, y + h, z) - n), 1e-4);
    EXPECT_LT(std::abs(perlin_noise(x, y, z + h) - n), 1e-4);
  }
  for (double y = 0.1; y < 2.0; y += 0.3)
    EXPECT_LT(std::abs(perlin_noise(3.0 - 1e-9, y, 0.4) - perlin_noise(3.0 + 1e-9, y, 0.4)), 1e-7);
}

TEST(PerlinNoise, RangeAboutUnit) {
  double lowest = 0.0, highest = 0.0;
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 40; ++j)
      for (int k = 0; k < 40; ++k) {
        const double n = perlin_noise(0.173 * i - 3.1, 0.219 * j + 0.05, 0.131 * k - 1.7);
        lowest = std::min(lowest, n);
        highest = std::max(highest, n);
      }
  EXPECT_GE(lowest, -1.1);
  EXPECT_LE(highest, 1.1);
  // Not degenerate: the samples span a good part of the range.
  EXPECT_LT(lowest, -0.5);
  EXPECT_GT(highest, 0.5);
}

TEST(PerlinNoise, FloatInterfaceAgrees) {
  const Vec3f p(1.5f, 2.25f, 3.75f);  // exactly representable
  EXPECT_NEAR(perlin_noise(p), -0.23534488677978516, 1e-7);
  const Vec3f q(-0.3f, 7.9f, 12.4f);
  EXPECT_FLOAT_EQ(perlin_noise(q), float(perlin_noise(double(q.x()), double(q.y()), double(q.z()))));
}

}  // namespace
}  // namespace limner
