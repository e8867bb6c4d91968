// The per-mesh preparation of the watercolor look: vertex-for-vertex
// agreement with the mesh the renderer traces, a consistent orientation,
// and the render's cache (prepared once, reused by re-renders and by other
// looks, prepared again only when a parameter declared prepared() changes).
#include "geometry/curvature.h"
#include "geometry/loop_subdivision.h"
#include "look/surface_preparation.h"
#include "look/watercolor_look.h"
#include "render/render_scene.h"
#include "render/renderer.h"
#include "scene/builtin_meshes.h"
#include "support/test_scene.h"
#include "support/preparation_stats.h"

#include <gtest/gtest.h>

#include <tbb/task_arena.h>

#include <cstring>

namespace limner {
namespace {

using testing::scene_from_json;

PreparationKindStats stats_of(const PreparationCache& cache, const std::string& kind) {
  return testing::kind_stats(cache, kind);
}

TEST(WatercolorPreparation, SurfaceIsVertexForVertexTheTracedSubdividedMesh) {
  const auto teapot = builtin_mesh("teapot", {});
  const TriangleMesh traced = loop_subdivide(*teapot, 1);
  const auto surface = prepare_surface(*teapot, 1, OrientationOptions{});
  ASSERT_EQ(surface->mesh().vertex_count(), traced.vertex_count());
  ASSERT_EQ(surface->mesh().triangle_count(), traced.triangle_count());
  for (size_t v = 0; v < traced.vertex_count(); ++v)
    ASSERT_TRUE(surface->mesh().positions[v] == traced.positions[v]) << "vertex " << v;
  for (size_t t = 0; t < traced.triangle_count(); ++t)
    ASSERT_TRUE(surface->mesh().triangles[t] == traced.triangles[t]) << "triangle " << t;
}

// One owner of the refined surface (issue 10): the watercolor look paints
// the very mesh the renderer traces, and its curvature, made from the
// refinement that made that mesh, is subdivide_with_curvature's.
TEST(WatercolorPreparation, TheLookPaintsTheMeshTheRendererTraces) {
  const SceneDesc scene = scene_from_json(R"({"render": {"width": 8, "height": 8},
    "objects": [{"mesh": "builtin:teapot", "subdivision": 1, "style": "w"}],
    "styles": {"w": {"look": "watercolor"}}})");
  const RenderScene render_scene(scene);
  const auto* look = dynamic_cast<const WatercolorLook*>(render_scene.objects()[0].look);
  ASSERT_NE(look, nullptr);
  const auto surface = look->surface(0);
  ASSERT_NE(surface, nullptr);
  EXPECT_EQ(&surface->mesh(), render_scene.objects()[0].prepared.render_mesh.get());
  EXPECT_EQ(&surface->refined(), render_scene.objects()[0].prepared.paint_surface.get());
  const SubdividedSurface direct = subdivide_with_curvature(*builtin_mesh("teapot", {}), 1);
  ASSERT_EQ(surface->curvature().k1.size(), direct.curvature.k1.size());
  EXPECT_TRUE(surface->curvature().k1 == direct.curvature.k1);
  EXPECT_TRUE(surface->curvature().k2 == direct.curvature.k2);
  EXPECT_TRUE(surface->curvature().d1 == direct.curvature.d1);
  const std::vector<PreparationKindStats> stats = render_scene.cache().stats();
  ASSERT_FALSE(stats.empty());
  EXPECT_EQ(stats[0].kind, "subdivision");
  EXPECT_EQ(stats[0].builds, 1u);
}

TEST(WatercolorPreparation, DirectionsAreOrientedUnitTangentsAndPerpendicular) {
  const auto torus = builtin_mesh("torus", {});
  const auto surface = prepare_surface(*torus, 1, OrientationOptions{});
  const auto& d1 = surface->direction(PrincipalDirection::Max);
  const auto& d2 = surface->direction(PrincipalDirection::Min);
  const auto& normals = surface->curvature().normals;
  for (size_t v = 0; v < d1.size(); ++v) {
    ASSERT_NEAR(d1[v].norm(), 1.0f, 1e-4f);
    ASSERT_NEAR(d2[v].norm(), 1.0f, 1e-4f);
    ASSERT_NEAR(d1[v].dot(normals[v]), 0.0f, 1e-4f);
    ASSERT_NEAR(d1[v].dot(d2[v]), 0.0f, 1e-4f);
  }
  // No flips across edges: the torus has no umbilics, so every edge agrees.
  int flipped = 0;
  for (const MeshEdge& edge : surface->adjacency().edges) {
    flipped += d1[edge.v0].dot(d1[edge.v1]) < 0.0f;
    flipped += d2[edge.v0].dot(d2[edge.v1]) < 0.0f;
  }
  EXPECT_EQ(flipped, 0);
}

const char* kTwoStyles = R"({
  "render": {"width": 16, "height": 16, "spp": 1},
  "objects": [{"mesh": "builtin:teapot", "style": "a", "subdivision": 1},
              {"mesh": "builtin:teapot", "style": "b", "subdivision": 1, "transform": {"translate": [2, 0, 0]}}],
  "styles": {"a": {"look": "watercolor", "layers": [{"kind": "diffuse", "texture": {"seed": 4}}]},
             "b": {"look": "watercolor", "layers": [{"kind": "unlit", "paint": "cerulean_blue",
                                                     "texture": {"seed": 4, "strength": 0.9}}]}}
})";

TEST(WatercolorPreparation, ReRendersAndOtherStylesReuseSurfacesAndTextures) {
  PreparationCache cache;
  RenderSceneOptions options;
  options.cache = &cache;
  const SceneDesc scene = scene_from_json(kTwoStyles);
  const RenderScene first(scene, options);
  EXPECT_EQ(stats_of(cache, "surface").builds, 1u);  // two objects, one mesh
  // Same noise, gain and LIC in both styles (strength and paint differ): one set of textures.
  EXPECT_EQ(stats_of(cache, "lic textures").builds, 1u);
  const auto* a = dynamic_cast<const WatercolorLook*>(first.objects()[0].look);
  const auto* b = dynamic_cast<const WatercolorLook*>(first.objects()[1].look);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->surface(0), b->surface(1));

  // The scene loaded again (a new document, new RenderScene): nothing is prepared twice.
  cache.begin_render();
  const SceneDesc reloaded = scene_from_json(kTwoStyles, {"render.width=32"});
  const RenderScene second(reloaded, options);
  EXPECT_EQ(stats_of(cache, "surface").builds, 1u);
  EXPECT_EQ(stats_of(cache, "lic textures").builds, 1u);
  EXPECT_EQ(dynamic_cast<const WatercolorLook*>(second.objects()[0].look)->surface(0), a->surface(0));
}

// The keys read the tables: an orientation key (declared prepared()) makes a
// new surface, a texture key a new texture, a colour nothing.
TEST(WatercolorPreparation, APreparedParameterPreparesAgainAndAColourDoesNot) {
  PreparationCache cache;
  auto builds_after = [&](const std::vector<std::string>& overrides) {
    cache.begin_render();
    const SceneDesc scene = scene_from_json(kTwoStyles, overrides);
    RenderSceneOptions options;
    options.cache = &cache;
    const RenderScene render_scene(scene, options);
    return std::make_pair(stats_of(cache, "surface").builds, stats_of(cache, "lic textures").builds);
  };
  using Builds = std::pair<uint64_t, uint64_t>;
  EXPECT_EQ(builds_after({}), Builds(1, 1));
  EXPECT_EQ(builds_after({"styles.a.layers.0.paint=\"cerulean_blue\""}), Builds(1, 1));
  EXPECT_EQ(builds_after({"styles.a.orientation={\"seeds\": 8}"}), Builds(1, 1));  // the default, written out
  EXPECT_EQ(builds_after({"styles.a.orientation={\"seeds\": 9}"}), Builds(2, 2));
  EXPECT_EQ(builds_after({"styles.a.layers.0.texture.length=0.4"}), Builds(2, 3));
}

TEST(WatercolorPreparation, FastTextureMatchesExactLicAtTheVertices) {
  const auto torus = builtin_mesh("torus", {});
  const auto surface = prepare_surface(*torus, 1, OrientationOptions{});
  LicTextureKey key;
  key.follow = PrincipalDirection::Min;
  key.noise.noise_scale = 0.15f;
  key.lic.length = 0.4f;
  const std::vector<LicTextureKey> keys = {key};
  const auto texture = surface->lic_textures(keys)[0];
  const ScalarField3D field = lic_source_field(key);
  const SurfaceStreamlines& streamlines = surface->streamlines(PrincipalDirection::Min);
  double total = 0;
  int count = 0;
  for (size_t v = 0; v < surface->mesh().vertex_count(); v += 37, ++count) {
    const float exact = lic_at_point(streamlines, streamlines.vertex_location(int(v)), field, key.lic);
    total += std::abs(exact - texture->vertex_values()[v]);
  }
  EXPECT_LT(total / count, 0.01) << "mean |fast − exact| over " << count << " vertices";
}

TEST(WatercolorPreparation, PreparationIsIndependentOfTheThreadCount) {
  // Prepared from scratch on 1 and on 4 threads, rendered on 1: identical bytes.
  const SceneDesc scene = scene_from_json(kTwoStyles, {"render.width=40", "render.height=30"});
  RenderOptions options;
  options.threads = 1;
  options.aovs = {"layer0.texture", "dir1", "k1"};
  std::vector<ImageBuffer> images;
  for (int threads : {1, 4}) {
    tbb::task_arena arena(threads);
    arena.execute([&] {
      const RenderScene render_scene(scene);  // its own cache: prepared from scratch
      EXPECT_EQ(stats_of(render_scene.cache(), "surface").builds, 1u);
      images.push_back(render_image(render_scene, options));
    });
  }
  ASSERT_EQ(images[0].data().size(), images[1].data().size());
  EXPECT_TRUE(images[0].data() == images[1].data());
}

}  // namespace
}  // namespace limner
