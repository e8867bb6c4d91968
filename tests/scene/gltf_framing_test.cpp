// A glTF scene renders with the framing its exporter gave it: the camera
// node's transform, its vertical field of view and its aspect ratio (which
// sets the image height when the scene does not give a size).
#include "render/camera.h"
#include "scene/scene_loader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace limner {
namespace {

namespace fs = std::filesystem;

fs::path write_gltf_with_camera(const fs::path& folder) {
  fs::create_directories(folder);
  // One triangle, so the file is a valid scene.
  const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  std::ofstream(folder / "tri.bin", std::ios::binary).write(reinterpret_cast<const char*>(positions), sizeof positions);
  // Camera at (0, 0, 10) turned 90° about +Y: it looks down world −X.
  const double s = std::sqrt(0.5);
  std::ofstream(folder / "scene.gltf") << R"({
    "asset": {"version": "2.0"},
    "scene": 0, "scenes": [{"nodes": [0, 1]}],
    "nodes": [{"mesh": 0},
              {"camera": 0, "translation": [0, 0, 10], "rotation": [0, )" << s << ", 0, " << s << R"(]}],
    "cameras": [{"type": "perspective", "perspective": {"yfov": )" << 2.0 * std::atan(0.5) << R"(, "aspectRatio": 2.0, "znear": 0.1}}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
    "buffers": [{"uri": "tri.bin", "byteLength": 36}],
    "bufferViews": [{"buffer": 0, "byteLength": 36}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0,0,0], "max": [1,1,0]}]
  })";
  return folder / "scene.gltf";
}

TEST(GltfFraming, CameraNodeFovAndAspectRatio) {
  const fs::path file = write_gltf_with_camera(fs::temp_directory_path() / "limner-gltf-framing");
  const SceneDesc scene = load_scene_file(file);
  // The aspect ratio sets the height for the default width.
  EXPECT_EQ(scene.render.height, scene.render.width / 2);
  const Camera camera(scene.camera, scene.render.width, scene.render.height);
  const float w = float(scene.render.width), h = float(scene.render.height);
  // tan(yfov/2) = 0.5: at distance 4 along the view (−X) the half-height is 2 and the half-width 4.
  const Vec3f eye(0, 0, 10);
  auto centre = camera.project(eye + Vec3f(-4, 0, 0));
  ASSERT_TRUE(centre);
  EXPECT_NEAR(centre->x(), w / 2, 1e-2f);
  EXPECT_NEAR(centre->y(), h / 2, 1e-2f);
  auto top = camera.project(eye + Vec3f(-4, 2, 0));
  ASSERT_TRUE(top);
  EXPECT_NEAR(top->y(), 0.0f, 1e-2f);
  // Looking down −X with +Y up, the camera's right is −Z.
  auto right = camera.project(eye + Vec3f(-4, 0, -4));
  ASSERT_TRUE(right);
  EXPECT_NEAR(right->x(), w, 1e-2f);
  // An explicit size wins, and the vertical field of view stays the same.
  const SceneDesc sized = load_scene_file(file, {"render.width=300", "render.height=300"});
  EXPECT_EQ(sized.render.height, 300);
  fs::remove_all(file.parent_path());
}

}  // namespace
}  // namespace limner
