// What a render prepares per mesh, kept in the caller's cache
// (render/prepared_meshes.h): one subdivision and one BVH per mesh content
// and level however many scenes are built from it, the same vertices as
// subdividing directly, found by content (an equal mesh elsewhere in memory),
// and a scene made without a cache sharing nothing with another.
#include "render/prepared_meshes.h"

#include "geometry/loop_subdivision.h"
#include "render/render_scene.h"
#include "scene/builtin_meshes.h"

#include "support/test_scene.h"
#include "support/preparation_stats.h"

#include <gtest/gtest.h>

namespace limner {
namespace {

PreparationKindStats stats_of(const PreparationCache& cache, const std::string& kind) {
  return testing::kind_stats(cache, kind);
}

TEST(PreparedMeshes, ASurfaceIsTheDirectSubdivisionMadeOnce) {
  PreparationCache cache;
  const auto control = std::make_shared<const TriangleMesh>(make_cube(1.0f));
  const ContentKey key = refined_surface_key(*control, 2);
  const auto first = prepared_refined_surface(cache, key, control, 2);
  const auto again = prepared_refined_surface(cache, key, control, 2);
  EXPECT_EQ(first.get(), again.get());
  const TriangleMesh direct = loop_subdivide(*control, 2);
  const auto mesh = first->mesh();
  ASSERT_EQ(mesh->positions.size(), direct.positions.size());
  ASSERT_EQ(mesh->triangles.size(), direct.triangles.size());
  for (size_t v = 0; v < direct.positions.size(); ++v) EXPECT_EQ(mesh->positions[v], direct.positions[v]) << v;
  EXPECT_EQ(stats_of(cache, "subdivision").builds, 1u);
  // Another level is another key; level 0 is the mesh itself.
  EXPECT_NE(refined_surface_key(*control, 1), key);
  const auto level0 = prepared_refined_surface(cache, refined_surface_key(*control, 0), control, 0);
  EXPECT_EQ(level0->mesh().get(), control.get());
}

TEST(PreparedMeshes, AnEqualMeshElsewhereFindsTheEntryAndAnotherDoesNot) {
  PreparationCache cache;
  const auto control = std::make_shared<const TriangleMesh>(make_cube(1.0f));
  const auto copy = std::make_shared<const TriangleMesh>(*control);
  TriangleMesh moved = *control;
  moved.positions[0].x() += 0.25f;
  EXPECT_EQ(refined_surface_key(*copy, 1), refined_surface_key(*control, 1));
  EXPECT_NE(refined_surface_key(moved, 1), refined_surface_key(*control, 1));
  TriangleMesh renamed = *control;
  renamed.name = "another name";
  EXPECT_EQ(refined_surface_key(renamed, 1), refined_surface_key(*control, 1));  // the name prepares nothing
  TriangleMesh coloured = *control;
  coloured.colors.assign(coloured.positions.size(), Vec4f(1, 0, 0, 1));
  EXPECT_NE(refined_surface_key(coloured, 1), refined_surface_key(*control, 1));  // colours are subdivided too
}

const char* kTwoTori = R"({"render": {"width": 8, "height": 8},
    "objects": [{"mesh": "builtin:torus", "subdivision": 1}, {"mesh": "builtin:torus", "subdivision": 1,
                 "transform": {"translate": [3, 0, 0]}}]})";

TEST(PreparedMeshes, ScenesBuiltAgainWithOneCacheReuseTheSubdivisionAndTheBvh) {
  PreparationCache cache;
  const TriangleMesh* traced = nullptr;
  for (int frame = 0; frame < 3; ++frame) {
    cache.begin_render();
    const SceneDesc scene = testing::scene_from_json(kTwoTori);
    RenderSceneOptions options;
    options.cache = &cache;
    const RenderScene render_scene(scene, options);
    if (!traced) traced = render_scene.objects()[0].prepared.render_mesh.get();
    EXPECT_EQ(render_scene.objects()[0].prepared.render_mesh.get(), traced) << frame;
    EXPECT_EQ(render_scene.objects()[1].prepared.render_mesh.get(), traced) << frame;
  }
  for (const char* kind : {"subdivision", "bvh"}) {
    const PreparationKindStats s = stats_of(cache, kind);
    EXPECT_EQ(s.builds, 1u) << kind;
    EXPECT_EQ(s.misses, 1u) << kind;
    EXPECT_EQ(s.hits, 2u) << kind;  // once per later scene: both objects share one key
    EXPECT_EQ(s.entries, 1u) << kind;
    EXPECT_GT(s.bytes, 0u) << kind;
  }
}

TEST(PreparedMeshes, ScenesWithoutACacheShareNothing) {
  const SceneDesc scene = testing::scene_from_json(kTwoTori);
  const RenderScene one(scene), two(scene);
  EXPECT_NE(&one.cache(), &two.cache());
  EXPECT_NE(one.objects()[0].prepared.render_mesh.get(), two.objects()[0].prepared.render_mesh.get());
  EXPECT_EQ(stats_of(two.cache(), "subdivision").hits, 0u);
  EXPECT_EQ(stats_of(two.cache(), "bvh").builds, 1u);
}

// Only a BVH no scene holds is refitted: two poses of one rest mesh in one
// frame get two, and the next frame refits those instead of building more.
TEST(PreparedMeshes, OnlyADeformingBvhNobodyTracesIsRefitted) {
  TriangleMesh triangle;
  triangle.positions = {Vec3f(0, 0, 0), Vec3f(1, 0, 0), Vec3f(0, 1, 0)};
  triangle.triangles = {Vec3i(0, 1, 2)};
  TriangleMesh moved = triangle;
  for (Vec3f& p : moved.positions) p.z() += 1.0f;
  PreparationCache cache;
  const ContentKey rest_key = refined_surface_key(triangle, 0);
  const auto pool = deforming_bvhs(cache, rest_key, triangle);
  EXPECT_EQ(deforming_bvhs(cache, rest_key, triangle).get(), pool.get());
  auto first = pool->take(triangle);
  auto second = pool->take(moved);
  EXPECT_NE(first.get(), second.get());
  EXPECT_EQ(pool->builds(), 2u);
  const EmbreeMeshScene* idle = second.get();
  second.reset();
  const auto third = pool->take(moved);
  EXPECT_EQ(third.get(), idle);
  EXPECT_EQ(pool->refits(), 1u);
  EXPECT_EQ(pool->builds(), 2u);
  EXPECT_EQ(pool->size(), 2u);
}

}  // namespace
}  // namespace limner
