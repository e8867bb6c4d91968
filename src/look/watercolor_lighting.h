// The pigment-based lighting model of Lum & Ma 2001, §5: paint is added
// where the surface is dark, the inverse of Phong's adding of light.
//   diffuse thickness = (1 − (V·R)^n k_specular) k_diffuse
//   minimal mixing    = (1 − (V·R)^n k_specular) (L·N) k_diffuse
//   unlit thickness   = (1 − L·N) k_ambient
// (the paper prints k_ambient in the minimal-mixing formula; it is the
// diffuse layer's thickness, so limner scales it by k_diffuse). Every
// layer then gets
//   x = k · G(ℓ) · (1 − s + 2·s·t) · (1 − a·(1 − V·N)^p)
// with ℓ the bracketed lighting term in [0, 1], G the layer's
// thickness_gain (gain/bias; the paper's Fig. 7 applies it to the unlit
// layer), t ∈ [0, 1] the layer's texture at the point and s its strength
// (the mean of t is about ½, so s changes contrast, not the amount of
// paint), a and p the edge softening (Fig. 8).
//
// Several lights (the paper has one). Each non-ambient light i with unit
// direction L_i, weight w_i = luminance(radiance_i) (colour × intensity ×
// falloff) and shadow visibility v_i contributes:
//   E = min(1, Σ_i v_i w_i max(0, N·L_i) + Σ_ambient w_a)   — light adds up, as in Phong;
//   H_n = max_i v_i min(1, w_i) max(0, V·R_i)^n, R_i = 2(N·L_i)N − L_i, over lights with N·L_i > 0
//                                                            — the brightest highlight is the one left unpainted:
//                                                              two highlights do not make the paper whiter;
// and the paper's L·N becomes E, its (V·R)^n becomes H_n. With one white
// directional light of intensity 1, no ambient light and no shadow these are
// the paper's formulas exactly. The light's colour is not used: in a
// watercolor the colour of light is the choice of paints.
#pragma once

#include "core/math.h"
#include "look/shading_point.h"
#include "look/watercolor_parameters.h"

#include <span>

namespace limner {

// E: how lit the point is, in [0, 1].
float watercolor_lightness(const Vec3f& N, std::span<const LightSample> lights);
// H_n: the highlight, in [0, 1].
float watercolor_highlight(const Vec3f& N, const Vec3f& V, std::span<const LightSample> lights, float shininess);

// ℓ for `layer` from E and its H_n, in [0, 1], before thickness_gain.
float layer_lighting_term(const WatercolorLayer& layer, float lightness, float highlight);
// 1 − a·(1 − max(0, V·N))^p (1 without softening).
float edge_softening_factor(const EdgeSoftening& softening, float V_dot_N);
// 1 − s + 2·s·t (1 for s = 0).
float texture_modulation(float strength, float texture);

// The whole thickness x of `layer` (see the top), for a texture value t.
float layer_thickness(const WatercolorLayer& layer, float lightness, float highlight, float V_dot_N, float texture);

}  // namespace limner
