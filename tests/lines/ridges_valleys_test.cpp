// Ridges and valleys on a corrugated sheet z = a·sin x (a = 0.3) seen from
// straight above, where they are known in closed form: across the waves the
// principal curvature is κ(x) = −a sin x / (1 + a² cos² x)^{3/2} (outward,
// upward normal), along them 0; κ is extremal where sin x = ±1, so the
// crests x = π/2 + 2πn are ridges (κ = a, a maximum) and the troughs
// x = −π/2 + 2πn valleys (κ = −a, a minimum). Nothing else is one.
#include "render/scene_lines.h"
#include "support/height_field.h"
#include "support/test_scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

namespace limner {
namespace {

using testing::height_field;
using testing::scene_from_json;

constexpr float kAmplitude = 0.3f;
constexpr float kPixelsPerUnit = 20.0f;  // 300 pixels for x ∈ [−7.5, 7.5]

LineDrawing draw_sheet(const std::string& types) {
  SceneDesc scene = scene_from_json(R"({
    "render": {"width": 300, "height": 80, "spp": 1},
    "camera": {"type": "orthographic", "height": 4, "position": [0, 0, 10], "look_at": [0, 0, 0], "up": [0, 1, 0]},
    "objects": [{"name": "sheet", "mesh": "builtin:plane", "style": "ink"}],
    "styles": {"ink": {"look": "lines", "lines": {"silhouette": {"enabled": false}, "crease": {"enabled": false},
                                                  "border": {"enabled": false}, )" + types + R"(}}}
  })");
  auto height = [](float x, float) { return kAmplitude * std::sin(x); };
  auto gradient = [](float x, float) { return Vec2f(kAmplitude * std::cos(x), 0.0f); };
  scene.objects[0].mesh = height_field(-7.5f, 7.5f, 300, -2.0f, 2.0f, 20, height, gradient);
  const RenderScene render_scene(scene);
  return draw_scene_lines(render_scene, render_scene.camera());
}

// The sheet's bounding radius: half the diagonal of [−7.5, 7.5] × [−2, 2] × [−0.3, 0.3].
const float kRadius = 0.5f * std::sqrt(15.0f * 15.0f + 4.0f * 4.0f + 0.6f * 0.6f);

TEST(RidgesValleys, ACorrugatedSheetHasRidgesOnItsCrestsAndValleysInItsTroughs) {
  // Strength a·R ≈ 2.3: a threshold of 1 keeps them.
  const LineDrawing drawing = draw_sheet(R"("ridge": {"enabled": true, "threshold": 1},
                                            "valley": {"enabled": true, "threshold": 1})");
  const float half_pi = 0.5f * kPi;
  const float crests[] = {half_pi - 2.0f * kPi, half_pi}, troughs[] = {-half_pi, -half_pi + 2.0f * kPi};
  float covered[2][2] = {{0.0f, 0.0f}, {0.0f, 0.0f}};  // [ridge/valley][which]
  for (const Stroke& stroke : drawing.strokes) {
    ASSERT_TRUE(stroke.type == LineType::Ridge || stroke.type == LineType::Valley);
    EXPECT_FALSE(stroke.hidden);
    const bool ridge = stroke.type == LineType::Ridge;
    const float* expected = ridge ? crests : troughs;
    for (size_t i = 0; i < stroke.points.size(); ++i) {
      const float x = (stroke.points[i].x() - 150.0f) / kPixelsPerUnit;
      const int nearest = std::abs(x - expected[0]) < std::abs(x - expected[1]) ? 0 : 1;
      EXPECT_NEAR(x * kPixelsPerUnit, expected[nearest] * kPixelsPerUnit, 0.5f)
          << (ridge ? "a ridge" : "a valley") << " at x = " << x;
      if (i > 0) covered[ridge ? 0 : 1][nearest] += std::abs(stroke.points[i].y() - stroke.points[i - 1].y());
    }
  }
  for (int type = 0; type < 2; ++type)
    for (int k = 0; k < 2; ++k) EXPECT_GT(covered[type][k], 70.0f) << (type == 0 ? "ridge " : "valley ") << k;  // of 80 px
}

TEST(RidgesValleys, OffByDefaultEachOnItsOwnAndCutByTheThreshold) {
  EXPECT_TRUE(draw_sheet(R"("suggestive": {"enabled": false})").strokes.empty());
  for (const Stroke& stroke : draw_sheet(R"("ridge": {"enabled": true, "threshold": 1})").strokes)
    EXPECT_EQ(stroke.type, LineType::Ridge);
  EXPECT_FALSE(draw_sheet(R"("valley": {"enabled": true, "threshold": 1})").strokes.empty());
  // Above a·R the crests are too gentle to be drawn.
  const float strength = kAmplitude * kRadius;
  EXPECT_FALSE(draw_sheet(R"("ridge": {"enabled": true, "threshold": )" + std::to_string(0.8f * strength) + "}")
                   .strokes.empty());
  EXPECT_TRUE(draw_sheet(R"("ridge": {"enabled": true, "threshold": )" + std::to_string(1.2f * strength) + "}")
                  .strokes.empty());
}

}  // namespace
}  // namespace limner
