// Skins and morph targets (glTF 2.0 §3.7.2.2, §3.7.3) on files written here,
// checked against positions and normals worked out by hand: a two-bone strip
// bent 90° about Y, and a cube stretched by a morph target at weights 0, ½, 1.
#include "scene/importer.h"
#include "scene/scene_loader.h"
#include "support/gltf_builder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace limner {
namespace {

namespace fs = std::filesystem;
using testing::GltfBuilder;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("limner_gltf_skin_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

// A strip in the XY plane from x = 0 to 2 (normal +Z), 9 vertex pairs at
// x = 0, 0.25, …, 2 and y = ±0.1. Joint 0 ("root") at the origin holds the
// vertices with x < 1, joint 1 ("tip", its child at x = 1) those with x ≥ 1,
// each with weight 1 (JOINTS_0 as unsigned bytes, WEIGHTS_0 floats). The tip
// turns about +Y from 0 to 90° over 1 s (frames 0–24 at 24 fps). The mesh's
// node is translated by (5, 0, 0), which a skinned mesh must ignore.
fs::path write_bending_strip() {
  GltfBuilder b;
  std::vector<float> positions, normals, weights;
  std::vector<uint8_t> joints;
  std::vector<uint16_t> indices;
  for (int i = 0; i <= 8; ++i) {
    const float x = 0.25f * float(i);
    for (const float y : {-0.1f, 0.1f}) {
      positions.insert(positions.end(), {x, y, 0.0f});
      normals.insert(normals.end(), {0.0f, 0.0f, 1.0f});
      joints.insert(joints.end(), {uint8_t(x < 1.0f ? 0 : 1), 0, 0, 0});
      weights.insert(weights.end(), {1.0f, 0.0f, 0.0f, 0.0f});
    }
    if (i < 8) {
      const uint16_t a = uint16_t(2 * i), c = uint16_t(2 * i + 2);
      indices.insert(indices.end(), {a, c, uint16_t(a + 1), uint16_t(a + 1), c, uint16_t(c + 1)});
    }
  }
  const int p = b.add_vec3(positions), n = b.add_vec3(normals);
  const int j = b.add_accessor(b.add_view(joints.data(), joints.size()), 0, testing::kGltfUnsignedByte, joints.size() / 4, "VEC4");
  const int w = b.add_floats(weights, "VEC4");
  const int i = b.add_indices(indices, testing::kGltfUnsignedShort);
  b.add_mesh("strip", {{"attributes", {{"POSITION", p}, {"NORMAL", n}, {"JOINTS_0", j}, {"WEIGHTS_0", w}}}, {"indices", i}});
  // Inverse bind matrices (column-major): identity, and a translation by −1 in x.
  const std::vector<float> inverse_bind = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1,
                                           1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -1, 0, 0, 1};
  const int ibm = b.add_accessor(b.add_view(inverse_bind.data(), inverse_bind.size() * 4), 0, testing::kGltfFloat, 2, "MAT4");
  b.doc["nodes"] = Json::array({{{"name", "strip"}, {"mesh", 0}, {"skin", 0}, {"translation", {5, 0, 0}}},
                                {{"name", "root"}, {"children", {2}}},
                                {{"name", "tip"}, {"translation", {1, 0, 0}}}});
  b.doc["skins"] = Json::array({{{"name", "bones"}, {"joints", {1, 2}}, {"inverseBindMatrices", ibm}}});
  b.set_scene({0, 1});
  const float s = float(std::sin(std::numbers::pi / 4));
  const int times = b.add_floats({0, 1}, "SCALAR");
  const int turns = b.add_floats({0, 0, 0, 1, 0, s, 0, s}, "VEC4");
  b.doc["animations"] = Json::array({{{"name", "bend"},
      {"samplers", Json::array({{{"input", times}, {"output", turns}}})},
      {"channels", Json::array({{{"sampler", 0}, {"target", {{"node", 2}, {"path", "rotation"}}}}})}}});
  return b.write_gltf(scratch("strip.gltf"));
}

// Where the strip's rest vertex (x, y, 0) lies with the tip turned by θ about +Y around (1, 0, 0).
Vec3f bent(const Vec3f& rest, double theta) {
  if (rest.x() < 1.0f) return rest;
  const double d = rest.x() - 1.0;
  return Vec3f(float(1.0 + d * std::cos(theta)), rest.y(), float(-d * std::sin(theta)));
}

TEST(GltfSkin, TwoBoneStripBendsByTheAnalyticAngle) {
  const fs::path file = write_bending_strip();
  const Animation animation = read_scene_animation(*read_scene_document(file));
  EXPECT_EQ(animation.first_frame, 0);
  EXPECT_EQ(animation.last_frame, 24);
  for (const int frame : {0, 6, 12, 24}) {
    const SceneDesc scene = load_scene_document(read_scene_document(file), {}, double(frame));
    ASSERT_EQ(scene.objects.size(), 1u);
    const ObjectDesc& object = scene.objects[0];
    ASSERT_TRUE(object.rest_mesh);
    EXPECT_EQ(object.skin_joints, 2);
    // The skinned mesh's node transform (5, 0, 0) is ignored.
    EXPECT_TRUE(object.transform.isIdentity());
    const double theta = std::numbers::pi / 2 * frame / 24.0;
    const TriangleMesh& mesh = *object.mesh;
    ASSERT_EQ(mesh.vertex_count(), object.rest_mesh->vertex_count());
    EXPECT_EQ(mesh.triangles, object.rest_mesh->triangles);
    for (size_t v = 0; v < mesh.vertex_count(); ++v) {
      const Vec3f rest = object.rest_mesh->positions[v];
      EXPECT_NEAR((mesh.positions[v] - bent(rest, theta)).norm(), 0.0f, 2e-6f) << "frame " << frame << " vertex " << v;
      // Normals turn with their bone: +Z becomes (sin θ, 0, cos θ) on the tip.
      const Vec3f normal = rest.x() < 1.0f ? Vec3f(0, 0, 1) : Vec3f(float(std::sin(theta)), 0, float(std::cos(theta)));
      EXPECT_NEAR((mesh.normals[v] - normal).norm(), 0.0f, 2e-6f) << "frame " << frame << " vertex " << v;
    }
  }
}

// A unit cube [−1, 1]³ (8 corners, unshared normals not needed) with one
// morph target that raises its top face by 1 and tilts its normals; the
// weight goes 0 → 1 over 1 s. The mesh's default weight is 0.25.
fs::path write_morph_cube(bool animated) {
  GltfBuilder b;
  std::vector<float> positions, raise;
  for (int corner = 0; corner < 8; ++corner) {
    const float x = corner & 1 ? 1.f : -1.f, y = corner & 2 ? 1.f : -1.f, z = corner & 4 ? 1.f : -1.f;
    positions.insert(positions.end(), {x, y, z});
    raise.insert(raise.end(), {0.0f, y > 0 ? 1.0f : 0.0f, 0.0f});
  }
  const std::vector<uint16_t> indices = {0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
                                         2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5};
  const int p = b.add_vec3(positions), t = b.add_vec3(raise), i = b.add_indices(indices, testing::kGltfUnsignedShort);
  b.doc["meshes"] = Json::array({{{"name", "cube"}, {"weights", {0.25}},
                                  {"primitives", Json::array({{{"attributes", {{"POSITION", p}}}, {"indices", i},
                                                               {"targets", Json::array({{{"POSITION", t}}})}}})}}});
  b.doc["nodes"] = Json::array({{{"name", "cube"}, {"mesh", 0}}});
  b.set_scene({0});
  if (animated) {
    const int times = b.add_floats({0, 1}, "SCALAR");
    const int weights = b.add_floats({0, 1}, "SCALAR");
    b.doc["animations"] = Json::array({{{"name", "stretch"},
        {"samplers", Json::array({{{"input", times}, {"output", weights}}})},
        {"channels", Json::array({{{"sampler", 0}, {"target", {{"node", 0}, {"path", "weights"}}}}})}}});
  }
  return b.write_gltf(scratch(animated ? "morph.gltf" : "morph-still.gltf"));
}

TEST(GltfMorph, CubeAtWeightsZeroHalfAndOne) {
  const fs::path file = write_morph_cube(true);
  for (const auto& [frame, weight] : {std::pair{0, 0.0f}, {12, 0.5f}, {24, 1.0f}}) {
    const SceneDesc scene = load_scene_document(read_scene_document(file), {}, double(frame));
    const ObjectDesc& object = scene.objects[0];
    EXPECT_EQ(object.morph_targets, 1);
    for (int corner = 0; corner < 8; ++corner) {
      const Vec3f rest = object.rest_mesh->positions[corner];
      const Vec3f expected = rest + Vec3f(0, rest.y() > 0 ? weight : 0.0f, 0);
      EXPECT_NEAR((object.mesh->positions[corner] - expected).norm(), 0.0f, 1e-6f) << "frame " << frame;
    }
  }
}

TEST(GltfMorph, MeshDefaultWeightsWithoutAnimation) {
  const SceneDesc scene = load_scene_file(write_morph_cube(false));
  const ObjectDesc& object = scene.objects[0];
  ASSERT_TRUE(object.rest_mesh);
  for (int corner = 0; corner < 8; ++corner) {
    const Vec3f rest = object.rest_mesh->positions[corner];
    EXPECT_NEAR(object.mesh->positions[corner].y(), rest.y() + (rest.y() > 0 ? 0.25f : 0.0f), 1e-6f);
  }
}

TEST(MeshDeformation, MorphedNormalsAndBlendedJointsByHand) {
  // One vertex at (1, 0, 0), normal +Y; a target moving it by (0, 0, 2) and
  // turning its normal by (1, −1, 0); then half on a joint translated by
  // (0, 4, 0) and half on one scaled by 3 in x.
  TriangleMesh rest;
  rest.positions = {Vec3f(1, 0, 0), Vec3f(0, 1, 0), Vec3f(0, 0, 1)};
  rest.normals = {Vec3f(0, 1, 0), Vec3f(0, 1, 0), Vec3f(0, 1, 0)};
  rest.triangles = {Vec3i(0, 1, 2)};
  MeshDeformation deformation;
  deformation.target_positions = {{Vec3f(0, 0, 2), Vec3f::Zero(), Vec3f::Zero()}};
  deformation.target_normals = {{Vec3f(1, -1, 0), Vec3f::Zero(), Vec3f::Zero()}};
  deformation.default_weights = {0.0};
  deformation.influences = 2;
  deformation.joints = {0, 1, 0, 1, 0, 1};
  deformation.weights = {0.5f, 0.5f, 1.0f, 0.0f, 1.0f, 0.0f};
  Mat4d moved = Mat4d::Identity(), stretched = Mat4d::Identity();
  moved(1, 3) = 4.0;
  stretched(0, 0) = 3.0;
  const TriangleMesh morphed = deform_mesh(rest, deformation, {0.5}, {});
  EXPECT_NEAR((morphed.positions[0] - Vec3f(1, 0, 1)).norm(), 0.0f, 1e-6f);
  EXPECT_NEAR((morphed.normals[0] - Vec3f(0.5f, 0.5f, 0).normalized()).norm(), 0.0f, 1e-6f);
  const TriangleMesh skinned = deform_mesh(rest, deformation, {1.0}, {moved, stretched});
  // ½·((1, 0, 2) + (0, 4, 0)) + ½·(3, 0, 2) = (2, 2, 2).
  EXPECT_NEAR((skinned.positions[0] - Vec3f(2, 2, 2)).norm(), 0.0f, 1e-6f);
  // Normal (1, 0, 0) after the full target: ½·(1, 0, 0) + ½·(1/3, 0, 0), normalised: +X.
  EXPECT_NEAR((skinned.normals[0] - Vec3f(1, 0, 0)).norm(), 0.0f, 1e-6f);
  EXPECT_NEAR((skinned.positions[1] - Vec3f(0, 5, 0)).norm(), 0.0f, 1e-6f);
}

TEST(GltfSkin, JointOutsideTheSkinIsBadInput) {
  GltfBuilder b;
  const int p = b.add_vec3({0, 0, 0, 1, 0, 0, 0, 1, 0});
  const std::vector<uint8_t> joints = {0, 0, 0, 0, 3, 0, 0, 0, 0, 0, 0, 0};
  const int j = b.add_accessor(b.add_view(joints.data(), joints.size()), 0, testing::kGltfUnsignedByte, 3, "VEC4");
  const int w = b.add_floats({1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}, "VEC4");
  b.add_mesh("tri", {{"attributes", {{"POSITION", p}, {"JOINTS_0", j}, {"WEIGHTS_0", w}}}});
  b.doc["nodes"] = Json::array({{{"mesh", 0}, {"skin", 0}}, {{"name", "bone"}}});
  b.doc["skins"] = Json::array({{{"joints", {1}}}});
  b.set_scene({0, 1});
  const fs::path file = b.write_gltf(scratch("bad-joint.gltf"));
  try {
    load_scene_file(file);
    FAIL() << "expected an error";
  } catch (const Error& error) {
    EXPECT_EQ(error.kind(), ErrorKind::BadInput);
    EXPECT_NE(error.message().find("joint 3"), std::string::npos) << error.message();
  }
}

}  // namespace
}  // namespace limner
