// The media passes on frames whose answers are known: a rectangle of uniform
// paint (how far each pixel lies from its edge is plain geometry), a paper
// whose height is read back from its AOV, two washes side by side at equal
// and at different depths, a thickness ramp (issue 13, "Tests with known
// answers").
#include "media/media_passes.h"

#include "media/thickness_effects.h"
#include "pigment/kubelka_munk.h"
#include "pigment/paint.h"

#include <gtest/gtest.h>

#include <cmath>

namespace limner {
namespace {

constexpr int kWidth = 64, kHeight = 40;

// A film of one layer: objects by rectangle, thickness and depth per object.
struct TestFilm {
  RenderSettings settings;
  MediaFrame frame;
  ImageBuffer film;

  explicit TestFilm(std::vector<std::string> aovs) {
    settings.paper_sheet.relief = 0.0f;
    settings.background_alpha = 0.0f;
    frame.settings = &settings;
    std::vector<std::string> channels = {"R", "G", "B", "A", "Z", "objectid", "layer0.thickness"};
    channels.insert(channels.end(), aovs.begin(), aovs.end());
    film = ImageBuffer(kWidth, kHeight, channels);
  }
  // Object `index` covers [x0, x1) × [y0, y1) at `depth` with thickness(x, y).
  template <typename Thickness>
  void paint(int index, int x0, int x1, int y0, int y1, float depth, Thickness thickness) {
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) {
        float* p = film.pixel(x, y);
        p[3] = 1.0f;
        p[4] = depth;
        p[5] = float(index + 1);
        p[6] = thickness(x, y);
      }
  }
  void layers(int object, const Paint& paint, const LayerEffects& effects) {
    if (frame.object_layers.size() <= size_t(object)) frame.object_layers.resize(object + 1);
    frame.object_layers[object] = {MediaLayer{paint.K, paint.S, paint.granulation, effects, 0}};
  }
  float at(int x, int y, const std::string& channel) const { return film.at(x, y, film.channel_index(channel)); }
};

const Paint kPaint{"test", Rgb(0.8f, 0.5f, 0.2f), Rgb(0.1f, 0.1f, 0.1f), 1.0f};

TEST(MediaPasses, EdgeDarkeningRaisesThicknessOnlyWithinItsWidthOfTheBoundary) {
  TestFilm t({"layer0.pigment", "layer0.edge"});
  const int x0 = 10, x1 = 50, y0 = 8, y1 = 34;
  t.paint(0, x0, x1, y0, y1, 5.0f, [](int, int) { return 0.5f; });
  LayerEffects effects = no_layer_effects();
  effects.edge_darkening = 0.6f;
  effects.edge_width = 4.0f;
  t.layers(0, kPaint, effects);
  finish_media_frame(t.film, t.frame);
  int raised = 0, untouched = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      // Distance to the nearest pixel outside the rectangle.
      const float d = float(std::min(std::min(x - x0 + 1, x1 - x), std::min(y - y0 + 1, y1 - y)));
      const float expected = 0.5f * (1.0f + 0.6f * (d < 4.0f ? (1.0f - d / 4.0f) * (1.0f - d / 4.0f) : 0.0f));
      ASSERT_NEAR(t.at(x, y, "layer0.pigment"), expected, 1e-6f) << x << "," << y;
      if (d < 4.0f) {
        ASSERT_GT(t.at(x, y, "layer0.pigment"), 0.5f) << x << "," << y;
        ++raised;
      } else {
        ASSERT_EQ(t.at(x, y, "layer0.pigment"), 0.5f) << x << "," << y;
        ++untouched;
      }
    }
  EXPECT_GT(raised, 300);
  EXPECT_GT(untouched, 300);
}

TEST(MediaPasses, EdgeDarkeningFindsASilhouetteAgainstANearerObject) {
  TestFilm t({"layer0.edge"});
  t.paint(0, 0, kWidth, 0, kHeight, 10.0f, [](int, int) { return 0.5f; });  // far, everywhere
  t.paint(1, 20, 40, 10, 30, 5.0f, [](int, int) { return 0.5f; });          // near, in front
  LayerEffects effects = no_layer_effects();
  effects.edge_darkening = 1.0f;
  effects.edge_width = 3.0f;
  t.layers(0, kPaint, effects);
  t.layers(1, kPaint, effects);
  finish_media_frame(t.film, t.frame);
  EXPECT_EQ(t.at(19, 20, "layer0.edge"), 1.0f);                   // the far wash ends at the near one
  EXPECT_NEAR(t.at(20, 20, "layer0.edge"), (2.0f / 3) * (2.0f / 3), 1e-6f);  // the near one's edge, 1 px in
  EXPECT_EQ(t.at(30, 20, "layer0.edge"), 0.0f);                   // the middle of the near wash
  EXPECT_EQ(t.at(5, 5, "layer0.edge"), 0.0f);                     // the far wash, away from everything
}

TEST(MediaPasses, GranulationCorrelatesWithThePaperHeightAsItsParameterSets) {
  for (const float granulation : {0.0f, 0.3f, 0.8f}) {
    TestFilm t({"layer0.pigment", "paper.height"});
    t.paint(0, 0, kWidth, 0, kHeight, 5.0f, [](int, int) { return 0.4f; });
    LayerEffects effects = no_layer_effects();
    effects.granulation = granulation;
    Paint paint = kPaint;
    paint.granulation = 0.5f;  // γ = granulation × the paint's
    t.layers(0, paint, effects);
    finish_media_frame(t.film, t.frame);
    // Least squares of pigment/thickness against height: slope −2γ, and every point on the line.
    double sh = 0, sf = 0, shh = 0, shf = 0, n = 0;
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x) {
        const double h = t.at(x, y, "paper.height"), f = t.at(x, y, "layer0.pigment") / 0.4;
        sh += h, sf += f, shh += h * h, shf += h * f, n += 1;
      }
    const double slope = (n * shf - sh * sf) / (n * shh - sh * sh);
    const double gamma = granulation * 0.5;
    EXPECT_NEAR(slope, -2.0 * gamma, 1e-4) << granulation;
    EXPECT_NEAR((sf - slope * sh) / n, 1.0 + gamma, 1e-4) << granulation;  // the intercept: 1 + γ at h = 0
    EXPECT_GT(n * shh - sh * sh, n * n * 0.005) << "the paper has grain to correlate with";
  }
}

TEST(MediaPasses, BleedingSpreadsAtOneDepthAndStopsAtADepthDiscontinuity) {
  for (const bool step : {false, true}) {
    TestFilm t({"layer0.pigment"});
    t.paint(0, 0, 32, 0, kHeight, 5.0f, [](int, int) { return 0.8f; });
    t.paint(1, 32, kWidth, 0, kHeight, step ? 8.0f : 5.0f, [](int, int) { return 0.0f; });
    LayerEffects effects = no_layer_effects();
    effects.bleeding = 1.0f;
    effects.bleeding_radius = 6.0f;
    effects.bleeding_depth = 0.02f;
    t.layers(0, kPaint, effects);
    t.layers(1, kPaint, effects);
    finish_media_frame(t.film, t.frame);
    for (int y = 0; y < kHeight; ++y) {
      if (step) {
        for (int x = 26; x < 38; ++x)
          ASSERT_NEAR(t.at(x, y, "layer0.pigment"), x < 32 ? 0.8f : 0.0f, x < 32 ? 1e-6f : 0.0f)
              << x << "," << y << ": bled across the step";
      } else {
        ASSERT_GT(t.at(33, y, "layer0.pigment"), 0.1f) << y << ": no bleeding at one depth";
        ASSERT_LT(t.at(30, y, "layer0.pigment"), 0.8f) << y;
        ASSERT_EQ(t.at(45, y, "layer0.pigment"), 0.0f) << y << ": beyond the radius";
      }
    }
  }
}

TEST(MediaPasses, AnOverlapGlazesOnlyWithinItsWidthOfTheSharedBoundary) {
  // Two washes side by side at one depth, of different paints; the boundary is between x = 31 and 32.
  const Paint other{"other", Rgb(0.1f, 0.3f, 0.9f), Rgb(0.2f, 0.2f, 0.2f), 0.0f};
  auto render = [&](float overlap) {
    TestFilm t({"layer0.overlap"});
    t.paint(0, 0, 32, 0, kHeight, 5.0f, [](int, int) { return 0.5f; });
    t.paint(1, 32, kWidth, 0, kHeight, 5.0f, [](int, int) { return 0.5f; });
    LayerEffects effects = no_layer_effects();
    effects.overlap = overlap;
    effects.overlap_width = 3.0f;
    t.layers(0, kPaint, effects);
    t.layers(1, other, effects);
    finish_media_frame(t.film, t.frame);
    return t;
  };
  const TestFilm plain = render(0.0f), overlapped = render(1.0f);
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      // Within 3 px of the other object's nearest pixel: x = 29…31 take B's wash, 32…34 take A's.
      const bool within = (x < 32 ? 32 - x : x - 31) <= 3;
      ASSERT_EQ(overlapped.at(x, y, "layer0.overlap"), within ? 0.5f : 0.0f) << x << "," << y;
      float before = 0.0f, after = 0.0f;
      for (const char* c : {"R", "G", "B"}) {
        before += plain.at(x, y, c);
        after += overlapped.at(x, y, c);
      }
      if (within)
        ASSERT_LT(after, before - 0.01f) << x << "," << y << ": the glaze darkens";
      else
        ASSERT_EQ(after, before) << x << "," << y << ": untouched beyond the overlap";
    }
}

TEST(MediaPasses, AnOverlapRunsInTheOrderOfDepthAtASilhouette) {
  // Paint A on x < 32, paint B on x >= 32, each 0.5 thick; A at depth 5 and B at
  // 8 (a silhouette: A in front), or both at 5. Where each wash runs over the
  // other (3 px either side), the stack over the paper must be the far paint
  // below the near one on both sides (R = R1 + T1²·R2/(1 − R1·R2), layer 1 on
  // top), never the far paint over the nearer object; at one depth each side
  // has its neighbour's wash under its own.
  const Paint a = kPaint, b{"other", Rgb(0.1f, 0.3f, 0.9f), Rgb(0.2f, 0.2f, 0.2f), 0.0f};
  auto render = [&](float far_depth) {
    TestFilm t({});
    t.paint(0, 0, 32, 0, kHeight, 5.0f, [](int, int) { return 0.5f; });
    t.paint(1, 32, kWidth, 0, kHeight, far_depth, [](int, int) { return 0.5f; });
    LayerEffects effects = no_layer_effects();
    effects.overlap = 1.0f;
    effects.overlap_width = 3.0f;
    t.layers(0, a, effects);
    t.layers(1, b, effects);
    finish_media_frame(t.film, t.frame);
    return t;
  };
  const Rgb paper = RenderSettings{}.paper;
  auto over = [](const KmLayer& top, const Rgb& below) {
    return Rgb(top.R + top.T * top.T * below / (Rgb::Ones() - top.R * below));
  };
  const KmLayer la = km_layer(a.K, a.S, 0.5f), lb = km_layer(b.K, b.S, 0.5f);
  const Rgb a_over_b = over(la, over(lb, paper)), b_over_a = over(lb, over(la, paper));
  const Rgb a_alone = over(la, paper), b_alone = over(lb, paper);
  ASSERT_GT((a_over_b - b_over_a).abs().maxCoeff(), 1e-3f) << "the two orders must differ for the test to tell them apart";
  const TestFilm silhouette = render(8.0f), level = render(5.0f);
  for (int y = 0; y < kHeight; y += 7)
    for (int x = 29; x < 35; ++x) {
      // The test film's traced colour is 0, so a pixel holds what the passes changed: stack − own layer alone.
      const Rgb own = x < 32 ? a_alone : b_alone;
      const Rgb at_silhouette = a_over_b - own;
      const Rgb at_one_depth = (x < 32 ? a_over_b : b_over_a) - own;
      for (int c = 0; c < 3; ++c) {
        ASSERT_NEAR(silhouette.film.at(x, y, c), at_silhouette[c], 1e-5f) << x << "," << y << " channel " << c;
        ASSERT_NEAR(level.film.at(x, y, c), at_one_depth[c], 1e-5f) << x << "," << y << " channel " << c;
      }
    }
}

TEST(MediaPasses, DryBrushLeavesPaperOnlyWhereTheLayerIsThinnerThanItsThreshold) {
  TestFilm t({"layer0.pigment", "layer0.dry_brush", "paper.height"});
  auto ramp = [](int x, int) { return 0.4f * float(x) / float(kWidth - 1); };
  t.paint(0, 0, kWidth, 0, kHeight, 5.0f, ramp);
  LayerEffects effects = no_layer_effects();
  effects.dry_brush = 1.0f;
  effects.dry_brush_threshold = 0.2f;
  t.layers(0, kPaint, effects);
  finish_media_frame(t.film, t.frame);
  int bare = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const float thickness = ramp(x, y), h = t.at(x, y, "paper.height");
      const bool expected = thickness < 0.2f && h > 1.0f - (1.0f - thickness / 0.2f);
      ASSERT_EQ(t.at(x, y, "layer0.dry_brush") == 1.0f, expected) << x << "," << y;
      ASSERT_EQ(t.at(x, y, "layer0.pigment"), expected ? 0.0f : thickness) << x << "," << y;
      bare += expected;
    }
  EXPECT_GT(bare, 100);
}

TEST(MediaPasses, WithEveryEffectOffTheFilmIsUntouched) {
  TestFilm t({});
  t.paint(0, 5, 40, 5, 30, 5.0f, [](int x, int y) { return 0.01f * float(x + y); });
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) t.film.at(x, y, 0) = 0.25f + 0.001f * float(x);
  t.layers(0, kPaint, no_layer_effects());
  const std::vector<float> before = t.film.data();
  finish_media_frame(t.film, t.frame);
  EXPECT_EQ(t.film.data(), before);
}

TEST(ThicknessEffects, TheRulesAtTheirLimits) {
  EXPECT_EQ(edge_weight(0.0f, 3.0f), 1.0f);
  EXPECT_EQ(edge_weight(3.0f, 3.0f), 0.0f);
  EXPECT_NEAR(edge_weight(1.5f, 3.0f), 0.25f, 1e-7f);
  EXPECT_EQ(granulation_factor(0.5f, 0.7f), 1.0f);
  EXPECT_NEAR(granulation_factor(0.0f, 0.7f), 1.7f, 1e-6f);
  EXPECT_EQ(granulation_factor(1.0f, 2.0f), 0.0f);  // never negative
  EXPECT_FALSE(dry_brush_bare(0.2f, 1.0f, 1.0f, 0.2f));  // at the threshold: painted
  EXPECT_TRUE(dry_brush_bare(0.0f, 0.01f, 1.0f, 0.2f));  // no paint: bare above the lowest valleys
  EXPECT_FALSE(dry_brush_bare(0.1f, 0.9f, 0.0f, 0.2f));  // amount 0: off
}

}  // namespace
}  // namespace limner
