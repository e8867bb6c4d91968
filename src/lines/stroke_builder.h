// From sampled chains to styled strokes: visible and hidden runs split where
// the invisibility changes, hidden runs dropped, dashed or faint; widths in
// pixels or a fraction of the object, tapered at the ends and scaled by
// depth; wobble and sketchy overdraw displaced by noise looked up at the
// object-space point, so they stay on the surface as it moves.
#pragma once

#include "lines/line_style.h"
#include "lines/line_visibility.h"
#include "lines/stroke.h"

#include <vector>

namespace limner {

struct StrokeContext {
  int object = 0;
  float object_radius_pixels = 100.0f;  // the object's bounding-sphere radius on the film
  float object_distance = 1.0f;         // the object's centre from the eye
  float object_size = 1.0f;             // half the object's bounding box diagonal, object space
  Rgb material_color = Rgb::Ones();     // the object's material's mean base colour (color_from material)
};

// Appends the strokes of `chain` drawn in `style` to `strokes`.
void build_strokes(const SampledChain& chain, const LineStyle& style, const StrokeContext& context,
                   std::vector<Stroke>& strokes);

}  // namespace limner
