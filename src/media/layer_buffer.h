// One paint layer over a whole frame, as the media passes work on it: its
// pigment thickness, pigment (K, S) and effect parameters per pixel, and the
// geometry they respect (which object a pixel shows, how far it is).
#pragma once

#include "core/color.h"
#include "look/layer_effects.h"

#include <vector>

namespace limner {

struct FrameGeometry {
  int width = 0, height = 0;
  std::vector<int> object;   // per pixel: object index, −1 where none is seen
  std::vector<float> depth;  // per pixel: distance from the eye (Z), 0 where none is seen

  size_t index(int x, int y) const { return size_t(y) * width + x; }
};

struct LayerBuffer {
  std::vector<float> thickness;            // per pixel
  // Per pixel, the pigment there where bleeding mixed pigments; empty until
  // then (every pixel has its layer's own K, S).
  std::vector<Rgb> K, S;
  std::vector<const MediaLayer*> layer;    // per pixel: its object's layer; null where it has none

  bool has(size_t i) const { return layer[i] != nullptr; }
  const Rgb& K_at(size_t i) const { return K.empty() ? layer[i]->K : K[i]; }
  const Rgb& S_at(size_t i) const { return S.empty() ? layer[i]->S : S[i]; }
};

}  // namespace limner
