// Renders whose values are known analytically, and determinism.
#include "render/renderer.h"
#include "support/test_scene.h"

#include <gtest/gtest.h>

#include <cmath>

namespace limner {
namespace {

using testing::scene_from_json;

// A unit sphere seen by an orthographic camera down −Z, lit by one
// directional light, Lambert only (k_specular 0), white diffuse colour in
// linear units, no ambient: the pixel at world (x, y) must be max(0, N·L)
// with N = (x, y, √(1 − x² − y²)).
const char* kLambertSphere = R"({
  "render": {"width": 96, "height": 96, "spp": 16, "filter": "box"},
  "camera": {"type": "orthographic", "height": 2.4, "position": [0, 0, 5], "look_at": [0, 0, 0]},
  "lights": [{"type": "directional", "direction": [-1, -1, -1], "intensity": 1}],
  "objects": [{"mesh": "builtin:sphere", "style": "lambert", "subdivision": 2}],
  "styles": {"lambert": {"look": "phong", "diffuse_color": [1, 1, 1], "k_diffuse": 1, "k_specular": 0}}
})";

TEST(Render, LambertSphereMatchesAnalyticValues) {
  const SceneDesc scene = scene_from_json(kLambertSphere);
  const RenderScene render_scene(scene);
  const ImageBuffer image = render_image(render_scene, RenderOptions{});
  const Vec3f L = Vec3f(1, 1, 1).normalized();
  const float pixel_size = 2.4f / 96.0f;
  int checked = 0;
  for (int py = 8; py < 96; py += 11)
    for (int px = 8; px < 96; px += 11) {
      const float x = (float(px) + 0.5f) * pixel_size - 1.2f;
      const float y = 1.2f - (float(py) + 0.5f) * pixel_size;
      const float r2 = x * x + y * y;
      if (r2 > 0.85f) continue;  // keep away from the silhouette
      const Vec3f N(x, y, std::sqrt(1.0f - r2));
      const float expected = std::max(0.0f, N.dot(L));
      EXPECT_NEAR(image.at(px, py, 0), expected, 0.02f) << "pixel " << px << "," << py;
      EXPECT_NEAR(image.at(px, py, 3), 1.0f, 1e-6f) << "pixel " << px << "," << py;
      ++checked;
    }
  EXPECT_GT(checked, 30);
  // Corners see no object: alpha 0.
  EXPECT_EQ(image.at(0, 0, 3), 0.0f);
  EXPECT_EQ(image.at(95, 95, 3), 0.0f);
}

TEST(Render, ShadowRaysDarkenOccludedPoints) {
  // A cube above a plane, lit along (−1, −1, 0)/√2 and seen from straight
  // above: the cube centred at (1.2, 1.5, 0) throws its shadow around
  // x = 1.2 − 1.5 = −0.3 on the plane, while the plane elsewhere gets N·L = 1/√2.
  const SceneDesc scene = scene_from_json(R"({
    "render": {"width": 64, "height": 64, "spp": 4},
    "camera": {"type": "orthographic", "height": 4, "position": [0, 10, 0.001], "look_at": [0, 0, 0], "up": [0, 0, -1]},
    "lights": [{"type": "directional", "direction": [-1, -1, 0]}],
    "objects": [{"mesh": "builtin:plane", "transform": {"scale": 2}, "style": "s"},
                {"mesh": "builtin:cube", "transform": {"translate": [1.2, 1.5, 0], "scale": 0.4}, "style": "s"}],
    "styles": {"s": {"look": "phong", "diffuse_color": [1, 1, 1], "k_diffuse": 1, "k_specular": 0}}
  })");
  const RenderScene render_scene(scene);
  const ImageBuffer image = render_image(render_scene, RenderOptions{});
  const Camera& camera = render_scene.camera();
  const auto in_shadow = camera.project(Vec3f(-0.3f, 0, 0));
  const auto in_light = camera.project(Vec3f(-1.5f, 0, 0.8f));
  ASSERT_TRUE(in_shadow && in_light);
  EXPECT_NEAR(image.at(int(in_shadow->x()), int(in_shadow->y()), 0), 0.0f, 0.02f);
  EXPECT_NEAR(image.at(int(in_light->x()), int(in_light->y()), 0), std::sqrt(0.5f), 0.02f);
}

// At 3 spp every pixel takes every sample; at 16 adaptive sampling's first
// pass decides which pixels get more (render/adaptive_sampling.h).
TEST(Render, IdenticalForAnyThreadCount) {
  for (const char* spp : {"render.spp=3", "render.spp=16"}) {
    const SceneDesc scene = scene_from_json(demo_scene_json(), {"render.width=80", "render.height=60", spp});
    const RenderScene render_scene(scene);
    RenderOptions options;
    options.aovs = {"N", "Z", "objectid"};
    options.threads = 1;
    const ImageBuffer one = render_image(render_scene, options);
    for (int threads : {2, 8}) {
      options.threads = threads;
      options.tile_size = threads == 8 ? 7 : 32;  // tile order and size must not matter either
      const ImageBuffer other = render_image(render_scene, options);
      ASSERT_EQ(one.data().size(), other.data().size());
      EXPECT_TRUE(one.data() == other.data()) << threads << " threads differ at " << spp;
    }
  }
}

TEST(Render, AovsLandInNamedChannels) {
  const SceneDesc scene = scene_from_json(kLambertSphere);
  const RenderScene render_scene(scene);
  RenderOptions options;
  options.aovs = {"N", "P", "Z", "objectid"};
  const ImageBuffer image = render_image(render_scene, options);
  const int nz = image.channel_index("N.Z"), pz = image.channel_index("P.Z"), z = image.channel_index("Z"),
            id = image.channel_index("objectid");
  ASSERT_GE(nz, 0);
  ASSERT_GE(pz, 0);
  ASSERT_GE(z, 0);
  ASSERT_GE(id, 0);
  // The centre pixel sees the sphere's front pole: N = +Z, P.z = 1, camera distance 5 − 1 = 4.
  EXPECT_NEAR(image.at(48, 48, nz), 1.0f, 0.01f);
  EXPECT_NEAR(image.at(48, 48, pz), 1.0f, 0.01f);
  EXPECT_NEAR(image.at(48, 48, z), 4.0f, 0.01f);
  EXPECT_EQ(image.at(48, 48, id), 1.0f);
  EXPECT_EQ(image.at(0, 0, id), 0.0f);
  EXPECT_THROW(check_aov_names(render_scene, {"normal"}, SourceLocation{"--aov normal"}), Error);
}

}  // namespace
}  // namespace limner
