// A skinned mesh's BVH is refitted frame to frame (render/prepared_meshes.h),
// not rebuilt; what the rays hit must not depend on that: a frame rendered
// after the BVH was refitted through the frames before it is the same image,
// byte for byte, as the same frame rendered from a BVH built for it alone,
// with 1 thread and with 2. And no pose rebuilds the rest pose's paint.
#include "look/surface_preparation.h"
#include "render/prepared_meshes.h"
#include "render/renderer.h"
#include "scene/scene_loader.h"
#include "support/skinned_tube.h"

#include <gtest/gtest.h>

#include <unistd.h>

namespace limner {
namespace {

std::filesystem::path tube_file() {
  const auto folder = std::filesystem::temp_directory_path() / ("limner_deforming_bvh_" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  return testing::write_tube(folder / "tube.gltf", 41, 24, true);
}

const std::vector<std::string> kOverrides = {"render.width=96", "render.height=72", "render.spp=2",
                                             "camera={\"position\": [3, 2.5, 6], \"look_at\": [0, 2, 0]}"};

RenderSceneOptions scene_options(PreparationCache& cache) {
  RenderSceneOptions options;
  options.look_override = "watercolor";
  options.cache = &cache;
  return options;
}

ImageBuffer render_frame(const std::shared_ptr<JsonDocument>& base, int frame, int threads, PreparationCache& cache) {
  const SceneDesc scene = load_scene_document(std::make_shared<JsonDocument>(*base), kOverrides, double(frame));
  cache.begin_render();
  const RenderScene render_scene(scene, scene_options(cache));
  RenderOptions options;
  options.threads = threads;
  return render_image(render_scene, options);
}

bool same_bytes(const ImageBuffer& a, const ImageBuffer& b) {
  return a.width() == b.width() && a.height() == b.height() && a.channel_names() == b.channel_names() && a.data() == b.data();
}

// The pool of BVHs the tube's poses are refitted in, as the cache holds it.
std::shared_ptr<const DeformingBvhs> tube_bvhs(const std::shared_ptr<JsonDocument>& base, PreparationCache& cache) {
  const SceneDesc scene = load_scene_document(std::make_shared<JsonDocument>(*base), kOverrides, 1.0);
  const ObjectDesc& tube = scene.objects.at(0);
  const int level = RenderScene::subdivision_levels(scene, scene_options(cache)).at(0);
  EXPECT_NE(tube.rest_mesh, nullptr);
  return deforming_bvhs(cache, refined_surface_key(*tube.rest_mesh, level), *tube.rest_mesh);
}

TEST(DeformingBvh, ARefittedFrameIsTheImageOfAFreshBuild) {
  const std::shared_ptr<JsonDocument> base = read_scene_document(tube_file());
  PreparationCache alone;
  const ImageBuffer fresh = render_frame(base, 12, 2, alone);
  EXPECT_EQ(tube_bvhs(base, alone)->refits(), 0u);

  PreparationCache cache;
  render_frame(base, 1, 2, cache);
  // The paint is the rest pose's: no pose makes new LIC textures (their scale
  // is the rest mesh's size, not the posed mesh's).
  auto lic_builds = [&cache] {
    for (const PreparationKindStats& s : cache.stats())
      if (s.kind == "lic textures") return s.builds;
    return uint64_t(0);
  };
  const uint64_t textures = lic_builds();
  EXPECT_GT(textures, 0u);
  for (int frame = 2; frame < 12; ++frame) render_frame(base, frame, 2, cache);
  EXPECT_EQ(lic_builds(), textures);
  const std::shared_ptr<const DeformingBvhs> bvhs = tube_bvhs(base, cache);
  EXPECT_EQ(bvhs->refits(), 10u);  // frames 2–11 refitted frame 1's BVH
  const ImageBuffer refitted = render_frame(base, 12, 2, cache);
  EXPECT_EQ(bvhs->refits(), 11u);
  EXPECT_EQ(bvhs->builds(), 1u);
  EXPECT_TRUE(same_bytes(fresh, refitted));
  EXPECT_TRUE(same_bytes(fresh, render_frame(base, 12, 1, cache)));
  // The pose matters: another frame is another image (the tube bends).
  EXPECT_FALSE(same_bytes(fresh, render_frame(base, 30, 2, cache)));
}

}  // namespace
}  // namespace limner
