// The watercolor paints a base colour stands for (docs/assets.md).
//
// Lit paint: Curtis et al. 1997 §5 let a paint be given by its colour at unit
// thickness over white (R_w) and over black (R_b). The base colour C is taken
// as R_w, and R_b = kOverBlackFraction · R_w (for a layer of thickness
// 1/kPaintDensity rather than 1): a paint that mostly absorbs
// and scatters little, as watercolour pigments do, so thin layers are
// transparent (the paper shows through) and thick ones saturate towards a
// deep C (R∞ is darker and more saturated than C; a red stays red).
//
// Shadow paint: Lum & Ma 2001 §5 paint the unlit side in a cool colour under
// a warm lit one; the shadow companion of C is darker and cooler: C moved
// kShadowCooling of the way towards a blue grey of C's luminance, times
// kShadowValue, then inverted as the lit paint is.
//
// Both are closed forms, evaluated per shading point (no second pyramid of
// K, S per texel), with the last result kept per thread for the next point
// of the same colour; bench/material_bench.cpp measures what they cost.
#pragma once

#include "core/color.h"
#include "pigment/paint.h"

namespace limner {

inline constexpr float kOverBlackFraction = 0.2f;
// K and S are scaled by this, so the colours above belong to a layer of
// thickness 1/kPaintDensity = 0.5: about what the lit layer's default
// lighting paints (k_diffuse 0.45), so a lit wash shows the base colour.
inline constexpr float kPaintDensity = 2.0f;
inline constexpr float kShadowCooling = 0.4f;
inline constexpr float kShadowValue = 0.5f;

// C clamped into the range the inversion accepts.
Rgb paintable_color(const Rgb& base_color);
// The darker, cooler companion colour of C (before inversion).
Rgb shadow_color_of(const Rgb& base_color);

// K, S of the lit and shadow paints of a base colour (name left empty: per point, no allocation).
void lit_paint_of(const Rgb& base_color, Rgb& K, Rgb& S);
void shadow_paint_of(const Rgb& base_color, Rgb& K, Rgb& S);

}  // namespace limner
