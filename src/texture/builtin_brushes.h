// The project's own brush-stroke images (Pal 2004 asks the user for three
// brush images, Fig. 21; these are defaults made procedurally, so nothing has
// to be shipped or licensed). Each is a square grayscale alpha mask, white =
// opaque, strokes drawn along +s (to the right):
//   round    a soft round dab with a slightly irregular rim
//   flat     a flat bristle stroke: streaks along its length from Perlin noise,
//            drying out towards its end
//   tapered  a long stroke, thin at both ends, gently curved
//   dry      a dry-brush drag: broken streaks with gaps
// Deterministic: the same name and size always give the same image.
#pragma once

#include "core/error.h"
#include "texture/brush_image.h"

#include <string>
#include <vector>

namespace limner {

std::vector<std::string> builtin_brush_names();

// The built-in brush `name` (without the "builtin:" prefix) at size×size
// texels; an unknown name is a BadInput error at `where` with a suggestion.
BrushImage make_builtin_brush(const std::string& name, const SourceLocation& where, int size = 128);

}  // namespace limner
