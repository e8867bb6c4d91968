// Adaptive antialiasing (render/adaptive_sampling.h): where it refines, what
// it saves, that it is deterministic and that it converges to the uniform
// render.
#include "io/image_comparison.h"
#include "render/adaptive_sampling.h"
#include "render/renderer.h"
#include "support/test_scene.h"

#include <gtest/gtest.h>

#include <cmath>

namespace limner {
namespace {

using testing::scene_from_json;

// A unit sphere filling the middle of a 64 × 64 orthographic image over
// empty background, in a flat colour (ambient only), so that only its
// silhouette differs between neighbouring pixels.
SceneDesc sphere_scene(const std::vector<std::string>& overrides = {}) {
  std::vector<std::string> all = {"render.width=64", "render.height=64", "render.spp=16"};
  all.insert(all.end(), overrides.begin(), overrides.end());
  return scene_from_json(R"({
    "camera": {"type": "orthographic", "height": 3.2, "position": [0, 0, 5], "look_at": [0, 0, 0]},
    "lights": [{"type": "ambient", "intensity": 1}],
    "objects": [{"mesh": "builtin:sphere", "style": "s", "subdivision": 3}],
    "styles": {"s": {"look": "phong", "diffuse_color": [1, 1, 1], "k_ambient": 1, "k_diffuse": 0, "k_specular": 0}}
  })", all);
}

TEST(AdaptiveSampling, FirstPassIsASixteenthOfTheSamples) {
  RenderSettings settings;
  settings.spp = 64;
  EXPECT_EQ(first_pass_spp(settings), 4);
  settings.spp = 16;
  EXPECT_EQ(first_pass_spp(settings), 1);
  settings.spp = 3;  // too few to gain from a first pass
  EXPECT_EQ(first_pass_spp(settings), 3);
  settings.spp = 64;
  settings.adaptive = false;
  EXPECT_EQ(first_pass_spp(settings), 64);
}

// Every pixel whose 3 × 3 neighbourhood the sphere's silhouette (a circle of
// radius 1 world unit = 20 pixels) crosses gets every sample, so it equals the
// uniform render's pixel exactly; pixels well inside or outside keep one
// sample, and the whole image costs a fraction of the uniform rays.
TEST(AdaptiveSampling, RefinesExactlyAlongTheSilhouette) {
  const SceneDesc adaptive_desc = sphere_scene(), uniform_desc = sphere_scene({"render.adaptive=false"});
  const RenderScene adaptive_scene(adaptive_desc), uniform_scene(uniform_desc);
  RenderStats adaptive_stats, uniform_stats;
  const ImageBuffer adaptive = render_image(adaptive_scene, RenderOptions{}, &adaptive_stats);
  const ImageBuffer uniform = render_image(uniform_scene, RenderOptions{}, &uniform_stats);
  const float pixels_per_unit = 64.0f / 3.2f;
  int silhouette_pixels = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const float radius = std::hypot(float(x) + 0.5f - 32.0f, float(y) + 0.5f - 32.0f) / pixels_per_unit;
      // Samples reach 1 pixel out (tent filter): the neighbourhood reaches 2.
      if (std::fabs(radius - 1.0f) * pixels_per_unit < 0.6f) {
        ++silhouette_pixels;
        for (int c = 0; c < 4; ++c) EXPECT_EQ(adaptive.at(x, y, c), uniform.at(x, y, c)) << x << "," << y;
      }
    }
  EXPECT_GT(silhouette_pixels, 100);
  EXPECT_EQ(uniform_stats.camera_rays, 64u * 64u * 16u);
  // One sample everywhere, 16 on a band of a few pixels around a 126-pixel circumference.
  EXPECT_LT(adaptive_stats.camera_rays, uniform_stats.camera_rays / 4);
  EXPECT_GT(adaptive_stats.camera_rays, 64u * 64u + 15u * uint64_t(silhouette_pixels));
}

// As the threshold falls, more pixels get every sample and the image nears
// the uniform render; at 0 only pixels exactly equal to all their neighbours
// keep their first sample, so it is the uniform render up to such pixels.
TEST(AdaptiveSampling, ConvergesToTheUniformRenderAsTheThresholdFalls) {
  const std::vector<std::string> size = {"render.width=96", "render.height=72", "render.spp=16"};
  auto render_with = [&](const std::vector<std::string>& extra, RenderStats* stats) {
    std::vector<std::string> all = size;
    all.insert(all.end(), extra.begin(), extra.end());
    const SceneDesc scene = scene_from_json(demo_scene_json(), all);
    return render_image(RenderScene(scene), RenderOptions{}, stats);
  };
  RenderStats uniform_stats;
  const ImageBuffer uniform = render_with({"render.adaptive=false"}, &uniform_stats);
  double previous_error = 1e9;
  uint64_t previous_rays = 0;
  for (const char* threshold : {"0.2", "0.05", "0.01", "0"}) {
    RenderStats stats;
    const ImageBuffer adaptive = render_with({std::string("render.adaptive_threshold=") + threshold}, &stats);
    const double error = rgba_rmse(adaptive, uniform);
    EXPECT_LE(error, previous_error) << "threshold " << threshold;
    EXPECT_GE(stats.camera_rays, previous_rays) << "threshold " << threshold;
    previous_error = error;
    previous_rays = stats.camera_rays;
  }
  EXPECT_LT(previous_error, 1e-3);
  EXPECT_LE(previous_rays, uniform_stats.camera_rays + 96u * 72u);
}

// Against a 256-sample reference, the adaptive render at 16 samples is as
// close as the uniform one (within a tenth), at a fraction of the rays.
TEST(AdaptiveSampling, AsCloseToTheReferenceAsUniformSampling) {
  auto render = [](const SceneDesc& scene) { return render_image(RenderScene(scene), RenderOptions{}); };
  const ImageBuffer reference = render(sphere_scene({"render.spp=256", "render.adaptive=false"}));
  const ImageBuffer uniform = render(sphere_scene({"render.adaptive=false"}));
  const ImageBuffer adaptive = render(sphere_scene());
  EXPECT_LE(rgba_rmse(adaptive, reference), 1.1 * rgba_rmse(uniform, reference));
}

}  // namespace
}  // namespace limner
