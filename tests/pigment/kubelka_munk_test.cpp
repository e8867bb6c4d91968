// Kubelka–Munk layers against DESIGN.md's published test vector and the
// identities of the model (Curtis et al. 1997 §5).
#include "pigment/kubelka_munk.h"

#include "pigment/builtin_paints.h"

#include <gtest/gtest.h>

#include <cmath>

namespace limner {
namespace {

void expect_rgb_near(const Rgb& actual, const Rgb& expected, double tolerance, const char* what) {
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(actual[c], expected[c], tolerance) << what << " channel " << c;
  }
}

// Relative comparison with an absolute floor for values near 0.
void expect_rgb_close(const Rgb& actual, const Rgb& expected, double relative, const char* what) {
  for (int c = 0; c < 3; ++c) {
    const double scale = std::max(1e-3, std::abs(double(expected[c])));
    EXPECT_NEAR(actual[c], expected[c], relative * scale) << what << " channel " << c;
  }
}

const Rgb kRoseK(0.22f, 1.47f, 0.57f);
const Rgb kRoseS(0.05f, 0.003f, 0.03f);

TEST(KubelkaMunk, QuinacridoneRoseTestVector) {
  const KmLayer layer = km_layer(kRoseK, kRoseS, 1.0f);
  expect_rgb_near(layer.R, Rgb(0.038659f, 0.000965f, 0.017473f), 1e-5, "R");
  expect_rgb_near(layer.T, Rgb(0.764184f, 0.229237f, 0.548984f), 1e-5, "T");
  expect_rgb_near(km_over_paper(layer, Rgb::Ones()), Rgb(0.646119f, 0.053565f, 0.324216f), 1e-5, "over white");
  // Over black paper only the layer's own reflectance is seen.
  expect_rgb_near(km_over_paper(layer, Rgb::Zero()), layer.R, 1e-7, "over black");
}

TEST(KubelkaMunk, ZeroThicknessIsNoLayer) {
  for (const Paint& paint : builtin_paints()) {
    const KmLayer layer = km_layer(paint.K, paint.S, 0.0f);
    expect_rgb_near(layer.R, Rgb::Zero(), 0.0, paint.name.c_str());
    expect_rgb_near(layer.T, Rgb::Ones(), 0.0, paint.name.c_str());
  }
  const KmLayer negative = km_layer(kRoseK, kRoseS, -2.0f);
  expect_rgb_near(negative.R, Rgb::Zero(), 0.0, "negative thickness R");
  expect_rgb_near(negative.T, Rgb::Ones(), 0.0, "negative thickness T");
}

TEST(KubelkaMunk, ThickLayerReachesInfiniteReflectance) {
  for (const Paint& paint : builtin_paints()) {
    // R∞ = a − b straight from Curtis' definitions.
    Rgb expected;
    for (int c = 0; c < 3; ++c) {
      const double a = 1.0 + double(paint.K[c]) / paint.S[c];
      expected[c] = float(a - std::sqrt(a * a - 1.0));
    }
    expect_rgb_close(km_reflectance_infinite(paint.K, paint.S), expected, 1e-5, paint.name.c_str());
    const KmLayer thick = km_layer(paint.K, paint.S, 1e4f);
    expect_rgb_close(thick.R, expected, 1e-5, paint.name.c_str());
    expect_rgb_near(thick.T, Rgb::Zero(), 1e-12, paint.name.c_str());
  }
}

TEST(KubelkaMunk, VeryThickLayerStaysFinite) {
  const KmLayer layer = km_layer(Rgb(5.0f, 0.0f, 1e-3f), Rgb(50.0f, 20.0f, 0.0f), 1e7f);
  for (int c = 0; c < 3; ++c) {
    EXPECT_TRUE(std::isfinite(layer.R[c])) << c;
    EXPECT_TRUE(std::isfinite(layer.T[c])) << c;
  }
  expect_rgb_close(layer.R, km_reflectance_infinite(Rgb(5.0f, 0.0f, 1e-3f), Rgb(50.0f, 20.0f, 0.0f)), 1e-5, "R");
  EXPECT_NEAR(layer.R[1], 1.0f, 1e-5);  // a pure scatterer reflects everything once thick enough
  EXPECT_EQ(layer.R[2], 0.0f);          // a pure absorber never reflects
  expect_rgb_near(layer.T, Rgb::Zero(), 1e-6, "T");
}

TEST(KubelkaMunk, PureAbsorberIsBeerLambert) {
  const Rgb K(0.3f, 1.0f, 4.0f);
  for (float x : {0.1f, 1.0f, 3.0f}) {
    const KmLayer layer = km_layer(K, Rgb::Zero(), x);
    expect_rgb_near(layer.R, Rgb::Zero(), 0.0, "R");
    expect_rgb_close(layer.T, (-K * x).exp(), 1e-6, "T");
    // Continuity: a nearly pure absorber is close to the limit.
    const KmLayer nearly = km_layer(K, Rgb::Constant(1e-7f), x);
    expect_rgb_near(nearly.R, Rgb::Zero(), 1e-6, "nearly R");
    expect_rgb_close(nearly.T, (-K * x).exp(), 1e-5, "nearly T");
  }
}

TEST(KubelkaMunk, PureScattererConservesEnergy) {
  const Rgb S(0.2f, 1.0f, 7.0f);
  for (float x : {0.1f, 1.0f, 3.0f}) {
    const KmLayer layer = km_layer(Rgb::Zero(), S, x);
    const Rgb Sx = S * x;
    expect_rgb_close(layer.R, Sx / (1.0f + Sx), 1e-6, "R");
    expect_rgb_close(layer.T, 1.0f / (1.0f + Sx), 1e-6, "T");
    const KmLayer nearly = km_layer(Rgb::Constant(1e-8f), S, x);
    expect_rgb_close(nearly.R, Sx / (1.0f + Sx), 1e-5, "nearly R");
    expect_rgb_close(nearly.T, 1.0f / (1.0f + Sx), 1e-5, "nearly T");
  }
}

TEST(KubelkaMunk, ClearMediumIsTransparent) {
  const KmLayer layer = km_layer(Rgb::Zero(), Rgb::Zero(), 2.0f);
  expect_rgb_near(layer.R, Rgb::Zero(), 0.0, "R");
  expect_rgb_near(layer.T, Rgb::Ones(), 0.0, "T");
  expect_rgb_near(km_reflectance_infinite(Rgb::Zero(), Rgb::Zero()), Rgb::Zero(), 0.0, "R infinite");
}

TEST(KubelkaMunk, StackingTwoLayersOfOnePaintAddsThickness) {
  for (const Paint& paint : builtin_paints()) {
    for (auto [x1, x2] : {std::pair{0.3f, 0.7f}, std::pair{1.0f, 1.0f}, std::pair{2.5f, 0.2f}}) {
      const KmLayer stacked = km_stack(km_layer(paint.K, paint.S, x1), km_layer(paint.K, paint.S, x2));
      const KmLayer single = km_layer(paint.K, paint.S, x1 + x2);
      expect_rgb_close(stacked.R, single.R, 1e-5, paint.name.c_str());
      expect_rgb_close(stacked.T, single.T, 1e-5, paint.name.c_str());
    }
  }
}

TEST(KubelkaMunk, ZeroLayerIsTheStackingIdentity) {
  const KmLayer layer = km_layer(kRoseK, kRoseS, 1.3f);
  const KmLayer nothing = km_layer(kRoseK, kRoseS, 0.0f);
  for (const KmLayer& result : {km_stack(nothing, layer), km_stack(layer, nothing)}) {
    expect_rgb_near(result.R, layer.R, 1e-7, "R");
    expect_rgb_near(result.T, layer.T, 1e-7, "T");
  }
}

TEST(KubelkaMunk, StackingOrderMattersForReflectanceOnly) {
  const KmLayer rose = km_layer(kRoseK, kRoseS, 1.0f);
  const Paint* lilac = find_builtin_paint("interference_lilac");
  ASSERT_NE(lilac, nullptr);
  const KmLayer white_ish = km_layer(lilac->K, lilac->S, 1.0f);
  const KmLayer a = km_stack(rose, white_ish);
  const KmLayer b = km_stack(white_ish, rose);
  // Transmittance is symmetric in the two layers; reflectance is not.
  expect_rgb_near(a.T, b.T, 1e-7, "T");
  EXPECT_GT((a.R - b.R).abs().maxCoeff(), 1e-2);
}

TEST(KubelkaMunk, PerfectReflectorsDoNotProduceNaN) {
  const KmLayer mirror{Rgb::Ones(), Rgb::Zero()};
  const KmLayer stacked = km_stack(mirror, mirror);
  expect_rgb_near(stacked.R, Rgb::Ones(), 0.0, "R");
  expect_rgb_near(stacked.T, Rgb::Zero(), 0.0, "T");
  expect_rgb_near(km_over_paper(mirror, Rgb::Ones()), Rgb::Ones(), 0.0, "over white");
}

TEST(KubelkaMunk, CurtisPaintsNeverCreateLight) {
  for (const Paint& paint : builtin_paints()) {
    for (float x : {0.05f, 0.25f, 0.5f, 1.0f, 2.0f, 4.0f, 16.0f, 100.0f}) {
      const KmLayer layer = km_layer(paint.K, paint.S, x);
      for (int c = 0; c < 3; ++c) {
        EXPECT_GE(layer.R[c], 0.0f) << paint.name << " x=" << x << " channel " << c;
        EXPECT_GE(layer.T[c], 0.0f) << paint.name << " x=" << x << " channel " << c;
        EXPECT_LE(layer.R[c] + layer.T[c], 1.0f + 1e-6f) << paint.name << " x=" << x << " channel " << c;
      }
      const Rgb over_white = km_over_paper(layer, Rgb::Ones());
      EXPECT_LE(over_white.maxCoeff(), 1.0f + 1e-6f) << paint.name << " x=" << x;
    }
  }
}

}  // namespace
}  // namespace limner
