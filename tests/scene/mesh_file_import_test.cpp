// Mesh files through Assimp: small OBJ, PLY and Collada files written by the
// tests, with expected triangles, orientations and node transforms worked
// out by hand.
#include "scene/importer.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

namespace limner {
namespace {

std::filesystem::path test_directory() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const auto dir = std::filesystem::temp_directory_path() /
                   ("limner_meshfile_" + std::string(info->test_suite_name()) + "_" + info->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::filesystem::path write(const std::filesystem::path& file, const std::string& text) {
  std::ofstream(file, std::ios::binary) << text;
  return file;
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

TEST(MeshFileImport, ObjQuadBecomesTwoTriangles) {
  const auto dir = test_directory();
  const auto file = write(dir / "quad.obj",
                          "v 0 0 0\nv 2 0 0\nv 2 1 0\nv 0 1 0\n"
                          "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
                          "f 1/1 2/2 3/3 4/4\n");
  const ImportedScene scene = import_mesh_file(file, SourceLocation{});
  ASSERT_EQ(scene.objects.size(), 1u);
  EXPECT_TRUE(scene.cameras.empty());
  EXPECT_TRUE(scene.lights.empty());
  const TriangleMesh& mesh = *scene.objects[0].mesh;
  ASSERT_EQ(mesh.triangle_count(), 2u);
  EXPECT_EQ(mesh.vertex_count(), 4u);  // shared corners joined
  float area = 0.0f;
  for (size_t t = 0; t < 2; ++t) {
    expect_near(face_normal(mesh, t), Vec3f(0, 0, 1));  // counter-clockwise kept: no handedness flip
    const Vec3i& tri = mesh.triangles[t];
    area += 0.5f * (mesh.positions[tri[1]] - mesh.positions[tri[0]]).cross(mesh.positions[tri[2]] - mesh.positions[tri[0]]).norm();
  }
  EXPECT_NEAR(area, 2.0f, 1e-5f);
  // Smooth normals generated (the file has none), unit +Z on a flat quad.
  ASSERT_TRUE(mesh.has_normals());
  for (const Vec3f& n : mesh.normals) expect_near(n, Vec3f(0, 0, 1));
  // UVs unflipped: the vertex at (2,1,0) carries vt (1,1), the one at (0,1,0) vt (0,1).
  ASSERT_TRUE(mesh.has_uvs());
  for (size_t v = 0; v < mesh.vertex_count(); ++v) {
    EXPECT_NEAR(mesh.uvs[v].x(), mesh.positions[v].x() / 2.0f, 1e-6f);
    EXPECT_NEAR(mesh.uvs[v].y(), mesh.positions[v].y(), 1e-6f);
  }
  EXPECT_EQ(scene.objects[0].transform, Mat4f::Identity());
}

TEST(MeshFileImport, ObjGroupsBecomeSeparateObjects) {
  const auto dir = test_directory();
  const auto file = write(dir / "groups.obj",
                          "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 0 1 1\n"
                          "g bottom\nf 1 2 3\n"
                          "g top\nf 4 5 6\n");
  const ImportedScene scene = import_mesh_file(file, SourceLocation{});
  ASSERT_EQ(scene.objects.size(), 2u);
  bool saw_bottom = false, saw_top = false;
  for (const ObjectDesc& object : scene.objects) {
    ASSERT_EQ(object.mesh->triangle_count(), 1u);
    const float z = transform_point(object.transform, object.mesh->positions[0]).z();
    if (object.name.find("bottom") != std::string::npos) {
      saw_bottom = true;
      EXPECT_NEAR(z, 0.0f, 1e-6f);
    }
    if (object.name.find("top") != std::string::npos) {
      saw_top = true;
      EXPECT_NEAR(z, 1.0f, 1e-6f);
    }
  }
  EXPECT_TRUE(saw_bottom && saw_top) << scene.objects[0].name << ", " << scene.objects[1].name;
}

TEST(MeshFileImport, AsciiPlyTetrahedronFacesOutward) {
  const auto dir = test_directory();
  const auto file = write(dir / "tetra.ply",
                          "ply\nformat ascii 1.0\nelement vertex 4\n"
                          "property float x\nproperty float y\nproperty float z\n"
                          "element face 4\nproperty list uchar int vertex_indices\nend_header\n"
                          "0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
                          "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
  const ImportedScene scene = import_mesh_file(file, SourceLocation{});
  ASSERT_EQ(scene.objects.size(), 1u);
  const TriangleMesh& mesh = *scene.objects[0].mesh;
  ASSERT_EQ(mesh.triangle_count(), 4u);
  EXPECT_EQ(mesh.vertex_count(), 4u);
  const Vec3f centroid(0.25f, 0.25f, 0.25f);
  for (size_t t = 0; t < 4; ++t) {
    const Vec3f& corner = mesh.positions[mesh.triangles[t][0]];
    EXPECT_GT(face_normal(mesh, t).dot(corner - centroid), 0.0f) << "triangle " << t << " faces inward";
  }
  for (size_t v = 0; v < 4; ++v) EXPECT_GT(mesh.normals[v].dot(mesh.positions[v] - centroid), 0.0f);
}

// Collada writes matrices row by row; the parent is Rz90 with translation
// (1,2,3), the child T(0,1,0)·Rx(90°)·S(2,1,1) — the hierarchy of the glTF
// test, so the unit triangle lands on (0,4,3), (0,2,4), (1,2,3).
TEST(MeshFileImport, NodeTransformsCarryOverFromRowMajorAssimpMatrices) {
  const auto dir = test_directory();
  const auto file = write(dir / "hierarchy.dae", R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>Y_UP</up_axis></asset>
  <library_geometries>
    <geometry id="tri" name="tri">
      <mesh>
        <source id="tri-positions">
          <float_array id="tri-positions-array" count="9">1 0 0 0 1 0 0 0 1</float_array>
          <technique_common>
            <accessor source="#tri-positions-array" count="3" stride="3">
              <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
            </accessor>
          </technique_common>
        </source>
        <vertices id="tri-vertices"><input semantic="POSITION" source="#tri-positions"/></vertices>
        <triangles count="1">
          <input semantic="VERTEX" source="#tri-vertices" offset="0"/>
          <p>0 1 2</p>
        </triangles>
      </mesh>
    </geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene" name="scene">
      <node id="parent" name="parent">
        <matrix>0 -1 0 1  1 0 0 2  0 0 1 3  0 0 0 1</matrix>
        <node id="child" name="child">
          <translate>0 1 0</translate>
          <rotate>1 0 0 90</rotate>
          <scale>2 1 1</scale>
          <instance_geometry url="#tri"/>
        </node>
      </node>
    </visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)");
  const ImportedScene scene = import_mesh_file(file, SourceLocation{});
  ASSERT_EQ(scene.objects.size(), 1u);
  const ObjectDesc& object = scene.objects[0];
  ASSERT_EQ(object.mesh->vertex_count(), 3u);
  // Assimp may reorder vertices: match each expected world point to some vertex.
  std::vector<Vec3f> world;
  for (const Vec3f& p : object.mesh->positions) world.push_back(transform_point(object.transform, p));
  for (const Vec3f& expected : {Vec3f(0, 4, 3), Vec3f(0, 2, 4), Vec3f(1, 2, 3)}) {
    float closest = 1e30f;
    for (const Vec3f& p : world) closest = std::min(closest, (p - expected).norm());
    EXPECT_LT(closest, 1e-4f) << "no vertex lands on (" << expected.transpose() << ")";
  }
  EXPECT_NEAR(object.transform(3, 3), 1.0f, 1e-6f);
  EXPECT_NEAR(object.transform.row(3).head<3>().norm(), 0.0f, 1e-6f);  // translation sits in the last column
}

void expect_bad_input_naming(const std::filesystem::path& file, const std::string& fragment = "") {
  try {
    import_mesh_file(file, SourceLocation{"scene.json", 9, 3, "objects[1].file"});
    ADD_FAILURE() << "no error for " << file;
  } catch (const Error& error) {
    EXPECT_EQ(error.kind(), ErrorKind::BadInput);
    EXPECT_NE(error.message().find(file.string()), std::string::npos) << error.message();
    if (!fragment.empty()) {
      EXPECT_NE(error.message().find(fragment), std::string::npos) << error.message();
    }
    EXPECT_EQ(error.where().line, 9);
  }
}

TEST(MeshFileImport, MissingGarbageAndEmptyFilesAreBadInput) {
  const auto dir = test_directory();
  expect_bad_input_naming(dir / "missing.obj", "cannot read mesh file");
  std::string garbage;
  for (int i = 0; i < 512; ++i) garbage += char((i * 7919 + 13) % 256);
  expect_bad_input_naming(write(dir / "garbage.ply", garbage));
  expect_bad_input_naming(write(dir / "garbage.obj", garbage));
  // Only a line: no triangles at all.
  expect_bad_input_naming(write(dir / "line.obj", "v 0 0 0\nv 1 0 0\nl 1 2\n"));
  // A face whose corners coincide.
  expect_bad_input_naming(write(dir / "degenerate.obj", "v 1 1 1\nv 1 1 1\nv 1 1 1\nf 1 2 3\n"));
}

// Faces Assimp 5.2 would abort or read past on are refused before it sees
// them, naming the face; a two-vertex face (a line) is still only warned.
TEST(MeshFileImport, PlyFacesAreCheckedBeforeAssimpReadsThem) {
  const auto dir = test_directory();
  const std::string header =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 2\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n";
  expect_bad_input_naming(write(dir / "empty-face.ply", header + "3 0 1 2\n0\n"), "face 1 has no vertices");
  expect_bad_input_naming(write(dir / "far-index.ply", header + "3 0 1 2\n3 0 1 7\n"),
                          "face 1 names vertex 7 but the file has 3 vertices");
  expect_bad_input_naming(write(dir / "short.ply", header + "3 0 1 2\n3 0 1\n"), "ends before");
  expect_bad_input_naming(write(dir / "long-list.ply", header + "3 0 1 2\n200 0 1 2\n"), "longer than the data");
  expect_bad_input_naming(write(dir / "unknown-keyword.ply", "ply\nformat ascii 1.0\nelemnt vertex 3\nend_header\n"),
                          "header is malformed");
  expect_bad_input_naming(write(dir / "unknown-type.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty flaot x\nend_header\n"),
                          "header is malformed");
  const ImportedScene scene = import_mesh_file(write(dir / "with-line.ply", header + "3 0 1 2\n2 0 1\n"), SourceLocation{"test"});
  ASSERT_EQ(scene.objects.size(), 1u);
  EXPECT_EQ(scene.objects[0].mesh->triangle_count(), 1u);
}

float total_area(const TriangleMesh& mesh) {
  float area = 0.0f;
  for (const Vec3i& tri : mesh.triangles)
    area += 0.5f * (mesh.positions[tri[1]] - mesh.positions[tri[0]]).cross(mesh.positions[tri[2]] - mesh.positions[tri[0]]).norm();
  return area;
}

// A 1 × 2 rectangle in the XY plane as one strip of 6 vertices (4 triangles),
// and a second strip after a −1 restart: (0, 2), (1, 2), (0, 3) → 1 triangle.
const char* kPlyStripHeader =
    "ply\nformat %s 1.0\nelement vertex 9\nproperty float x\nproperty float y\nproperty float z\n"
    "element tristrips 1\nproperty list int int vertex_indices\nend_header\n";
const float kStripVertices[9][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0, 2, 0}, {1, 2, 0},
                                    {0, 2, 0}, {1, 2, 0}, {0, 3, 0}};
const int kStripIndices[] = {0, 1, 2, 3, 4, 5, -1, 6, 7, 8};

void expect_strip_rectangle(const ImportedScene& scene) {
  ASSERT_EQ(scene.objects.size(), 1u);
  const TriangleMesh& mesh = *scene.objects[0].mesh;
  ASSERT_EQ(mesh.triangle_count(), 5u);
  // Alternate triangles are flipped back, so every face looks along +Z.
  for (size_t t = 0; t < mesh.triangle_count(); ++t) expect_near(face_normal(mesh, t), Vec3f(0, 0, 1));
  EXPECT_NEAR(total_area(mesh), 2.5f, 1e-5f);
}

TEST(MeshFileImport, AsciiPlyTriangleStripsWithRestart) {
  const auto dir = test_directory();
  char header[512];
  std::snprintf(header, sizeof header, kPlyStripHeader, "ascii");
  std::string text = header;
  for (const auto& v : kStripVertices) text += std::to_string(v[0]) + " " + std::to_string(v[1]) + " " + std::to_string(v[2]) + "\n";
  text += "10";
  for (const int i : kStripIndices) text += " " + std::to_string(i);
  text += "\n";
  expect_strip_rectangle(import_mesh_file(write(dir / "strip.ply", text), SourceLocation{"test"}));
}

TEST(MeshFileImport, BinaryPlyTriangleStrips) {
  const auto dir = test_directory();
  char header[512];
  std::snprintf(header, sizeof header, kPlyStripHeader, "binary_little_endian");
  std::string bytes = header;
  auto put = [&](const void* data, size_t size) { bytes.append(static_cast<const char*>(data), size); };
  for (const auto& v : kStripVertices) put(v, sizeof v);  // x86 and ARM are little-endian, as the file says
  const int32_t count = 10;
  put(&count, 4);
  for (const int i : kStripIndices) {
    const int32_t index = i;
    put(&index, 4);
  }
  expect_strip_rectangle(import_mesh_file(write(dir / "strip-binary.ply", bytes), SourceLocation{"test"}));
}

TEST(MeshFileImport, FarFewerTrianglesThanDeclaredFacesIsBadInput) {
  const auto dir = test_directory();
  // Ten two-corner "faces" (lines) and one triangle: 1 triangle of 11 faces declared.
  std::string text = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  for (int i = 0; i < 10; ++i) text += "f 1 2\n";
  text += "f 1 2 3\n";
  try {
    import_mesh_file(write(dir / "mostly-lines.obj", text), SourceLocation{"test"});
    FAIL() << "expected an error";
  } catch (const Error& error) {
    EXPECT_EQ(error.kind(), ErrorKind::BadInput);
    EXPECT_NE(error.message().find("declares 11 faces but only 1 triangle"), std::string::npos) << error.message();
  }
}

TEST(MeshFileImport, PolygonsAreTriangulatedAndLinesWarned) {
  const auto dir = test_directory();
  // A convex pentagon (area 1 + 0.25) and a line beside it.
  const ImportedScene scene = import_mesh_file(
      write(dir / "pentagon.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0.5 1.5 0\nv 0 1 0\nv 3 0 0\nv 4 0 0\nf 1 2 3 4 5\nl 6 7\n"),
      SourceLocation{"test"});
  ASSERT_EQ(scene.objects.size(), 1u);
  const TriangleMesh& mesh = *scene.objects[0].mesh;
  EXPECT_EQ(mesh.triangle_count(), 3u);
  EXPECT_NEAR(total_area(mesh), 1.25f, 1e-5f);
  ASSERT_EQ(scene.warnings.size(), 1u);
  EXPECT_EQ(scene.warnings[0].kind, "point and line primitives");
}

}  // namespace
}  // namespace limner
