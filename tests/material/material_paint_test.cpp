// The watercolor paints of a base colour (material/material_paint.h) against
// what Curtis' inversion promises: a layer of thickness 1/kPaintDensity over white is the base
// colour, over black kOverBlackFraction of it; thin layers are transparent,
// thick ones saturate keeping the hue; the shadow paint is darker and cooler.
#include "material/material_paint.h"

#include "pigment/kubelka_munk.h"

#include <gtest/gtest.h>

namespace limner {
namespace {

const Rgb kRed(0.8f, 0.05f, 0.04f);

TEST(MaterialPaint, AHalfLayerOverWhiteIsTheBaseColourAndOverBlackAFifthOfIt) {
  for (const Rgb& C : {kRed, Rgb(0.2f, 0.5f, 0.3f), Rgb(0.9f, 0.9f, 0.85f)}) {
    Rgb K, S;
    lit_paint_of(C, K, S);
    const KmLayer layer = km_layer(K, S, 1.0f / kPaintDensity);
    const Rgb over_white = km_over_paper(layer, Rgb::Ones());
    const Rgb over_black = km_over_paper(layer, Rgb::Zero());
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(over_white[c], C[c], 1e-4f) << c;
      EXPECT_NEAR(over_black[c], kOverBlackFraction * C[c], 1e-4f) << c;
    }
  }
}

TEST(MaterialPaint, ThinLayersAreTransparentAndThickOnesSaturateToTheHue) {
  Rgb K, S;
  lit_paint_of(kRed, K, S);
  const Rgb thin = km_over_paper(km_layer(K, S, 0.01f), Rgb::Ones());
  EXPECT_GT(thin.minCoeff(), 0.9f);  // the paper shows through a fiftieth of the layer that shows C
  const Rgb thick = km_reflectance_infinite(K, S);
  EXPECT_GT(thick[0], 4.0f * thick[1]);  // still red, and deeper: R∞ below the unit layer's colour
  EXPECT_GT(thick[0], 4.0f * thick[2]);
  EXPECT_LT(thick[0], kRed[0]);
}

TEST(MaterialPaint, TheShadowCompanionIsDarkerAndCooler) {
  for (const Rgb& C : {kRed, Rgb(0.6f, 0.5f, 0.2f), Rgb(0.5f, 0.5f, 0.5f)}) {
    const Rgb shadow = shadow_color_of(C);
    EXPECT_LT(luminance(shadow), luminance(C));
    EXPECT_GT(shadow[2] / shadow[0], C[2] / C[0]);  // more blue against red
  }
}

TEST(MaterialPaint, ColoursOutsideTheInvertibleRangeStillGiveFinitePaint) {
  for (const Rgb& C : {Rgb(0, 0, 0), Rgb(1, 1, 1), Rgb(5, -1, 0.5f), Rgb(NAN, 0.5f, 0.5f)}) {
    Rgb K, S;
    lit_paint_of(C, K, S);
    EXPECT_TRUE(K.allFinite() && S.allFinite());
    EXPECT_TRUE((K >= 0.0f).all() && (S > 0.0f).all());
    shadow_paint_of(C, K, S);
    EXPECT_TRUE(K.allFinite() && S.allFinite());
  }
}

}  // namespace
}  // namespace limner
