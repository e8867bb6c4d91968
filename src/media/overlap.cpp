// Washes running over their neighbours at object boundaries (see overlap.h).
#include "media/overlap.h"
#include "core/stop_request.h"

#include "media/distance_transform.h"
#include "media/pixels_beside.h"

#include <tbb/parallel_for.h>

#include <cmath>
#include <cstdint>

namespace limner {

OverlapGlaze overlap_glaze(const LayerBuffer& layer, const FrameGeometry& g, float pixel_scale,
                           const std::vector<bool>& painted) {
  float widest = 0.0f;
  for (const MediaLayer* paint : layer.paint_of_object)
    if (paint && paint->effects.overlap > 0.0f) widest = std::max(widest, paint->effects.overlap_width / pixel_scale);
  OverlapGlaze glaze;
  if (widest <= 0.0f) return glaze;
  const size_t count = layer.thickness.size();
  auto source = [&](size_t q) {  // q's paint when its wash can run over a neighbour, else null
    const MediaLayer* paint = layer.paint(q);
    return paint && layer.strength(q, ControlledEffect::Overlap, paint->effects.overlap) > 0.0f &&
                   layer.thickness[q] > 0.0f
               ? paint
               : nullptr;
  };
  // Pixels beside another object: only within `widest` of one can a wash reach across.
  const std::vector<uint8_t> boundary =
      pixels_beside(g, [&](size_t i, size_t q) { return g.object[q] != g.object[i]; });
  const SeedRows near_boundary(boundary, g.width, g.height, widest);
  glaze.thickness.assign(count, 0.0f);
  glaze.from.assign(count, -1);
  glaze.over.assign(count, 0);
  const int reach = int(std::ceil(widest));
  tbb::parallel_for(0, g.height, [&](int y) {
    throw_if_stop_requested();
    for (int x = 0; x < g.width; ++x) {
      const size_t i = g.index(x, y);
      const int object = g.object[i];
      if (object < 0 || !painted[object] || !(near_boundary.distance(x, y) <= widest)) continue;
      // The nearest pixel of another object's wash that reaches this far.
      int best = -1, best_d2 = 0;
      for (int dy = -reach; dy <= reach; ++dy)
        for (int dx = -reach; dx <= reach; ++dx) {
          const int qx = x + dx, qy = y + dy;
          if (qx < 0 || qy < 0 || qx >= g.width || qy >= g.height) continue;
          const int d2 = dx * dx + dy * dy;
          if (best >= 0 && d2 >= best_d2) continue;
          const size_t q = g.index(qx, qy);
          if (g.object[q] == object) continue;
          const MediaLayer* paint = source(q);
          if (!paint) continue;
          const float width = paint->effects.overlap_width / pixel_scale;
          if (float(d2) > width * width) continue;
          best = int(q);
          best_d2 = d2;
        }
      if (best < 0) continue;
      glaze.from[i] = best;
      const size_t from = size_t(best);
      glaze.over[i] = g.nearer(from, i);
      glaze.thickness[i] = layer.strength(from, ControlledEffect::Overlap, layer.paint(from)->effects.overlap) *
                           layer.thickness[from];
    }
  });
  return glaze;
}

}  // namespace limner
