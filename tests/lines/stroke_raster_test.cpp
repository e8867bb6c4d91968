// The ribbon rasterizer and the line layer's compositing against closed forms:
// a ribbon's coverage summed across it is its width, a blend is
// C(1 − α) + colour·α, a glaze is Curtis' R_l + T_l²·R/(1 − R_l·R).
#include "lines/stroke_raster.h"

#include <gtest/gtest.h>

#include <cmath>

namespace limner {
namespace {

Stroke horizontal_stroke(float y, float width) {
  Stroke stroke;
  stroke.points = {Vec2f(4.0f, y), Vec2f(60.0f, y)};
  stroke.widths = {width, width};
  stroke.color = Rgb(0.1f, 0.2f, 0.3f);
  return stroke;
}

TEST(StrokeRaster, CoverageAcrossARibbonSumsToItsWidth) {
  for (const float width : {1.0f, 1.5f, 2.0f, 3.7f, 8.25f})
    for (const float y : {20.0f, 20.3f, 20.5f, 20.81f}) {
      const Stroke stroke = horizontal_stroke(y, width);
      float sum = 0.0f;
      for (int row = 0; row < 40; ++row) sum += stroke_coverage(stroke, Vec2f(30.5f, float(row) + 0.5f));
      EXPECT_NEAR(sum, width, 1e-4f) << "width " << width << " at y " << y;
    }
  // Thinner than a pixel: fainter by the width, never narrower than a pixel.
  const Stroke thin = horizontal_stroke(20.5f, 0.4f);
  EXPECT_NEAR(stroke_coverage(thin, Vec2f(30.5f, 20.5f)), 0.4f, 1e-6f);
}

ImageBuffer grey_film(float value, float alpha) {
  ImageBuffer film(64, 40, {"R", "G", "B", "A", "lines.alpha", "lines.type"});
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 64; ++x) {
      for (int c = 0; c < 3; ++c) film.at(x, y, c) = value * alpha;
      film.at(x, y, 3) = alpha;
    }
  return film;
}

TEST(StrokeRaster, BlendIsTheAlphaMixOverTheFinishedPixel) {
  ImageBuffer film = grey_film(0.8f, 1.0f);
  LineDrawing drawing;
  drawing.strokes.push_back(horizontal_stroke(20.5f, 5.0f));
  drawing.strokes.back().opacity = 0.6f;
  drawing.strokes.back().type = LineType::Crease;
  LineCompositeOptions options;
  options.alpha_channel = 4;
  options.type_channel = 5;
  composite_line_drawing(drawing, film, options);
  const Rgb color(0.1f, 0.2f, 0.3f);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(film.at(30, 20, c), 0.8f * 0.4f + color[c] * 0.6f, 1e-6f);
  EXPECT_NEAR(film.at(30, 20, 3), 1.0f, 1e-6f);
  EXPECT_NEAR(film.at(30, 20, 4), 0.6f, 1e-6f);
  EXPECT_EQ(film.at(30, 20, 5), float(LineType::Crease));
  // Far from the stroke nothing changes.
  EXPECT_EQ(film.at(30, 5, 0), 0.8f);
  EXPECT_EQ(film.at(30, 5, 4), 0.0f);
  EXPECT_EQ(film.at(30, 5, 5), 0.0f);
}

TEST(StrokeRaster, KubelkaMunkGlazeOverTheFinishedColourIsCurtisFormula) {
  ImageBuffer film = grey_film(0.7f, 1.0f);
  LineDrawing drawing;
  Stroke stroke = horizontal_stroke(20.5f, 5.0f);
  stroke.compositing = LineCompositing::KubelkaMunk;
  stroke.K = Rgb(0.8f, 1.2f, 2.0f);
  stroke.S = Rgb(0.3f, 0.2f, 0.1f);
  stroke.thickness = 0.9f;
  drawing.strokes.push_back(stroke);
  composite_line_drawing(drawing, film, LineCompositeOptions{});
  for (int c = 0; c < 3; ++c) {
    // Curtis et al. 1997 §5, written out here: a = 1 + K/S, b = √(a² − 1), c = a·sinh(bSx) + b·cosh(bSx).
    const double K = stroke.K[c], S = stroke.S[c], x = 0.9;
    const double a = 1.0 + K / S, b = std::sqrt(a * a - 1.0);
    const double d = a * std::sinh(b * S * x) + b * std::cosh(b * S * x);
    const double R = std::sinh(b * S * x) / d, T = b / d;
    const double below = 0.7;
    EXPECT_NEAR(film.at(30, 20, c), R + T * T * below / (1.0 - R * below), 1e-5) << "channel " << c;
  }
}

TEST(StrokeRaster, SameBytesForAnyThreadCount) {
  LineDrawing drawing;
  for (int k = 0; k < 40; ++k) {
    Stroke stroke;
    for (int i = 0; i < 30; ++i) {
      stroke.points.push_back(Vec2f(32.0f + 25.0f * std::cos(0.21f * float(i) + float(k)), 20.0f + 15.0f * std::sin(0.37f * float(i) * float(k % 5 + 1))));
      stroke.widths.push_back(0.5f + float((i + k) % 7));
    }
    stroke.opacity = 0.3f + 0.01f * float(k);
    stroke.color = Rgb(0.01f * float(k), 0.5f, 0.2f);
    drawing.strokes.push_back(stroke);
  }
  ImageBuffer reference = grey_film(0.5f, 0.5f);
  LineCompositeOptions options;
  options.threads = 1;
  composite_line_drawing(drawing, reference, options);
  for (const int threads : {2, 7}) {
    ImageBuffer film = grey_film(0.5f, 0.5f);
    options.threads = threads;
    composite_line_drawing(drawing, film, options);
    EXPECT_EQ(film.data(), reference.data()) << threads << " threads";
  }
}

}  // namespace
}  // namespace limner
