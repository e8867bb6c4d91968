// Lum & Ma 2001, §5: the inverted, pigment-based lighting model (see watercolor_lighting.h).
#include "look/watercolor_lighting.h"

#include "core/color.h"

#include <cmath>

namespace limner {

float watercolor_lightness(const Vec3f& N, std::span<const LightSample> lights) {
  float E = 0.0f;
  for (const LightSample& light : lights) {
    const float w = luminance(light.radiance);
    if (light.ambient) {
      E += w;
      continue;
    }
    if (light.visibility <= 0.0f) continue;
    E += light.visibility * w * std::max(0.0f, N.dot(light.L));
  }
  return std::min(E, 1.0f);
}

float watercolor_highlight(const Vec3f& N, const Vec3f& V, std::span<const LightSample> lights, float shininess) {
  float H = 0.0f;
  for (const LightSample& light : lights) {
    if (light.ambient || light.visibility <= 0.0f) continue;
    const float N_dot_L = N.dot(light.L);
    if (N_dot_L <= 0.0f) continue;
    const Vec3f R = 2.0f * N_dot_L * N - light.L;
    const float V_dot_R = std::max(0.0f, V.dot(R));
    const float weight = light.visibility * std::min(1.0f, luminance(light.radiance));
    H = std::max(H, weight * std::pow(V_dot_R, shininess));
  }
  return std::min(H, 1.0f);
}

float layer_lighting_term(const WatercolorLayer& layer, float lightness, float highlight) {
  if (layer.lighting == LayerLighting::Unlit) return clamp01(1.0f - lightness);
  float term = clamp01(1.0f - highlight * layer.k_specular);
  if (layer.minimal_mixing) term *= lightness;
  return term;
}

float edge_softening_factor(const EdgeSoftening& softening, float V_dot_N) {
  if (!softening.enabled()) return 1.0f;
  const float rim = 1.0f - clamp01(V_dot_N);
  return clamp01(1.0f - softening.amount * std::pow(rim, softening.power));
}

float texture_modulation(float strength, float texture) {
  if (strength <= 0.0f) return 1.0f;
  return std::max(0.0f, 1.0f - strength + 2.0f * strength * texture);
}

float layer_thickness(const WatercolorLayer& layer, float lightness, float highlight, float V_dot_N, float texture) {
  float term = layer_lighting_term(layer, lightness, highlight);
  if (!layer.thickness_gain.is_identity()) term = layer.thickness_gain.apply(term);
  const float k = layer.lighting == LayerLighting::Unlit ? layer.k_ambient : layer.k_diffuse;
  return k * term * texture_modulation(layer.texture.strength, texture) *
         edge_softening_factor(layer.edge_softening, V_dot_N);
}

}  // namespace limner
