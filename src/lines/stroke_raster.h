// Antialiased ribbons: each stroke is the union of round-capped segments
// whose radius varies linearly along each segment; a pixel's coverage by a
// stroke is the largest of its segments' (a stroke never darkens itself
// twice), from the distance of the pixel centre to the segment with a
// one-pixel ramp. Strokes are composited in order over the finished pixel:
// an alpha blend, or for watercolor a Kubelka–Munk glaze — the line layer is
// the top layer, so R = R_l + T_l²·R/(1 − R_l·R) on the finished colour R is
// exact (Curtis et al. 1997 §5), with T_l, R_l of the line's paint at
// thickness × coverage. Each pixel depends only on the strokes, so the
// result is the same for any thread count and tile order.
#pragma once

#include "io/image_buffer.h"
#include "lines/stroke.h"

namespace limner {

struct LineCompositeOptions {
  Rgb paper = Rgb::Ones();  // the colour under a pixel the camera sees no object in
  int alpha_channel = -1;   // film channel for lines.alpha, −1 for none
  int type_channel = -1;    // film channel for lines.type (the most covering stroke's LineType), −1 for none
  int threads = 0;          // 0 = all
};

// Coverage of the pixel centred at `pixel` by `stroke` (0…1), for tests.
float stroke_coverage(const Stroke& stroke, const Vec2f& pixel);

// Composites `drawing` onto the film's premultiplied R, G, B, A (channels 0–3).
void composite_line_drawing(const LineDrawing& drawing, ImageBuffer& film, const LineCompositeOptions& options);

}  // namespace limner
