// Kubelka–Munk layers of paint, after Curtis, Anderson, Seims, Fleischer and
// Salesin, "Computer-Generated Watercolor", SIGGRAPH 1997, §5 (as used by
// Lum & Ma 2001, §5). Every function works per RGB channel on linear values.
//
// A layer of absorption K, scattering S (per unit thickness) and thickness x has
//   a = 1 + K/S,  b = √(a² − 1),  c = a·sinh(bSx) + b·cosh(bSx),
//   R = sinh(bSx)/c,  T = b/c.
// The limits are well defined and handled: S = 0 (pure absorber) gives R = 0,
// T = exp(−Kx); K = 0 (pure scatterer) gives R = Sx/(1 + Sx), T = 1/(1 + Sx);
// K = S = 0 (clear medium) and x = 0 give R = 0, T = 1. Thick layers do not
// overflow. A negative thickness counts as 0.
#pragma once

#include "core/color.h"

namespace limner {

// Reflectance R and transmittance T of one layer (or of a composite of layers).
struct KmLayer {
  Rgb R = Rgb::Zero();
  Rgb T = Rgb::Ones();
};

// One layer of K, S (non-negative, per unit thickness) and thickness x.
KmLayer km_layer(const Rgb& K, const Rgb& S, float thickness);

// Layer `top` over layer `bottom` (Curtis §5):
//   R = R1 + T1²·R2/(1 − R1·R2),  T = T1·T2/(1 − R1·R2).
KmLayer km_stack(const KmLayer& top, const KmLayer& bottom);

// Final reflectance of `layer` over opaque paper of reflectance Rp:
//   R + T²·Rp/(1 − R·Rp).
Rgb km_over_paper(const KmLayer& layer, const Rgb& paper);

// Reflectance of an infinitely thick layer, R∞ = a − b (= 1/(a + b)); 0 for a
// clear medium (K = S = 0).
Rgb km_reflectance_infinite(const Rgb& K, const Rgb& S);

}  // namespace limner
