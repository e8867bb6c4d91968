// The parameters of the `painterly` look (Pal 2004), as a style in a scene
// file gives them; every key, its default and range is documented in
// docs/painterly.md.
#pragma once

#include "core/color.h"
#include "core/error.h"
#include "core/parameter_table.h"
#include "core/parameters.h"
#include "core/preparation_cache.h"
#include "geometry/uv_projection.h"
#include "look/layer_stack.h"
#include "pigment/paint.h"
#include "texture/brush_image.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace limner {

struct SceneDesc;

enum class PaintedSides { Double, Single };

// Where the broken edge and the outline are measured from: Pal's V·N at the
// point, or the silhouette lines of the lines module (src/lines).
enum class EdgeSource { Normal, Lines };

// The underpainting: painted where the angle between V and N is below
// threshold + noise (Pal 2004, Figs. 22–23); nothing is painted beyond it.
struct UnderpaintingParameters {
  Rgb color = Rgb::Zero();          // default: 0.55 × base_color
  float opacity = 1.0f;             // [0, 1]
  float threshold_degrees = 70.0f;  // [0, 90]
  float noise_degrees = 8.0f;       // ≥ 0: the threshold varies by ±noise
  float noise_scale = 0.15f;        // > 0, in object sizes (half the bounding box diagonal)
  // `edge: "lines"` (default): bare (the broken edge) beyond the angle and
  // within edge_width ± edge_noise pixels of the object's visible silhouette
  // lines; `"normal"`: beyond the angle near a silhouette (silhouette_band).
  EdgeSource edge = EdgeSource::Lines;
  float edge_width = 6.0f;          // ≥ 0, pixels
  float edge_noise = 3.0f;          // ≥ 0, pixels: the width varies by ± this
};

// The outline: where V·N < threshold + noise (Pal 2004, ch. III).
struct OutlineParameters {
  Rgb color = Rgb(0.02f, 0.015f, 0.012f);
  float opacity = 0.8f;       // [0, 1]
  float threshold = 0.45f;    // on V·N, [0, 1]: larger is thicker
  float noise = 0.12f;        // ≥ 0: the threshold varies by ±noise
  float noise_scale = 0.08f;  // > 0, in object sizes
  bool above_strokes = false; // the thesis paints it under the strokes
  // `source: "lines"`: no V·N band; the silhouette lines drawn as strokes
  // `width` pixels wide whose width varies by ± noise/threshold (Pal's noise).
  EdgeSource source = EdgeSource::Lines;
  float width = 3.0f;         // ≥ 0, pixels
};

struct StrokeJitter {
  float position = 0.6f;          // [0, 1]: of a tile; 1 puts a stroke's centre anywhere in its tile
  float scale = 0.3f;             // [0, 0.95]: size varies by ±scale
  float rotation_degrees = 20.0f; // [0, 180]: angle varies by ±rotation
  float color = 0.15f;            // [0, 1]: each channel varies by ±color (relative)
};

struct StrokeParameters {
  int layers = 4;                 // [0, 32]: layer k tiles texture space k×k times
  std::vector<std::shared_ptr<const BrushImage>> brushes;  // default: builtin round, flat, tapered
  float opacity = 0.75f;          // [0, 1]
  float size = 1.3f;              // (0, 4]: a stroke's width in tiles
  float rotate_degrees = 0.0f;    // the strokes' mean direction in UV space
  int tones = 4;                  // [0, 64]: 0 continuous; n ≥ 2: each stroke takes one of n light levels
  StrokeJitter jitter;
  float noise = 0.15f;            // ≥ 0: ss, tt perturbed by ±noise tiles
  float noise_scale = 0.5f;       // > 0, in object sizes
  float thickness = 1.0f;         // > 0: km paint thickness of a fully opaque stroke
};

// Atmospheric perspective (Pal 2004, Fig. 20) and, by option, the thesis'
// future work "dynamic stroke depth": fewer stroke layers in the distance.
// near and far are distances from the eye in world units, read as fractions
// of the scene's size (half the diagonal of every object's world bounds) with
// `units: "relative"` (the default), so a scene scaled as a whole keeps its
// atmosphere, or as given with `units: "absolute"`.
struct DepthCueParameters {
  bool enabled = false;           // true when the style has `depth_cue`
  Rgb color = Rgb(0.75f, 0.8f, 0.9f);
  float near = 0.0f;              // ≥ 0: no shift closer than this (world units, resolved)
  float far = 100.0f;             // > near: full shift (× amount) from here on (world units, resolved)
  float amount = 1.0f;            // [0, 1]
  bool fewer_strokes = false;
  int far_layers = 1;             // [0, layers]: stroke layers left at `far`
};

struct BumpParameters {
  float strength = 0.0f;          // ≥ 0; 0 is off
};

// Paints for `compositing: "km"`: the stroke pigment is a mixture of these.
struct StrokePaints {
  Paint base, diffuse, shadow;
};

// The colours that follow the base colour when a style does not set them:
// lit towards a warm white, shadow darker and cooler, underpainting darker.
Rgb painterly_diffuse_color_of(const Rgb& base_color);
Rgb painterly_shadow_color_of(const Rgb& base_color);
Rgb painterly_underpainting_color_of(const Rgb& base_color);

// Which colours a point of an object with a material takes from its base
// colour (ShadingPoint::base_color): those the style does not set.
struct ColorsFromMaterial {
  bool base = true, diffuse = true, shadow = true, underpainting = true;
};

struct PainterlyParameters {
  Rgb base_color = Rgb(0.45f, 0.2f, 0.09f);
  ColorsFromMaterial from_material;
  Rgb diffuse_color = Rgb::Ones();  // default: base + 0.45·((1, 0.95, 0.85) − base)
  Rgb shadow_color = Rgb::Zero();   // default: 0.3·base + (0.01, 0.015, 0.05)
  PaintedSides sides = PaintedSides::Double;
  float transmission = 0.0f;      // ≥ 0: light from behind a thin surface, scaled
  uint32_t seed = 0;
  UvProjectionSpec uv;
  UnderpaintingParameters underpainting;
  OutlineParameters outline;
  StrokeParameters strokes;
  DepthCueParameters depth_cue;
  BumpParameters bump;
  Compositing compositing = Compositing::Blend;
  StrokePaints paints;            // used with Compositing::KubelkaMunk
  // The bare rim and the outline are painted only this close to a silhouette
  // (in object sizes, along the surface): see PainterlyLook.
  float silhouette_band = 0.6f;   // > 0; on a unit sphere: rims from 44° on
  SourceLocation where;           // the style, for errors found later (prepare)
};

// Reads every key (and calls finish() on each nested object; the caller
// finishes the top level). Brushes are loaded here, relative to the scene
// file's folder; `scene` (may be null) provides the scene's `paints`.
// Brush images are kept in `cache` (kind "brush") when it is not null.
PainterlyParameters read_painterly_parameters(const Parameters& params, const SceneDesc* scene,
                                              PreparationCache* cache = nullptr);

// Half the diagonal of the world-space bounds of every object of `scene`
// (1 without objects): what relative depth-cue distances are fractions of.
float scene_size(const SceneDesc* scene);

// The depth cue's defaults in scene sizes: from the eye out to 4 scene sizes.
inline constexpr float kDefaultDepthCueFar = 4.0f;

// The painterly style's keys, declared once (core/parameter_table.h); docs/painterly.md § Reference lists them.
std::vector<ParameterTable> painterly_parameter_tables();

}  // namespace limner
