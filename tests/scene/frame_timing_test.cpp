// Frame timing against Blender: tests/data/blender_keyed_cube.gltf was
// written by Blender 3.4's own glTF exporter (tests/data/blender_keyed_cube.py)
// from a cube keyed at frame 5 (x = 0) and frame 29 (x = 2), linear, 24 fps.
// Blender stores frame f at time f/fps and imports time t as frame t·fps, so
// limner's frame f must show Blender's frame f: x = 2·(f − 5)/24, and the
// default range must be Blender's 5–29.
#include "scene/scene_loader.h"
#include "support/test_paths.h"

#include <gtest/gtest.h>

#include <fstream>

namespace limner {
namespace {

namespace fs = std::filesystem;

fs::path blender_export() { return testing::source_dir() / "tests/data/blender_keyed_cube.gltf"; }

// The x of the keyed cube's world transform at `frame` of a scene.
float cube_x(const fs::path& scene, double frame, const std::vector<std::string>& overrides = {}) {
  const SceneDesc loaded = load_scene_document(read_scene_document(scene), overrides, frame);
  EXPECT_EQ(loaded.objects.size(), 1u);
  return loaded.objects.at(0).transform(0, 3);
}

TEST(FrameTiming, BlenderFramesAreLimnerFrames) {
  for (int frame = 5; frame <= 29; ++frame)
    EXPECT_NEAR(cube_x(blender_export(), frame), 2.0f * float(frame - 5) / 24.0f, 1e-5f) << "frame " << frame;
  // Before the first key the first value holds, after the last the last (Blender's constant extrapolation).
  EXPECT_NEAR(cube_x(blender_export(), 1), 0.0f, 1e-6f);
  EXPECT_NEAR(cube_x(blender_export(), 40), 2.0f, 1e-6f);
}

TEST(FrameTiming, DefaultRangeIsBlendersFrameRange) {
  const Animation animation = read_scene_animation(*read_scene_document(blender_export()));
  EXPECT_EQ(animation.first_frame, 5);
  EXPECT_EQ(animation.last_frame, 29);
  // Without a frame the first frame of the range is loaded: Blender's frame 5.
  EXPECT_NEAR(load_scene_file(blender_export()).objects.at(0).transform(0, 3), 0.0f, 1e-6f);
}

TEST(FrameTiming, TheScenesFrameRateScalesTime) {
  // At 48 fps frame f is f/48 s: the keys (5/24 s … 29/24 s) span frames 10 … 58.
  const fs::path folder = fs::temp_directory_path() / ("limner_frame_timing_" + std::to_string(::getpid()));
  fs::create_directories(folder);
  const fs::path scene = folder / "at48.json";
  std::ofstream(scene) << R"({"import": ")" << blender_export().string() << R"(", "animation": {"fps": 48}})";
  const Animation animation = read_scene_animation(*read_scene_document(scene));
  EXPECT_EQ(animation.first_frame, 10);
  EXPECT_EQ(animation.last_frame, 58);
  // Frame 24 at 48 fps is 0.5 s = Blender's frame 12: x = 2·7/24.
  EXPECT_NEAR(cube_x(scene, 24), 2.0f * 7.0f / 24.0f, 1e-5f);
  fs::remove_all(folder);
}

}  // namespace
}  // namespace limner
