// A stack of paint layers at one shading point, bottom (first applied) to top,
// and the compositors that turn it into a colour over the paper.
#pragma once

#include "core/color.h"

#include <vector>

namespace limner {

enum class Compositing {
  Blend,         // Pal 2004: c ← c(1−x) + colour·x, back to front
  KubelkaMunk,   // Curtis 1997 / Lum & Ma 2001: per-channel reflectance and transmittance
};

struct PaintLayer {
  // Blend compositing.
  Rgb color = Rgb::Zero();
  float opacity = 0.0f;
  // Kubelka–Munk compositing: absorption K and scattering S per unit thickness.
  Rgb K = Rgb::Zero();
  Rgb S = Rgb::Zero();
  float thickness = 0.0f;
};

struct LayerStack {
  Compositing compositing = Compositing::Blend;
  std::vector<PaintLayer> layers;  // bottom first
  // Fraction of the point that is painted at all: 0 leaves the canvas bare
  // (A = 0 there), as the painterly look's broken silhouette needs.
  float coverage = 1.0f;
  // What the unpainted fraction (1 − coverage) shows: false, the bare canvas
  // (A = 0 there); true, whatever is behind the point: the camera ray goes on
  // to the next surface (renderer.cpp, shade_along_ray). A material's alpha
  // makes any look's point see-through this way.
  bool see_through = false;

  void clear() {
    layers.clear();
    coverage = 1.0f;
    see_through = false;
  }
};

// The colour of `stack` painted on a canvas of colour `paper` (linear RGB).
// Kubelka–Munk is delegated to the pigment module (registered by it) so that
// this header stays free of pigment details.
Rgb composite(const LayerStack& stack, const Rgb& paper);

}  // namespace limner
