// Watercolor paints from a base colour; see material_paint.h.
#include "material/material_paint.h"

#include "core/math.h"

namespace limner {

namespace {

// Outside it the inversion is undefined (R_w = 1: no paint; R_w = 0: infinitely absorbing).
constexpr float kLowest = 0.004f, kHighest = 0.96f;

void invert(const Rgb& over_white, Rgb& K, Rgb& S) {
  for (int c = 0; c < 3; ++c) {
    double k = 0.0, s = 0.0;
    if (km_from_appearance(over_white[c], kOverBlackFraction * over_white[c], k, s)) {
      K[c] = kPaintDensity * float(k);
      S[c] = kPaintDensity * float(s);
    } else {
      K[c] = S[c] = 0.0f;  // not reached for paintable colours; a clear channel if it were
    }
  }
}

}  // namespace

Rgb paintable_color(const Rgb& base_color) {
  Rgb c = base_color;
  for (int i = 0; i < 3; ++i) c[i] = std::isfinite(c[i]) ? std::clamp(c[i], kLowest, kHighest) : kHighest;
  return c;
}

Rgb shadow_color_of(const Rgb& base_color) {
  const Rgb c = paintable_color(base_color);
  // A blue grey of luminance 1 (French ultramarine's hue, lightened).
  const Rgb cool = Rgb(0.55f, 0.7f, 1.0f) / luminance(Rgb(0.55f, 0.7f, 1.0f));
  return paintable_color(kShadowValue * ((1.0f - kShadowCooling) * c + kShadowCooling * luminance(c) * cool));
}

namespace {

// The last inversion on this thread: neighbouring samples of a constant
// colour (or of one texel) ask for the same paint again. A pure function's
// memo, so the result does not depend on the order of samples.
struct PaintMemo {
  Rgb color = Rgb::Constant(-1.0f);
  Rgb K = Rgb::Zero(), S = Rgb::Zero();

  template <typename Make>
  void get(const Rgb& base_color, Rgb& K_out, Rgb& S_out, Make&& make) {
    if (!(color == base_color).all()) {
      make(base_color, K, S);
      color = base_color;
    }
    K_out = K;
    S_out = S;
  }
};

}  // namespace

void lit_paint_of(const Rgb& base_color, Rgb& K, Rgb& S) {
  thread_local PaintMemo memo;
  memo.get(base_color, K, S, [](const Rgb& c, Rgb& k, Rgb& s) { invert(paintable_color(c), k, s); });
}

void shadow_paint_of(const Rgb& base_color, Rgb& K, Rgb& S) {
  thread_local PaintMemo memo;
  memo.get(base_color, K, S, [](const Rgb& c, Rgb& k, Rgb& s) { invert(shadow_color_of(c), k, s); });
}

}  // namespace limner
