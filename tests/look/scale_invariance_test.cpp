// Issue 11, "every size scales with the object": the same scene with its
// mesh data, camera and lights scaled together by 0.01, 1 and 1000 must give
// the same picture in every look, because every length a look uses is a
// fraction of the object's (or the scene's) size. The scaling is applied to
// the mesh's vertices, not to a transform (a transform scales object-space
// textures with the object anyway): it is what a 0.15-unit bunny or a
// 1000-unit engine file is. The counter-test shows the comparison can fail:
// with absolute units the 0.01 scene differs.
#include "render/renderer.h"
#include "support/test_scene.h"

#include <gtest/gtest.h>

#include <cmath>

namespace limner {
namespace {

using testing::scene_from_json;

// A teapot on a ground plane (both scaled), a directional and an ambient
// light (neither has a length: a point light's 1/d² would need its intensity
// scaled by s² as well), a perspective camera.
std::string teapot_scene(const std::string& style) {
  return R"({
    "render": {"width": 96, "height": 72, "spp": 4, "paper": [1, 1, 1]},
    "camera": {"type": "perspective", "fov": 30, "position": [2.3, 2.0, 4.0], "look_at": [0.07, 0.45, 0]},
    "lights": [{"type": "directional", "direction": [0.45, -0.75, -0.5], "intensity": 1},
               {"type": "ambient", "intensity": 0.2}],
    "objects": [{"name": "teapot", "mesh": "builtin:teapot", "subdivision": 1, "style": "s"},
                {"name": "ground", "mesh": "builtin:plane", "style": "s"}],
    "styles": {"s": )" + style + R"(}
  })";
}

SceneDesc scaled(SceneDesc scene, float s) {
  for (ObjectDesc& object : scene.objects) {
    auto mesh = std::make_shared<TriangleMesh>(*object.mesh);
    for (Vec3f& p : mesh->positions) p *= s;
    object.mesh = mesh;
  }
  scene.camera.position *= s;
  scene.camera.look_at *= s;
  scene.camera.ortho_height *= s;
  return scene;
}

ImageBuffer render_at(const std::string& style, float s) {
  const SceneDesc scene = scaled(scene_from_json(teapot_scene(style)), s);  // RenderScene keeps a reference
  const RenderScene render_scene(scene);
  return render_image(render_scene, RenderOptions{});
}

struct Difference {
  double mean = 0.0;         // over every pixel and channel (RGBA)
  double differing = 0.0;    // fraction of pixels with a channel off by more than 0.1
};

Difference compare(const ImageBuffer& a, const ImageBuffer& b) {
  Difference d;
  const int pixels = a.width() * a.height();
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) {
      float worst = 0.0f;
      for (int c = 0; c < 4; ++c) {
        const float e = std::abs(a.at(x, y, c) - b.at(x, y, c));
        d.mean += e;
        worst = std::max(worst, e);
      }
      if (worst > 0.1f) d.differing += 1.0;
    }
  d.mean /= 4.0 * pixels;
  d.differing /= pixels;
  return d;
}

// Edge pixels may flip between object and paper where a ray grazes a
// silhouette, so a few pixels may differ; the rest must agree.
void expect_scale_invariant(const std::string& style) {
  const ImageBuffer reference = render_at(style, 1.0f);
  for (float s : {0.01f, 1000.0f}) {
    const Difference d = compare(reference, render_at(style, s));
    EXPECT_LT(d.mean, 0.004) << "scale " << s;
    EXPECT_LT(d.differing, 0.01) << "scale " << s;
  }
}

TEST(ScaleInvariance, WatercolorDefaultsScaleWithTheObject) {
  expect_scale_invariant(R"({"look": "watercolor"})");
}

TEST(ScaleInvariance, WatercolorExplicitRelativeSizes) {
  expect_scale_invariant(R"({"look": "watercolor", "layers": [
      {"kind": "diffuse", "texture": {"noise_scale": 0.03, "length": 0.3, "step": 0.004}},
      {"kind": "brush", "paint": "burnt_umber", "texture": {"noise_scale": 0.05, "method": "exact"}}]})");
}

TEST(ScaleInvariance, PainterlyWithDepthCue) {
  expect_scale_invariant(R"({"look": "painterly", "depth_cue": {"near": 1, "far": 4}, "bump": {"strength": 0.02}})");
}

TEST(ScaleInvariance, Phong) { expect_scale_invariant(R"({"look": "phong"})"); }

TEST(ScaleInvariance, AbsoluteUnitsDoNotScale) {
  const std::string style = R"({"look": "watercolor", "layers": [
      {"kind": "diffuse", "texture": {"units": "absolute", "noise_scale": 0.08, "length": 0.25, "strength": 1}}]})";
  const Difference d = compare(render_at(style, 1.0f), render_at(style, 0.01f));
  EXPECT_GT(d.mean, 0.01);
}

}  // namespace
}  // namespace limner
