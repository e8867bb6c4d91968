// The traceable region (render/scene_extent.h): coordinates within ±1e12 are
// built, anything reaching beyond is a located BadInput before Embree sees it.
#include "render/render_scene.h"
#include "render/scene_extent.h"
#include "support/test_scene.h"

#include <gtest/gtest.h>

namespace limner {
namespace {

using testing::scene_from_json;

ErrorKind build(const std::string& text, Error* caught = nullptr) {
  const SceneDesc scene = scene_from_json(text);
  try {
    RenderScene render_scene(scene);
    return ErrorKind::RenderFailure;  // stands for "built" here
  } catch (const Error& error) {
    if (caught) *caught = error;
    return error.kind();
  }
}

std::string with_camera(const std::string& camera) {
  return R"({"render": {"width": 8, "height": 6},
  "camera": )" + camera + R"(,
  "objects": [{"mesh": "builtin:sphere"}]})";
}

TEST(SceneExtent, TheLimitKeepsTheCubeOfTheLongestDistanceFinite) {
  const double longest = 2.0 * std::sqrt(3.0) * kMaxSceneCoordinate;  // corner to opposite corner
  EXPECT_LT(longest * longest * longest, double(std::numeric_limits<float>::max()));
  EXPECT_LT(kMaxSceneCoordinate, 1.844e18);  // Embree's ray.valid() bound on origins
}

TEST(SceneExtent, ACameraJustInsideTheLimitBuilds) {
  EXPECT_EQ(build(with_camera(R"({"position": [0, 0, 9e11], "look_at": [0, 0, 0], "fov": 0.01})")), ErrorKind::RenderFailure);
}

TEST(SceneExtent, ACameraBeyondTheLimitIsALocatedError) {
  Error error(ErrorKind::RenderFailure, SourceLocation{}, "");
  EXPECT_EQ(build(with_camera(R"({"position": [0, 0, 1e19], "look_at": [0, 0, 0]})"), &error), ErrorKind::BadInput);
  EXPECT_EQ(error.where().file, "test.json");
  EXPECT_EQ(error.where().line, 2);
  EXPECT_NE(error.message().find("1e+19 from the origin"), std::string::npos) << error.message();
}

TEST(SceneExtent, AnOrthographicWindowBeyondTheLimitIsAnError) {
  // Its corners lie 5e29 from the axis although the camera sits at z = 5.
  Error error(ErrorKind::RenderFailure, SourceLocation{}, "");
  EXPECT_EQ(build(with_camera(R"({"type": "orthographic", "height": 1e30, "position": [0, 0, 5]})"), &error),
            ErrorKind::BadInput);
  EXPECT_NE(error.message().find("orthographic"), std::string::npos) << error.message();
  EXPECT_EQ(build(with_camera(R"({"type": "orthographic", "height": 1e11, "position": [0, 0, 5]})")), ErrorKind::RenderFailure);
}

TEST(SceneExtent, AnObjectWhoseTransformOverflowsIsAnError) {
  // A sphere of radius 3e38 with its centre at the origin: finite, but far beyond the limit.
  Error error(ErrorKind::RenderFailure, SourceLocation{}, "");
  EXPECT_EQ(build(R"({"camera": {"position": [0, 0, 5]},
  "objects": [{"mesh": "builtin:sphere", "transform": {"scale": [3e38, 3e38, 3e38], "translate": [0, 0, 0]}}]})",
                  &error),
            ErrorKind::BadInput);
  EXPECT_NE(error.message().find("object 'sphere'"), std::string::npos) << error.message();
}

}  // namespace
}  // namespace limner
