// The pigment lighting model of Lum & Ma 2001 §5 against the paper's
// formulas evaluated by hand for configurations whose dot products are known.
#include "look/watercolor_lighting.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace limner {
namespace {

LightSample directional(const Vec3f& L, float intensity = 1.0f, float visibility = 1.0f) {
  LightSample light;
  light.L = L.normalized();
  light.radiance = Rgb::Constant(intensity);
  light.visibility = visibility;
  return light;
}

LightSample ambient(float intensity) {
  LightSample light;
  light.ambient = true;
  light.radiance = Rgb::Constant(intensity);
  return light;
}

WatercolorLayer diffuse_layer(float k_diffuse, float k_specular, float shininess) {
  WatercolorLayer layer;
  layer.kind = LayerKind::Diffuse;
  layer.lighting = LayerLighting::Diffuse;
  layer.k_diffuse = k_diffuse;
  layer.k_specular = k_specular;
  layer.shininess = shininess;
  layer.texture.strength = 0.0f;
  return layer;
}

WatercolorLayer unlit_layer(float k_ambient) {
  WatercolorLayer layer;
  layer.kind = LayerKind::Unlit;
  layer.lighting = LayerLighting::Unlit;
  layer.k_ambient = k_ambient;
  layer.texture.strength = 0.0f;
  return layer;
}

float thickness(const WatercolorLayer& layer, const Vec3f& N, const Vec3f& V, const std::vector<LightSample>& lights,
                float texture = 0.5f) {
  return layer_thickness(layer, watercolor_lightness(N, lights), watercolor_highlight(N, V, lights, layer.shininess),
                         N.dot(V), texture);
}

const Vec3f kN = Vec3f::UnitZ();
using Lights = std::vector<LightSample>;

TEST(WatercolorLighting, DiffuseIsKDiffuseMinusTheHighlight) {
  // Light at angle θ on one side of N, viewer at θ on the other: R = V exactly, (V·R)^n = 1.
  const float theta = 0.6f;
  const Vec3f L(std::sin(theta), 0, std::cos(theta)), mirror(-std::sin(theta), 0, std::cos(theta));
  const std::vector<LightSample> lights = {directional(L)};
  EXPECT_NEAR(thickness(diffuse_layer(0.7f, 0.8f, 30.0f), kN, mirror, lights), (1.0f - 0.8f) * 0.7f, 1e-5f);
  // Viewer along N: R = 2(N·L)N − L = (−sin θ, 0, cos θ), so V·R = cos θ.
  const Vec3f V = kN;
  const float expected = (1.0f - std::pow(std::cos(theta), 10.0f) * 0.5f) * 0.9f;
  EXPECT_NEAR(thickness(diffuse_layer(0.9f, 0.5f, 10.0f), kN, V, lights), expected, 1e-5f);
}

TEST(WatercolorLighting, DiffuseIsExactlyKDiffuseWithoutSpecularTextureOrSoftening) {
  const std::vector<LightSample> lights = {directional(Vec3f(1, 2, 3)), directional(Vec3f(-1, 0, 1), 0.4f)};
  for (const Vec3f& V : {Vec3f(0, 0, 1), Vec3f(0.6f, 0, 0.8f), Vec3f(0, 1, 0), Vec3f(0, -0.8f, 0.6f)})
    for (float t : {0.0f, 0.3f, 1.0f}) {
      WatercolorLayer layer = diffuse_layer(0.65f, 0.0f, 20.0f);
      EXPECT_EQ(layer_thickness(layer, watercolor_lightness(kN, lights), watercolor_highlight(kN, V, lights, 20.0f),
                                kN.dot(V), t),
                0.65f);
    }
}

TEST(WatercolorLighting, UnlitIsOneMinusLDotNTimesKAmbient) {
  for (float theta : {0.0f, 0.4f, 1.0f, 1.5f, 2.0f, 3.0f}) {
    const Vec3f L(std::sin(theta), 0, std::cos(theta));
    const float expected = (1.0f - std::max(0.0f, std::cos(theta))) * 0.8f;
    EXPECT_NEAR(thickness(unlit_layer(0.8f), kN, kN, {directional(L)}), expected, 1e-6f) << theta;
  }
}

TEST(WatercolorLighting, MinimalMixingFadesTheDiffuseLayerWithTheLight) {
  const float theta = 1.1f;
  const Vec3f L(std::sin(theta), 0, std::cos(theta));
  WatercolorLayer layer = diffuse_layer(0.5f, 0.0f, 20.0f);
  layer.minimal_mixing = true;
  EXPECT_NEAR(thickness(layer, kN, kN, {directional(L)}), std::cos(theta) * 0.5f, 1e-6f);
  // Fully unlit: no diffuse paint at all.
  EXPECT_EQ(thickness(layer, kN, kN, {directional(-L)}), 0.0f);
}

TEST(WatercolorLighting, SeveralLightsAddUpAndTheBrightestHighlightWins) {
  const Vec3f L1 = Vec3f(0.3f, 0, 1).normalized(), L2 = Vec3f(-0.5f, 0.5f, 1).normalized();
  const std::vector<LightSample> lights = {directional(L1, 0.5f), directional(L2, 0.3f), ambient(0.1f)};
  const float E = 0.5f * L1.z() + 0.3f * L2.z() + 0.1f;
  EXPECT_NEAR(watercolor_lightness(kN, lights), E, 1e-6f);
  EXPECT_NEAR(thickness(unlit_layer(1.0f), kN, kN, lights), 1.0f - E, 1e-6f);
  // The sum is clamped: strong lights leave no unlit paint.
  EXPECT_EQ(watercolor_lightness(kN, Lights{directional(kN, 0.8f), directional(kN, 0.8f)}), 1.0f);
  // Highlight: each light's (V·R)^n weighted by its intensity (at most 1); the larger wins.
  const Vec3f V = kN;
  const float h1 = 0.5f * std::pow((2.0f * L1.z() * kN - L1).dot(V), 8.0f);
  const float h2 = 0.3f * std::pow((2.0f * L2.z() * kN - L2).dot(V), 8.0f);
  EXPECT_NEAR(watercolor_highlight(kN, V, lights, 8.0f), std::max(h1, h2), 1e-6f);
  // A light in shadow adds neither light nor highlight.
  EXPECT_NEAR(watercolor_lightness(kN, Lights{directional(L1, 0.5f, 0.0f), directional(L2, 0.3f)}), 0.3f * L2.z(), 1e-6f);
  EXPECT_NEAR(watercolor_highlight(kN, V, Lights{directional(L1, 1.0f, 0.0f)}, 8.0f), 0.0f, 0.0f);
}

TEST(WatercolorLighting, ThicknessGainIsPerlinHoffertOnTheLightingTerm) {
  // bias_b(t) = t^(ln b / ln ½); with gain ½ gain is the identity.
  WatercolorLayer layer = unlit_layer(0.9f);
  layer.thickness_gain = GainBias{0.5f, 0.3f};
  const float theta = 0.9f;
  const Vec3f L(std::sin(theta), 0, std::cos(theta));
  const float term = 1.0f - std::cos(theta);
  const float expected = 0.9f * std::pow(term, std::log(0.3f) / std::log(0.5f));
  EXPECT_NEAR(thickness(layer, kN, kN, {directional(L)}), expected, 1e-5f);
  // Gain > ½ makes the transition abrupt (Fig. 7): terms below ½ drop, above rise.
  layer.thickness_gain = GainBias{0.9f, 0.5f};
  const float dark = 0.9f * 0.8f, light = 0.9f * 0.2f;
  const Vec3f L_dark(std::sqrt(1.0f - 0.04f), 0, 0.2f), L_light(0.6f, 0, 0.8f);
  EXPECT_GT(thickness(layer, kN, kN, {directional(L_dark)}), dark);
  EXPECT_LT(thickness(layer, kN, kN, {directional(L_light)}), light);
}

TEST(WatercolorLighting, EdgeSofteningThinsTowardTheSilhouette) {
  EdgeSoftening softening{1.0f, 2.0f};
  EXPECT_EQ(edge_softening_factor(softening, 1.0f), 1.0f);
  EXPECT_EQ(edge_softening_factor(softening, 0.0f), 0.0f);
  EXPECT_NEAR(edge_softening_factor(softening, 0.5f), 1.0f - 0.25f, 1e-6f);
  softening = EdgeSoftening{0.6f, 3.0f};
  EXPECT_NEAR(edge_softening_factor(softening, 0.2f), 1.0f - 0.6f * 0.512f, 1e-6f);
  EXPECT_EQ(edge_softening_factor(EdgeSoftening{}, 0.0f), 1.0f);  // none by default
}

TEST(WatercolorLighting, TextureModulatesAroundTheUntexturedThickness) {
  EXPECT_EQ(texture_modulation(0.0f, 0.9f), 1.0f);
  EXPECT_EQ(texture_modulation(1.0f, 0.0f), 0.0f);
  EXPECT_EQ(texture_modulation(1.0f, 1.0f), 2.0f);
  EXPECT_EQ(texture_modulation(0.4f, 0.5f), 1.0f);
  EXPECT_NEAR(texture_modulation(0.4f, 0.25f), 0.8f, 1e-6f);
  WatercolorLayer layer = diffuse_layer(0.5f, 0.0f, 1.0f);
  layer.texture.strength = 0.5f;
  EXPECT_NEAR(layer_thickness(layer, 1.0f, 0.0f, 1.0f, 0.9f), 0.5f * (1.0f - 0.5f + 0.9f), 1e-6f);
}

}  // namespace
}  // namespace limner
