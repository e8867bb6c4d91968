// Width by curvature: an ellipsoid with semi-axes 2, 1, 1 seen orthographically
// along z has for its silhouette the ellipse x = a cos t, y = b sin t (a = 2,
// b = 1 units), whose curvature is κ(t) = ab / (a² sin² t + b² cos² t)^{3/2}:
// a/b² at the ends of the long axis, b/a² at the ends of the short one. The
// width is w·clamp((κ·R)^e, ¼, 4), R the object's bounding radius on the film.
// The ellipsoid is turned about its long axis, which leaves it as it is but
// takes the mesh's vertices off the contour (where N·V would be exactly 0).
#include "render/scene_lines.h"
#include "support/test_scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace limner {
namespace {

using testing::scene_from_json;

constexpr float kPixelsPerUnit = 200.0f / 3.0f;  // 200 pixels for an orthographic height of 3

Stroke ellipse_stroke(float exponent) {
  const SceneDesc scene = scene_from_json(R"({
    "render": {"width": 300, "height": 200, "spp": 1},
    "camera": {"type": "orthographic", "height": 3, "position": [0, 0, 5], "look_at": [0, 0, 0]},
    "objects": [{"mesh": "builtin:sphere", "subdivision": 2, "style": "ink", "transform": {"scale": [2, 1, 1], "rotate": [17, 0, 0]}}],
    "styles": {"ink": {"look": "lines", "lines": {"width": 2, "curvature": )" + std::to_string(exponent) + R"(}}}
  })");
  const RenderScene render_scene(scene);
  const LineDrawing drawing = draw_scene_lines(render_scene, render_scene.camera());
  EXPECT_EQ(drawing.strokes.size(), 1u);
  return drawing.strokes.empty() ? Stroke{} : drawing.strokes[0];
}

// The bounding sphere of the box [−2, 2]×[−1, 1]×[−1, 1]: radius √6, in pixels.
const float kRadiusPixels = std::sqrt(6.0f) * kPixelsPerUnit;

float expected_width(const Vec2f& film, float exponent) {
  const float a = 2.0f * kPixelsPerUnit, b = kPixelsPerUnit;
  const Vec2f d = film - Vec2f(150.0f, 100.0f);
  const float t = std::atan2(d.y() / b, d.x() / a);
  const float kappa = a * b / std::pow(a * a * std::sin(t) * std::sin(t) + b * b * std::cos(t) * std::cos(t), 1.5f);
  return 2.0f * std::clamp(std::pow(kappa * kRadiusPixels, exponent), 0.25f, 4.0f);
}

TEST(LineWidthByCurvature, FollowsTheEllipsesCurvature) {
  const Stroke stroke = ellipse_stroke(0.5f);
  ASSERT_GT(stroke.points.size(), 600u);  // round the ellipse, a pixel apart
  for (size_t i = 0; i < stroke.points.size(); ++i) {
    const float expected = expected_width(stroke.points[i], 0.5f);
    EXPECT_NEAR(stroke.widths[i], expected, 0.06f * expected) << "at " << stroke.points[i].transpose();
  }
}

TEST(LineWidthByCurvature, ThickestWhereMostCurvedOrWhereStraightest) {
  // At the long axis' ends κ = a/b², at the short axis' ends b/a²: the widths' ratio is (a/b)^{3e} = 2^{3e}.
  auto end_widths = [](const Stroke& stroke) {
    float long_end = 0.0f, short_end = 0.0f;
    int long_count = 0, short_count = 0;
    for (size_t i = 0; i < stroke.points.size(); ++i) {
      const Vec2f d = stroke.points[i] - Vec2f(150.0f, 100.0f);
      if (std::abs(d.y()) < 2.0f) long_end += stroke.widths[i], ++long_count;
      if (std::abs(d.x()) < 2.0f) short_end += stroke.widths[i], ++short_count;
    }
    return std::pair(long_end / float(std::max(1, long_count)), short_end / float(std::max(1, short_count)));
  };
  const auto [bending_long, bending_short] = end_widths(ellipse_stroke(0.5f));
  EXPECT_NEAR(bending_long / bending_short, std::pow(2.0f, 1.5f), 0.08f * std::pow(2.0f, 1.5f));
  const auto [straight_long, straight_short] = end_widths(ellipse_stroke(-0.5f));
  EXPECT_NEAR(straight_short / straight_long, std::pow(2.0f, 1.5f), 0.08f * std::pow(2.0f, 1.5f));
  const auto [plain_long, plain_short] = end_widths(ellipse_stroke(0.0f));
  EXPECT_NEAR(plain_long, 2.0f, 1e-4f);
  EXPECT_NEAR(plain_short, 2.0f, 1e-4f);
}

}  // namespace
}  // namespace limner
