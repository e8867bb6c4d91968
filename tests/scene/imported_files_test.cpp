// Imported mesh files kept in the caller's preparation cache
// (SceneLoadOptions::cache): loads with one cache import a file once, a
// changed file is imported again, and loads without one share nothing.
#include "scene/scene_loader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

namespace limner {
namespace {

namespace fs = std::filesystem;

PreparationKindStats imports_of(const PreparationCache& cache) {
  for (const PreparationKindStats& s : cache.stats())
    if (s.kind == "import") return s;
  return {};
}

fs::path write_quad(const fs::path& folder, float width) {
  const fs::path file = folder / "quad.obj";
  std::ofstream(file, std::ios::binary) << "v 0 0 0\nv " << width << " 0 0\nv " << width << " 1 0\nv 0 1 0\nf 1 2 3 4\n";
  return file;
}

TEST(ImportedFiles, OneCacheImportsAFileOnceUntilItChanges) {
  const fs::path folder = fs::temp_directory_path() / "limner_imported_files";
  fs::remove_all(folder);
  fs::create_directories(folder);
  const fs::path file = write_quad(folder, 2.0f);
  const std::shared_ptr<JsonDocument> base = read_scene_document(file);
  PreparationCache cache;
  SceneLoadOptions options;
  options.cache = &cache;
  const SceneDesc first = load_scene_document(std::make_shared<JsonDocument>(*base), {}, options);
  const SceneDesc second = load_scene_document(std::make_shared<JsonDocument>(*base), {}, options);
  EXPECT_EQ(first.objects.at(0).mesh.get(), second.objects.at(0).mesh.get());
  EXPECT_EQ(imports_of(cache).builds, 1u);
  EXPECT_GE(imports_of(cache).hits, 1u);
  // Without a cache: imported for that load alone.
  const SceneDesc alone = load_scene_document(std::make_shared<JsonDocument>(*base));
  EXPECT_NE(alone.objects.at(0).mesh.get(), first.objects.at(0).mesh.get());
  // Another size (and time) of the file: imported again.
  write_quad(folder, 30.0f);
  const SceneDesc changed = load_scene_document(std::make_shared<JsonDocument>(*base), {}, options);
  EXPECT_EQ(imports_of(cache).builds, 2u);
  float widest = 0.0f;
  for (const Vec3f& p : changed.objects.at(0).mesh->positions) widest = std::max(widest, p.x());
  EXPECT_FLOAT_EQ(widest, 30.0f);
  fs::remove_all(folder);
}

}  // namespace
}  // namespace limner
