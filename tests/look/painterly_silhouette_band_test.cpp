// Painterly's bare rim and outline only near a silhouette (issue 11): a cube's
// faces and a ground plane seen at grazing angles are flat, so however far
// their normals turn from the viewer no point of them is within the band of a
// silhouette and every pixel they cover is painted; a sphere, where V·N falls
// to 0 at the silhouette, keeps its bare rim, and a band set narrower than the
// rim cuts the rim to its width (distance to the silhouette ≈ R·cot θ on a
// sphere of radius R at angle θ between V and N).
#include "render/renderer.h"
#include "support/test_scene.h"

#include <gtest/gtest.h>

#include <cmath>

namespace limner {
namespace {

using testing::scene_from_json;

constexpr int kSize = 96;

// Orthographic, 10° above the horizon and 20° round: the cube's top face is
// seen at 80° from its normal, its right face at 70°, the ground at 80°.
std::string grazing_scene(const std::string& style) {
  const float elevation = radians(10.0f), azimuth = radians(20.0f);
  const Vec3f eye = 6.0f * Vec3f(std::sin(azimuth) * std::cos(elevation), std::sin(elevation),
                                 std::cos(azimuth) * std::cos(elevation));
  return R"({
    "render": {"width": 96, "height": 96, "spp": 1, "filter": "box", "filter_radius": 0.05},
    "camera": {"type": "orthographic", "height": 4, "position": [)" +
         std::to_string(eye.x()) + ", " + std::to_string(eye.y()) + ", " + std::to_string(eye.z()) +
         R"(], "look_at": [0, 0, 0]},
    "lights": [{"type": "directional", "direction": [-1, -1, -1]}, {"type": "ambient", "intensity": 0.2}],
    "objects": [{"name": "box", "mesh": "builtin:cube", "style": "paint"},
                {"name": "ground", "mesh": "builtin:plane", "style": "paint",
                 "transform": {"translate": [0, -0.75, 0], "scale": 4}}],
    "styles": {"paint": )" + style + R"(}
  })";
}

TEST(PainterlySilhouetteBand, CubeAndGroundAtGrazingAnglesArePaintedEverywhere) {
  const SceneDesc desc = scene_from_json(grazing_scene(R"({"look": "painterly", "uv": {"projection": "box"}})"));
  const RenderScene scene(desc);  // keeps a reference to desc
  RenderOptions options;
  options.aovs = {"objectid", "N"};
  const ImageBuffer image = render_image(scene, options);
  const int id = image.channel_index("objectid"), ny = image.channel_index("N.Y");
  int box_top = 0, ground = 0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const float object = image.at(x, y, id);
      if (object == 0.0f) continue;
      EXPECT_EQ(image.at(x, y, 3), 1.0f) << "hole at pixel " << x << "," << y << " (object " << object << ")";
      if (object == 1.0f && image.at(x, y, ny) > 0.99f) ++box_top;
      if (object == 2.0f) ++ground;
    }
  EXPECT_GT(box_top, 100);  // the grazing top face is in view
  EXPECT_GT(ground, 1000);
}

TEST(PainterlySilhouetteBand, ASphereKeepsItsRimAndANarrowBandBoundsIt) {
  auto bare_fraction = [](const std::string& band, float r_low, float r_high) {
    const std::string text = R"({
      "render": {"width": 96, "height": 96, "spp": 1, "filter": "box", "filter_radius": 0.05, "background_alpha": 0},
      "camera": {"type": "orthographic", "height": 2.4, "position": [0, 0, 5], "look_at": [0, 0, 0]},
      "lights": [{"type": "directional", "direction": [-1, -1, -1]}],
      "objects": [{"mesh": "builtin:sphere", "style": "paint"}],
      "styles": {"paint": {"look": "painterly", "silhouette_band": )" + band + R"(,
                 "underpainting": {"threshold": 50, "noise": 0, "edge": "normal"}, "outline": {"opacity": 0}}}
    })";
    const SceneDesc desc = scene_from_json(text);
    const RenderScene scene(desc);  // keeps a reference to desc
    const ImageBuffer image = render_image(scene, RenderOptions{});
    int bare = 0, total = 0;
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        const float pixel = 2.4f / float(kSize);
        const float r = Vec2f((float(x) + 0.5f) * pixel - 1.2f, 1.2f - (float(y) + 0.5f) * pixel).norm();
        if (r < r_low || r > r_high) continue;
        ++total;
        bare += image.at(x, y, 3) == 0.0f;
      }
    return total > 0 ? double(bare) / total : -1.0;
  };
  // Beyond 50° (r > sin 50° = 0.77) the rim is bare with the default band.
  EXPECT_GT(bare_fraction("0.6", 0.80f, 0.97f), 0.99);
  // A band of 0.2 object sizes (0.35 for the unit sphere, whose size is √3):
  // bare only where R·cot θ < 0.35, θ > 70.9°, r > 0.945; painted from 50° to 65°.
  EXPECT_LT(bare_fraction("0.2", 0.80f, 0.90f), 0.01);
  EXPECT_GT(bare_fraction("0.2", 0.96f, 0.98f), 0.99);
}

// Behind the broken rim lies whatever is behind the object: over a backdrop
// the rim shows the backdrop's own pixels (not paper, not the sphere's
// inside), and the Cryptomatte-style coverage goes to the backdrop.
TEST(PainterlySilhouetteBand, TheBareRimShowsWhatIsBehindTheObject) {
  auto render = [](bool with_sphere) {
    // Without: the sphere hidden behind the backdrop (a style must paint something).
    const std::string sphere = std::string(R"({"mesh": "builtin:sphere", "style": "paint", "transform": {"translate": [0, 0, )") +
                               (with_sphere ? "0" : "-5") + "]}},";
    const std::string text = R"({
      "render": {"width": 96, "height": 96, "spp": 1, "filter": "box", "filter_radius": 0.05, "background_alpha": 0},
      "camera": {"type": "orthographic", "height": 2.4, "position": [0, 0, 5], "look_at": [0, 0, 0]},
      "lights": [{"type": "directional", "direction": [-1, -1, -1]}],
      "objects": [)" + sphere + R"({"mesh": "builtin:plane", "style": "backdrop",
                   "transform": {"translate": [0, 0, -2], "rotate": [90, 0, 0], "scale": 3}}],
      "styles": {"paint": {"look": "painterly", "underpainting": {"threshold": 50, "noise": 0, "edge": "normal"}, "outline": {"opacity": 0}},
                 "backdrop": {"look": "phong"}}
    })";
    const SceneDesc desc = scene_from_json(text);
    const RenderScene scene(desc);  // keeps a reference to desc
    return render_image(scene, RenderOptions{});
  };
  const ImageBuffer with_sphere = render(true), backdrop = render(false);
  int rim = 0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const float pixel = 2.4f / float(kSize);
      const float r = Vec2f((float(x) + 0.5f) * pixel - 1.2f, 1.2f - (float(y) + 0.5f) * pixel).norm();
      if (r < 0.80f || r > 0.97f) continue;  // beyond 50°: the rim
      ASSERT_EQ(backdrop.at(x, y, 3), 1.0f);
      for (int c = 0; c < 4; ++c) EXPECT_EQ(with_sphere.at(x, y, c), backdrop.at(x, y, c)) << x << "," << y;
      ++rim;
    }
  EXPECT_GT(rim, 500);
}

}  // namespace
}  // namespace limner
