// Pixels next to a pixel of another kind: the boundary finding that edge
// darkening (silhouettes) and the overlaps (object boundaries) share.
#pragma once

#include "core/stop_request.h"
#include "media/layer_buffer.h"

#include <tbb/parallel_for.h>

#include <cstdint>
#include <vector>

namespace limner {

// Per window pixel, 1 where it shows an object and one of its 4 neighbours q
// that shows one too has beside(i, q) true; rows in parallel.
template <class Beside>
std::vector<uint8_t> pixels_beside(const FrameGeometry& g, Beside beside) {
  std::vector<uint8_t> marked(g.object.size(), 0);
  tbb::parallel_for(0, g.height, [&](int y) {
    throw_if_stop_requested();
    for (int x = 0; x < g.width; ++x) {
      const size_t i = g.index(x, y);
      if (g.object[i] < 0) continue;
      auto test = [&](int qx, int qy) {
        if (qx < 0 || qy < 0 || qx >= g.width || qy >= g.height) return false;
        const size_t q = g.index(qx, qy);
        return g.object[q] >= 0 && beside(i, q);
      };
      marked[i] = test(x - 1, y) || test(x + 1, y) || test(x, y - 1) || test(x, y + 1);
    }
  });
  return marked;
}

}  // namespace limner
