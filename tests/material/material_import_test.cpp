// Materials read from glTF and Assimp files reach ObjectDesc::material, and
// material_base_color gives factor × texture × vertex colour, with
// KHR_texture_transform, TEXCOORD sets and alpha modes as glTF 2.0 defines them.
#include "material/material.h"

#include "material/material_test_files.h"
#include "scene/importer.h"

#include <gtest/gtest.h>

#include <fstream>

namespace limner {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

const SourceLocation kHere{"test"};

// Base colour at barycentric (u, v) of triangle `t` of the object's mesh.
Vec4f base_color_at(const ObjectDesc& object, uint32_t t, Vec2f barycentric) {
  MaterialLookup at{object.mesh.get(), t, barycentric, &object.transform, 0.0f};
  return material_base_color(*object.material, at);
}

// The quad's UV at a point of triangle 0 (vertices 0, 1, 2: UVs (0,1), (1,1), (1,0)).
Vec2f barycentric_for_uv(const Vec2f& uv) {
  // uv = (1−b1−b2)(0,1) + b1 (1,1) + b2 (1,0) → u = b1 + b2, v = 1 − b2.
  const float b2 = 1.0f - uv.y(), b1 = uv.x() - b2;
  return Vec2f(b1, b2);
}

TEST(MaterialImport, GltfBaseColourFactorAndMaterialName) {
  const fs::path dir = testing::material_test_dir("factor");
  const fs::path file = testing::write_textured_quad(
      dir / "red.gltf", {{"name", "Lacquer"}, {"pbrMetallicRoughness", {{"baseColorFactor", {0.8, 0.05, 0.04, 1.0}}}}});
  const ImportedScene scene = import_file(file, kHere);
  ASSERT_EQ(scene.objects.size(), 1u);
  ASSERT_TRUE(scene.objects[0].material);
  EXPECT_EQ(scene.objects[0].material->name, "Lacquer");
  const Vec4f color = base_color_at(scene.objects[0], 0, Vec2f(0.3f, 0.3f));
  EXPECT_NEAR(color.x(), 0.8f, 1e-6f);
  EXPECT_NEAR(color.y(), 0.05f, 1e-6f);
  EXPECT_NEAR(color.w(), 1.0f, 1e-6f);
  fs::remove_all(dir);
}

TEST(MaterialImport, GltfTextureTimesFactorTimesVertexColourWithTextureTransform) {
  const fs::path dir = testing::material_test_dir("texture");
  // 2×2 cells of 4 pixels: white (0,0), black, black, white.
  testing::write_png(dir / "checker.png", 8, 8, 3, testing::checker_pixels(2, 4, {255, 255, 255}, {0, 0, 0}));
  const json material = {{"name", "Checker"},
                         {"pbrMetallicRoughness",
                          {{"baseColorFactor", {1.0, 0.5, 1.0, 1.0}}, {"baseColorTexture", {{"index", 0}}}}}};
  // Vertex colours: all (1, 1, 0.5, 1).
  std::vector<float> colors;
  for (int v = 0; v < 4; ++v) colors.insert(colors.end(), {1.0f, 1.0f, 0.5f, 1.0f});
  const fs::path file = testing::write_textured_quad(dir / "checker.gltf", material, json::array({{{"uri", "checker.png"}}}), colors);
  const ImportedScene scene = import_file(file, kHere);
  const ObjectDesc& quad = scene.objects.at(0);
  ASSERT_TRUE(quad.material && quad.material->base_color_texture && quad.material->base_color_texture->image)
      << (quad.material && quad.material->base_color_texture ? quad.material->base_color_texture->problem : "");
  EXPECT_EQ(quad.material->base_color_texture->image->width(), 8);
  const Vec4f white = base_color_at(quad, 0, barycentric_for_uv(Vec2f(0.75f, 0.75f)));  // cell (1, 1): white
  const Vec4f black = base_color_at(quad, 0, barycentric_for_uv(Vec2f(0.75f, 0.25f)));  // cell (1, 0): black
  EXPECT_NEAR(white.x(), 1.0f, 1e-5f);
  EXPECT_NEAR(white.y(), 0.5f, 1e-5f);
  EXPECT_NEAR(white.z(), 0.5f, 1e-5f);
  EXPECT_NEAR(black.x(), 0.0f, 1e-5f);

  // KHR_texture_transform offset by half a texture moves white onto black.
  json shifted = material;
  shifted["pbrMetallicRoughness"]["baseColorTexture"]["extensions"] = {{"KHR_texture_transform", {{"offset", {0.5, 0.0}}}}};
  const fs::path moved = testing::write_textured_quad(dir / "moved.gltf", shifted, json::array({{{"uri", "checker.png"}}}));
  const ImportedScene moved_scene = import_file(moved, kHere);
  EXPECT_NEAR(base_color_at(moved_scene.objects.at(0), 0, barycentric_for_uv(Vec2f(0.75f, 0.75f))).x(), 0.0f, 1e-5f);
  fs::remove_all(dir);
}

TEST(MaterialImport, AlphaModes) {
  const fs::path dir = testing::material_test_dir("alpha");
  auto alpha_of = [&](const json& material) {
    const fs::path file = testing::write_textured_quad(dir / "alpha.gltf", material);
    return base_color_at(import_file(file, kHere).objects.at(0), 0, Vec2f(0.2f, 0.2f)).w();
  };
  const json translucent = {{"pbrMetallicRoughness", {{"baseColorFactor", {1, 1, 1, 0.3}}}}};
  EXPECT_EQ(alpha_of(translucent), 1.0f);  // OPAQUE ignores alpha
  json blend = translucent;
  blend["alphaMode"] = "BLEND";
  EXPECT_NEAR(alpha_of(blend), 0.3f, 1e-6f);
  json mask = translucent;
  mask["alphaMode"] = "MASK";
  EXPECT_EQ(alpha_of(mask), 0.0f);  // 0.3 < the default cutoff 0.5
  mask["alphaCutoff"] = 0.25;
  EXPECT_EQ(alpha_of(mask), 1.0f);
  fs::remove_all(dir);
}

TEST(MaterialImport, AMissingTextureLeavesTheMaterialUntexturedAndSaysWhy) {
  const fs::path dir = testing::material_test_dir("missing");
  const json material = {{"pbrMetallicRoughness", {{"baseColorFactor", {0.2, 0.4, 0.6, 1}}, {"baseColorTexture", {{"index", 0}}}}}};
  const fs::path file = testing::write_textured_quad(dir / "missing.gltf", material, json::array({{{"uri", "nowhere.png"}}}));
  const ImportedScene scene = import_file(file, kHere);
  const Material& m = *scene.objects.at(0).material;
  ASSERT_TRUE(m.base_color_texture);
  EXPECT_FALSE(m.base_color_texture->image);
  EXPECT_FALSE(m.base_color_texture->problem.empty());
  EXPECT_NEAR(base_color_at(scene.objects.at(0), 0, Vec2f(0.2f, 0.2f)).z(), 0.6f, 1e-6f);
  fs::remove_all(dir);
}

TEST(MaterialImport, ObjMtlDiffuseColourAndTexture) {
  const fs::path dir = testing::material_test_dir("obj");
  testing::write_png(dir / "checker.png", 8, 8, 3, testing::checker_pixels(2, 4, {255, 255, 255}, {0, 0, 0}));
  std::ofstream(dir / "quad.mtl") << "newmtl Painted\nKd 0.2 0.4 0.6\nnewmtl Tiles\nKd 1 1 1\nmap_Kd checker.png\n";
  // Two quads: one painted, one tiled. OBJ texture coordinates have v up.
  std::ofstream(dir / "quad.obj") << "mtllib quad.mtl\n"
                                     "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n"
                                     "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\n"
                                     "o painted\nusemtl Painted\nf 1/1/1 2/2/1 3/3/1\n"
                                     "o tiled\nusemtl Tiles\nf 1/1/1 2/2/1 3/3/1\n";
  const ImportedScene scene = import_file(dir / "quad.obj", kHere);
  ASSERT_EQ(scene.objects.size(), 2u);
  const ObjectDesc* painted = nullptr;
  const ObjectDesc* tiled = nullptr;
  for (const ObjectDesc& object : scene.objects) (object.material && object.material->name == "Painted" ? painted : tiled) = &object;
  ASSERT_TRUE(painted && tiled && tiled->material);
  EXPECT_NEAR(base_color_at(*painted, 0, Vec2f(0.3f, 0.3f)).z(), 0.6f, 1e-6f);
  ASSERT_TRUE(tiled->material->base_color_texture && tiled->material->base_color_texture->image)
      << tiled->material->base_color_texture->problem;
  // Barycentric (b1, b2) on (v1, v2, v3) with vt (0,0), (1,0), (1,1): the file's uv = (b1 + b2, b2).
  // v up: the file's uv (0.75, 0.25) is the image's bottom-right cell (1, 1), white.
  EXPECT_NEAR(base_color_at(*tiled, 0, Vec2f(0.5f, 0.25f)).x(), 1.0f, 1e-5f);
  // The file's (0.75, 0.75) is the image's top-right cell (1, 0), black.
  EXPECT_NEAR(base_color_at(*tiled, 0, Vec2f(0.0f, 0.75f)).x(), 0.0f, 1e-5f);
  fs::remove_all(dir);
}

TEST(MaterialImport, PlyVertexColoursAreSrgbBytes) {
  const fs::path dir = testing::material_test_dir("ply");
  std::ofstream(dir / "scan.ply") << "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                     "property float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
                                     "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
                                     "0 0 0 188 0 255\n1 0 0 188 0 255\n0 1 0 188 0 255\n3 0 1 2\n";
  const ImportedScene scene = import_file(dir / "scan.ply", kHere);
  ASSERT_TRUE(scene.objects.at(0).material);
  const Vec4f color = base_color_at(scene.objects.at(0), 0, Vec2f(0.3f, 0.3f));
  EXPECT_NEAR(color.x(), 0.5029f, 2e-3f);
  EXPECT_NEAR(color.y(), 0.0f, 1e-6f);
  EXPECT_NEAR(color.z(), 1.0f, 1e-5f);
  fs::remove_all(dir);
}

TEST(MaterialImport, MeshFilesWithoutMaterialsHaveNone) {
  const fs::path dir = testing::material_test_dir("plain");
  std::ofstream(dir / "plain.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  EXPECT_FALSE(import_file(dir / "plain.obj", kHere).objects.at(0).material);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace limner
