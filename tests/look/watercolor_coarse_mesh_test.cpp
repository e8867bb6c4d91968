// Fast LIC must not show the mesh (issue 11): triangles too big for the
// noise (an edge longer than kLicPatchSpacing × noise_scale) get patches of
// exact-LIC texels (texture/lic_patches.h), so a 12-triangle cube's texture
// stays close to the exact method's, streaky rather than interpolated
// between 8 corners; on a mesh fine enough for the noise Fast LIC stays close
// to exact.
#include "look/surface_preparation.h"
#include "look/watercolor_parameters.h"
#include "render/renderer.h"
#include "support/test_scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace limner {
namespace {

using testing::scene_from_json;

// dicing_rate 0: the level asked, though a 64x64 image would need less (the mesh's triangles are what is tested).
std::string scene(const std::string& mesh, int subdivision, const std::string& method) {
  return R"({
    "render": {"width": 64, "height": 64, "spp": 1, "filter": "box", "filter_radius": 0.05, "dicing_rate": 0},
    "camera": {"type": "orthographic", "height": 3.2, "position": [3, 2.5, 4], "look_at": [0, 0, 0]},
    "lights": [{"type": "directional", "direction": [-1, -2, -1.5]}],
    "objects": [{"mesh": ")" + mesh + R"(", "subdivision": )" + std::to_string(subdivision) + R"(, "style": "wc"}],
    "styles": {"wc": {"look": "watercolor", "layers": [
      {"kind": "diffuse", "texture": {"strength": 1, "method": ")" + method + R"("}}]}}
  })";
}

ImageBuffer texture_aov(const std::string& mesh, int subdivision, const std::string& method, int threads = 0) {
  const SceneDesc desc = scene_from_json(scene(mesh, subdivision, method));  // RenderScene keeps a reference
  const RenderScene render_scene(desc);
  RenderOptions options;
  options.aovs = {"layer0.texture", "objectid"};
  options.threads = threads;
  return render_image(render_scene, options);
}

struct Comparison {
  int pixels = 0;
  double mean_difference = 0.0, max_difference = 0.0, rms_difference = 0.0;
  double deviation = 0.0;  // of the exact texture: it has structure
};

Comparison compare(const ImageBuffer& fast, const ImageBuffer& exact) {
  const int texture = exact.channel_index("layer0.texture"), id = exact.channel_index("objectid");
  Comparison c;
  double sum = 0.0, sum_squares = 0.0;
  for (int y = 0; y < exact.height(); ++y)
    for (int x = 0; x < exact.width(); ++x) {
      if (exact.at(x, y, id) == 0.0f) continue;
      const double e = exact.at(x, y, texture), f = fast.at(x, y, texture);
      ++c.pixels;
      c.mean_difference += std::abs(f - e);
      c.max_difference = std::max(c.max_difference, std::abs(f - e));
      c.rms_difference += (f - e) * (f - e);
      sum += e;
      sum_squares += e * e;
    }
  if (c.pixels > 0) {
    c.mean_difference /= c.pixels;
    c.rms_difference = std::sqrt(c.rms_difference / c.pixels);
    const double mean = sum / c.pixels;
    c.deviation = std::sqrt(std::max(0.0, sum_squares / c.pixels - mean * mean));
  }
  return c;
}

TEST(WatercolorCoarseMesh, TwelveTriangleCubeGetsTheExactTexture) {
  const Comparison c = compare(texture_aov("builtin:cube", 0, "fast"), texture_aov("builtin:cube", 0, "exact"));
  ASSERT_GT(c.pixels, 1000);
  // Interpolating 4 corner values per face would give smooth ramps; the
  // exact wash has the noise's streaks, and the patches follow them: their
  // RMSE from the exact texture is a fraction of its deviation (0.022 against
  // 0.16, 0.14 σ, when written: texels 0.3 to 0.45 noise scales apart, as fine
  // as the triangles whose vertex values alone serve).
  EXPECT_GT(c.deviation, 0.03);
  EXPECT_GT(c.max_difference, 0.0);  // the patches really ran
  EXPECT_LT(c.rms_difference, 0.2 * c.deviation) << "RMSE " << c.rms_difference << ", deviation " << c.deviation;
}

TEST(WatercolorCoarseMesh, PatchesGiveTheSameImageForAnyThreadCount) {
  // The patches are filled by whichever thread meets a triangle first; each
  // RenderScene here has a cache of its own, so every render fills its own.
  std::vector<std::vector<float>> textures;
  for (int threads : {1, 2, 3}) {
    const ImageBuffer image = texture_aov("builtin:cube", 0, "fast", threads);
    const int channel = image.channel_index("layer0.texture");
    std::vector<float>& values = textures.emplace_back();
    for (int y = 0; y < image.height(); ++y)
      for (int x = 0; x < image.width(); ++x) values.push_back(image.at(x, y, channel));
  }
  EXPECT_EQ(textures[0], textures[1]);
  EXPECT_EQ(textures[0], textures[2]);
}

TEST(WatercolorCoarseMesh, FineMeshKeepsFastLicCloseToExact) {
  // The plane (2 × 2, 16 × 16 cells) subdivided 3 times: edges of 0.016 to
  // 0.022 against a noise scale of 0.06 × 1.41: every triangle takes Fast LIC.
  const Comparison c = compare(texture_aov("builtin:plane", 3, "fast"), texture_aov("builtin:plane", 3, "exact"));
  ASSERT_GT(c.pixels, 500);
  EXPECT_GT(c.max_difference, 0.0);  // Fast LIC really ran
  EXPECT_LT(c.mean_difference, 0.02);
  EXPECT_GT(c.deviation, 0.03);
}

}  // namespace
}  // namespace limner
