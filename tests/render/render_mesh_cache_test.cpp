// The process-wide subdivision cache: one subdivision per (mesh, level) however
// many scenes are built, the same vertices as subdividing directly, no stale
// entry once a mesh is gone, and only the most recent idle subdivisions kept.
#include "render/render_mesh_cache.h"

#include "geometry/loop_subdivision.h"
#include "render/embree_mesh_cache.h"
#include "render/render_scene.h"
#include "scene/builtin_meshes.h"

#include "support/test_scene.h"

#include <gtest/gtest.h>

namespace limner {
namespace {

const RenderMeshCacheEntry* entry_for(const TriangleMesh* mesh, int level) {
  static std::vector<RenderMeshCacheEntry> entries;
  entries = render_mesh_cache_stats();
  for (const RenderMeshCacheEntry& entry : entries)
    if (entry.control == mesh && entry.level == level) return &entry;
  return nullptr;
}

TEST(RenderMeshCache, SubdividesOncePerMeshAndLevel) {
  clear_render_mesh_cache();
  const auto control = std::make_shared<const TriangleMesh>(make_cube(1.0f));
  const auto first = subdivided_render_mesh(control, 2);
  const auto again = subdivided_render_mesh(control, 2);
  EXPECT_EQ(first.get(), again.get());
  const TriangleMesh direct = loop_subdivide(*control, 2);
  ASSERT_EQ(first->positions.size(), direct.positions.size());
  ASSERT_EQ(first->triangles.size(), direct.triangles.size());
  for (size_t v = 0; v < direct.positions.size(); ++v) EXPECT_EQ(first->positions[v], direct.positions[v]) << v;
  const RenderMeshCacheEntry* entry = entry_for(control.get(), 2);
  ASSERT_NE(entry, nullptr);
  EXPECT_EQ(entry->subdivisions, 1u);
  EXPECT_EQ(entry->uses, 2u);
  // Another level is another entry; level 0 is the mesh itself.
  EXPECT_NE(subdivided_render_mesh(control, 1).get(), first.get());
  EXPECT_EQ(subdivided_render_mesh(control, 0).get(), control.get());
}

TEST(RenderMeshCache, ScenesBuiltAgainReuseTheSubdivision) {
  clear_render_mesh_cache();
  const char* text = R"({"render": {"width": 8, "height": 8},
    "objects": [{"mesh": "builtin:torus", "subdivision": 1}, {"mesh": "builtin:torus", "subdivision": 1,
                 "transform": {"translate": [3, 0, 0]}}]})";
  const TriangleMesh* traced = nullptr;
  for (int frame = 0; frame < 3; ++frame) {
    const SceneDesc scene = testing::scene_from_json(text);
    const RenderScene render_scene(scene);
    if (!traced) traced = render_scene.objects()[0].prepared.render_mesh.get();
    EXPECT_EQ(render_scene.objects()[0].prepared.render_mesh.get(), traced) << frame;
    EXPECT_EQ(render_scene.objects()[1].prepared.render_mesh.get(), traced) << frame;
  }
  const RenderMeshCacheEntry* entry = entry_for(builtin_mesh("torus", {}).get(), 1);
  ASSERT_NE(entry, nullptr);
  EXPECT_EQ(entry->subdivisions, 1u);
  EXPECT_EQ(entry->uses, 3u);  // once per scene build: both objects share one key
}

TEST(RenderMeshCache, MeshesNobodyHoldsAreDropped) {
  clear_render_mesh_cache();
  std::weak_ptr<const TriangleMesh> gone;
  {
    auto control = std::make_shared<const TriangleMesh>(make_cube(2.0f));
    gone = control;
    subdivided_render_mesh(control, 1);
  }
  EXPECT_FALSE(gone.expired());  // the cache still holds it…
  subdivided_render_mesh(std::make_shared<const TriangleMesh>(make_cube(3.0f)), 1);
  EXPECT_TRUE(gone.expired());   // …until the next entry is added
}

TEST(RenderMeshCache, OnlyTheMostRecentIdleSubdivisionsAreKept) {
  // Control meshes that stay alive (like the built-ins), each subdivided once
  // and let go: an artist trying one level after another.
  clear_render_mesh_cache();
  std::vector<std::shared_ptr<const TriangleMesh>> controls;
  std::vector<std::weak_ptr<const TriangleMesh>> subdivided;
  const size_t tried = kRenderMeshCacheCapacity + 3;
  for (size_t i = 0; i < tried; ++i) {
    controls.push_back(std::make_shared<const TriangleMesh>(make_cube(1.0f + float(i))));
    subdivided.push_back(subdivided_render_mesh(controls.back(), 1));
  }
  // The capacity's worth of idle ones are kept besides the one asked for last.
  for (size_t i = 0; i < tried; ++i)
    EXPECT_EQ(subdivided[i].expired(), i + kRenderMeshCacheCapacity + 1 < tried) << i;
  // Asked again, a dropped one is made again and a kept one is not.
  const auto oldest = subdivided_render_mesh(controls[0], 1);
  const auto newest = subdivided_render_mesh(controls[tried - 1], 1);
  EXPECT_EQ(entry_for(controls[0].get(), 1)->subdivisions, 2u);
  EXPECT_EQ(entry_for(controls[tried - 1].get(), 1)->subdivisions, 1u);
  EXPECT_EQ(newest.get(), subdivided[tried - 1].lock().get());
}

TEST(RenderMeshCache, SubdivisionsAScenesTracesAreNeverDropped) {
  clear_render_mesh_cache();
  const auto held_control = std::make_shared<const TriangleMesh>(make_cube(0.5f));
  const auto held = subdivided_render_mesh(held_control, 2);
  std::vector<std::shared_ptr<const TriangleMesh>> controls;
  for (size_t i = 0; i < 2 * kRenderMeshCacheCapacity; ++i) {
    controls.push_back(std::make_shared<const TriangleMesh>(make_cube(1.0f + float(i))));
    subdivided_render_mesh(controls.back(), 1);
  }
  EXPECT_EQ(subdivided_render_mesh(held_control, 2).get(), held.get());
  EXPECT_EQ(entry_for(held_control.get(), 2)->subdivisions, 1u);
}

TEST(RenderMeshCache, ADroppedSubdivisionTakesItsBvhWithIt) {
  clear_render_mesh_cache();
  clear_embree_mesh_cache();
  std::vector<std::shared_ptr<const TriangleMesh>> controls;
  std::weak_ptr<const EmbreeMeshScene> first_bvh;
  for (size_t i = 0; i < kRenderMeshCacheCapacity + 2; ++i) {
    controls.push_back(std::make_shared<const TriangleMesh>(make_cube(1.0f + float(i))));
    const auto bvh = cached_embree_mesh(subdivided_render_mesh(controls.back(), 1));
    if (i == 0) first_bvh = bvh;
  }
  EXPECT_TRUE(first_bvh.expired());
  EXPECT_LE(embree_mesh_cache_stats().meshes, kRenderMeshCacheCapacity + 1);
}

}  // namespace
}  // namespace limner
