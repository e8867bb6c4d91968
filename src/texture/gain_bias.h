// Bias and gain: Perlin & Hoffert, "Hypertexture", SIGGRAPH 1989, §2 — the
// exact power forms (not Schlick's rational approximations):
//   bias_b(t) = t^(ln b / ln 0.5)
//   gain_g(t) = bias_{1−g}(2t) / 2           for t < ½
//             = 1 − bias_{1−g}(2 − 2t) / 2   otherwise
// b = 0.5 and g = 0.5 are the identity. bias_b(½) = b: b < ½ darkens
// (pushes values towards 0), b > ½ brightens. g > ½ steepens the middle
// (sharper, brush-like noise, Lum & Ma 2001 Fig. 4), g < ½ flattens it
// (smoother washes). Both map [0,1] onto [0,1] monotonically with 0 ↦ 0, 1 ↦ 1.
// Edge cases: t outside [0,1] is clamped into it; b or g at or beyond 0 or 1
// is clamped into [ε, 1−ε] (ε = kGainBiasEpsilon), where the curves become
// steps but stay finite.
#pragma once

namespace limner {

inline constexpr float kGainBiasEpsilon = 1e-6f;

float bias(float t, float b);
float gain(float t, float g);

// A gain/bias pair as the looks' parameters hold it. apply(t) = gain(bias(t)):
// bias first shifts where the middle of the range lies, then gain sets how
// abruptly values pass through it.
struct GainBias {
  float gain = 0.5f;
  float bias = 0.5f;

  float apply(float t) const;
  // True when apply is the identity (both 0.5), so callers can skip it.
  bool is_identity() const { return gain == 0.5f && bias == 0.5f; }
};

}  // namespace limner
