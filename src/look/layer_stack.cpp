#include "look/layer_stack.h"

#include "pigment/kubelka_munk.h"

namespace limner {

static Rgb composite_blend(const LayerStack& stack, const Rgb& paper) {
  // Pal 2004: blend(a, b, x) = a(1 − x) + b·x, applied back to front.
  Rgb color = paper;
  for (const PaintLayer& layer : stack.layers) color = color * (1.0f - layer.opacity) + layer.color * layer.opacity;
  return color;
}

static Rgb composite_kubelka_munk(const LayerStack& stack, const Rgb& paper) {
  // Curtis et al. 1997 §5: each new layer goes on top of what is already on the paper.
  KmLayer painted{Rgb::Zero(), Rgb::Ones()};
  for (const PaintLayer& layer : stack.layers) {
    if (layer.thickness <= 0.0f) continue;
    painted = km_stack(km_layer(layer.K, layer.S, layer.thickness), painted);
  }
  return km_over_paper(painted, paper);
}

Rgb composite(const LayerStack& stack, const Rgb& paper) {
  switch (stack.compositing) {
    case Compositing::Blend: return composite_blend(stack, paper);
    case Compositing::KubelkaMunk: return composite_kubelka_munk(stack, paper);
  }
  return paper;
}

}  // namespace limner
