// Bias and gain after Perlin & Hoffert, "Hypertexture", SIGGRAPH 1989, §2.
#include "texture/gain_bias.h"

#include <algorithm>
#include <cmath>

namespace limner {

namespace {
float clamp_parameter(float b) { return std::clamp(b, kGainBiasEpsilon, 1.0f - kGainBiasEpsilon); }
}  // namespace

float bias(float t, float b) {
  t = std::clamp(t, 0.0f, 1.0f);
  b = clamp_parameter(b);
  if (b == 0.5f) return t;  // exact identity, no pow rounding
  return std::pow(t, std::log(b) / std::log(0.5f));
}

float gain(float t, float g) {
  t = std::clamp(t, 0.0f, 1.0f);
  const float b = 1.0f - clamp_parameter(g);
  if (t < 0.5f) return 0.5f * bias(2.0f * t, b);
  return 1.0f - 0.5f * bias(2.0f - 2.0f * t, b);
}

float GainBias::apply(float t) const { return limner::gain(limner::bias(t, bias), gain); }

}  // namespace limner
