// Subdivision by screen size (render/screen_dicing.h): the projected edge of
// triangles of known size, seen by cameras whose pixel size is known, and the
// level a scene is traced at.
#include "render/screen_dicing.h"

#include "render/render_scene.h"
#include "scene/scene_loader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace limner {
namespace {

// A right triangle with legs `leg` in the z = 0 plane: edges leg, leg, leg·√2.
TriangleMesh right_triangle(float leg) {
  TriangleMesh mesh;
  mesh.positions = {Vec3f(0, 0, 0), Vec3f(leg, 0, 0), Vec3f(0, leg, 0)};
  mesh.triangles = {Vec3i(0, 1, 2)};
  return mesh;
}

CameraDesc camera_at(CameraType type, float z) {
  CameraDesc desc;
  desc.type = type;
  desc.position = Vec3f(0, 0, z);
  desc.look_at = Vec3f(0, 0, 0);
  desc.fov_degrees = 90.0f;  // tan(45°) = 1: the image is 2·d high at distance d
  desc.ortho_height = 2.0f;
  return desc;
}

TEST(ScreenDicing, MeanEdgeOfAKnownTriangle) {
  const TriangleMesh triangle = right_triangle(0.3f);
  EXPECT_NEAR(mean_world_edge(triangle, Mat4f::Identity()), 0.3f * (2.0f + std::sqrt(2.0f)) / 3.0f, 1e-6f);
  Mat4f scale = Mat4f::Identity();
  scale.topLeftCorner<3, 3>() *= 2.5f;
  EXPECT_NEAR(mean_world_edge(triangle, scale), 2.5f * 0.3f * (2.0f + std::sqrt(2.0f)) / 3.0f, 1e-6f);
}

TEST(ScreenDicing, OrthographicEdgeInPixels) {
  // 2 world units over 100 pixels: a pixel is 0.02 wide at any distance.
  const Camera camera(camera_at(CameraType::Orthographic, 5.0f), 100, 100);
  const TriangleMesh triangle = right_triangle(0.3f);
  const float mean = 0.3f * (2.0f + std::sqrt(2.0f)) / 3.0f;
  EXPECT_NEAR(screen_edge_pixels(triangle, Mat4f::Identity(), 0, camera), mean / 0.02f, 1e-3f);
  // Each Loop level halves every edge.
  EXPECT_NEAR(screen_edge_pixels(triangle, Mat4f::Identity(), 3, camera), mean / 0.02f / 8.0f, 1e-4f);
}

TEST(ScreenDicing, PerspectiveEdgeAtTheNearestPointOfTheBoundingSphere) {
  // fov 90° over 200 pixels: a pixel is 2d/200 wide at distance d.
  const Camera camera(camera_at(CameraType::Perspective, 5.0f), 200, 200);
  const TriangleMesh triangle = right_triangle(0.4f);
  const float mean = 0.4f * (2.0f + std::sqrt(2.0f)) / 3.0f;
  // Bounds [0, 0.4]² × {0}: centre (0.2, 0.2, 0), radius 0.2·√2.
  const float nearest = std::sqrt(0.08f + 25.0f) - 0.2f * std::sqrt(2.0f);
  EXPECT_NEAR(screen_edge_pixels(triangle, Mat4f::Identity(), 0, camera), mean / (2.0f * nearest / 200.0f), 1e-3f);
  // Twice as far, half as many pixels (the sphere's own radius aside).
  Mat4f away = Mat4f::Identity();
  away(2, 3) = -5.0f;
  const float farther = std::sqrt(0.08f + 100.0f) - 0.2f * std::sqrt(2.0f);
  EXPECT_NEAR(screen_edge_pixels(triangle, away, 0, camera), mean / (2.0f * farther / 200.0f), 1e-3f);
  // A camera inside the sphere sees edges of any size.
  Mat4f around = Mat4f::Identity();
  around.topLeftCorner<3, 3>() *= 100.0f;
  around(0, 3) = around(1, 3) = -20.0f;
  EXPECT_EQ(screen_edge_pixels(triangle, around, 0, camera), std::numeric_limits<float>::infinity());
}

TEST(ScreenDicing, LowestLevelWhoseEdgesFitTheRate) {
  // Level 0 edges of 20 pixels: 10, 5, 2.5, 1.25, 0.625 at levels 1–5.
  const Camera camera(camera_at(CameraType::Orthographic, 5.0f), 100, 100);
  const float mean = 20.0f * 0.02f;
  const TriangleMesh triangle = right_triangle(3.0f * mean / (2.0f + std::sqrt(2.0f)));
  const Mat4f identity = Mat4f::Identity();
  ASSERT_NEAR(screen_edge_pixels(triangle, identity, 0, camera), 20.0f, 1e-3f);
  EXPECT_EQ(screen_subdivision_level(triangle, identity, 6, camera, 1.0f), 5);
  EXPECT_EQ(screen_subdivision_level(triangle, identity, 6, camera, 2.0f), 4);
  EXPECT_EQ(screen_subdivision_level(triangle, identity, 6, camera, 5.0f), 2);  // 5 pixels at level 2: it fits
  EXPECT_EQ(screen_subdivision_level(triangle, identity, 3, camera, 1.0f), 3);  // never above the level asked
  EXPECT_EQ(screen_subdivision_level(triangle, identity, 6, camera, 100.0f), 1);  // level 1 at least
  EXPECT_EQ(screen_subdivision_level(triangle, identity, 0, camera, 100.0f), 0);
  EXPECT_EQ(screen_subdivision_level(triangle, identity, 6, camera, 0.0f), 6);  // rate 0: as asked
}

TEST(ScreenDicing, TheSceneIsTracedAtTheLevelItsImageSizeNeeds) {
  // The demo teapot at its own size, 640x480, keeps level 2 (its default image is the same as without
  // dicing); a 64x48 image of it needs level 1; with dicing_rate 0 every size gets the level asked.
  const size_t control = load_demo_scene({}).objects[0].mesh->triangle_count();
  struct Case {
    std::vector<std::string> overrides;
    int level;
  } cases[] = {
      {{}, 2},
      {{"render.width=64", "render.height=48"}, 1},
      {{"render.width=64", "render.height=48", "render.dicing_rate=0"}, 2},
      {{"objects.0.subdivision=3", "render.width=64", "render.height=48"}, 1},
  };
  for (const Case& c : cases) {
    const SceneDesc scene = load_demo_scene(c.overrides);
    const RenderScene prepared(scene);
    ASSERT_EQ(prepared.levels().size(), 1u);
    EXPECT_EQ(prepared.levels()[0], c.level) << ::testing::PrintToString(c.overrides);
    EXPECT_EQ(prepared.objects()[0].prepared.render_mesh->triangle_count(), control << (2 * c.level));
  }
  // A preview dices for its own picture: the 640x480 scene prepared for an 80x60 image.
  const SceneDesc scene = load_demo_scene({"objects.0.subdivision=4"});
  RenderSceneOptions small;
  small.dicing_width = 80;
  small.dicing_height = 60;
  EXPECT_EQ(RenderScene::subdivision_levels(scene, small), std::vector<int>{1});
  EXPECT_EQ(RenderScene::subdivision_levels(scene), std::vector<int>{4});
}

}  // namespace
}  // namespace limner
