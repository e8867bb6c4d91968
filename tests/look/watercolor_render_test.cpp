// Renders of the watercolor look whose values are known independently of it:
// analytic spheres and cylinders under orthographic cameras, Kubelka–Munk
// stacks computed from the pigment module's functions, Curtis' definition of
// a paint by its colour over white and black, streak orientation measured
// from the image's structure tensor, and translation invariance.
#include "pigment/builtin_paints.h"
#include "pigment/kubelka_munk.h"
#include "pigment/paint.h"
#include "render/renderer.h"
#include "scene/builtin_meshes.h"
#include "support/test_scene.h"

#include <gtest/gtest.h>

#include <cmath>

namespace limner {
namespace {

using testing::scene_from_json;

ImageBuffer render(const SceneDesc& scene, const std::vector<std::string>& aovs = {}) {
  const RenderScene render_scene(scene);
  RenderOptions options;
  options.aovs = aovs;
  return render_image(render_scene, options);
}

int channel(const ImageBuffer& image, const std::string& name) {
  const int index = image.channel_index(name);
  EXPECT_GE(index, 0) << name;
  return std::max(index, 0);
}

// An orthographic camera down −Z over [−1.2, 1.2]², a unit sphere, one white
// directional light of intensity 1 (no ambient): N at pixel (x, y) is
// (x, y, √(1 − x² − y²)), V = +Z. One sample per pixel within 0.06 pixel of
// its centre, so values compare with the centre's.
std::string sphere_scene(const std::string& layers, const std::string& light = "[-1, -1, -1]") {
  return R"({
    "render": {"effects": false, "width": 64, "height": 64, "spp": 1, "filter": "box", "filter_radius": 0.06, "paper": [1, 1, 1]},
    "camera": {"type": "orthographic", "height": 2.4, "position": [0, 0, 5], "look_at": [0, 0, 0]},
    "lights": [{"type": "directional", "direction": )" +
         light + R"(, "intensity": 1}],
    "objects": [{"mesh": "builtin:sphere", "style": "wc", "subdivision": 1}],
    "styles": {"wc": {"look": "watercolor", "layers": [)" +
         layers + R"(]}}
  })";
}

struct SpherePixel {
  int px, py;
  Vec3f N;
};

// Pixels well inside the sphere's silhouette with their analytic normals.
std::vector<SpherePixel> sphere_pixels(int size = 64, float height = 2.4f, float max_r2 = 0.8f) {
  std::vector<SpherePixel> pixels;
  const float pixel = height / float(size);
  for (int py = 2; py < size; py += 5)
    for (int px = 2; px < size; px += 5) {
      const float x = (float(px) + 0.5f) * pixel - 0.5f * height, y = 0.5f * height - (float(py) + 0.5f) * pixel;
      const float r2 = x * x + y * y;
      if (r2 > max_r2) continue;
      pixels.push_back({px, py, Vec3f(x, y, std::sqrt(1.0f - r2))});
    }
  return pixels;
}

TEST(WatercolorRender, DiffuseLayerIsExactlyKDiffuseEverywhere) {
  const ImageBuffer image =
      render(scene_from_json(sphere_scene(R"({"kind": "diffuse", "k_diffuse": 0.37, "k_specular": 0,
                                              "texture": {"strength": 0}})")),
             {"layer0.thickness", "objectid"});
  const int thickness = channel(image, "layer0.thickness"), id = channel(image, "objectid");
  int painted = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      if (image.at(x, y, id) == 0.0f) continue;
      ++painted;
      ASSERT_EQ(image.at(x, y, thickness), 0.37f) << "pixel " << x << "," << y;
    }
  EXPECT_GT(painted, 1000);
}

TEST(WatercolorRender, UnlitAndDiffuseThicknessFollowThePaperOnASphere) {
  const ImageBuffer image = render(
      scene_from_json(sphere_scene(R"({"kind": "unlit", "k_ambient": 0.8, "texture": {"strength": 0}},
                                      {"kind": "diffuse", "k_diffuse": 0.5, "k_specular": 0.9, "shininess": 6,
                                       "texture": {"strength": 0}})")),
      {"layer0.thickness", "layer1.thickness"});
  const Vec3f L = Vec3f(1, 1, 1).normalized(), V = Vec3f::UnitZ();
  const int unlit = channel(image, "layer0.thickness"), diffuse = channel(image, "layer1.thickness");
  int checked = 0;
  for (const SpherePixel& p : sphere_pixels()) {
    const float N_dot_L = p.N.dot(L);
    if (std::abs(N_dot_L) < 0.1f) continue;  // the terminator, where shading and geometric normals disagree
    EXPECT_NEAR(image.at(p.px, p.py, unlit), 0.8f * (1.0f - std::max(0.0f, N_dot_L)), 0.01f) << p.px << "," << p.py;
    const Vec3f R = 2.0f * N_dot_L * p.N - L;
    const float highlight = N_dot_L > 0.0f ? std::pow(std::max(0.0f, V.dot(R)), 6.0f) : 0.0f;
    EXPECT_NEAR(image.at(p.px, p.py, diffuse), 0.5f * (1.0f - 0.9f * highlight), 0.015f) << p.px << "," << p.py;
    ++checked;
  }
  EXPECT_GT(checked, 60);
}

TEST(WatercolorRender, EdgeSofteningFollowsVDotN) {
  const ImageBuffer image = render(scene_from_json(
                                       sphere_scene(R"({"kind": "diffuse", "k_diffuse": 0.6, "k_specular": 0,
                                                        "texture": {"strength": 0},
                                                        "edge_softening": {"amount": 0.9, "power": 1.5}})")),
                                   {"layer0.thickness", "N"});
  const int thickness = channel(image, "layer0.thickness"), n = channel(image, "N.Z");
  int checked = 0;
  for (const SpherePixel& p : sphere_pixels(64, 2.4f, 0.95f)) {
    auto expected = [](float V_dot_N) { return 0.6f * (1.0f - 0.9f * std::pow(1.0f - V_dot_N, 1.5f)); };
    // Against the analytic normal, and exactly against the normal the sample saw (V = +Z).
    EXPECT_NEAR(image.at(p.px, p.py, thickness), expected(p.N.z()), 0.02f) << p.px << "," << p.py;
    EXPECT_NEAR(image.at(p.px, p.py, thickness), expected(image.at(p.px, p.py, n)), 1e-5f) << p.px << "," << p.py;
    ++checked;
  }
  EXPECT_GT(checked, 60);
}

TEST(WatercolorRender, TwoLayersCompositeByKubelkaMunkOverThePaper) {
  const char* scene_text = R"({
    "render": {"effects": false, "width": 32, "height": 32, "spp": 1, "filter": "box", "paper": [0.9, 0.85, 0.7]},
    "camera": {"type": "orthographic", "height": 2.4, "position": [0, 0, 5], "look_at": [0, 0, 0]},
    "lights": [{"type": "directional", "direction": [0, 0, -1]}],
    "objects": [{"mesh": "builtin:sphere", "style": "wc"}],
    "styles": {"wc": {"look": "watercolor", "layers": [
      {"kind": "diffuse", "paint": "cadmium_yellow", "k_diffuse": 0.7, "k_specular": 0, "texture": {"strength": 0}},
      {"kind": "diffuse", "paint": {"K": [0.2, 0.5, 1.5], "S": [0.3, 0.2, 0.1]}, "k_diffuse": 0.4, "k_specular": 0,
       "texture": {"strength": 0}}]}}
  })";
  const ImageBuffer image = render(scene_from_json(scene_text));
  const Paint& yellow = *find_builtin_paint("cadmium_yellow");
  // The second listed layer lies on top of the first; the glaze is built from
  // the paper upward (DESIGN.md §3): R1 = Rb + Tb²·Rp/(1 − Rb·Rp), then
  // R = Rt + Tt²·R1/(1 − Rt·R1).
  const KmLayer bottom = km_layer(yellow.K, yellow.S, 0.7f);
  const KmLayer top = km_layer(Rgb(0.2f, 0.5f, 1.5f), Rgb(0.3f, 0.2f, 0.1f), 0.4f);
  const Rgb paper(0.9f, 0.85f, 0.7f);
  Rgb expected, stack_first, wrong_order;
  for (int c = 0; c < 3; ++c) {
    const double Rp = paper[c], Rb = bottom.R[c], Tb = bottom.T[c], Rt = top.R[c], Tt = top.T[c];
    const double R1 = Rb + Tb * Tb * Rp / (1.0 - Rb * Rp);
    expected[c] = float(Rt + Tt * Tt * R1 / (1.0 - Rt * R1));
    const double R1_swapped = Rt + Tt * Tt * Rp / (1.0 - Rt * Rp);  // the layers the other way round
    wrong_order[c] = float(Rb + Tb * Tb * R1_swapped / (1.0 - Rb * R1_swapped));
    const double Rt_on_b = Rt + Tt * Tt * Rb / (1.0 - Rt * Rb);
    // The stack first (R, T of top over bottom), then the stack over the paper.
    const double T_stack = Tt * Tb / (1.0 - Rt * Rb);
    stack_first[c] = float(Rt_on_b + T_stack * T_stack * Rp / (1.0 - Rt_on_b * Rp));
  }
  ASSERT_GT((expected - wrong_order).abs().maxCoeff(), 0.01f);  // the test can tell the order
  ASSERT_GT((expected - stack_first).abs().maxCoeff(), 2e-4f);  // and the paper-upward composite
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(image.at(16, 16, c), expected[c], 1e-5f) << c;
    EXPECT_NEAR(image.at(10, 20, c), expected[c], 1e-5f) << c;
  }
  EXPECT_EQ(image.at(16, 16, 3), 1.0f);
}

TEST(WatercolorRender, APaintGivenByItsLookOverWhiteAndBlackLooksSoAtUnitThickness) {
  // Curtis et al. 1997 §5: the user picks the colour of a unit-thickness layer over white and over black.
  const Rgb over_white(0.8f, 0.5f, 0.3f), over_black(0.1f, 0.06f, 0.02f);
  for (const Rgb& paper : {Rgb(1, 1, 1), Rgb(0, 0, 0)}) {
    const std::string text = R"({
      "render": {"effects": false, "width": 16, "height": 16, "spp": 1, "filter": "box", "paper": [)" +
                             std::to_string(paper[0]) + "," + std::to_string(paper[1]) + "," + std::to_string(paper[2]) + R"(]},
      "camera": {"type": "orthographic", "height": 2.4, "position": [0, 0, 5], "look_at": [0, 0, 0]},
      "lights": [{"type": "directional", "direction": [0, 0, -1]}],
      "paints": {"ochre": {"over_white": [0.8, 0.5, 0.3], "over_black": [0.1, 0.06, 0.02]}},
      "objects": [{"mesh": "builtin:sphere", "style": "wc"}],
      "styles": {"wc": {"look": "watercolor", "layers": [
        {"kind": "diffuse", "paint": "ochre", "k_diffuse": 1, "k_specular": 0, "texture": {"strength": 0}}]}}
    })";
    const ImageBuffer image = render(scene_from_json(text));
    const Rgb& expected = paper[0] > 0.5f ? over_white : over_black;
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(image.at(8, 8, c), expected[c], 2e-4f) << "paper " << paper[0];
  }
}

// Streak orientation from the structure tensor J = Σ ∇I ∇Iᵀ of the
// luminance over a window: streaks run across the dominant gradient.
struct StructureTensor {
  double xx = 0, xy = 0, yy = 0;
};

StructureTensor structure_tensor(const ImageBuffer& image, int x0, int y0, int x1, int y1) {
  auto lum = [&](int x, int y) {
    return 0.2126 * image.at(x, y, 0) + 0.7152 * image.at(x, y, 1) + 0.0722 * image.at(x, y, 2);
  };
  StructureTensor J;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const double gx = 0.5 * (lum(x + 1, y) - lum(x - 1, y)), gy = 0.5 * (lum(x, y + 1) - lum(x, y - 1));
      J.xx += gx * gx;
      J.xy += gx * gy;
      J.yy += gy * gy;
    }
  return J;
}

SceneDesc cylinder_scene(const std::string& follow, const std::string& method = "fast") {
  // A cylinder along Y (radius 0.5), facing an orthographic camera, lit from
  // the camera so that only the texture varies the paint.
  SceneDesc scene = scene_from_json(R"({
    "render": {"effects": false, "width": 128, "height": 128, "spp": 1, "filter": "box"},
    "camera": {"type": "orthographic", "height": 1.2, "position": [0, 0, 5], "look_at": [0, 0, 0]},
    "lights": [{"type": "directional", "direction": [0, 0, -1]}],
    "objects": [{"mesh": "builtin:cylinder", "style": "wc"}],
    "styles": {"wc": {"look": "watercolor", "layers": [
      {"kind": "diffuse", "paint": "french_ultramarine", "k_diffuse": 1, "k_specular": 0,
       "texture": {"follow": ")" + follow + R"(", "method": ")" + method + R"(", "noise_scale": 0.06, "octaves": 1,
                   "length": 0.8, "strength": 1, "gain_after": {"gain": 0.85}}}]}}
  })");
  scene.objects[0].mesh = std::make_shared<const TriangleMesh>(make_cylinder(0.5f, 2.0f, 256, 128, false));
  return scene;
}

TEST(WatercolorRender, StreaksOnACylinderRunAlongTheFollowedDirection) {
  // Lines of minimum curvature on a cylinder are its rulings (vertical here),
  // of maximum curvature its circles (horizontal on screen).
  for (const std::string follow : {"min", "max"}) {
    const ImageBuffer image = render(cylinder_scene(follow));
    // The front third of the cylinder (|x| < 0.3 of radius 0.5), away from its ends.
    const StructureTensor J = structure_tensor(image, 32, 16, 96, 112);
    const double streak_angle = 0.5 * std::atan2(2.0 * J.xy, J.xx - J.yy) + 0.5 * M_PI;  // across the gradient
    const double coherence = std::hypot(J.xx - J.yy, 2.0 * J.xy) / (J.xx + J.yy);
    SCOPED_TRACE("follow " + follow + ": Jxx " + std::to_string(J.xx) + ", Jyy " + std::to_string(J.yy) +
                 ", Jxy " + std::to_string(J.xy));
    EXPECT_GT(coherence, 0.5);
    if (follow == "min") {
      EXPECT_GT(J.xx, 4.0 * J.yy);  // intensity changes across x: vertical streaks
      EXPECT_NEAR(std::abs(std::cos(streak_angle)), 0.0, 0.2);
    } else {
      EXPECT_GT(J.yy, 4.0 * J.xx);  // horizontal streaks
      EXPECT_NEAR(std::abs(std::sin(streak_angle)), 0.0, 0.2);
    }
  }
}

TEST(WatercolorRender, FastTextureAgreesWithTheExactPerPointLic) {
  SceneDesc fast_scene = cylinder_scene("min", "fast");
  SceneDesc exact_scene = cylinder_scene("min", "exact");
  for (SceneDesc* scene : {&fast_scene, &exact_scene}) scene->render.width = scene->render.height = 48;
  const ImageBuffer fast = render(fast_scene, {"layer0.texture", "objectid"});
  const ImageBuffer exact = render(exact_scene, {"layer0.texture", "objectid"});
  const int t = channel(fast, "layer0.texture"), id = channel(fast, "objectid");
  double sum = 0, sum_fast = 0, sum_exact = 0, fast2 = 0, exact2 = 0, cross = 0;
  int n = 0;
  for (int y = 6; y < 42; ++y)
    for (int x = 12; x < 36; ++x) {
      if (fast.at(x, y, id) == 0.0f) continue;
      const double a = fast.at(x, y, t), b = exact.at(x, y, t);
      sum += std::abs(a - b);
      sum_fast += a;
      sum_exact += b;
      fast2 += a * a;
      exact2 += b * b;
      cross += a * b;
      ++n;
    }
  ASSERT_GT(n, 500);
  const double mean_fast = sum_fast / n, mean_exact = sum_exact / n;
  const double covariance = cross / n - mean_fast * mean_exact;
  const double correlation =
      covariance / std::sqrt((fast2 / n - mean_fast * mean_fast) * (exact2 / n - mean_exact * mean_exact));
  EXPECT_LT(sum / n, 0.03) << "mean |fast − exact|";
  EXPECT_GT(correlation, 0.95);
}

TEST(WatercolorRender, ATranslatedObjectCarriesItsTextureAndColourExactly) {
  // Object and camera moved by the same d: object-space textures make the images identical.
  auto scene_text = [](const Vec3f& d) {
    auto v = [](const Vec3f& p) {
      return "[" + std::to_string(p.x()) + "," + std::to_string(p.y()) + "," + std::to_string(p.z()) + "]";
    };
    return R"({
      "render": {"effects": false, "width": 48, "height": 40, "spp": 2},
      "camera": {"fov": 35, "position": )" + v(Vec3f(2, 1.5f, 3.5f) + d) + R"(, "look_at": )" + v(Vec3f(0, 0.5f, 0) + d) + R"(},
      "lights": [{"type": "directional", "direction": [0.5, -0.75, -0.5]}],
      "objects": [{"mesh": "builtin:teapot", "style": "wc", "transform": {"translate": )" + v(d) + R"(}}],
      "styles": {"wc": {"look": "watercolor", "layers": [
        {"kind": "diffuse", "texture": {"strength": 1, "noise_scale": 0.05}},
        {"kind": "unlit", "texture": {"strength": 0.8, "follow": "min"}}]}}
    })";
  };
  const std::vector<std::string> aovs = {"layer0.texture", "layer1.texture"};
  const ImageBuffer here = render(scene_from_json(scene_text(Vec3f::Zero())), aovs);
  const ImageBuffer there = render(scene_from_json(scene_text(Vec3f(4, 2, -8))), aovs);
  ASSERT_EQ(here.channel_count(), there.channel_count());
  int differing = 0;
  float largest = 0.0f;
  for (int y = 0; y < here.height(); ++y)
    for (int x = 0; x < here.width(); ++x)
      for (int c = 0; c < here.channel_count(); ++c) {
        const float difference = std::abs(here.at(x, y, c) - there.at(x, y, c));
        largest = std::max(largest, difference);
        if (difference > 1e-6f) {
          ++differing;
          ADD_FAILURE_AT(__FILE__, __LINE__) << "pixel " << x << "," << y << " channel " << here.channel_names()[c]
                                             << ": " << here.at(x, y, c) << " vs " << there.at(x, y, c);
          if (differing > 5) return;
        }
      }
  EXPECT_LE(largest, 1e-6f);
  // Moving the object alone (camera fixed) must change the image: the test can fail.
  const ImageBuffer moved_alone = render(scene_from_json([&] {
    std::string text = scene_text(Vec3f::Zero());
    const std::string from = "\"translate\": [0.000000,0.000000,0.000000]";
    text.replace(text.find(from), from.size(), "\"translate\": [0.300000,0.000000,0.000000]");
    return text;
  }()), aovs);
  double change = 0;
  for (size_t i = 0; i < here.data().size(); ++i) change += std::abs(here.data()[i] - moved_alone.data()[i]);
  EXPECT_GT(change, 10.0);
}

TEST(WatercolorRender, CurvatureAovsOnACylinderAndASphere) {
  // Cylinder of radius 0.5 along Y: k1 = 2 around, k2 = 0 along; dir2 is the axis.
  SceneDesc scene = cylinder_scene("max");
  scene.render.width = scene.render.height = 32;
  const ImageBuffer cylinder = render(scene, {"k1", "k2", "dir1", "dir2", "N"});
  const int k1 = channel(cylinder, "k1"), k2 = channel(cylinder, "k2"), d1 = channel(cylinder, "dir1.X"),
            d2 = channel(cylinder, "dir2.X"), n = channel(cylinder, "N.X");
  for (int y = 6; y < 26; y += 3)
    for (int x = 10; x < 22; x += 3) {
      EXPECT_NEAR(cylinder.at(x, y, k1), 2.0f, 0.05f) << x << "," << y;
      EXPECT_NEAR(cylinder.at(x, y, k2), 0.0f, 0.05f) << x << "," << y;
      const Vec3f dir1(cylinder.at(x, y, d1), cylinder.at(x, y, d1 + 1), cylinder.at(x, y, d1 + 2));
      const Vec3f dir2(cylinder.at(x, y, d2), cylinder.at(x, y, d2 + 1), cylinder.at(x, y, d2 + 2));
      const Vec3f N(cylinder.at(x, y, n), cylinder.at(x, y, n + 1), cylinder.at(x, y, n + 2));
      EXPECT_NEAR(dir1.norm(), 1.0f, 1e-3f);
      EXPECT_NEAR(std::abs(dir2.y()), 1.0f, 0.01f) << x << "," << y;
      EXPECT_NEAR(dir1.y(), 0.0f, 0.05f);
      EXPECT_NEAR(dir1.dot(N), 0.0f, 0.02f);
      EXPECT_NEAR(dir1.dot(dir2), 0.0f, 0.02f);
    }
  // Rotated 90° about Z and scaled 2×: the axis is X in the world and k1 = 1/(2·0.5).
  Mat4f rotate_scale = Mat4f::Identity();
  rotate_scale.topLeftCorner<3, 3>() = 2.0f * Eigen::AngleAxisf(kPi / 2, Vec3f::UnitZ()).toRotationMatrix();
  scene.objects[0].transform = rotate_scale;
  scene.camera.ortho_height = 2.4f;
  const ImageBuffer turned = render(scene, {"k1", "dir2"});
  const int tk1 = channel(turned, "k1"), td2 = channel(turned, "dir2.X");
  EXPECT_NEAR(turned.at(16, 16, tk1), 1.0f, 0.03f);
  EXPECT_NEAR(std::abs(turned.at(16, 16, td2)), 1.0f, 0.01f);

  const ImageBuffer sphere = render(scene_from_json(sphere_scene(R"({"kind": "unlit"})")), {"k1", "k2"});
  const int sk1 = channel(sphere, "k1"), sk2 = channel(sphere, "k2");
  for (const SpherePixel& p : sphere_pixels()) {
    EXPECT_NEAR(sphere.at(p.px, p.py, sk1), 1.0f, 0.05f);
    EXPECT_NEAR(sphere.at(p.px, p.py, sk2), 1.0f, 0.05f);
  }
}

TEST(WatercolorRender, TextureAovIsAHalfWhereUntexturedAndVariesWhereTextured) {
  const ImageBuffer image =
      render(scene_from_json(sphere_scene(R"({"kind": "unlit", "texture": {"strength": 0}},
                                             {"kind": "unlit", "texture": {"strength": 1}})")),
             {"layer0.texture", "layer1.texture", "layer1.thickness"});
  const int t0 = channel(image, "layer0.texture"), t1 = channel(image, "layer1.texture");
  float low = 1.0f, high = 0.0f;
  for (const SpherePixel& p : sphere_pixels()) {
    EXPECT_EQ(image.at(p.px, p.py, t0), 0.5f);
    low = std::min(low, image.at(p.px, p.py, t1));
    high = std::max(high, image.at(p.px, p.py, t1));
  }
  EXPECT_GT(high - low, 0.2f);
}

}  // namespace
}  // namespace limner
