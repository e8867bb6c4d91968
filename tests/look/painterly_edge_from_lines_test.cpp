// Painterly's broken edge and outline from the silhouette lines (issue 14):
// on a sphere of radius R pixels, Pal's rim beyond the angle θ between V and
// N is R·(1 − sin θ) wide, so it widens with the sphere; measured from the
// silhouette line (`underpainting.edge: "lines"`, the default) it is Pal's
// rim cut to edge_width pixels, so edge_width at any radius with threshold 0.
// `outline.source: "lines"` replaces the V·N outline by the silhouette
// strokes, outline.width wide with Pal's noise on the width.
#include "look/lined_look.h"
#include "render/renderer.h"
#include "render/scene_lines.h"
#include "support/test_scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace limner {
namespace {

using testing::scene_from_json;

constexpr int kSize = 200;
constexpr float kViewHeight = 4.0f;  // orthographic: kSize / kViewHeight pixels per unit

std::string sphere_scene(float radius, const std::string& underpainting, const std::string& outline) {
  return R"({
    "render": {"width": 200, "height": 200, "spp": 1, "filter": "box", "filter_radius": 0.05, "background_alpha": 0},
    "camera": {"type": "orthographic", "height": 4, "position": [0, 0, 5], "look_at": [0, 0, 0]},
    "lights": [{"type": "directional", "direction": [-1, -1, -1]}],
    "objects": [{"mesh": "builtin:sphere", "subdivision": 1, "style": "paint", "transform": {"scale": )" +
         std::to_string(radius) + R"(}}],
    "styles": {"paint": {"look": "painterly", "underpainting": )" + underpainting + R"(, "outline": )" + outline +
         R"(}}
  })";
}

// The bare rim's width in pixels: from its area A inside the silhouette circle
// (radius R pixels, pixels whose centre is within R − ½), as R − √(ρ² − A/π), ρ = R − ½.
float bare_rim_width(float radius, const std::string& underpainting) {
  const SceneDesc desc = scene_from_json(sphere_scene(radius, underpainting, R"({"opacity": 0})"));
  const RenderScene scene(desc);  // keeps a reference to desc
  const ImageBuffer image = render_image(scene, RenderOptions{});
  const float R = radius * float(kSize) / kViewHeight, rho = R - 0.5f;
  double bare = 0.0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const float r = Vec2f(float(x) + 0.5f - 0.5f * kSize, float(y) + 0.5f - 0.5f * kSize).norm();
      if (r < rho) bare += 1.0 - image.at(x, y, 3);
    }
  return R - std::sqrt(std::max(0.0f, rho * rho - float(bare) / kPi));
}

TEST(PainterlyEdgeFromLines, TheBandFromTheLinesHasOneWidthInPixelsAtAnyRadius) {
  // Threshold 0: every angle is beyond it, so the band alone decides.
  const std::string from_lines = R"({"edge": "lines", "threshold": 0, "noise": 0, "edge_width": 5, "edge_noise": 0})";
  for (const float radius : {0.6f, 1.5f}) {  // 30 and 75 pixels
    EXPECT_NEAR(bare_rim_width(radius, from_lines), 5.0f, 0.5f) << "radius " << radius;
  }
}

TEST(PainterlyEdgeFromLines, TheBandFromTheNormalWidensWithTheRadius) {
  // Bare beyond θ = 60°: R·(1 − sin 60°) = 0.134·R pixels (where the band estimate allows: all of it on a sphere).
  const std::string from_normal = R"({"edge": "normal", "threshold": 60, "noise": 0})";
  for (const float radius : {0.6f, 1.5f}) {
    const float R = radius * float(kSize) / kViewHeight;
    EXPECT_NEAR(bare_rim_width(radius, from_normal), R * (1.0f - std::sin(radians(60.0f))), 0.6f) << "radius " << radius;
  }
}

TEST(PainterlyEdgeFromLines, TheDefaultRimIsPalsWhereItIsNarrowerThanTheBand) {
  // The default edge: bare beyond θ = 70° and within edge_width = 5 px of the silhouette, so
  // min(R·(1 − sin 70°), 5): 1.8 px on a sphere of 30 px (a thin part keeps its paint), 5 px on 95 px.
  const std::string by_default = R"({"threshold": 70, "noise": 0, "edge_width": 5, "edge_noise": 0})";
  for (const float radius : {0.6f, 1.9f}) {
    const float R = radius * float(kSize) / kViewHeight;
    EXPECT_NEAR(bare_rim_width(radius, by_default), std::min(5.0f, R * (1.0f - std::sin(radians(70.0f)))), 0.6f)
        << "radius " << radius;
  }
}

TEST(PainterlyEdgeFromLines, TheOutlineFromTheLinesIsTheSilhouetteDrawnAsPalsNoisyStroke) {
  const SceneDesc desc = scene_from_json(
      sphere_scene(1.5f, R"({"noise": 0})", R"({"source": "lines", "width": 4, "threshold": 0.4, "noise": 0.1})"));
  const RenderScene scene(desc);  // keeps a reference to desc
  // The look draws the silhouette lines alone, in the outline's colour.
  ASSERT_NE(line_style_of(scene.objects()[0].look), nullptr);
  const LineDrawing drawing = draw_scene_lines(scene, scene.camera());
  ASSERT_EQ(drawing.strokes.size(), 1u);
  const Stroke& stroke = drawing.strokes[0];
  EXPECT_EQ(stroke.type, LineType::Silhouette);
  EXPECT_TRUE(stroke.closed);
  EXPECT_NEAR(stroke.color.matrix().norm(), Rgb(0.02f, 0.015f, 0.012f).matrix().norm(), 1e-6f);
  // The width varies by about ± noise/threshold = ± 25% of 4 pixels, and not less (the noise is there).
  float thinnest = 1e9f, thickest = 0.0f, sum = 0.0f;
  for (size_t i = 0; i < stroke.points.size(); ++i) {
    EXPECT_NEAR((stroke.points[i] - Vec2f(100.0f, 100.0f)).norm(), 75.0f, 0.5f);
    thinnest = std::min(thinnest, stroke.widths[i]);
    thickest = std::max(thickest, stroke.widths[i]);
    sum += stroke.widths[i];
  }
  EXPECT_GE(thinnest, 4.0f * (1.0f - 0.25f * 1.6f));  // the noise is within about ±1.6 × its amplitude's unit
  EXPECT_LE(thickest, 4.0f * (1.0f + 0.25f * 1.6f));
  EXPECT_GT(thickest - thinnest, 0.5f);
  EXPECT_NEAR(sum / float(stroke.points.size()), 4.0f, 0.4f);
  // No V·N outline under it.
  RenderOptions options;
  options.aovs = {"outline.alpha"};
  const ImageBuffer image = render_image(scene, options);
  const int alpha = image.channel_index("outline.alpha");
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) ASSERT_EQ(image.at(x, y, alpha), 0.0f) << x << "," << y;
}

TEST(PainterlyEdgeFromLines, IdenticalForAnyThreadCount) {
  // Two spheres, one partly in front of the other: each rim follows its own visible silhouette.
  const SceneDesc desc = scene_from_json(R"({
    "render": {"width": 120, "height": 90, "spp": 2, "background_alpha": 0},
    "camera": {"position": [0.4, 0.6, 5], "look_at": [0, 0, 0], "fov": 40},
    "lights": [{"type": "directional", "direction": [-1, -1, -1]}],
    "objects": [{"mesh": "builtin:sphere", "style": "paint"},
                {"mesh": "builtin:sphere", "style": "paint", "transform": {"translate": [0.9, 0.2, 1], "scale": 0.6}}],
    "styles": {"paint": {"look": "painterly", "underpainting": {"edge": "lines", "threshold": 0, "edge_width": 4, "edge_noise": 2},
                         "outline": {"source": "lines"}}}
  })");
  const RenderScene scene(desc);  // keeps a reference to desc
  RenderOptions one, two;
  one.threads = 1;
  two.threads = 2;
  one.aovs = two.aovs = {"objectid"};
  const ImageBuffer a = render_image(scene, one), b = render_image(scene, two);
  ASSERT_EQ(a.width(), b.width());
  const int id = a.channel_index("objectid");
  int bare = 0;  // pixels of a sphere left bare: the rims are there
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) {
      for (int c = 0; c < a.channel_count(); ++c) ASSERT_EQ(a.at(x, y, c), b.at(x, y, c)) << x << "," << y << " channel " << c;
      bare += a.at(x, y, id) > 0.0f && a.at(x, y, 3) == 0.0f;
    }
  EXPECT_GT(bare, 50);
}

}  // namespace
}  // namespace limner
