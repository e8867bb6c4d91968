// glTF node animation sampled at the scene's frame rate, frame f = time f/fps:
// a file written here with LINEAR, STEP and CUBICSPLINE channels, and every
// expected transform worked out by hand from the glTF 2.0 specification
// (Appendix C).
#include "scene/gltf_animation.h"
#include "scene/importer.h"
#include "scene/scene_loader.h"
#include "support/gltf_builder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

namespace limner {
namespace {

namespace fs = std::filesystem;
using testing::GltfBuilder;

// Writes the builder's file into this process's scratch folder.
fs::path write_in_scratch(const GltfBuilder& builder, const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("limner_gltf_animation_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return builder.write_gltf(dir / name);
}

const double kS = std::sqrt(0.5);

// Node 0 "mover": LINEAR translation (0,0,0)→(2,0,0) over 1 s; STEP scale 1 → 3 at 0.5 s.
// Node 1 "spinner": CUBICSPLINE rotation identity → 90° about Y over 1 s with zero
// tangents; CUBICSPLINE translation from 0 back to 0 with out-tangent (1,0,0).
// Node 2: a camera with a LINEAR translation z 5 → 10 over 2 s.
fs::path write_animated_file() {
  GltfBuilder b;
  const int positions = b.add_floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
  b.doc["meshes"] = Json::array({{{"name", "tri"}, {"primitives", Json::array({{{"attributes", {{"POSITION", positions}}}}})}}});
  b.doc["cameras"] = Json::array({{{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.1}}}}});
  b.doc["nodes"] = Json::array({{{"name", "mover"}, {"mesh", 0}}, {{"name", "spinner"}, {"mesh", 0}},
                                {{"name", "eye"}, {"camera", 0}, {"translation", {0, 0, 5}}}});
  b.doc["scenes"] = Json::array({{{"nodes", {0, 1, 2}}}});
  b.doc["scene"] = 0;
  const int one_second = b.add_floats({0, 1}, "SCALAR");
  const int half = b.add_floats({0, 0.5f}, "SCALAR");
  const int two_seconds = b.add_floats({0, 2}, "SCALAR");
  const int moves = b.add_floats({0, 0, 0, 2, 0, 0}, "VEC3");
  const int grows = b.add_floats({1, 1, 1, 3, 3, 3}, "VEC3");
  const float s = float(kS);
  // CUBICSPLINE triplets per key: in-tangent, value, out-tangent.
  const int turns = b.add_floats({0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, /**/ 0, 0, 0, 0, 0, s, 0, s, 0, 0, 0, 0}, "VEC4");
  const int nudges = b.add_floats({0, 0, 0, 0, 0, 0, 1, 0, 0, /**/ 0, 0, 0, 0, 0, 0, 0, 0, 0}, "VEC3");
  const int backs = b.add_floats({0, 0, 5, 0, 0, 10}, "VEC3");
  b.doc["animations"] = Json::array({{{"name", "action"},
      {"samplers", Json::array({{{"input", one_second}, {"output", moves}, {"interpolation", "LINEAR"}},
                                {{"input", half}, {"output", grows}, {"interpolation", "STEP"}},
                                {{"input", one_second}, {"output", turns}, {"interpolation", "CUBICSPLINE"}},
                                {{"input", one_second}, {"output", nudges}, {"interpolation", "CUBICSPLINE"}},
                                {{"input", two_seconds}, {"output", backs}}})},
      {"channels", Json::array({{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}},
                                {{"sampler", 1}, {"target", {{"node", 0}, {"path", "scale"}}}},
                                {{"sampler", 2}, {"target", {{"node", 1}, {"path", "rotation"}}}},
                                {{"sampler", 3}, {"target", {{"node", 1}, {"path", "translation"}}}},
                                {{"sampler", 4}, {"target", {{"node", 2}, {"path", "translation"}}}}})}}});
  return write_in_scratch(b, "animated.gltf");
}

SceneDesc scene_at(const fs::path& file, double frame) {
  return load_scene_document(read_scene_document(file), {}, frame);
}

const ObjectDesc& object_named(const SceneDesc& scene, const std::string& name) {
  for (const ObjectDesc& object : scene.objects)
    if (object.name == name) return object;
  throw std::runtime_error("no object " + name);
}

TEST(GltfAnimation, LinearTranslationAtTheFrameRate) {
  const fs::path file = write_animated_file();
  // 24 fps, frame f = f/24 s: frame 6 = 0.25 s, frame 12 = 0.5 s, frame 24 = 1 s.
  EXPECT_NEAR(object_named(scene_at(file, 0), "mover").transform(0, 3), 0.0f, 1e-6f);
  EXPECT_NEAR(object_named(scene_at(file, 6), "mover").transform(0, 3), 0.5f, 1e-6f);
  EXPECT_NEAR(object_named(scene_at(file, 12), "mover").transform(0, 3), 1.0f, 1e-6f);
  EXPECT_NEAR(object_named(scene_at(file, 24), "mover").transform(0, 3), 2.0f, 1e-6f);
  // After the last key the last value holds.
  EXPECT_NEAR(object_named(scene_at(file, 60), "mover").transform(0, 3), 2.0f, 1e-6f);
}

TEST(GltfAnimation, StepScaleSwitchesAtItsKey) {
  const fs::path file = write_animated_file();
  EXPECT_NEAR(object_named(scene_at(file, 11), "mover").transform(1, 1), 1.0f, 1e-6f);  // 11/24 s < 0.5 s
  EXPECT_NEAR(object_named(scene_at(file, 12), "mover").transform(1, 1), 3.0f, 1e-6f);  // 0.5 s
  EXPECT_NEAR(object_named(scene_at(file, 19), "mover").transform(0, 0), 3.0f, 1e-6f);
}

TEST(GltfAnimation, CubicSplineRotationAndTangents) {
  const fs::path file = write_animated_file();
  // Zero tangents, s = ½: p = ½(identity) + ½(90° about Y), normalised: 45° about Y.
  const Mat4f m = object_named(scene_at(file, 12), "spinner").transform;
  EXPECT_NEAR(m(0, 0), float(kS), 1e-5f);
  EXPECT_NEAR(m(0, 2), float(kS), 1e-5f);
  EXPECT_NEAR(m(2, 0), -float(kS), 1e-5f);
  // Translation: t_d·(s³ − 2s² + s)·b_0 with t_d = 1, s = ½, b_0 = (1, 0, 0): x = 0.125.
  EXPECT_NEAR(m(0, 3), 0.125f, 1e-6f);
  // At s = ¼: (1/64 − 2/16 + 1/4) = 0.140625.
  EXPECT_NEAR(object_named(scene_at(file, 6), "spinner").transform(0, 3), 0.140625f, 1e-6f);
  // At the keys: the key values.
  EXPECT_NEAR(object_named(scene_at(file, 24), "spinner").transform(0, 2), 1.0f, 1e-5f);
  EXPECT_NEAR(object_named(scene_at(file, 24), "spinner").transform(0, 3), 0.0f, 1e-6f);
}

TEST(GltfAnimation, CamerasFollowTheirNodes) {
  const fs::path file = write_animated_file();
  EXPECT_NEAR(scene_at(file, 0).camera.position.z(), 5.0f, 1e-5f);
  EXPECT_NEAR(scene_at(file, 24).camera.position.z(), 7.5f, 1e-5f);  // 1 s of 2
  ASSERT_TRUE(scene_at(file, 48).camera.camera_to_world.has_value());
  EXPECT_NEAR((*scene_at(file, 48).camera.camera_to_world)(2, 3), 10.0f, 1e-5f);
}

TEST(GltfAnimation, FrameRateAndRangeComeFromTheScene) {
  const fs::path file = write_animated_file();
  // The keys span 0–2 s: at 24 fps frames 0–48.
  const Animation range = read_scene_animation(*read_scene_document(file));
  EXPECT_EQ(range.first_frame, 0);
  EXPECT_EQ(range.last_frame, 48);
  // A limner scene importing it at 12 fps: frame 6 is 0.5 s.
  const fs::path scene = file.parent_path() / "at12.json";
  std::ofstream(scene) << R"({"import": "animated.gltf", "animation": {"fps": 12}})";
  EXPECT_NEAR(object_named(load_scene_file(scene), "mover").transform(0, 3), 0.0f, 1e-6f);
  EXPECT_NEAR(object_named(load_scene_document(read_scene_document(scene), {}, 6.0), "mover").transform(0, 3), 1.0f, 1e-6f);
  EXPECT_EQ(read_scene_animation(*read_scene_document(scene)).last_frame, 24);
}

TEST(GltfAnimation, SamplerSlerpsTheShorterArc) {
  GltfSampler sampler;
  sampler.components = 4;
  sampler.times = {0.0, 1.0};
  // Identity and 90° about Z written with w < 0 (the same rotation as +w).
  sampler.values = {0, 0, 0, 1, 0, 0, -kS, -kS};
  const std::vector<double> q = sampler.sample(0.5);
  // 45° about Z (either sign of the quaternion).
  const double sign = q[3] < 0 ? -1.0 : 1.0;
  EXPECT_NEAR(sign * q[2], std::sin(M_PI / 8), 1e-9);
  EXPECT_NEAR(sign * q[3], std::cos(M_PI / 8), 1e-9);
}

}  // namespace
}  // namespace limner
