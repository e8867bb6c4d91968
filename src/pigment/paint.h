// A paint: absorption K and scattering S per unit thickness, per linear RGB
// channel, as in Curtis et al. 1997 §5 — either given directly or recovered
// from how the paint looks over white and over black.
#pragma once

#include "core/color.h"
#include "core/error.h"

#include <string>

namespace limner {

struct Paint {
  std::string name;
  Rgb K = Rgb::Zero();  // absorption, ≥ 0
  Rgb S = Rgb::Zero();  // scattering, ≥ 0
  // How much the pigment settles into the paper's valleys, 0 (staining, smooth)
  // to 1 (strongly granulating): Curtis et al. 1997 give each pigment a
  // granularity γ; the watercolor's granulation effect scales by it.
  float granulation = 0.0f;
};

// Curtis' inversion (§5): the K, S whose layer of unit thickness has colour
// `over_white` (R_w) over white paper and `over_black` (R_b) over black, linear.
// Needs 0 < R_b < R_w < 1 in every channel; otherwise throws a BadInput Error
// at `where` naming the offending channel.
Paint paint_from_appearance(const std::string& name, const Rgb& over_white, const Rgb& over_black,
                            const SourceLocation& where);

// The same inversion for one channel, without errors: false when the colours
// break 0 < R_b < R_w < 1 or are too close to tell the opacity (K, S are then unset).
bool km_from_appearance(double over_white, double over_black, double& K, double& S);

}  // namespace limner
