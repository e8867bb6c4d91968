// Ctrl+C while a large model loads: the importers poll the process-wide stop
// request (core/stop_request.h) between nodes, primitives and textures, and
// Assimp's progress callback asks it too, so the load throws StopRequested
// (exit 130 in the app, nothing written) instead of running to its end; once
// the request is cleared the same file imports.
#include "core/stop_request.h"
#include "material/texture_image.h"
#include "scene/importer.h"
#include "support/gltf_builder.h"
#include "support/image_files.h"
#include "support/temp_folder.h"

#include <gtest/gtest.h>

#include <signal.h>

namespace limner {
namespace {

using testing::TempFolder;

class ImportStop : public ::testing::Test {
 protected:
  void SetUp() override { clear_stop_request(); }
  void TearDown() override { clear_stop_request(); }
};

std::filesystem::path write_triangle_gltf(const std::filesystem::path& file) {
  testing::GltfBuilder gltf;
  const int positions = gltf.add_vec3({0, 0, 0, 1, 0, 0, 0, 1, 0});
  const int mesh = gltf.add_mesh("triangle", {{"attributes", {{"POSITION", positions}}}});
  gltf.set_scene({gltf.add_node({{"mesh", mesh}})});
  return gltf.write_gltf(file);
}

TEST_F(ImportStop, AGltfImportStopsWhenAskedAndImportsOnceCleared) {
  const TempFolder folder("limner-import-stop");
  const std::filesystem::path file = write_triangle_gltf(folder / "triangle.gltf");
  request_stop(SIGINT);
  EXPECT_THROW(import_gltf(file, SourceLocation{"triangle.gltf"}), StopRequested);
  clear_stop_request();
  const ImportedScene imported = import_gltf(file, SourceLocation{"triangle.gltf"});
  ASSERT_EQ(imported.objects.size(), 1u);
  EXPECT_EQ(imported.objects[0].mesh->triangles.size(), 1u);
}

TEST_F(ImportStop, AnAssimpImportStopsWhenAskedAndImportsOnceCleared) {
  const TempFolder folder("limner-import-stop");
  const std::filesystem::path file = folder.write("quad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
  request_stop(SIGTERM);
  EXPECT_THROW(import_mesh_file(file, SourceLocation{"quad.obj"}), StopRequested);
  clear_stop_request();
  const ImportedScene imported = import_mesh_file(file, SourceLocation{"quad.obj"});
  ASSERT_EQ(imported.objects.size(), 1u);
  EXPECT_EQ(imported.objects[0].mesh->triangles.size(), 2u);
}

TEST_F(ImportStop, ATextureDecodeStopsWhenAsked) {
  const TempFolder folder("limner-import-stop");
  const std::vector<std::uint8_t> pixels(4 * 4 * 3, 200);
  ASSERT_TRUE(testing::write_png_file(folder / "texture.png", 4, 4, 3, pixels));
  request_stop(SIGINT);
  EXPECT_THROW(read_texture_image(folder / "texture.png", SourceLocation{"texture.png"}), StopRequested);
  clear_stop_request();
  EXPECT_EQ(read_texture_image(folder / "texture.png", SourceLocation{"texture.png"})->width(), 4);
}

}  // namespace
}  // namespace limner
