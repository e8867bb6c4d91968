// The watercolor style as users write it: defaults, every form of a paint,
// and errors that name the key, its place and the likely intended spelling.
#include "look/watercolor_look.h"
#include "pigment/builtin_paints.h"
#include "render/render_scene.h"
#include "support/test_scene.h"

#include <gtest/gtest.h>

namespace limner {
namespace {

using testing::scene_from_json;

std::string scene_with_style(const std::string& style, const std::string& paints = "{}") {
  return R"({
    "render": {"width": 8, "height": 8, "spp": 1},
    "paints": )" +
         paints + R"(,
    "objects": [{"mesh": "builtin:cube", "style": "wc"}],
    "styles": {"wc": )" +
         style + R"(}
  })";
}

WatercolorParameters parameters_of(const std::string& style, const std::string& paints = "{}") {
  const SceneDesc scene = scene_from_json(scene_with_style(style, paints));
  const RenderScene render_scene(scene);
  const auto* look = dynamic_cast<const WatercolorLook*>(render_scene.objects()[0].look);
  if (!look) throw std::runtime_error("not a watercolor look");
  return look->parameters();
}

// The formatted error of building the scene, or "" if it builds.
std::string error_of(const std::string& style, const std::string& paints = "{}") {
  try {
    parameters_of(style, paints);
  } catch (const Error& error) {
    EXPECT_EQ(error.kind(), ErrorKind::BadInput) << error.formatted();
    return error.formatted();
  }
  return "";
}

TEST(WatercolorParameters, DefaultsAreAWarmDiffuseAndACoolUnlitLayer) {
  const WatercolorParameters p = parameters_of(R"({"look": "watercolor"})");
  ASSERT_EQ(p.layers.size(), 2u);
  EXPECT_EQ(p.layers[0].kind, LayerKind::Diffuse);
  EXPECT_EQ(p.layers[0].paint.name, kDefaultDiffusePaint);
  EXPECT_EQ(p.layers[1].kind, LayerKind::Unlit);
  EXPECT_EQ(p.layers[1].paint.name, kDefaultUnlitPaint);
  // Different seeds by default: the layers' textures are independent.
  EXPECT_NE(p.layers[0].texture.source.noise.seed, p.layers[1].texture.source.noise.seed);
}

TEST(WatercolorParameters, EveryKeyIsRead) {
  const WatercolorParameters p = parameters_of(R"({"look": "watercolor", "two_sided": false,
    "orientation": {"seeds": 3, "smoothing_passes": 5, "seed": 9, "umbilic_anisotropy": 0.1,
                    "reliable_anisotropy": 0.3, "fill_passes": 2},
    "layers": [
      {"kind": "diffuse", "paint": "hansa_yellow", "k_diffuse": 0.4, "k_specular": 0.7, "shininess": 12,
       "minimal_mixing": true, "thickness_gain": {"gain": 0.6, "bias": 0.4},
       "edge_softening": {"amount": 0.5, "power": 3},
       "texture": {"noise_scale": 0.2, "octaves": 3, "seed": 17, "gain_before": {"gain": 0.8, "bias": 0.45},
                   "gain_after": {"gain": 0.3}, "follow": "min", "length": 0.7, "step": 0.01, "kernel": "box",
                   "strength": 0.25, "method": "exact"}},
      {"kind": "unlit", "k_ambient": 1.3},
      {"kind": "brush", "lighting": "diffuse", "k_diffuse": 0.2}]})");
  EXPECT_FALSE(p.two_sided);
  EXPECT_EQ(p.orientation.seeds, 3);
  EXPECT_EQ(p.orientation.smoothing_passes, 5);
  EXPECT_EQ(p.orientation.seed, 9u);
  EXPECT_FLOAT_EQ(p.orientation.umbilic_anisotropy, 0.1f);
  EXPECT_FLOAT_EQ(p.orientation.reliable_anisotropy, 0.3f);
  EXPECT_EQ(p.orientation.fill_passes, 2);
  const WatercolorLayer& d = p.layers[0];
  EXPECT_EQ(d.paint.name, "hansa_yellow");
  EXPECT_TRUE((d.paint.K == find_builtin_paint("hansa_yellow")->K).all());
  EXPECT_FLOAT_EQ(d.k_diffuse, 0.4f);
  EXPECT_FLOAT_EQ(d.k_specular, 0.7f);
  EXPECT_FLOAT_EQ(d.shininess, 12.0f);
  EXPECT_TRUE(d.minimal_mixing);
  EXPECT_FLOAT_EQ(d.thickness_gain.gain, 0.6f);
  EXPECT_FLOAT_EQ(d.thickness_gain.bias, 0.4f);
  EXPECT_FLOAT_EQ(d.edge_softening.amount, 0.5f);
  EXPECT_FLOAT_EQ(d.edge_softening.power, 3.0f);
  const LayerTexture& t = d.texture;
  EXPECT_FLOAT_EQ(t.source.noise.noise_scale, 0.2f);
  EXPECT_EQ(t.source.noise.octaves, 3);
  EXPECT_EQ(t.source.noise.seed, 17u);
  EXPECT_FLOAT_EQ(t.source.before.gain, 0.8f);
  EXPECT_FLOAT_EQ(t.source.before.bias, 0.45f);
  EXPECT_FLOAT_EQ(t.after.gain, 0.3f);
  EXPECT_FLOAT_EQ(t.after.bias, 0.5f);
  EXPECT_EQ(t.source.follow, PrincipalDirection::Min);
  EXPECT_FLOAT_EQ(t.source.lic.length, 0.7f);
  EXPECT_FLOAT_EQ(t.source.lic.step, 0.01f);
  EXPECT_EQ(t.source.lic.kernel, LicKernel::Box);
  EXPECT_FLOAT_EQ(t.strength, 0.25f);
  EXPECT_EQ(t.method, LicMethod::Exact);
  EXPECT_FLOAT_EQ(p.layers[1].k_ambient, 1.3f);
  EXPECT_EQ(p.layers[2].kind, LayerKind::Brush);
  EXPECT_EQ(p.layers[2].lighting, LayerLighting::Diffuse);
  EXPECT_FLOAT_EQ(p.layers[2].k_diffuse, 0.2f);
}

TEST(WatercolorParameters, PaintsByNameCoefficientsAppearanceAndScenePaints) {
  const WatercolorParameters p = parameters_of(
      R"({"look": "watercolor", "layers": [
        {"kind": "diffuse", "paint": {"K": [0.1, 0.2, 0.3], "S": [0.4, 0.5, 0.6]}},
        {"kind": "unlit", "paint": "shadow"},
        {"kind": "unlit", "paint": {"over_white": [0.7, 0.6, 0.5], "over_black": [0.1, 0.1, 0.1]}}]})",
      R"({"shadow": "cerulean_blue"})");
  EXPECT_TRUE((p.layers[0].paint.K == Rgb(0.1f, 0.2f, 0.3f)).all());
  EXPECT_TRUE((p.layers[0].paint.S == Rgb(0.4f, 0.5f, 0.6f)).all());
  EXPECT_TRUE((p.layers[1].paint.K == find_builtin_paint("cerulean_blue")->K).all());
  const Paint expected = paint_from_appearance("x", Rgb(0.7f, 0.6f, 0.5f), Rgb(0.1f, 0.1f, 0.1f), {});
  EXPECT_TRUE(p.layers[2].paint.K.isApprox(expected.K));
  EXPECT_TRUE(p.layers[2].paint.S.isApprox(expected.S));
}

TEST(WatercolorParameters, TyposAndMisplacedKeysAreErrorsWithSuggestions) {
  std::string e = error_of(R"({"look": "watercolor", "layers": [{"kind": "diffuse", "paint": "indain_red"}]})");
  EXPECT_NE(e.find("indian_red"), std::string::npos) << e;
  EXPECT_NE(e.find("layers[0]"), std::string::npos) << e;

  e = error_of(R"({"look": "watercolor", "layers": [{"kind": "diffuse", "texture": {"octave": 2}}]})");
  EXPECT_NE(e.find("octave"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'octaves'"), std::string::npos) << e;

  e = error_of(R"({"look": "watercolor", "layers": [{"kind": "difuse"}]})");
  EXPECT_NE(e.find("did you mean 'diffuse'"), std::string::npos) << e;

  e = error_of(R"({"look": "watercolor", "layers": [{"paint": "indian_red"}]})");
  EXPECT_NE(e.find("needs a kind"), std::string::npos) << e;

  e = error_of(R"({"look": "watercolor", "layers": [{"kind": "diffuse", "k_ambient": 0.5}]})");
  EXPECT_NE(e.find("k_ambient does not apply to a diffuse layer"), std::string::npos) << e;

  e = error_of(R"({"look": "watercolor", "layers": [{"kind": "unlit", "shininess": 5}]})");
  EXPECT_NE(e.find("shininess does not apply to an unlit layer"), std::string::npos) << e;

  e = error_of(R"({"look": "watercolor", "layers": [{"kind": "unlit", "texture": {"follow": "mid"}}]})");
  EXPECT_NE(e.find("'max', 'min'"), std::string::npos) << e;

  e = error_of(R"({"look": "watercolor", "layers": [{"kind": "unlit", "texture": {"strength": 1.5}}]})");
  EXPECT_NE(e.find("strength must be between 0 and 1"), std::string::npos) << e;

  e = error_of(R"({"look": "watercolor", "layers": [{"kind": "unlit", "texture": {"noise_scale": 0}}]})");
  EXPECT_NE(e.find("noise_scale"), std::string::npos) << e;

  e = error_of(R"({"look": "watercolor", "layers": [{"kind": "unlit", "paint": {"K": [1, 1, 1]}}]})");
  EXPECT_NE(e.find("K but not S"), std::string::npos) << e;

  e = error_of(R"({"look": "watercolor", "layers": [{"kind": "unlit", "edge_softening": {"amout": 1}}]})");
  EXPECT_NE(e.find("did you mean 'amount'"), std::string::npos) << e;

  e = error_of(R"({"look": "watercolor", "layer": []})");
  EXPECT_NE(e.find("did you mean 'layers'"), std::string::npos) << e;

  e = error_of(R"({"look": "watercolor", "orientation": {"seeds": 0}})");
  EXPECT_NE(e.find("seeds"), std::string::npos) << e;

  e = error_of(R"({"look": "watercolr"})");
  EXPECT_NE(e.find("did you mean 'watercolor'"), std::string::npos) << e;

  EXPECT_EQ(error_of(R"({"look": "watercolor", "layers": [{"kind": "brush", "k_ambient": 0.4}]})"), "");
}

}  // namespace
}  // namespace limner
