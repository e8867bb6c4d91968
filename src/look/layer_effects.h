// The watercolor media effects one paint layer receives (issue 13; docs/
// watercolor.md § Paper and media), after MNPR (Montesdeoca et al. 2017–18),
// Bousseau et al. 2006 and Curtis et al. 1997. Each acts on the layer's
// pigment thickness before the layers are mixed by Kubelka–Munk, so the
// mixing stays physical. Turbulence is object-space noise applied while
// shading; the others need neighbouring pixels and run as image-space passes
// over the whole frame (media/). Lengths are in pixels of the scene's image
// size, so a preview at a lower resolution shows the same picture.
//
// A style's "effects" object sets them for all its layers, a layer's own
// "effects" object overrides them key by key (a style's defaults are these,
// but granulation 0.5: watercolor_parameters.cpp):
//   {"turbulence": 0.25, "turbulence_scale": 0.44 (object sizes),
//    "granulation": 1,
//    "edge_darkening": 0.6, "edge_width": 3, "edge_threshold": 0.03,
//    "dry_brush": 0, "dry_brush_threshold": 0.15,
//    "bleeding": 0, "bleeding_radius": 6, "bleeding_depth": 0.02,
//    "wobble": 0, "wobble_scale": 40,
//    "overlap": 0, "overlap_width": 3}
#pragma once

#include "core/color.h"
#include "core/parameter_table.h"
#include "core/parameters.h"
#include "material/texture_image.h"

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace limner {

inline constexpr float kDefaultTurbulenceScale = 0.44f;          // object sizes
inline constexpr float kDefaultAbsoluteTurbulenceScale = 0.6f;   // object units

// The effects whose strength a control can drive, by their keys' names.
enum class ControlledEffect { Turbulence, Granulation, EdgeDarkening, DryBrush, Bleeding, Wobble, Overlap };
inline constexpr int kControlledEffectCount = 7;
inline constexpr std::array<const char*, kControlledEffectCount> kControlledEffectNames = {
    "turbulence", "granulation", "edge_darkening", "dry_brush", "bleeding", "wobble", "overlap"};

// Art direction per vertex or by a texture (docs/watercolor.md § Art
// direction): each channel r, g, b, a of the object's vertex colours (glTF
// COLOR_0, interpolated) or of an image (at the surface's uv, the value as
// stored in the file) scales one effect's strength: 0 turns it off there, 1
// leaves it as the keys set it. {"from": "vertex_colors" | "file.png",
// "r": "bleeding", "g": …, "b": …, "a": …}.
struct EffectControl {
  bool vertex_colors = false;
  std::shared_ptr<const TextureImage> image;  // read when the style is read
  std::array<int, kControlledEffectCount> channel{-1, -1, -1, -1, -1, -1, -1};  // per effect: 0–3, −1 = not controlled

  bool active() const { return vertex_colors || image != nullptr; }
  bool controls(ControlledEffect effect) const { return active() && channel[int(effect)] >= 0; }
  bool controls_a_pass() const {  // an effect of the image-space passes (all but turbulence)
    for (int e = 1; e < kControlledEffectCount; ++e)
      if (controls(ControlledEffect(e))) return true;
    return false;
  }
};

struct LayerEffects {
  // Density variation: thickness × (1 + turbulence·n), n low-frequency 3D
  // Perlin noise in object space with features of turbulence_scale, in the
  // units of the layer's texture (issue 11: object sizes unless its texture
  // says "units": "absolute"); 0 = the default, 0.44 object sizes or 0.6
  // object units (the same on the built-in teapot).
  float turbulence = 0.25f;
  float turbulence_scale = 0.0f;
  // Pigment in the paper's valleys: thickness × (1 + γ(1 − 2h)), h the paper
  // height in [0, 1], γ = granulation × the paint's granulation.
  float granulation = 1.0f;
  // Pigment carried to where a wash ends: thickness × (1 + edge_darkening·(1 − d/w)²)
  // within w = edge_width pixels of the layer region's boundary (where its
  // thickness falls below edge_threshold) or of a silhouette.
  float edge_darkening = 0.6f;
  float edge_width = 3.0f;
  float edge_threshold = 0.03f;
  // Paper peaks left bare where the layer is thin: thickness 0 where it is
  // below dry_brush_threshold and h > 1 − dry_brush·(1 − thickness/threshold).
  float dry_brush = 0.0f;
  float dry_brush_threshold = 0.15f;
  // Wet-in-wet: pigment (thickness and K, S) spread over bleeding_radius
  // pixels, not across a depth step larger than bleeding_depth (relative).
  float bleeding = 0.0f;
  float bleeding_radius = 6.0f;
  float bleeding_depth = 0.02f;
  // Wash boundaries displaced up to `wobble` pixels by image-space noise of
  // wobble_scale pixels (fixed to the paper); at a silhouette this leaves
  // gaps of bare paper.
  float wobble = 0.0f;
  float wobble_scale = 40.0f;
  // Washes running over their neighbours at object boundaries: up to
  // overlap_width pixels past the boundary, onto another object's paint, a
  // glaze of overlap × the thickness at the nearest pixel of this wash.
  float overlap = 0.0f;
  float overlap_width = 3.0f;
  // Strengths driven per vertex or by a texture (none by default).
  EffectControl control;

  // Whether any image-space pass has work to do.
  bool needs_passes() const {
    return granulation > 0.0f || edge_darkening > 0.0f || dry_brush > 0.0f || bleeding > 0.0f || wobble > 0.0f ||
           overlap > 0.0f;
  }
};

// The AOV of layer `layer`'s control of `effect` (written by the look, read by the media passes).
inline std::string media_control_aov(int layer, ControlledEffect effect) {
  return "layer" + std::to_string(layer) + ".control." + kControlledEffectNames[int(effect)];
}

// Reads an "effects" object's keys over `fallback` (absent keys keep its values).
LayerEffects read_layer_effects(const Parameters& effects, const LayerEffects& fallback);

// A watercolor style's effects when it gives none (granulation ½).
LayerEffects style_layer_effects();

// The effects' keys at `scope` ("watercolor:effects", or a layer's, whose
// defaults are its style's) and those of its control, declared once.
std::vector<ParameterTable> layer_effects_parameter_tables(const std::string& scope, bool per_layer);

// Every effect off (the switch render.effects = false).
LayerEffects no_layer_effects();

// What the image-space passes need of one paint layer of a look.
struct MediaLayer {
  Rgb K = Rgb::Zero();
  Rgb S = Rgb::Zero();
  float granulation = 0.0f;  // the paint's own (pigment/paint.h)
  LayerEffects effects;
  uint32_t seed = 0;         // the layer's noise seed (its texture's; the layer index by default)
};

}  // namespace limner
