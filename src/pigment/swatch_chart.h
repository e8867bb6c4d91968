// A chart of paints as a painter makes one: thickness ramps over white and
// over a black stripe (how opaque a paint is), and a grid of glazes (one paint
// over another). Unlabelled; `limner paints` prints the legend.
//
// Layout, for n paints, swatch size s = swatch_pixels and gap g = max(1, s/8),
// pitch p = s + g; every swatch is an s×s square of one colour; everything
// else is bare white paper (1, 1, 1) except the black stripe:
//   width  = max(10p + 3g, g + n·p),  height = 2g + 2n·p
//   ramps:  row i (paint i, in the order given) has its swatches at y = g + i·p;
//           thickness kSwatchThicknesses[k] over white at x = g + k·p (k = 0..4);
//           a black stripe (0, 0, 0) covers x ∈ [g + 5p, 10p + 2g) over the
//           whole ramp height [0, g + n·p), and the same thicknesses over black
//           sit on it at x = 2g + 5p + k·p;
//   glazes: below the ramps, the swatch of paint i (unit thickness) over paint j
//           (unit thickness), over white, at x = g + j·p, y = 2g + n·p + i·p
//           (the diagonal is a paint over itself, i.e. thickness 2).
// Channels R, G, B, A; linear, premultiplied, A = 1 everywhere.
#pragma once

#include "io/image_buffer.h"
#include "pigment/paint.h"

#include <array>
#include <vector>

namespace limner {

inline constexpr std::array<float, 5> kSwatchThicknesses = {0.25f, 0.5f, 1.0f, 2.0f, 4.0f};

// Throws a BadInput Error if swatch_pixels < 1.
ImageBuffer render_swatch_chart(const std::vector<Paint>& paints, int swatch_pixels);

}  // namespace limner
