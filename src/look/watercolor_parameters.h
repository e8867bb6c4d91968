// The parameters of the `watercolor` look (Lum & Ma 2001) as a style holds
// them; docs/watercolor.md documents every key with its default.
//
//   {"look": "watercolor",
//    "layers": [ {layer}, … ],          bottom (first painted) first; default: a
//                                       warm diffuse layer and a cool unlit layer
//    "orientation": {seeds, smoothing_passes, seed, umbilic_anisotropy,
//                    reliable_anisotropy, fill_passes},
//    "two_sided": true}
//
//   layer = {"kind": "diffuse" | "unlit" | "brush",
//            "paint": paint (pigment/paint_library.h),
//            "texture": {noise_scale, octaves, seed, gain_before: {gain, bias},
//                        gain_after: {gain, bias}, follow: "max" | "min",
//                        length, step, kernel: "hann" | "box", strength,
//                        method: "fast" | "exact", units: "relative" | "absolute"},
//            diffuse: k_diffuse, k_specular, shininess, minimal_mixing
//            unlit:   k_ambient
//            brush:   lighting: "unlit" | "diffuse", then that lighting's keys
//            any:     thickness_gain: {gain, bias}, edge_softening: {amount, power},
//                     effects: {…} (look/layer_effects.h, over the style's)}
//   "effects": {…}                     the media effects of every layer (look/layer_effects.h)
//
// A key that belongs to another kind of layer is an error saying so; any
// other unknown key is an error with a "did you mean".
#pragma once

#include "core/parameter_table.h"
#include "core/parameters.h"
#include "geometry/direction_field.h"
#include "look/layer_effects.h"
#include "look/surface_preparation.h"
#include "pigment/paint.h"
#include "pigment/paint_library.h"
#include "texture/gain_bias.h"

#include <string>
#include <vector>

namespace limner {

enum class LayerKind { Diffuse, Unlit, Brush };
// Which of the paper's two thickness formulas a layer uses (a brush layer may use either).
enum class LayerLighting { Diffuse, Unlit };
// Exact: LIC per shading point (the paper's way); Fast: Fast LIC at the
// vertices, interpolated, and on triangles too big for the noise (an edge
// longer than kLicPatchSpacing × noise_scale) exact LIC at a grid of texels
// inside them (look/surface_preparation.h), so the mesh never shows through.
enum class LicMethod { Fast, Exact };
// How a texture's lengths (noise_scale, length, step) are given: as fractions
// of the object's size (look/object_size.h: half its bounding-box diagonal in
// object space), so one style reads the same on a 0.15-unit bunny and a
// 1000-unit engine; or in object-space units, as scenes before issue 11 did.
enum class LengthUnits { Relative, Absolute };

struct LayerTexture {
  LicTextureKey source;          // direction followed, noise, gain/bias before LIC, LIC parameters, in `units`
  GainBias after;                // applied to the LIC value
  float strength = 0.5f;         // 0 = untextured; thickness × (1 − strength + 2·strength·t)
  LicMethod method = LicMethod::Fast;
  LengthUnits units = LengthUnits::Relative;

  bool enabled() const { return strength > 0.0f; }
  // `source` with its lengths in object-space units, for an object of size `object_size`.
  LicTextureKey resolved(float object_size) const;
};

// The default texture lengths, in object sizes: on the built-in teapot
// (size 1.37) they are the 0.08 and 0.25 units the demo used before they
// became relative, on the unit sphere (size 1.73) about the 0.1 and 0.3 of
// the paper-figure examples.
inline constexpr float kDefaultNoiseScale = 0.06f;
inline constexpr float kDefaultLicLength = 0.18f;
// With "units": "absolute" the defaults are the object-space values they had before.
inline constexpr float kAbsoluteNoiseScale = 0.08f;
inline constexpr float kAbsoluteLicLength = 0.25f;

struct EdgeSoftening {
  float amount = 0.0f;  // 0 = none; 1 = no paint at all where V·N = 0
  float power = 2.0f;   // larger: only closer to the silhouette

  bool enabled() const { return amount > 0.0f; }
};

// Where a layer's paint comes from. The material's paints are those of its
// base colour (material/material_paint.h): the lit paint for diffuse lighting,
// the cooler, darker shadow paint for unlit lighting.
enum class PaintSource {
  Named,            // `paint` always (a name, K/S or over_white/over_black)
  FromMaterial,     // "paint": "from_material": the material's, `paint` (the kind's default) without one
  MaterialIfAny,    // no `paint` key: the same, the default
};

// The paint value that asks for the material's paint.
inline constexpr const char* kFromMaterialPaint = "from_material";

struct WatercolorLayer {
  LayerKind kind = LayerKind::Diffuse;
  LayerLighting lighting = LayerLighting::Diffuse;
  Paint paint;
  PaintSource paint_source = PaintSource::MaterialIfAny;
  LayerTexture texture;
  // diffuse lighting: thickness (1 − (V·R)^n k_specular) k_diffuse [· (L·N) with minimal_mixing]
  float k_diffuse = 0.45f;
  float k_specular = 1.0f;
  float shininess = 8.0f;
  bool minimal_mixing = false;
  // unlit lighting: thickness (1 − L·N) k_ambient
  float k_ambient = 1.2f;
  GainBias thickness_gain;  // on the lighting term in [0, 1], before the k factor
  EdgeSoftening edge_softening;
  LayerEffects effects;     // all off when the scene's render.effects is false
};

struct WatercolorParameters {
  std::vector<WatercolorLayer> layers;
  OrientationOptions orientation;
  // The orientation's keys declared prepared() in its table, as a cache key
  // (core/prepared_parameters.h): a surface is prepared again when one changes.
  ContentKey orientation_key;
  bool two_sided = true;  // paint back faces (the inside of a cup) with the flipped normal
};

// The default paints of each kind (warm diffuse, cool unlit).
inline constexpr const char* kDefaultDiffusePaint = "brilliant_orange";
inline constexpr const char* kDefaultUnlitPaint = "french_ultramarine";
inline constexpr const char* kDefaultBrushPaint = "burnt_umber";
// The unlit layer's thickness_gain when the style has no `layers` (explicit layers default to none).
inline constexpr GainBias kDefaultUnlitThicknessGain{0.65f, 0.35f};

// The layers a style without `layers` paints, as explicit `layers` JSON that
// reads back to the same parameters (so a preview can offer them for editing).
Json default_watercolor_layers_json();

// Reads a watercolor style (everything but `look`, which the scene read).
// Paints are resolved through `paints` (built-ins plus the scene's). Does
// not call params.finish() on the style itself; it finishes every nested object.
// With `effects` false (render.effects) every layer's effects are off; their
// keys are still read and checked.
WatercolorParameters read_watercolor_parameters(const Parameters& params, const PaintLibrary& paints,
                                                bool effects = true);

// The watercolor style's keys, declared once (core/parameter_table.h): the
// style, its layers, their textures, gains, edge softening and media
// effects, and the orientation; docs/watercolor.md § Reference lists them.
std::vector<ParameterTable> watercolor_parameter_tables();

}  // namespace limner
