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
  // Curtis et al. 1997 §5, from the paper upward (DESIGN.md §3): each layer,
  // bottom first, goes over what is already on the paper, R ← R_i + T_i²·R/(1 − R_i·R).
  // (Stacking the layers first and the stack over the paper would use the
  // stack's reflectance from below, which differs from its reflectance from above.)
  Rgb reflectance = paper;
  for (const PaintLayer& layer : stack.layers) {
    if (layer.thickness <= 0.0f) continue;
    reflectance = km_over_paper(km_layer(layer.K, layer.S, layer.thickness), reflectance);
  }
  return reflectance;
}

Rgb composite(const LayerStack& stack, const Rgb& paper) {
  switch (stack.compositing) {
    case Compositing::Blend: return composite_blend(stack, paper);
    case Compositing::KubelkaMunk: return composite_kubelka_munk(stack, paper);
  }
  return paper;
}

}  // namespace limner
