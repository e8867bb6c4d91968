// Choosing a camera (a file's by name or index, or the automatic one),
// editing one key of whichever is in use, the automatic framing rule
// (docs/scene-format.md#the-automatic-camera) checked by projecting the
// objects, and the default lights following the camera.
#include "render/camera.h"
#include "scene/scene_loader.h"
#include "support/gltf_builder.h"
#include "support/test_scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

namespace limner {
namespace {

namespace fs = std::filesystem;
using testing::GltfBuilder;
using testing::scene_from_json;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("limner_camera_choice_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

// A triangle and two cameras: "front" at (0, 0, 5) and "side" at (5, 0, 0) turned 90° about Y.
fs::path write_two_cameras() {
  GltfBuilder b;
  const int p = b.add_vec3({0, 0, 0, 1, 0, 0, 0, 1, 0});
  b.add_mesh("tri", {{"attributes", {{"POSITION", p}}}});
  b.doc["cameras"] = Json::array({{{"name", "front"}, {"type", "perspective"}, {"perspective", {{"yfov", 0.5}, {"znear", 0.1}}}},
                                  {{"name", "side"}, {"type", "perspective"}, {"perspective", {{"yfov", 0.7}, {"znear", 0.1}}}}});
  const double s = std::sqrt(0.5);
  b.doc["nodes"] = Json::array({{{"mesh", 0}}, {{"camera", 0}, {"translation", {0, 0, 5}}},
                                {{"camera", 1}, {"translation", {5, 0, 0}}, {"rotation", {0, s, 0, s}}}});
  b.set_scene({0, 1, 2});
  return b.write_gltf(scratch("two-cameras.gltf"));
}

bool has_warning(const SceneDesc& scene, const std::string& kind) {
  for (const SceneWarning& warning : scene.warnings)
    if (warning.kind == kind) return true;
  return false;
}

TEST(CameraChoice, FirstFileCameraByNameByIndexOrAutomatic) {
  const fs::path file = write_two_cameras();
  const SceneDesc first = load_scene_file(file);
  EXPECT_EQ(first.camera.name, "front");
  EXPECT_EQ(first.file_cameras.size(), 2u);
  EXPECT_TRUE(has_warning(first, "unused cameras"));
  const SceneDesc side = load_scene_file(file, {"camera=\"side\""});
  EXPECT_EQ(side.camera.name, "side");
  EXPECT_NEAR(side.camera.position.x(), 5.0f, 1e-5f);
  EXPECT_NEAR(load_scene_file(file, {"camera=1"}).camera.fov_degrees, float(0.7 * 180 / std::numbers::pi), 1e-3f);
  const SceneDesc automatic = load_scene_file(file, {"camera=\"auto\""});
  EXPECT_EQ(automatic.camera_source, "automatic");
  for (const std::string& bad : {"camera=\"sied\"", "camera=2", "camera=true"}) {
    try {
      load_scene_file(file, {bad});
      FAIL() << bad;
    } catch (const Error& error) {
      EXPECT_EQ(error.kind(), ErrorKind::BadInput) << bad;
      if (bad == "camera=\"sied\"") EXPECT_NE(error.message().find("did you mean 'side'"), std::string::npos) << error.message();
    }
  }
}

TEST(CameraChoice, SetEditsOneKeyOfTheCameraInUse) {
  const fs::path file = write_two_cameras();
  // A file camera: only its field of view changes.
  const SceneDesc side = load_scene_file(file, {"camera=\"side\"", "camera.fov=20"});
  EXPECT_FLOAT_EQ(side.camera.fov_degrees, 20.0f);
  EXPECT_NEAR(side.camera.to_world()(0, 3), 5.0f, 1e-5f);
  EXPECT_NEAR(-side.camera.to_world()(0, 2), -1.0f, 1e-5f);  // still looking down −X
  // The automatic camera: only its position changes; it still looks at what it framed.
  const SceneDesc framed = load_scene_file(file, {"camera=\"auto\""});
  const SceneDesc moved = load_scene_file(file, {"camera=\"auto\"", "camera.position=[0, 0, 9]"});
  EXPECT_NEAR((moved.camera.look_at - framed.camera.look_at).norm(), 0.0f, 1e-5f);
  EXPECT_NEAR(moved.camera.position.z(), 9.0f, 1e-6f);
  // A scene without any camera.
  const SceneDesc plain = scene_from_json(R"({"objects": [{"mesh": "builtin:cube"}]})", {"camera.fov=25"});
  EXPECT_FLOAT_EQ(plain.camera.fov_degrees, 25.0f);
}

// The largest |NDC| of `points` seen by `desc` on a width×height image, per axis.
Vec2f ndc_extent(const CameraDesc& desc, int width, int height, const std::vector<Vec3f>& points) {
  const Camera camera(desc, width, height);
  Vec2f extent = Vec2f::Zero();
  for (const Vec3f& p : points) {
    const std::optional<Vec2f> film = camera.project(p);
    EXPECT_TRUE(film.has_value());
    if (!film) continue;
    extent = extent.cwiseMax(Vec2f(std::abs(2.0f * film->x() / width - 1.0f), std::abs(2.0f * film->y() / height - 1.0f)));
  }
  return extent;
}

std::vector<Vec3f> world_points(const SceneDesc& scene, size_t object) {
  std::vector<Vec3f> points;
  for (const Vec3f& p : scene.objects[object].mesh->positions) points.push_back(transform_point(scene.objects[object].transform, p));
  return points;
}

TEST(AutomaticCamera, FillsNinetyPercentFromAThreeQuarterView) {
  const SceneDesc scene = scene_from_json(R"({"render": {"width": 200, "height": 100},
    "objects": [{"mesh": "builtin:sphere", "transform": {"translate": [3, 1, -2], "scale": 0.5}}]})");
  const Vec2f extent = ndc_extent(scene.camera, 200, 100, world_points(scene, 0));
  // The limiting direction (vertical, on a wide image) is filled to 90%, the other within it.
  EXPECT_NEAR(std::max(extent.x(), extent.y()), 0.9f, 2e-3f);
  EXPECT_LE(extent.x(), 0.9f + 2e-3f);
  // Seen from 30° right of +Z and 20° above.
  const Vec3f back = (scene.camera.position - scene.camera.look_at).normalized();
  const float elevation = std::asin(back.y()) * 180.0f / float(std::numbers::pi);
  const float azimuth = std::atan2(back.x(), back.z()) * 180.0f / float(std::numbers::pi);
  EXPECT_NEAR(elevation, 20.0f, 1e-3f);
  EXPECT_NEAR(azimuth, 30.0f, 1e-3f);
}

TEST(AutomaticCamera, AGroundPlaneDoesNotSetTheFraming) {
  const char* cube = R"({"mesh": "builtin:cube", "transform": {"translate": [0, 1, 0]}})";
  const SceneDesc alone = scene_from_json(std::string(R"({"objects": [)") + cube + "]}");
  const SceneDesc grounded = scene_from_json(std::string(R"({"objects": [)") + cube +
                                             R"(, {"mesh": "builtin:plane", "transform": {"scale": [100, 1, 100]}}]})");
  EXPECT_NEAR((alone.camera.position - grounded.camera.position).norm(), 0.0f, 1e-4f);
  EXPECT_NEAR((alone.camera.look_at - grounded.camera.look_at).norm(), 0.0f, 1e-4f);
}

// A static cube and one that travels from x = 0 to x = 10 over frames 1–25.
const char* kTravelling = R"({"render": {"width": 64, "height": 48},
  "objects": [{"mesh": "builtin:cube"}, {"mesh": "builtin:cube", "transform": {"translate": [0, 0, 0]}}],
  "animation": {"frames": [1, 25], "tracks": [{"path": "objects.1.transform.translate", "keys": [[1, [0, 0, 0]], [25, [10, 0, 0]]]}]}})";

TEST(AutomaticCamera, FittedOnceOverTheShot) {
  const auto base = JsonDocument::parse_text(kTravelling, "travelling.json");
  std::vector<int> frames;
  for (int frame = 1; frame <= 25; ++frame) frames.push_back(frame);
  const std::optional<CameraDesc> shot = fit_shot_camera(*base, {}, frames);
  ASSERT_TRUE(shot.has_value());
  Vec2f first_extent = Vec2f::Constant(-1.0f);
  Vec2f all_extent = Vec2f::Zero();
  for (const int frame : frames) {
    SceneLoadOptions options;
    options.frame = frame;
    options.shot_camera = shot;
    const SceneDesc scene = load_scene_document(std::make_shared<JsonDocument>(*base), {}, options);
    // The static cube's projected bounds are the same in every frame.
    const Vec2f extent = ndc_extent(scene.camera, 64, 48, world_points(scene, 0));
    if (first_extent.x() < 0.0f) first_extent = extent;
    EXPECT_EQ(extent, first_extent) << "frame " << frame;
    all_extent = all_extent.cwiseMax(ndc_extent(scene.camera, 64, 48, world_points(scene, 1)));
  }
  // The moving cube stays in frame all along, and reaches the 90% border.
  EXPECT_LE(std::max(all_extent.x(), all_extent.y()), 0.9f + 2e-3f);
  EXPECT_GE(std::max(all_extent.x(), all_extent.y()), 0.9f - 2e-3f);
  // A scene with its own camera is not fitted.
  EXPECT_FALSE(fit_shot_camera(*JsonDocument::parse_text(R"({"objects": [{"mesh": "builtin:cube"}],
    "camera": {"position": [0, 0, 5]}})", "own.json"), {}, frames));
}

TEST(DefaultLights, FollowTheCamera) {
  // From the front, behind, the side and above, the key light comes from the
  // upper left of the view and toward the subject, so the visible side is lit.
  for (const char* position : {"[0, 0, 6]", "[0, 0, -6]", "[6, 0, 0]", "[0.1, 6, 0.1]"}) {
    const SceneDesc scene = scene_from_json(std::string(R"({"objects": [{"mesh": "builtin:sphere"}],
      "camera": {"position": )") + position + "}}");
    ASSERT_EQ(scene.lights.size(), 3u);
    const Mat4f to_world = scene.camera.to_world();
    const Vec3f right = to_world.block<3, 1>(0, 0), up = to_world.block<3, 1>(0, 1), forward = -to_world.block<3, 1>(0, 2);
    const LightDesc& key = scene.lights[0];
    EXPECT_EQ(key.type, LightType::Directional);
    EXPECT_GT(key.direction.dot(forward), 0.3f) << position;  // travels away from the camera, onto the visible side
    EXPECT_LT(key.direction.dot(up), -0.5f) << position;      // from above
    EXPECT_GT(key.direction.dot(right), 0.3f) << position;    // from the left
    EXPECT_EQ(scene.lights[2].type, LightType::Ambient);
  }
  // A scene's own lights are untouched.
  const SceneDesc lit = scene_from_json(R"({"objects": [{"mesh": "builtin:sphere"}],
    "lights": [{"type": "directional", "direction": [0, 0, 1]}], "camera": {"position": [0, 0, -6]}})");
  ASSERT_EQ(lit.lights.size(), 1u);
  EXPECT_EQ(lit.lights[0].direction, Vec3f(0, 0, 1));
}

}  // namespace
}  // namespace limner
