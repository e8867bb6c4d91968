// No "shower door" (Lum & Ma 2001 §1: textures in object space let "animation
// sequences be generated without temporal artifacts"): an object that moves
// rigidly carries its paint with it.
// - Object and camera translate together by d between frames 1 and 2: every
//   camera ray meets the same object-space point, so the frames must be the
//   same pixels (the sample pattern is fixed across frames by default). Paint
//   tied to world space would differ.
// - The object alone moves by exactly 8 pixels under an orthographic camera:
//   frame 2 shifted back by 16 pixels must match frame 1 far better than the
//   unshifted frames match each other (they can't be equal pixel for pixel:
//   each pixel's sub-pixel samples are its own). Paint stuck to the screen
//   would match unshifted instead.
#include "look/look.h"
#include "render/renderer.h"
#include "scene/scene_loader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace limner {
namespace {

// Transparent and without the media effects: the paper and its grain stay
// with the image, not the object (tests/media/media_render_test.cpp).
std::string scene_text(const std::string& look, const std::string& camera, const std::string& tracks) {
  return R"({
  "render": {"width": 160, "height": 128, "spp": 4, "background_alpha": 0, "effects": false},
  "camera": )" + camera + R"(,
  "lights": [{"type": "directional", "direction": [-0.4, -0.6, -0.7]}, {"type": "ambient", "intensity": 0.3}],
  "objects": [{"mesh": "builtin:teapot", "style": "paint", "subdivision": 1,
               "transform": {"translate": [0, -0.5, 0], "rotate": [15, 25, 0], "scale": 0.85}}],
  "styles": {"paint": {"look": ")" + look + R"("}},
  "animation": {"frames": [1, 2], "tracks": [)" + tracks + R"(]}
})";
}

ImageBuffer render_frame(const std::string& text, int frame) {
  const SceneDesc scene = load_scene_document(JsonDocument::parse_text(text, "moving.json"), {}, double(frame));
  const Animation animation = read_scene_animation(*JsonDocument::parse_text(text, "moving.json"));
  const RenderScene render_scene(scene);
  RenderOptions options;
  options.frame = animation.sample_frame(frame);
  return render_image(render_scene, options);
}

bool look_exists(const std::string& look) {
  const auto names = look_names();
  return std::find(names.begin(), names.end(), look) != names.end();
}

void expect_same_pixels_when_object_and_camera_move(const std::string& look) {
  if (!look_exists(look)) GTEST_SKIP() << "the " << look << " look is not built in yet";
  // d = (0.5, 0.25, 0): every coordinate involved is exact in binary.
  const std::string text = scene_text(
      look, R"({"position": [0, 0, 3.5], "look_at": [0, 0, 0], "fov": 35})",
      R"({"path": "objects.0.transform.translate", "keys": [[1, [0, -0.5, 0]], [2, [0.5, -0.25, 0]]]},
         {"path": "camera.position", "keys": [[1, [0, 0, 3.5]], [2, [0.5, 0.25, 3.5]]]},
         {"path": "camera.look_at", "keys": [[1, [0, 0, 0]], [2, [0.5, 0.25, 0]]]})");
  const ImageBuffer first = render_frame(text, 1);
  const ImageBuffer second = render_frame(text, 2);
  int covered = 0, differing = 0;
  float worst = 0.0f;
  std::string where;
  for (int y = 0; y < first.height(); ++y)
    for (int x = 0; x < first.width(); ++x) {
      if (first.at(x, y, 3) > 0.0f) ++covered;
      for (int c = 0; c < 4; ++c) {
        const float difference = std::abs(first.at(x, y, c) - second.at(x, y, c));
        if (difference > 1e-3f) ++differing;
        if (difference > worst) {
          worst = difference;
          where = "pixel (" + std::to_string(x) + ", " + std::to_string(y) + ") channel " + std::to_string(c);
        }
      }
    }
  EXPECT_GT(covered, 3000) << "the object should fill much of the frame";
  // Rounding in the moved transforms may flip a rare sample; a world-space paint changes nearly every pixel.
  EXPECT_LE(differing, covered / 500) << look << ": largest difference " << worst << " at " << where;
}

void expect_paint_to_follow_the_object(const std::string& look) {
  if (!look_exists(look)) GTEST_SKIP() << "the " << look << " look is not built in yet";
  // 128 pixels over a height of 2: 0.25 is 16 pixels.
  const std::string text = scene_text(
      look, R"({"type": "orthographic", "height": 2, "position": [0, 0, 10], "look_at": [0, 0, 0]})",
      R"({"path": "objects.0.transform.translate", "keys": [[1, [-0.125, -0.5, 0]], [2, [0.125, -0.5, 0]]]})");
  const ImageBuffer first = render_frame(text, 1);
  const ImageBuffer second = render_frame(text, 2);
  constexpr int kShift = 16;
  // Inside the object in both frames, both ways of comparing, away from edges.
  auto inside = [](const ImageBuffer& image, int x, int y) {
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int sx = std::clamp(x + dx, 0, image.width() - 1), sy = std::clamp(y + dy, 0, image.height() - 1);
        if (image.at(sx, sy, 3) < 1.0f) return false;
      }
    return true;
  };
  double shifted = 0.0, unshifted = 0.0;
  int count = 0;
  for (int y = 0; y < first.height(); ++y)
    for (int x = 0; x + kShift < first.width(); ++x) {
      if (!inside(first, x, y) || !inside(second, x + kShift, y) || !inside(second, x, y)) continue;
      ++count;
      for (int c = 0; c < 3; ++c) {
        shifted += std::abs(first.at(x, y, c) - second.at(x + kShift, y, c));
        unshifted += std::abs(first.at(x, y, c) - second.at(x, y, c));
      }
    }
  // Enough pixels for the means (painterly leaves a bare band about 6 pixels wide along every silhouette line).
  ASSERT_GT(count, 600);
  EXPECT_LT(shifted, 0.2 * unshifted) << look << ": mean difference moved with the object " << shifted / (3 * count)
                                        << ", left in place " << unshifted / (3 * count);
}

TEST(RigidMotion, PhongFramesMatchWhenObjectAndCameraMove) { expect_same_pixels_when_object_and_camera_move("phong"); }
TEST(RigidMotion, WatercolorFramesMatchWhenObjectAndCameraMove) {
  expect_same_pixels_when_object_and_camera_move("watercolor");
}
TEST(RigidMotion, PainterlyFramesMatchWhenObjectAndCameraMove) {
  expect_same_pixels_when_object_and_camera_move("painterly");
}
TEST(RigidMotion, WatercolorPaintFollowsTheObject) { expect_paint_to_follow_the_object("watercolor"); }
TEST(RigidMotion, PainterlyStrokesFollowTheObject) { expect_paint_to_follow_the_object("painterly"); }

}  // namespace
}  // namespace limner
