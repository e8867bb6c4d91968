// The per-pixel rules of the media effects on one layer's pigment thickness
// (look/layer_effects.h documents the parameters). The passes in
// media_passes.cpp apply them over whole frames; tests check them alone.
#pragma once

#include <algorithm>

namespace limner {

// Edge darkening's weight at `distance` pixels inside a wash of edge width
// `width`: (1 − d/w)², 0 from d = w on. Thickness × (1 + strength·weight).
inline float edge_weight(float distance, float width) {
  if (!(distance < width)) return 0.0f;
  const float u = 1.0f - distance / width;
  return u * u;
}

// Granulation's factor on the thickness at paper height h ∈ [0, 1] for
// γ = the effect's granulation × the paint's: 1 + γ(1 − 2h), never below 0.
// More pigment in the valleys (h < ½), less on the peaks; the mean over a
// paper whose heights average ½ is 1, so the wash keeps its strength.
inline float granulation_factor(float h, float gamma) { return std::max(0.0f, 1.0f + gamma * (1.0f - 2.0f * h)); }

// Dry brush: whether the paper at height h stays bare under a layer of
// thickness t, for `amount` ∈ [0, 1] and `threshold` > 0: only where
// t < threshold, and there the peaks above 1 − amount·(1 − t/threshold).
inline bool dry_brush_bare(float t, float h, float amount, float threshold) {
  if (!(t < threshold) || amount <= 0.0f) return false;
  return h > 1.0f - amount * (1.0f - t / threshold);
}

}  // namespace limner
