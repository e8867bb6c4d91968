// The painterly look's shading in stages, in Pal 2004's order (ch. IV):
//   underpainting  the base colour Cs and the underpainting, or the bare
//                  canvas of the broken silhouette (Figs. 22–23);
//   outline        the dark band where V·N is small (Fig. 21);
//   strokes        the brush strokes of each overpainting layer at the point
//                  (Figs. 24–29);
//   bump           the normal displaced by the overpainting's gray value (Fig. 31);
//   compositing    the stroke layers coloured by the light at the bumped normal
//                  (the illuminance loop, Fig. 30) and stacked with the
//                  underpainting and the outline, back to front (Figs. 27–28).
// Each stage reads the shading point and what the stages before it left in a
// PainterlyShading, and adds to it and to the layer stack; one that returns
// false has finished the point (the canvas shows) and the rest do not run.
// This header is the stages' own (painterly_*.cpp), not the look's interface.
#pragma once

#include "look/look.h"
#include "look/painterly_parameters.h"
#include "look/stroke_layer.h"
#include "pigment/paint.h"

#include <array>
#include <optional>
#include <span>

namespace limner {

// What the stages have found at one point so far.
struct PainterlyShading {
  // underpainting
  const UvProjection* projection = nullptr;  // the object's, fitted by prepare()
  float object_size = 1.0f;                  // the unit of the noise scales
  Vec3f noise_point = Vec3f::Zero();         // the paint position in object sizes
  Vec2f uv = Vec2f::Zero();
  Vec3f N = Vec3f::UnitY(), Ng = Vec3f::UnitY();  // turned toward the viewer
  float V_dot_N = 1.0f;
  std::optional<bool> near_silhouette;  // estimated once, where a rim or an outline could be
  float cue = 0.0f, depth = 0.0f;       // depth cue (Fig. 20)
  Rgb base_color = Rgb::Zero(), diffuse_color = Rgb::Zero(), shadow_color = Rgb::Zero();
  // outline
  PaintLayer outline_layer;
  // strokes
  bool paint_strokes = false;
  float stroke_opacity = 0.0f;  // the thesis' final opacity: stroke × underpainting opacity
  const StrokeHit* hits = nullptr;  // layer k's at (k − 1)·StrokeLayers::kMaxHits
  const int* hit_counts = nullptr;  // per layer
  bool bump = false;                // the strokes were probed for the bump
  Vec3f dP_ds = Vec3f::Zero(), dP_dt = Vec3f::Zero();
  float height = 0.0f, height_s = 0.0f, height_t = 0.0f;  // Σ_k weight·alpha_k here, a step along s, along t
  // bump
  Vec3f N_bumped = Vec3f::UnitY();

  // Colours shift toward the cue colour with distance (Fig. 20).
  Rgb cued(const Rgb& color, const Rgb& cue_color) const {
    return cue > 0.0f ? Rgb(color + (cue_color - color) * cue) : color;
  }
};

// The distance along the surface from the point to its silhouette (V·N = 0),
// to first order; see painterly_underpainting.cpp.
float silhouette_distance(const ShadingPoint& point, bool flipped);

// The weight of stroke layer k of `layers` at `depth` (0 near, 1 far): the
// depth fade of "fewer strokes in the distance", the finest layers first.
float stroke_layer_weight(const PainterlyParameters& p, int k, float depth);

// The Kubelka–Munk paint (S = 1) whose infinitely thick layer reflects `color`.
Paint paint_reflecting(const Rgb& color, const std::string& name);

}  // namespace limner
