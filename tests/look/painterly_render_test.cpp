// The painterly look rendered: an orthographic unit sphere, where the normal
// at film position (x, y) is (x, y, √(1 − x² − y²)), so the angle between V
// and N at pixel radius r is arcsin r; the underpainting's bare rim and the
// outline ring must lie exactly where the thresholds put them. Also the
// projected UVs as an AOV, and identical images for any thread count.
#include "render/renderer.h"
#include "support/test_scene.h"

#include <gtest/gtest.h>

#include <cmath>

namespace limner {
namespace {

using testing::scene_from_json;

constexpr int kSize = 96;
constexpr float kHeight = 2.4f;  // orthographic view height in world units

std::string sphere_scene(const std::string& style, const std::string& mesh = "builtin:sphere") {
  return R"({
    "render": {"width": 96, "height": 96, "spp": 16, "filter": "box", "background_alpha": 0},
    "camera": {"type": "orthographic", "height": 2.4, "position": [0, 0, 5], "look_at": [0, 0, 0]},
    "lights": [{"type": "directional", "direction": [-1, -1, -1]}, {"type": "ambient", "intensity": 0.2}],
    "objects": [{"name": "ball", "mesh": ")" + mesh + R"(", "style": "paint"}],
    "styles": {"paint": )" + style + R"(}
  })";
}

// World position of a pixel's centre on the film plane.
Vec2f film_position(int px, int py) {
  const float pixel = kHeight / float(kSize);
  return Vec2f((float(px) + 0.5f) * pixel - 0.5f * kHeight, 0.5f * kHeight - (float(py) + 0.5f) * pixel);
}

TEST(PainterlyRender, BareRimAndOutlineLieExactlyAtTheirThresholds) {
  const SceneDesc scene = scene_from_json(sphere_scene(R"({"look": "painterly",
      "underpainting": {"color": [0.1, 0.3, 0.6], "threshold": 60, "noise": 0, "edge": "normal"},
      "outline": {"color": [0.9, 0.2, 0.1], "opacity": 1, "threshold": 0.65, "noise": 0, "source": "normal"},
      "strokes": {"layers": 0}})"));
  const RenderScene render_scene(scene);
  const ImageBuffer image = render_image(render_scene, RenderOptions{});
  const float rim = std::sin(radians(60.0f));            // angle(V, N) = 60°
  const float outline = std::sqrt(1.0f - 0.65f * 0.65f);  // V·N = 0.65
  const float margin = 0.03f;  // a pixel (0.025) and the tessellation's normal error
  int inside = 0, ring = 0, bare = 0;
  for (int py = 0; py < kSize; ++py)
    for (int px = 0; px < kSize; ++px) {
      const float r = film_position(px, py).norm();
      const float A = image.at(px, py, 3);
      const Rgb color(image.at(px, py, 0), image.at(px, py, 1), image.at(px, py, 2));
      if (r < outline - margin) {
        ASSERT_EQ(A, 1.0f) << "pixel " << px << "," << py << " r " << r;
        ASSERT_TRUE(color.isApprox(Rgb(0.1f, 0.3f, 0.6f), 1e-5f)) << "pixel " << px << "," << py;
        ++inside;
      } else if (r > outline + margin && r < rim - margin) {
        ASSERT_EQ(A, 1.0f) << "pixel " << px << "," << py << " r " << r;
        ASSERT_TRUE(color.isApprox(Rgb(0.9f, 0.2f, 0.1f), 1e-5f)) << "pixel " << px << "," << py;
        ++ring;
      } else if (r > rim + margin) {
        // Beyond the threshold the sphere is there but unpainted: A = 0, also where r < 1.
        ASSERT_EQ(A, 0.0f) << "pixel " << px << "," << py << " r " << r;
        if (r < 1.0f - margin) ++bare;
      }
    }
  EXPECT_GT(inside, 2000);
  EXPECT_GT(ring, 300);
  EXPECT_GT(bare, 400);
}

TEST(PainterlyRender, PlanarUVsReachTheFilmAsAnAov) {
  const SceneDesc scene = scene_from_json(sphere_scene(R"({"look": "painterly",
      "uv": {"projection": "planar", "axis": "z"}, "underpainting": {"noise": 0}, "strokes": {"layers": 1}})"));
  const RenderScene render_scene(scene);
  RenderOptions options;
  options.aovs = {"painterly_uv", "layer1.alpha", "layer1.color"};
  const ImageBuffer image = render_image(render_scene, options);
  const int u = image.channel_index("painterly_uv.U"), v = image.channel_index("painterly_uv.V");
  ASSERT_GE(u, 0);
  ASSERT_GE(v, 0);
  EXPECT_GE(image.channel_index("layer1.alpha"), 0);
  EXPECT_GE(image.channel_index("layer1.color.R"), 0);
  int checked = 0;
  for (int py = 4; py < kSize; py += 7)
    for (int px = 4; px < kSize; px += 7) {
      const Vec2f p = film_position(px, py);
      if (p.norm() > 0.9f) continue;
      // Seen from +Z, planar along z: s = (x + 1)/2, t = (1 − y)/2 (averaged over the pixel).
      EXPECT_NEAR(image.at(px, py, u), (p.x() + 1.0f) / 2.0f, 0.01f) << "pixel " << px << "," << py;
      EXPECT_NEAR(image.at(px, py, v), (1.0f - p.y()) / 2.0f, 0.01f) << "pixel " << px << "," << py;
      ++checked;
    }
  EXPECT_GT(checked, 80);
}

TEST(PainterlyRender, SameImageForAnyThreadCount) {
  const SceneDesc scene = scene_from_json(sphere_scene(R"({"look": "painterly", "bump": {"strength": 0.05},
      "uv": {"projection": "spherical", "scale": [3, 2]},
      "depth_cue": {"near": 3, "far": 6, "fewer_strokes": true}, "strokes": {"layers": 5}})"));
  const RenderScene render_scene(scene);
  RenderOptions options;
  options.aovs = {"painterly_N", "layer3.alpha"};
  options.threads = 1;
  const ImageBuffer one = render_image(render_scene, options);
  options.threads = 3;
  const ImageBuffer three = render_image(render_scene, options);
  ASSERT_EQ(one.data().size(), three.data().size());
  EXPECT_TRUE(one.data() == three.data());
  // And the strokes did paint something different from the underpainting.
  float low = 1e9f, high = -1e9f;
  for (int py = 30; py < 66; ++py)
    for (int px = 30; px < 66; ++px) {
      low = std::min(low, one.at(px, py, 0));
      high = std::max(high, one.at(px, py, 0));
    }
  EXPECT_GT(high - low, 0.05f);
}

}  // namespace
}  // namespace limner
