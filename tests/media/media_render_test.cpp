// The media effects in whole renders: the paper stays put while objects and
// the camera move, every effect off gives Lum & Ma's look exactly, the
// passes do not depend on tiles or threads, and the output's alpha choice.
#include "render/renderer.h"
#include "support/test_scene.h"

#include <gtest/gtest.h>

namespace limner {
namespace {

using testing::scene_from_json;

std::string sphere_scene(const std::string& render_extra, const std::string& style_extra = "",
                         const std::string& sphere_x = "0", const std::string& camera_x = "0") {
  return R"({
    "render": {"width": 64, "height": 48, "spp": 2)" + render_extra + R"(},
    "camera": {"position": [)" + camera_x + R"(, 0, 4], "look_at": [)" + camera_x + R"(, 0, 0], "fov": 40},
    "lights": [{"type": "directional", "direction": [-1, -1, -1]}],
    "objects": [{"mesh": "builtin:sphere", "style": "wc", "subdivision": 1,
                 "transform": {"translate": [)" + sphere_x + R"(, 0, 0], "scale": 0.8}}],
    "styles": {"wc": {"look": "watercolor")" + style_extra + R"(}}
  })";
}

ImageBuffer render(const std::string& text, const std::vector<std::string>& aovs = {}, int tile = 32, int threads = 0) {
  const SceneDesc scene = scene_from_json(text);
  const RenderScene render_scene(scene);
  RenderOptions options;
  options.aovs = aovs;
  options.tile_size = tile;
  options.threads = threads;
  return render_image(render_scene, options);
}

TEST(MediaRender, ThePaperIsIdenticalUnderAMovingObjectAndAMovingCamera) {
  const ImageBuffer left = render(sphere_scene("", "", "-0.6"), {"paper.height", "objectid"});
  const ImageBuffer right = render(sphere_scene("", "", "0.6"), {"paper.height", "objectid"});
  const ImageBuffer panned = render(sphere_scene("", "", "0", "0.5"), {"paper.height", "objectid"});
  const int height = left.channel_index("paper.height"), id = left.channel_index("objectid");
  ASSERT_GE(height, 0);
  int background = 0;
  for (int y = 0; y < left.height(); ++y)
    for (int x = 0; x < left.width(); ++x) {
      ASSERT_EQ(left.at(x, y, height), right.at(x, y, height)) << x << "," << y;
      ASSERT_EQ(left.at(x, y, height), panned.at(x, y, height)) << x << "," << y;
      if (left.at(x, y, id) != 0.0f || right.at(x, y, id) != 0.0f) continue;
      ++background;  // bare paper in both: the same pixel of the same sheet
      for (int c = 0; c < 4; ++c) ASSERT_EQ(left.at(x, y, c), right.at(x, y, c)) << x << "," << y << " channel " << c;
    }
  EXPECT_GT(background, 500);
}

TEST(MediaRender, EveryEffectOffGivesLumAndMasLookExactly) {
  // The switch, against every effect at 0 on flat paper: the same bytes, so the
  // switch does nothing but turn the effects off (and at 0 they change nothing).
  const ImageBuffer off = render(sphere_scene(R"(, "effects": false)"));
  const ImageBuffer zero = render(sphere_scene(R"(, "paper": {"color": [1, 1, 1], "relief": {"strength": 0}})",
                                               R"(, "effects": {"turbulence": 0, "granulation": 0, "edge_darkening": 0})"));
  ASSERT_EQ(off.channel_names(), zero.channel_names());
  EXPECT_EQ(off.data(), zero.data());
  // The defaults are on: a default render differs from Lum & Ma's.
  const ImageBuffer on = render(sphere_scene(""));
  EXPECT_NE(on.data(), off.data());
}

TEST(MediaRender, EveryPassIsIndependentOfTilesAndThreads) {
  const std::string all = R"(, "effects": {"dry_brush": 0.5, "bleeding": 0.5, "wobble": 2})";
  const std::vector<std::string> aovs = {"layer0.edge", "layer1.pigment", "paper.shade"};
  const ImageBuffer a = render(sphere_scene("", all), aovs, 32, 0);
  const ImageBuffer b = render(sphere_scene("", all), aovs, 7, 1);
  ASSERT_EQ(a.channel_names(), b.channel_names());
  EXPECT_EQ(a.data(), b.data());
  EXPECT_EQ(a.channel_names().back(), "paper.shade");  // only what was asked for
  EXPECT_EQ(a.channel_index("Z"), -1);
}

TEST(MediaRender, PaintedLooksAreOpaqueOnThePaperAndPhongTransparentByDefault) {
  const ImageBuffer painted = render(sphere_scene(R"(, "effects": false, "paper": "#e0d0b0")"));
  const Rgb paper = scene_from_json(sphere_scene(R"(, "paper": "#e0d0b0")")).render.paper;
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(painted.at(1, 1, c), paper[c], 1e-6f);
  EXPECT_EQ(painted.at(1, 1, 3), 1.0f);
  const ImageBuffer transparent = render(sphere_scene(R"(, "effects": false, "background_alpha": 0)"));
  for (int c = 0; c < 4; ++c) EXPECT_EQ(transparent.at(1, 1, c), 0.0f);
  std::string phong = sphere_scene(R"(, "paper": "#e0d0b0")");
  phong.replace(phong.find("\"watercolor\""), 12, "\"phong\"");
  const ImageBuffer reference = render(phong);
  EXPECT_EQ(reference.at(1, 1, 3), 0.0f);
  // Half opaque: the paper at half coverage.
  const ImageBuffer half = render(sphere_scene(R"(, "effects": false, "paper": "#e0d0b0", "background_alpha": 0.5)"));
  EXPECT_NEAR(half.at(1, 1, 3), 0.5f, 1e-6f);
  EXPECT_NEAR(half.at(1, 1, 0), 0.5f * paper[0], 1e-6f);
}

TEST(MediaRender, BadPaperAndEffectKeysAreErrorsWithSuggestions) {
  EXPECT_THROW(scene_from_json(sphere_scene(R"(, "paper": {"colour": [1, 1, 1]})")), Error);
  EXPECT_THROW(scene_from_json(sphere_scene(R"(, "paper": {"grain": {"size": 2, "size_mm": 0.3}})")), Error);
  try {
    render(sphere_scene("", R"(, "effects": {"granulaton": 1})"));
    FAIL() << "no error";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("granulation"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace limner
