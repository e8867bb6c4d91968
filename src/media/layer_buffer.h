// One paint layer over a whole frame, as the media passes work on it: its
// pigment thickness, pigment (K, S) and effect parameters per pixel, and the
// geometry they respect (which object a pixel shows, how far it is).
#pragma once

#include "core/color.h"
#include "look/layer_effects.h"

#include <array>
#include <vector>

namespace limner {

// The passes work on the part of the frame where objects are seen (with a
// pixel of the background around it), since nothing changes elsewhere: x, y
// and indices below are within that window, whose top-left pixel is (left,
// top) of a frame of frame_width × frame_height pixels.
// A depth step, relative to the distance, that is a silhouette (edge darkening's and the overlaps' order).
inline constexpr float kSilhouetteDepthStep = 0.05f;

struct FrameGeometry {
  int width = 0, height = 0;
  int left = 0, top = 0, frame_width = 0, frame_height = 0;
  std::vector<int> object;   // per pixel: object index, −1 where none is seen
  std::vector<float> depth;  // per pixel: distance from the eye (Z), 0 where none is seen

  size_t index(int x, int y) const { return size_t(y) * width + x; }
  // The index of window pixel (x, y) in a whole-frame buffer (the paper, wobble's noise).
  size_t frame_index(int x, int y) const { return size_t(y + top) * frame_width + size_t(x + left); }
  // Whether pixel a shows a surface nearer than pixel b's by more than a silhouette's step.
  bool nearer(size_t a, size_t b) const { return depth[b] - depth[a] > kSilhouetteDepthStep * depth[b]; }
};

struct LayerBuffer {
  std::vector<float> thickness;  // per pixel
  // Per pixel, the pigment there where bleeding mixed pigments; empty until
  // then, or when every object's paint of this layer is the same (every
  // pixel has its layer's own K, S).
  std::vector<Rgb> K, S;
  // By object index: its paint of this layer, null where it has none. A
  // pixel's paint is its object's, so no per-pixel table is needed.
  std::vector<const MediaLayer*> paint_of_object;
  const std::vector<int>* object = nullptr;  // FrameGeometry::object
  // Per controlled effect, per pixel, the art direction's factor on its
  // strength (look/layer_effects.h EffectControl); empty: 1 everywhere.
  std::array<std::vector<float>, kControlledEffectCount> control;

  const MediaLayer* paint(size_t i) const {
    const int o = (*object)[i];
    return o >= 0 && size_t(o) < paint_of_object.size() ? paint_of_object[o] : nullptr;
  }
  bool has(size_t i) const { return paint(i) != nullptr; }
  const Rgb& K_at(size_t i) const { return K.empty() ? paint(i)->K : K[i]; }
  const Rgb& S_at(size_t i) const { return S.empty() ? paint(i)->S : S[i]; }
  // `strength` of `effect` at pixel i, as the control there scales it.
  float strength(size_t i, ControlledEffect effect, float strength) const {
    const std::vector<float>& factor = control[int(effect)];
    return factor.empty() ? strength : strength * factor[i];
  }
};

}  // namespace limner
