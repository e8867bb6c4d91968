// Camera conventions: known world points land on known pixels (glTF: the
// camera looks down −Z with +Y up; fov is vertical; film y grows downward).
#include "render/camera.h"

#include <gtest/gtest.h>

#include <cmath>

namespace limner {
namespace {

CameraDesc perspective_camera(float fov) {
  CameraDesc desc;
  desc.type = CameraType::Perspective;
  desc.position = Vec3f(0, 0, 5);
  desc.look_at = Vec3f(0, 0, 0);
  desc.fov_degrees = fov;
  return desc;
}

TEST(Camera, PerspectiveCentreAndEdges) {
  // fov 90°: tan(45°) = 1, so at depth d the visible half-height is d.
  const Camera camera(perspective_camera(90.0f), 200, 100);
  auto centre = camera.project(Vec3f(0, 0, 0));
  ASSERT_TRUE(centre);
  EXPECT_NEAR(centre->x(), 100.0f, 1e-3f);
  EXPECT_NEAR(centre->y(), 50.0f, 1e-3f);
  // Top edge: y = depth.
  auto top = camera.project(Vec3f(0, 2.0f, 3.0f));
  ASSERT_TRUE(top);
  EXPECT_NEAR(top->x(), 100.0f, 1e-3f);
  EXPECT_NEAR(top->y(), 0.0f, 1e-3f);
  // Aspect 2: the right edge is at x = 2·depth.
  auto right = camera.project(Vec3f(4.0f, 0, 3.0f));
  ASSERT_TRUE(right);
  EXPECT_NEAR(right->x(), 200.0f, 1e-3f);
  // +X is to the right and +Y up in the image.
  auto quadrant = camera.project(Vec3f(1.0f, 1.0f, 0.0f));
  ASSERT_TRUE(quadrant);
  EXPECT_GT(quadrant->x(), 100.0f);
  EXPECT_LT(quadrant->y(), 50.0f);
  // Behind the camera: no projection.
  EXPECT_FALSE(camera.project(Vec3f(0, 0, 6)));
}

TEST(Camera, PerspectiveRayThroughPixelHitsKnownPoint) {
  const Camera camera(perspective_camera(60.0f), 64, 64);
  const float half = std::tan(radians(30.0f));
  // The ray through the film point (48, 16) reaches, at depth 5, x = 0.5·half·5, y = 0.5·half·5.
  const Ray ray = camera.generate_ray(48.0f, 16.0f);
  EXPECT_NEAR(ray.direction.norm(), 1.0f, 1e-5f);
  const float t = 5.0f / -ray.direction.z();
  const Vec3f point = ray.origin + t * ray.direction;
  EXPECT_NEAR(point.x(), 0.5f * half * 5.0f, 1e-4f);
  EXPECT_NEAR(point.y(), 0.5f * half * 5.0f, 1e-4f);
  EXPECT_NEAR(point.z(), 0.0f, 1e-4f);
}

TEST(Camera, OrthographicMapsWorldHeight) {
  CameraDesc desc;
  desc.type = CameraType::Orthographic;
  desc.position = Vec3f(0, 0, 10);
  desc.look_at = Vec3f(0, 0, 0);
  desc.ortho_height = 4.0f;  // y ∈ [−2, 2]; 200×100 → x ∈ [−4, 4]
  const Camera camera(desc, 200, 100);
  auto p = camera.project(Vec3f(2.0f, 1.0f, -3.0f));
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->x(), 150.0f, 1e-3f);
  EXPECT_NEAR(p->y(), 25.0f, 1e-3f);
  const Ray ray = camera.generate_ray(150.0f, 25.0f);
  EXPECT_NEAR(ray.origin.x(), 2.0f, 1e-5f);
  EXPECT_NEAR(ray.origin.y(), 1.0f, 1e-5f);
  EXPECT_NEAR(ray.direction.z(), -1.0f, 1e-6f);
}

TEST(Camera, LookAtFromTheSideAndUp) {
  CameraDesc desc;
  desc.position = Vec3f(5, 0, 0);  // on +X looking at the origin: +Z appears to the left? No: right = forward × up.
  desc.look_at = Vec3f(0, 0, 0);
  desc.fov_degrees = 90.0f;
  const Camera camera(desc, 100, 100);
  // forward = −X, up = +Y, right = forward × up = −X × Y = −Z: a point at −Z is on the right.
  auto p = camera.project(Vec3f(0, 0, -1));
  ASSERT_TRUE(p);
  EXPECT_GT(p->x(), 50.0f);
  EXPECT_NEAR(p->y(), 50.0f, 1e-3f);
}

}  // namespace
}  // namespace limner
