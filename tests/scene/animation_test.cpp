// The animation block: tracks reach what --set reaches (transforms, camera,
// lights, style parameters), go through the same checks with errors naming
// the track and the frame, and --set wins over a track.
#include "scene/animation.h"
#include "scene/scene_loader.h"

#include "support/test_scene.h"

#include <gtest/gtest.h>

namespace limner {
namespace {

const char* kTurntable = R"({
  "render": {"width": 32, "height": 24},
  "camera": {"position": [0, 0, 5], "look_at": [0, 0, 0]},
  "lights": [{"type": "point", "position": [1, 2, 3], "color": "#ffffff"}],
  "objects": [{"mesh": "builtin:cube", "transform": {"rotate": [0, 0, 0], "translate": [0, 0, 0]}}],
  "animation": {
    "frames": [1, 49], "fps": 24,
    "tracks": [
      {"path": "objects.0.transform.rotate", "keys": [[1, [0, 0, 0]], [49, [0, 360, 0]]]},
      {"path": "camera.position", "keys": [[1, [0, 0, 5]], [49, [0, 0, 9]]], "interpolation": "step"},
      {"path": "lights.0.color", "keys": [[1, "#000000"], [49, "#ffffff"]]}
    ]
  }
})";

std::shared_ptr<JsonDocument> document(const std::string& text) { return JsonDocument::parse_text(text, "anim.json"); }

TEST(Animation, ReadsTheBlock) {
  const Animation animation = read_animation(document(kTurntable));
  EXPECT_TRUE(animation.declared);
  EXPECT_EQ(animation.first_frame, 1);
  EXPECT_EQ(animation.last_frame, 49);
  EXPECT_EQ(animation.frame_count(), 49);
  EXPECT_DOUBLE_EQ(animation.fps, 24.0);
  ASSERT_EQ(animation.tracks.size(), 3u);
  EXPECT_EQ(animation.tracks[1].keys.interpolation(), Interpolation::Step);
  EXPECT_EQ(animation.sample_pattern, SamplePattern::Fixed);
  EXPECT_EQ(animation.sample_frame(7), 0u);
}

TEST(Animation, NoBlockIsAStill) {
  const Animation animation = read_animation(document(R"({"objects": [{"mesh": "builtin:cube"}]})"));
  EXPECT_FALSE(animation.declared);
  EXPECT_EQ(animation.first_frame, 1);
  EXPECT_EQ(animation.last_frame, 1);
  EXPECT_TRUE(animation.tracks.empty());
}

TEST(Animation, FramesPoseTransformsCameraAndLights) {
  // Frame 25 is halfway: a quarter… no, half a turn about Y.
  const SceneDesc middle = load_scene_document(document(kTurntable), {}, 25.0);
  const Mat4f& m = middle.objects[0].transform;
  // Rotating 180° about Y maps +X to −X.
  const Vec3f x = transform_point(m, Vec3f(1, 0, 0));
  EXPECT_NEAR(x.x(), -1.0f, 1e-5f);
  EXPECT_NEAR(x.z(), 0.0f, 1e-5f);
  // The step track holds its first value until frame 49.
  EXPECT_FLOAT_EQ(middle.camera.position.z(), 5.0f);
  EXPECT_FLOAT_EQ(load_scene_document(document(kTurntable), {}, 49.0).camera.position.z(), 9.0f);
  // Linear light colour: halfway in linear RGB.
  EXPECT_NEAR(middle.lights[0].color[0], 0.5f, 1e-6f);
  // Frame 13: a quarter turn maps +X to −Z.
  const Vec3f quarter = transform_point(load_scene_document(document(kTurntable), {}, 13.0).objects[0].transform, Vec3f(1, 0, 0));
  EXPECT_NEAR(quarter.z(), -1.0f, 1e-5f);
  // No frame: the first frame of the range.
  EXPECT_NEAR(load_scene_document(document(kTurntable)).lights[0].color[0], 0.0f, 1e-6f);
}

TEST(Animation, SetWinsOverATrackAndCanEditTheAnimation) {
  const SceneDesc pinned = load_scene_document(document(kTurntable), {"lights.0.color=#ffffff"}, 1.0);
  EXPECT_NEAR(pinned.lights[0].color[0], 1.0f, 1e-6f);
  const SceneDesc edited = load_scene_document(document(kTurntable), {"animation.tracks.2.keys=[[1, \"#ffffff\"]]"}, 25.0);
  EXPECT_NEAR(edited.lights[0].color[0], 1.0f, 1e-6f);
}

TEST(Animation, AnimatedValuesAreCheckedWithTheTracksLocation) {
  // Scale animated through zero: frame 2 is the bad one.
  const std::string text = R"({
  "objects": [{"mesh": "builtin:cube", "transform": {"scale": 1}}],
  "animation": {"frames": [1, 3], "tracks": [
    {"path": "objects.0.transform.scale", "keys": [[1, 1], [3, -1]]}]}
})";
  EXPECT_NO_THROW(load_scene_document(document(text), {}, 1.0));
  try {
    load_scene_document(document(text), {}, 2.0);
    FAIL() << "zero scale accepted";
  } catch (const Error& error) {
    EXPECT_EQ(error.kind(), ErrorKind::BadInput);
    const std::string what = error.what();
    EXPECT_NE(what.find("anim.json:4:"), std::string::npos) << what;
    EXPECT_NE(what.find("animation track 0 at frame 2"), std::string::npos) << what;
    EXPECT_NE(what.find("zero"), std::string::npos) << what;
  }
}

TEST(Animation, BadTracksAreLocatedErrors) {
  auto error_of = [](const std::string& text) -> std::string {
    try {
      load_scene_document(JsonDocument::parse_text(text, "bad.json"), {}, 1.0);
    } catch (const Error& error) {
      return error.what();
    }
    return "";
  };
  const std::string path = error_of(R"({"objects": [{"mesh": "builtin:cube"}],
    "animation": {"tracks": [{"path": "objects.0.transfrom.rotate", "keys": [[1, [0, 0, 0]]]}]}})");
  EXPECT_NE(path.find("bad.json:2:"), std::string::npos) << path;
  EXPECT_NE(path.find("transfrom"), std::string::npos) << path;
  const std::string typo = error_of(R"({"objects": [{"mesh": "builtin:cube"}],
    "animation": {"frames": [1, 2], "fsp": 24}})");
  EXPECT_NE(typo.find("unknown key 'fsp'"), std::string::npos) << typo;
  EXPECT_NE(typo.find("fps"), std::string::npos) << typo;
  const std::string order = error_of(R"({"objects": [{"mesh": "builtin:cube"}],
    "animation": {"tracks": [{"path": "render.spp", "keys": [[5, 1], [2, 4]]}]}})");
  EXPECT_NE(order.find("increase"), std::string::npos) << order;
  const std::string frames = error_of(R"({"objects": [{"mesh": "builtin:cube"}], "animation": {"frames": [9, 1]}})");
  EXPECT_NE(frames.find("first frame"), std::string::npos) << frames;
  const std::string self = error_of(R"({"objects": [{"mesh": "builtin:cube"}],
    "animation": {"tracks": [{"path": "animation.fps", "keys": [[1, 12]]}]}})");
  EXPECT_NE(self.find("animation block itself"), std::string::npos) << self;
  // An integer parameter animated to a fraction is refused by the parameter's own check.
  const std::string fraction = error_of(R"({"objects": [{"mesh": "builtin:cube"}],
    "animation": {"tracks": [{"path": "render.spp", "keys": [[0, 1], [2, 2]]}]}})");
  EXPECT_NE(fraction.find("integer"), std::string::npos) << fraction;
  EXPECT_NE(fraction.find("at frame 1"), std::string::npos) << fraction;
}

TEST(Animation, PerFramePatternSeedsWithTheFrame) {
  const Animation animation = read_animation(document(R"({"animation": {"sample_pattern": "per_frame"}})"));
  EXPECT_EQ(animation.sample_pattern, SamplePattern::PerFrame);
  EXPECT_EQ(animation.sample_frame(1001), 1001u);
}

}  // namespace
}  // namespace limner
