// The line layer through render_image: errors with locations, AOVs whose
// values are known from the geometry, the same bytes for any thread count,
// and wobble fixed to the surface (moving object and camera together moves nothing).
#include "core/error.h"
#include "lines/line_type.h"
#include "render/renderer.h"
#include "support/test_scene.h"

#include <gtest/gtest.h>

#include <cmath>

namespace limner {
namespace {

using testing::scene_from_json;

std::string cube_scene(const std::string& lines, const std::string& translate = "[0, 0, 0]",
                       const std::string& eye = "[3, 2.2, 4]", const std::string& look_at = "[0, 0, 0]") {
  return R"({
    "render": {"width": 160, "height": 120, "spp": 2},
    "camera": {"position": )" + eye + R"(, "look_at": )" + look_at + R"(, "fov": 30},
    "objects": [{"name": "cube", "mesh": "builtin:cube", "style": "s", "transform": {"translate": )" + translate + R"(}}],
    "styles": {"s": {"look": "phong", "lines": )" + lines + R"(}}
  })";
}

TEST(LineLayer, UnknownKeysAreErrorsWithASuggestion) {
  try {
    const SceneDesc scene = scene_from_json(cube_scene(R"({"widht": 2})"));
    const RenderScene render_scene(scene);
    FAIL() << "no error";
  } catch (const Error& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("widht"), std::string::npos) << message;
    EXPECT_NE(message.find("did you mean 'width'"), std::string::npos) << message;
    EXPECT_NE(message.find("test.json:"), std::string::npos) << message;
  }
  EXPECT_THROW(RenderScene(scene_from_json(cube_scene(R"({"hidden": {"style": "dotted"}})"))), Error);
  EXPECT_THROW(RenderScene(scene_from_json(cube_scene(R"({"width": -1})"))), Error);
}

TEST(LineLayer, TypeAndAlphaAovsMarkTheCubesEdges) {
  const SceneDesc scene = scene_from_json(cube_scene(R"({"width": 3})"));
  const RenderScene render_scene(scene);
  RenderOptions options;
  options.aovs = {"lines.alpha", "lines.type"};
  const ImageBuffer image = render_image(render_scene, options);
  const int alpha = image.channel_index("lines.alpha"), type = image.channel_index("lines.type");
  ASSERT_GE(alpha, 0);
  ASSERT_GE(type, 0);
  const Camera& camera = render_scene.camera();
  // The middle of the edge between the +X and +Z faces (both facing the eye): a crease.
  const Vec2f crease = *camera.project(Vec3f(0.75f, 0.0f, 0.75f));
  // The middle of the edge between the +X face (front) and the −Z face (back): an occluding contour.
  const Vec2f contour = *camera.project(Vec3f(0.75f, 0.0f, -0.75f));
  const Vec2f face = *camera.project(Vec3f(0.75f, 0.0f, 0.0f));  // the middle of the +X face: no line
  EXPECT_NEAR(image.at(int(crease.x()), int(crease.y()), alpha), 1.0f, 1e-4f);
  EXPECT_EQ(image.at(int(crease.x()), int(crease.y()), type), float(LineType::Crease));
  EXPECT_NEAR(image.at(int(contour.x()), int(contour.y()), alpha), 1.0f, 1e-4f);
  EXPECT_EQ(image.at(int(contour.x()), int(contour.y()), type), float(LineType::Silhouette));
  EXPECT_EQ(image.at(int(face.x()), int(face.y()), alpha), 0.0f);
  EXPECT_EQ(image.at(int(face.x()), int(face.y()), type), 0.0f);
  // The line darkens the pixel: the default colour is near black.
  EXPECT_LT(image.at(int(crease.x()), int(crease.y()), 0), 0.05f);
}

TEST(LineLayer, IdenticalForAnyThreadCount) {
  const SceneDesc scene = scene_from_json(cube_scene(
      R"({"width": 2.5, "taper": 12, "depth": 1, "hidden": {"style": "dashed"}, "wobble": {"amplitude": 1.5},
          "overdraw": {"passes": 2}, "color_from": "surface"})"));
  const RenderScene render_scene(scene);
  RenderOptions options;
  options.aovs = {"lines.alpha", "lines.type"};
  options.threads = 1;
  const ImageBuffer one = render_image(render_scene, options);
  for (const int threads : {2, 5}) {
    options.threads = threads;
    EXPECT_EQ(render_image(render_scene, options).data(), one.data()) << threads << " threads";
  }
}

TEST(LineLayer, WobbleStaysOnTheSurfaceWhenObjectAndCameraMoveTogether) {
  const std::string lines = R"({"width": 2, "wobble": {"amplitude": 2, "scale": 0.3}, "overdraw": {"passes": 1}})";
  RenderOptions options;
  options.aovs = {"lines.alpha"};
  const ImageBuffer here = render_image(RenderScene(scene_from_json(cube_scene(lines))), options);
  const ImageBuffer there = render_image(
      RenderScene(scene_from_json(cube_scene(lines, "[4, 0, -2]", "[7, 2.2, 2]", "[4, 0, -2]"))), options);
  const int alpha = here.channel_index("lines.alpha");
  double difference = 0.0, total = 0.0;
  for (int y = 0; y < here.height(); ++y)
    for (int x = 0; x < here.width(); ++x) {
      difference += std::abs(here.at(x, y, alpha) - there.at(x, y, alpha));
      total += here.at(x, y, alpha);
    }
  EXPECT_GT(total, 100.0);
  EXPECT_LT(difference, 1e-3 * total);  // rounding of the moved positions only
}

}  // namespace
}  // namespace limner
