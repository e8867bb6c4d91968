// glTF import: files are written by the tests themselves and every expected
// value is worked out by hand from the glTF 2.0 specification (T·R·S node
// matrices, column-major `matrix`, cameras and lights looking down −Z).
#include "scene/importer.h"
#include "support/gltf_builder.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <numbers>

namespace limner {
namespace {

using nlohmann::json;

using testing::GltfBuilder;
using testing::kGltfFloat, testing::kGltfUnsignedByte, testing::kGltfUnsignedInt, testing::kGltfUnsignedShort;
const double kHalfSqrt2 = std::sqrt(0.5);

std::filesystem::path test_directory() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const auto dir = std::filesystem::temp_directory_path() /
                   ("limner_gltf_" + std::string(info->test_suite_name()) + "_" + info->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

void expect_near(const Vec3f& actual, const Vec3f& expected, float tolerance = 1e-5f) {
  EXPECT_TRUE((actual - expected).norm() < tolerance) << "actual (" << actual.transpose() << "), expected ("
                                                      << expected.transpose() << ")";
}

Vec3f face_normal(const TriangleMesh& mesh, size_t t) {
  const Vec3i& tri = mesh.triangles[t];
  return (mesh.positions[tri[1]] - mesh.positions[tri[0]])
      .cross(mesh.positions[tri[2]] - mesh.positions[tri[0]])
      .normalized();
}

// Triangle (1,0,0), (0,1,0), (0,0,1).
json unit_triangle(GltfBuilder& gltf) {
  return {{"attributes", {{"POSITION", gltf.add_vec3({1, 0, 0, 0, 1, 0, 0, 0, 1})}}}};
}

// Parent: translation (1,2,3), 90° about +Z. Child: translation (0,1,0),
// 90° about +X, scale (2,1,1), holding the unit triangle. By hand, child
// local = T·R·S: (1,0,0) → (2,1,0), (0,1,0) → (0,1,1), (0,0,1) → (0,0,0);
// then Rz90 (x,y,z) → (−y,x,z) and + (1,2,3):
// (0,4,3), (0,2,4), (1,2,3).
void add_two_level_hierarchy(GltfBuilder& gltf) {
  const int mesh = gltf.add_mesh("tri", unit_triangle(gltf));
  const int child = gltf.add_node({{"name", "child"},
                                   {"mesh", mesh},
                                   {"translation", {0, 1, 0}},
                                   {"rotation", {kHalfSqrt2, 0, 0, kHalfSqrt2}},
                                   {"scale", {2, 1, 1}}});
  const int parent = gltf.add_node({{"name", "parent"},
                                    {"translation", {1, 2, 3}},
                                    {"rotation", {0, 0, kHalfSqrt2, kHalfSqrt2}},
                                    {"children", {child}}});
  gltf.set_scene({parent});
}

void expect_two_level_world_points(const ImportedScene& scene) {
  ASSERT_EQ(scene.objects.size(), 1u);
  const ObjectDesc& object = scene.objects[0];
  ASSERT_EQ(object.mesh->vertex_count(), 3u);
  expect_near(transform_point(object.transform, object.mesh->positions[0]), Vec3f(0, 4, 3));
  expect_near(transform_point(object.transform, object.mesh->positions[1]), Vec3f(0, 2, 4));
  expect_near(transform_point(object.transform, object.mesh->positions[2]), Vec3f(1, 2, 3));
}

TEST(GltfImport, TwoLevelHierarchyMapsVerticesToKnownWorldPoints) {
  const auto dir = test_directory();
  GltfBuilder gltf;
  add_two_level_hierarchy(gltf);
  const ImportedScene scene = import_gltf(gltf.write_gltf(dir / "hierarchy.gltf"), SourceLocation{});
  expect_two_level_world_points(scene);
  const ObjectDesc& object = scene.objects[0];
  EXPECT_EQ(object.name, "child");
  EXPECT_EQ(object.mesh_source, (dir / "hierarchy.gltf").string() + "#tri/0");
  // The mesh stays in its own space.
  expect_near(object.mesh->positions[0], Vec3f(1, 0, 0));
  // No NORMAL attribute: computed from the face, (1,1,1)/√3 for this winding.
  ASSERT_TRUE(object.mesh->has_normals());
  expect_near(object.mesh->normals[0], Vec3f(1, 1, 1).normalized());
}

TEST(GltfImport, GlbAndSeparateBinFileLoadTheSameHierarchy) {
  const auto dir = test_directory();
  GltfBuilder gltf;
  add_two_level_hierarchy(gltf);
  expect_two_level_world_points(import_gltf(gltf.write_glb(dir / "hierarchy.glb"), SourceLocation{}));
  expect_two_level_world_points(import_gltf(gltf.write_gltf_with_bin(dir / "external.gltf", "data.bin"), SourceLocation{}));
}

TEST(GltfImport, NodeMatrixIsColumnMajor) {
  const auto dir = test_directory();
  GltfBuilder gltf;
  const int mesh = gltf.add_mesh("tri", unit_triangle(gltf));
  // Column-major: Rz90 (columns (0,1,0), (−1,0,0), (0,0,1)) with translation (1,2,3).
  const int node = gltf.add_node({{"mesh", mesh}, {"matrix", {0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 1, 2, 3, 1}}});
  gltf.set_scene({node});
  const ImportedScene scene = import_gltf(gltf.write_gltf(dir / "matrix.gltf"), SourceLocation{});
  ASSERT_EQ(scene.objects.size(), 1u);
  const ObjectDesc& object = scene.objects[0];
  expect_near(transform_point(object.transform, Vec3f(1, 0, 0)), Vec3f(1, 3, 3));
  expect_near(transform_point(object.transform, Vec3f(0, 1, 0)), Vec3f(0, 2, 3));
  // Unnamed node: the object takes the mesh's name.
  EXPECT_EQ(object.name, "tri");
}

TEST(GltfImport, PerspectiveCameraOnRotatedScaledNode) {
  const auto dir = test_directory();
  GltfBuilder gltf;
  gltf.doc["cameras"] = json::array(
      {{{"name", "shot"}, {"type", "perspective"}, {"perspective", {{"yfov", 0.5}, {"aspectRatio", 1.5}, {"znear", 0.1}}}}});
  // 90° about +Y takes −Z to −X and +X to −Z; the scale must not leak into the camera.
  const int node = gltf.add_node({{"camera", 0},
                                  {"translation", {5, 0, 0}},
                                  {"rotation", {0, kHalfSqrt2, 0, kHalfSqrt2}},
                                  {"scale", {2, 3, 4}}});
  gltf.set_scene({node});
  const ImportedScene scene = import_gltf(gltf.write_gltf(dir / "camera.gltf"), SourceLocation{});
  ASSERT_EQ(scene.cameras.size(), 1u);
  EXPECT_TRUE(scene.objects.empty());
  const CameraDesc& camera = scene.cameras[0];
  EXPECT_EQ(camera.name, "shot");
  EXPECT_EQ(camera.type, CameraType::Perspective);
  EXPECT_NEAR(camera.fov_degrees, 0.5 * 180.0 / std::numbers::pi, 1e-4);
  ASSERT_TRUE(camera.aspect_ratio.has_value());
  EXPECT_NEAR(*camera.aspect_ratio, 1.5f, 1e-6f);
  ASSERT_TRUE(camera.camera_to_world.has_value());
  const Mat4f m = camera.to_world();
  expect_near(m.block<3, 1>(0, 0), Vec3f(0, 0, -1));  // right
  expect_near(m.block<3, 1>(0, 1), Vec3f(0, 1, 0));   // up
  expect_near(m.block<3, 1>(0, 2), Vec3f(1, 0, 0));   // backward (+Z of the camera)
  expect_near(m.block<3, 1>(0, 3), Vec3f(5, 0, 0));
  EXPECT_NEAR(m(3, 3), 1.0f, 1e-6f);
  expect_near(camera.position, Vec3f(5, 0, 0));
  expect_near(camera.look_at, Vec3f(4, 0, 0));
  expect_near(camera.up, Vec3f(0, 1, 0));
}

TEST(GltfImport, OrthographicCameraHeightIsTwiceYmag) {
  const auto dir = test_directory();
  GltfBuilder gltf;
  gltf.doc["cameras"] = json::array(
      {{{"type", "orthographic"}, {"orthographic", {{"xmag", 4.0}, {"ymag", 3.0}, {"znear", 0.1}, {"zfar", 100.0}}}}});
  const int node = gltf.add_node({{"name", "top"}, {"camera", 0}, {"translation", {0, 0, 10}}});
  gltf.set_scene({node});
  const ImportedScene scene = import_gltf(gltf.write_gltf(dir / "ortho.gltf"), SourceLocation{});
  ASSERT_EQ(scene.cameras.size(), 1u);
  const CameraDesc& camera = scene.cameras[0];
  EXPECT_EQ(camera.type, CameraType::Orthographic);
  EXPECT_NEAR(camera.ortho_height, 6.0f, 1e-6f);
  EXPECT_EQ(camera.name, "top");  // unnamed camera: the node's name
  expect_near(camera.look_at, Vec3f(0, 0, 9));
}

TEST(GltfImport, PunctualLights) {
  const auto dir = test_directory();
  GltfBuilder gltf;
  gltf.doc["extensionsUsed"] = {"KHR_lights_punctual"};
  gltf.doc["extensions"]["KHR_lights_punctual"]["lights"] = json::array({
      {{"name", "sun"}, {"type", "directional"}, {"color", {1.0, 0.5, 0.25}}, {"intensity", 3.0}},
      {{"name", "bulb"}, {"type", "point"}},
      {{"name", "cone"}, {"type", "spot"}, {"intensity", 7.0}, {"spot", {{"innerConeAngle", 0.2}, {"outerConeAngle", 0.6}}}},
      {{"name", "default cone"}, {"type", "spot"}, {"spot", json::object()}},
  });
  auto light_on = [](int light) { return json{{"KHR_lights_punctual", {{"light", light}}}}; };
  // −45° about +X: −Z → (0, −sin45°, −cos45°).
  const int sun = gltf.add_node({{"extensions", light_on(0)}, {"rotation", {-std::sin(std::numbers::pi / 8), 0, 0, std::cos(std::numbers::pi / 8)}}});
  const int bulb = gltf.add_node({{"extensions", light_on(1)}, {"translation", {1, 2, 3}}});
  const int bulb_parent = gltf.add_node({{"translation", {10, 0, 0}}, {"children", {bulb}}});
  const int cone = gltf.add_node({{"extensions", light_on(2)}, {"translation", {0, 4, 0}}});
  const int default_cone = gltf.add_node({{"extensions", light_on(3)}});
  gltf.set_scene({sun, bulb_parent, cone, default_cone});
  const ImportedScene scene = import_gltf(gltf.write_gltf(dir / "lights.gltf"), SourceLocation{});
  ASSERT_EQ(scene.lights.size(), 4u);

  const LightDesc& directional = scene.lights[0];
  EXPECT_EQ(directional.name, "sun");
  EXPECT_EQ(directional.type, LightType::Directional);
  expect_near(directional.direction, Vec3f(0, -float(kHalfSqrt2), -float(kHalfSqrt2)));
  EXPECT_FLOAT_EQ(directional.intensity, 3.0f);
  EXPECT_FLOAT_EQ(directional.color.y(), 0.5f);
  EXPECT_FLOAT_EQ(directional.color.z(), 0.25f);

  const LightDesc& point = scene.lights[1];
  EXPECT_EQ(point.type, LightType::Point);
  expect_near(point.position, Vec3f(11, 2, 3));
  EXPECT_FLOAT_EQ(point.intensity, 1.0f);
  EXPECT_FLOAT_EQ(point.color.x(), 1.0f);
  EXPECT_FLOAT_EQ(point.color.z(), 1.0f);

  const LightDesc& spot = scene.lights[2];
  EXPECT_EQ(spot.type, LightType::Spot);
  expect_near(spot.position, Vec3f(0, 4, 0));
  expect_near(spot.direction, Vec3f(0, 0, -1));
  EXPECT_NEAR(spot.inner_cone_degrees, 0.2 * 180.0 / std::numbers::pi, 1e-4);
  EXPECT_NEAR(spot.outer_cone_degrees, 0.6 * 180.0 / std::numbers::pi, 1e-4);
  EXPECT_FLOAT_EQ(spot.intensity, 7.0f);

  // Specification defaults: inner 0, outer π/4.
  EXPECT_NEAR(scene.lights[3].inner_cone_degrees, 0.0f, 1e-6f);
  EXPECT_NEAR(scene.lights[3].outer_cone_degrees, 45.0f, 1e-4f);
}

TEST(GltfImport, OneObjectPerPrimitiveAndSharedInstances) {
  const auto dir = test_directory();
  GltfBuilder gltf;
  const int single = gltf.add_mesh("single", unit_triangle(gltf));
  gltf.doc["meshes"].push_back({{"name", "pair"}, {"primitives", json::array({unit_triangle(gltf), unit_triangle(gltf)})}});
  const int pair = 1;
  const int a = gltf.add_node({{"name", "a"}, {"mesh", single}});
  const int b = gltf.add_node({{"name", "b"}, {"mesh", pair}});
  const int c = gltf.add_node({{"name", "c"}, {"mesh", single}, {"translation", {0, 5, 0}}});
  gltf.set_scene({a, b, c});
  const auto file = gltf.write_gltf(dir / "meshes.gltf");
  const ImportedScene scene = import_gltf(file, SourceLocation{});
  ASSERT_EQ(scene.objects.size(), 4u);
  EXPECT_EQ(scene.objects[0].name, "a");
  EXPECT_EQ(scene.objects[1].name, "b/primitive 0");
  EXPECT_EQ(scene.objects[2].name, "b/primitive 1");
  EXPECT_EQ(scene.objects[2].mesh_source, file.string() + "#pair/1");
  EXPECT_NE(scene.objects[1].mesh, scene.objects[2].mesh);
  // Nodes a and c instance the same mesh: one TriangleMesh, two transforms.
  EXPECT_EQ(scene.objects[0].mesh, scene.objects[3].mesh);
  expect_near(transform_point(scene.objects[3].transform, Vec3f(1, 0, 0)), Vec3f(1, 5, 0));
}

TEST(GltfImport, IndicesOfEveryComponentType) {
  const auto dir = test_directory();
  // Quad (0,0,0) (1,0,0) (1,1,0) (0,1,0) as two counter-clockwise triangles.
  const std::vector<float> quad = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
  const std::vector<int> expected = {0, 1, 2, 0, 2, 3};
  for (int type : {kGltfUnsignedByte, kGltfUnsignedShort, kGltfUnsignedInt}) {
    GltfBuilder gltf;
    const int positions = gltf.add_vec3(quad);
    int indices = -1;
    if (type == kGltfUnsignedByte) indices = gltf.add_indices(std::vector<uint8_t>(expected.begin(), expected.end()), type);
    if (type == kGltfUnsignedShort) indices = gltf.add_indices(std::vector<uint16_t>(expected.begin(), expected.end()), type);
    if (type == kGltfUnsignedInt) indices = gltf.add_indices(std::vector<uint32_t>(expected.begin(), expected.end()), type);
    const int mesh = gltf.add_mesh("quad", {{"attributes", {{"POSITION", positions}}}, {"indices", indices}});
    gltf.set_scene({gltf.add_node({{"mesh", mesh}})});
    const ImportedScene scene =
        import_gltf(gltf.write_gltf(dir / ("quad" + std::to_string(type) + ".gltf")), SourceLocation{});
    ASSERT_EQ(scene.objects.size(), 1u) << "component type " << type;
    const TriangleMesh& mesh_out = *scene.objects[0].mesh;
    ASSERT_EQ(mesh_out.triangle_count(), 2u) << "component type " << type;
    for (int t = 0; t < 2; ++t)
      for (int k = 0; k < 3; ++k) EXPECT_EQ(mesh_out.triangles[t][k], expected[3 * t + k]) << "component type " << type;
  }
}

TEST(GltfImport, UnindexedStripAndFanPrimitives) {
  const auto dir = test_directory();
  GltfBuilder gltf;
  // Unindexed list: six vertices, two triangles. Strip: a zig-zag quad. Fan: a quad around vertex 0.
  const int list = gltf.add_vec3({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0});
  const int strip = gltf.add_vec3({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0});
  const int fan = gltf.add_vec3({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0});
  const int points = gltf.add_vec3({0, 0, 0, 1, 0, 0, 0, 1, 0});
  gltf.doc["meshes"] = json::array({{{"name", "shapes"},
                                     {"primitives", json::array({
                                                        {{"attributes", {{"POSITION", list}}}},
                                                        {{"attributes", {{"POSITION", strip}}}, {"mode", 5}},
                                                        {{"attributes", {{"POSITION", fan}}}, {"mode", 6}},
                                                        {{"attributes", {{"POSITION", points}}}, {"mode", 0}},
                                                    })}}});
  gltf.set_scene({gltf.add_node({{"mesh", 0}})});
  const ImportedScene scene = import_gltf(gltf.write_gltf(dir / "modes.gltf"), SourceLocation{});
  ASSERT_EQ(scene.objects.size(), 3u);  // the POINTS primitive is skipped
  for (const ObjectDesc& object : scene.objects) {
    ASSERT_EQ(object.mesh->triangle_count(), 2u) << object.name;
    // Every triangle keeps the counter-clockwise winding (+Z) of the input.
    for (size_t t = 0; t < 2; ++t) expect_near(face_normal(*object.mesh, t), Vec3f(0, 0, 1));
  }
}

TEST(GltfImport, InterleavedAttributesAndNormalizedTexcoords) {
  const auto dir = test_directory();
  GltfBuilder gltf;
  // Interleaved position + normal (stride 24 bytes); the normals are deliberately not unit length.
  const std::vector<float> interleaved = {0, 0, 0, 0, 0, 2, 1, 0, 0, 0, 0, 2, 0, 1, 0, 0, 0, 2};
  const int view = gltf.add_view(interleaved.data(), interleaved.size() * 4, 24);
  const int positions = gltf.add_accessor(view, 0, kGltfFloat, 3, "VEC3");
  const int normals = gltf.add_accessor(view, 12, kGltfFloat, 3, "VEC3");
  const std::vector<uint16_t> uv = {0, 0, 65535, 0, 0, 32768};
  const int uvs = gltf.add_accessor(gltf.add_view(uv.data(), uv.size() * 2), 0, kGltfUnsignedShort, 3, "VEC2", true);
  const int mesh =
      gltf.add_mesh("tri", {{"attributes", {{"POSITION", positions}, {"NORMAL", normals}, {"TEXCOORD_0", uvs}}}});
  gltf.set_scene({gltf.add_node({{"mesh", mesh}})});
  const ImportedScene scene = import_gltf(gltf.write_gltf(dir / "interleaved.gltf"), SourceLocation{});
  ASSERT_EQ(scene.objects.size(), 1u);
  const TriangleMesh& out = *scene.objects[0].mesh;
  ASSERT_EQ(out.vertex_count(), 3u);
  expect_near(out.positions[1], Vec3f(1, 0, 0));
  expect_near(out.positions[2], Vec3f(0, 1, 0));
  for (const Vec3f& n : out.normals) expect_near(n, Vec3f(0, 0, 1));
  ASSERT_TRUE(out.has_uvs());
  EXPECT_NEAR(out.uvs[1].x(), 1.0f, 1e-6f);
  EXPECT_NEAR(out.uvs[2].y(), 32768.0f / 65535.0f, 1e-6f);
}

TEST(GltfImport, SparseAccessorReplacesListedElements) {
  const auto dir = test_directory();
  GltfBuilder gltf;
  const int positions = gltf.add_vec3({1, 0, 0, 0, 1, 0, 0, 0, 1});
  const std::vector<uint8_t> which = {2};
  const std::vector<float> replacement = {0, 0, 5};
  const int index_view = gltf.add_view(which.data(), which.size());
  const int value_view = gltf.add_view(replacement.data(), replacement.size() * 4);
  gltf.doc["accessors"][positions]["sparse"] = {
      {"count", 1},
      {"indices", {{"bufferView", index_view}, {"componentType", kGltfUnsignedByte}}},
      {"values", {{"bufferView", value_view}}}};
  gltf.set_scene({gltf.add_node({{"mesh", gltf.add_mesh("tri", {{"attributes", {{"POSITION", positions}}}})}})});
  const ImportedScene scene = import_gltf(gltf.write_gltf(dir / "sparse.gltf"), SourceLocation{});
  ASSERT_EQ(scene.objects.size(), 1u);
  const TriangleMesh& mesh = *scene.objects[0].mesh;
  expect_near(mesh.positions[0], Vec3f(1, 0, 0));
  expect_near(mesh.positions[1], Vec3f(0, 1, 0));
  expect_near(mesh.positions[2], Vec3f(0, 0, 5));
}

TEST(GltfImport, DefaultSceneAndSceneless) {
  const auto dir = test_directory();
  GltfBuilder gltf;
  const int mesh = gltf.add_mesh("tri", unit_triangle(gltf));
  const int first = gltf.add_node({{"name", "first"}, {"mesh", mesh}});
  const int second = gltf.add_node({{"name", "second"}, {"mesh", mesh}});
  const int third = gltf.add_node({{"name", "third"}, {"mesh", mesh}, {"children", {second}}});
  gltf.doc["scenes"] = json::array({{{"nodes", {first}}}, {{"nodes", {third}}}});
  gltf.doc["scene"] = 1;
  const ImportedScene chosen = import_gltf(gltf.write_gltf(dir / "scenes.gltf"), SourceLocation{});
  ASSERT_EQ(chosen.objects.size(), 2u);
  EXPECT_EQ(chosen.objects[0].name, "third");
  EXPECT_EQ(chosen.objects[1].name, "second");

  // Without scenes every root node is drawn: first and third (second is third's child).
  gltf.doc.erase("scenes");
  gltf.doc.erase("scene");
  const ImportedScene all = import_gltf(gltf.write_gltf(dir / "sceneless.gltf"), SourceLocation{});
  EXPECT_EQ(all.objects.size(), 3u);
}

void expect_bad_input_naming(const std::filesystem::path& file, const std::string& fragment = "") {
  try {
    import_gltf(file, SourceLocation{"scene.json", 4, 7, "objects[0].file"});
    ADD_FAILURE() << "no error for " << file;
  } catch (const Error& error) {
    EXPECT_EQ(error.kind(), ErrorKind::BadInput);
    EXPECT_NE(error.message().find(file.string()), std::string::npos) << error.message();
    if (!fragment.empty()) {
      EXPECT_NE(error.message().find(fragment), std::string::npos) << error.message();
    }
    EXPECT_EQ(error.where().file, "scene.json");
    EXPECT_EQ(error.where().line, 4);
  }
}

TEST(GltfImport, MalformedFilesAreBadInputNamingTheFile) {
  const auto dir = test_directory();
  std::ofstream(dir / "broken.gltf") << "{ \"asset\": { \"version\": \"2.0\" }, \"nodes\": [ ";
  expect_bad_input_naming(dir / "broken.gltf");
  std::ofstream(dir / "broken.glb") << "this is not a binary glTF";
  expect_bad_input_naming(dir / "broken.glb");
  expect_bad_input_naming(dir / "missing.gltf");

  // An accessor claiming more elements than its buffer view holds.
  GltfBuilder overrun;
  const int positions = overrun.add_vec3({1, 0, 0, 0, 1, 0, 0, 0, 1});
  overrun.doc["accessors"][positions]["count"] = 30;
  overrun.set_scene({overrun.add_node({{"mesh", overrun.add_mesh("tri", {{"attributes", {{"POSITION", positions}}}})}})});
  expect_bad_input_naming(overrun.write_gltf(dir / "overrun.gltf"), "past the end");

  // Every triangle degenerate: validate_mesh rejects it.
  GltfBuilder degenerate;
  const int flat = degenerate.add_vec3({1, 1, 1, 1, 1, 1, 1, 1, 1});
  degenerate.set_scene(
      {degenerate.add_node({{"mesh", degenerate.add_mesh("flat", {{"attributes", {{"POSITION", flat}}}})}})});
  expect_bad_input_naming(degenerate.write_gltf(dir / "degenerate.gltf"), "degenerate");

  // An index past the last vertex.
  GltfBuilder bad_index;
  const int tri = bad_index.add_vec3({1, 0, 0, 0, 1, 0, 0, 0, 1});
  const int indices = bad_index.add_indices(std::vector<uint16_t>{0, 1, 3}, kGltfUnsignedShort);
  bad_index.set_scene({bad_index.add_node(
      {{"mesh", bad_index.add_mesh("tri", {{"attributes", {{"POSITION", tri}}}, {"indices", indices}})}})});
  expect_bad_input_naming(bad_index.write_gltf(dir / "bad_index.gltf"), "vertex 3");
}

TEST(ImportFile, DispatchesOnExtensionAndRejectsMissingFiles) {
  const auto dir = test_directory();
  GltfBuilder gltf;
  add_two_level_hierarchy(gltf);
  expect_two_level_world_points(import_file(gltf.write_gltf(dir / "upper.GLTF"), SourceLocation{}));
  try {
    import_file(dir / "nowhere.obj", SourceLocation{});
    ADD_FAILURE() << "no error for a missing file";
  } catch (const Error& error) {
    EXPECT_EQ(error.kind(), ErrorKind::BadInput);
    EXPECT_NE(error.message().find((dir / "nowhere.obj").string()), std::string::npos) << error.message();
  }
}

}  // namespace
}  // namespace limner
