// The render options the preview server relies on: another size and sample
// count than the scene's, cancelling between tiles, a paint layer alone.
#include "render/render_scene.h"
#include "render/renderer.h"
#include "scene/builtin_meshes.h"
#include "scene/scene_loader.h"
#include "support/test_scene.h"

#include <gtest/gtest.h>

#include <atomic>

namespace limner {
namespace {

const char* kScene = R"({
  "render": {"width": 48, "height": 36, "spp": 3, "paper": "#f0e8d8"},
  "camera": {"position": [0, 0, 4], "look_at": [0, 0, 0], "fov": 40},
  "objects": [{"mesh": "builtin:sphere", "style": "wash"}],
  "styles": {"wash": {"look": "watercolor", "layers": [
    {"kind": "diffuse", "paint": "hansa_yellow"}, {"kind": "unlit", "paint": "french_ultramarine"}]}}
})";

bool same_pixels(const ImageBuffer& a, const ImageBuffer& b) {
  return a.width() == b.width() && a.height() == b.height() && a.data() == b.data();
}

TEST(PreviewRenderOptions, ASizeAndSampleOverrideEqualsASceneOfThatSize) {
  const SceneDesc scene = testing::scene_from_json(kScene);
  const RenderScene render_scene(scene);
  RenderOptions options;
  options.width = 24;
  options.height = 18;
  options.spp = 2;
  const ImageBuffer overridden = render_image(render_scene, options);
  // The media effects' lengths (the paper's grain, edge widths) are pixels of
  // the scene's own size, so a preview shows the final picture's paper; a
  // scene of the smaller size has a finer paper. Without them the two agree.
  const SceneDesc flat = testing::scene_from_json(kScene, {"render.effects=false"});
  const RenderScene flat_scene(flat);
  const ImageBuffer flat_overridden = render_image(flat_scene, options);
  const SceneDesc smaller =
      testing::scene_from_json(kScene, {"render.width=24", "render.height=18", "render.spp=2", "render.effects=false"});
  const RenderScene smaller_scene(smaller);
  EXPECT_TRUE(same_pixels(flat_overridden, render_image(smaller_scene, RenderOptions{})));
  EXPECT_FALSE(same_pixels(overridden, flat_overridden));
  // Overrides equal to the scene's own settings change nothing.
  RenderOptions same;
  same.width = 48;
  same.height = 36;
  same.spp = 3;
  EXPECT_TRUE(same_pixels(render_image(render_scene, same), render_image(render_scene, RenderOptions{})));
}

// The render polls before each tile and before each of its pixels, 65 polls
// for a whole 8×8 tile: asked to stop at the 11th pixel of the third tile (one
// thread, which takes the top row's whole tiles first), it reports the two
// tiles before it and no more.
TEST(PreviewRenderOptions, CancellingStopsWithinATile) {
  const SceneDesc scene = testing::scene_from_json(kScene);
  const RenderScene render_scene(scene);
  RenderOptions options;
  options.tile_size = 8;  // 6 × 5 tiles
  options.threads = 1;
  std::atomic<int> polls{0};
  std::atomic<int64_t> pixels{0};
  options.cancelled = [&] { return ++polls > 2 * 65 + 1 + 10; };
  options.on_progress = [&](int64_t count) { pixels += count; };
  EXPECT_THROW(render_image(render_scene, options), RenderCancelled);
  EXPECT_EQ(pixels.load(), 2 * 8 * 8);
  options.cancelled = [] { return false; };
  EXPECT_NO_THROW(render_image(render_scene, options));
}

TEST(PreviewRenderOptions, ALayerAloneIsThatLayerOverThePaper) {
  // Only layer 1 in the scene itself against layer 1 alone by the option:
  // the same paint stack, so the same pixels.
  const SceneDesc scene = testing::scene_from_json(kScene);
  const RenderScene render_scene(scene);
  RenderOptions solo;
  solo.solo_layer = 1;
  const ImageBuffer alone = render_image(render_scene, solo);
  const std::string only_unlit = R"({
    "render": {"width": 48, "height": 36, "spp": 3, "paper": "#f0e8d8"},
    "camera": {"position": [0, 0, 4], "look_at": [0, 0, 0], "fov": 40},
    "objects": [{"mesh": "builtin:sphere", "style": "wash"}],
    "styles": {"wash": {"look": "watercolor", "layers": [
      {"kind": "unlit", "paint": "french_ultramarine", "texture": {"seed": 1}}]}}
  })";
  const SceneDesc unlit_scene = testing::scene_from_json(only_unlit);
  const RenderScene unlit_render(unlit_scene);
  EXPECT_TRUE(same_pixels(alone, render_image(unlit_render, RenderOptions{})));
  // A layer no stack has leaves bare paper wherever the sphere is.
  // (The paper's relief shades it: paper.shade.)
  RenderOptions missing;
  missing.solo_layer = 7;
  missing.aovs = {"paper.shade"};
  const ImageBuffer bare = render_image(render_scene, missing);
  const Rgb paper = scene.render.paper;
  const float* centre = bare.pixel(24, 18);
  const float shade = centre[bare.channel_index("paper.shade")];
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(centre[c], std::min(1.0f, paper[c] * shade), 1e-5f);
  EXPECT_NEAR(centre[3], 1.0f, 1e-6f);
  // The looks name their layers for the page.
  EXPECT_EQ(render_scene.looks().front()->layer_names().size(), 2u);
}

}  // namespace
}  // namespace limner
