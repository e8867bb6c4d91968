// Wet-in-wet bleeding stopped at depth discontinuities (see bleeding.h).
#include "media/bleeding.h"

#include "core/stop_request.h"

#include <tbb/parallel_for.h>

#include <array>
#include <cmath>
#include <limits>

namespace limner {

namespace {

// Pigment amounts at a pixel: t, and where paints differ t·K (3), t·S (3).
template <int N>
using Amounts = std::array<float, N>;

// The pixels that bleed, found once for both passes: per pixel its radius
// and depth tolerance (−1 where it does not bleed, so that nothing counts
// for it), per row the widest and narrowest radius there (−1: none bleeds).
struct Centres {
  std::vector<int> radius;
  std::vector<float> tolerance;
  std::vector<int> widest, narrowest;

  Centres(const LayerBuffer& layer, const FrameGeometry& g, float pixel_scale)
      : radius(layer.thickness.size(), 0), tolerance(layer.thickness.size(), -1.0f), widest(g.height, -1),
        narrowest(g.height, std::numeric_limits<int>::max()) {
    // Each object's radius in this image's pixels.
    std::vector<int> object_radius;
    for (const MediaLayer* paint : layer.paint_of_object)
      object_radius.push_back(paint ? std::max(1, int(std::lround(paint->effects.bleeding_radius / pixel_scale))) : 0);
    tbb::parallel_for(0, g.height, [&](int y) {
      for (int x = 0; x < g.width; ++x) {
        const size_t i = g.index(x, y);
        const MediaLayer* paint = layer.paint(i);
        if (!paint || !(layer.strength(i, ControlledEffect::Bleeding, paint->effects.bleeding) > 0.0f)) continue;
        radius[i] = object_radius[size_t(g.object[i])];
        tolerance[i] = paint->effects.bleeding_depth * g.depth[i];
        widest[y] = std::max(widest[y], radius[i]);
        narrowest[y] = std::min(narrowest[y], radius[i]);
      }
    });
  }
};

// A pass of the separable tent filter over one direction, at the pixels that
// bleed; `amounts(q)` gives the input at pixel q, `write(i, sum, weights)`
// takes the weighted sum there. A pixel q counts for the centre i when it is
// wet (has the layer) at a depth within the centre's tolerance: `wet_depth`
// is NaN where a pixel is dry, so one comparison decides. A row at a time,
// one offset at a time over the row (each pixel's sum grows in the order of
// its offsets, as one pixel at a time would), so the pixels of a row are
// summed side by side; an offset that does not count adds a weight of 0.
template <int N, typename Input, typename Output>
void filter_pass(const Centres& centres, const FrameGeometry& g, const std::vector<float>& wet_depth, bool along_rows,
                 const Input& amounts, const Output& write) {
  tbb::parallel_for(0, g.height, [&](int y) {
    throw_if_stop_requested();
    const int width = g.width, widest = centres.widest[y];
    if (widest < 0) return;
    const bool one_radius = centres.narrowest[y] == widest;  // then the weight of an offset is the same for the whole row
    const size_t row = g.index(0, y);
    const int* radius = &centres.radius[row];
    const float* centre_depth = &g.depth[row];
    const float* tolerance = &centres.tolerance[row];
    std::vector<Amounts<N>> sum(width, Amounts<N>{});
    std::vector<float> weights(width, 0.0f);
    for (int k = -widest; k <= widest; ++k) {
      // The centres whose pixel at offset k lies in the frame, and where that pixel's row starts.
      int x0 = 0, x1 = width;
      size_t first = row;
      if (along_rows) {
        x0 = std::max(0, -k);
        x1 = std::min(width, width - k);
        first = size_t(long(row) + k);
      } else {
        if (y + k < 0 || y + k >= g.height) continue;
        first = g.index(0, y + k);
      }
      const int distance = std::abs(k);
      const float row_weight = 1.0f - float(distance) / float(widest + 1);
      auto add = [&](int x, float w) {
        const Amounts<N> a = amounts(first + size_t(x));
        for (int c = 0; c < N; ++c) sum[x][c] += w * a[c];
        weights[x] += w;
      };
      if (one_radius) {  // without branches, so that the compiler can vectorise it
        for (int x = x0; x < x1; ++x)
          add(x, std::abs(wet_depth[first + size_t(x)] - centre_depth[x]) <= tolerance[x] ? row_weight : 0.0f);
      } else {
        for (int x = x0; x < x1; ++x)
          if (distance <= radius[x] && std::abs(wet_depth[first + size_t(x)] - centre_depth[x]) <= tolerance[x])
            add(x, 1.0f - float(distance) / float(radius[x] + 1));
      }
    }
    for (int x = 0; x < width; ++x)
      if (tolerance[x] >= 0.0f) write(g.index(x, y), sum[x], weights[x]);
  });
}

// Both passes with N amounts per pixel, then the blend with the layer by `bleeding`.
template <int N>
void bleed(LayerBuffer& layer, const FrameGeometry& g, const std::vector<float>& wet_depth, float pixel_scale) {
  const size_t count = layer.thickness.size();
  auto original = [&](size_t q) {
    const float t = layer.thickness[q];
    if constexpr (N == 1) {
      return Amounts<N>{t};
    } else {
      if (!layer.has(q)) return Amounts<N>{};  // dry: it counts for no centre
      const Rgb& K = layer.K_at(q);
      const Rgb& S = layer.S_at(q);
      return Amounts<N>{t, t * K[0], t * K[1], t * K[2], t * S[0], t * S[1], t * S[2]};
    }
  };
  // The row pass, where a pixel bleeds; elsewhere its own amounts (as the column pass reads them).
  std::vector<Amounts<N>> rows(count);
  tbb::parallel_for(size_t(0), count, [&](size_t i) { rows[i] = layer.has(i) ? original(i) : Amounts<N>{}; });
  const Centres centres(layer, g, pixel_scale);
  filter_pass<N>(centres, g, wet_depth, true, original,
                 [&](size_t i, const Amounts<N>& sum, float weights) {
                   for (int c = 0; c < N; ++c) rows[i][c] = sum[c] / weights;
                 });
  std::vector<float> thickness(count);
  std::vector<Rgb> K, S;
  if constexpr (N > 1) {
    K.resize(count);
    S.resize(count);
    tbb::parallel_for(size_t(0), count, [&](size_t i) {
      if (!layer.has(i)) return;
      K[i] = layer.K_at(i);
      S[i] = layer.S_at(i);
    });
  }
  filter_pass<N>(centres, g, wet_depth, false, [&](size_t q) { return rows[q]; },
                 [&](size_t i, const Amounts<N>& sum, float weights) {
                   const float b = layer.strength(i, ControlledEffect::Bleeding, layer.paint(i)->effects.bleeding);
                   const Amounts<N> own = original(i);
                   Amounts<N> mixed;
                   for (int c = 0; c < N; ++c) mixed[c] = (1.0f - b) * own[c] + b * (sum[c] / weights);
                   thickness[i] = mixed[0];
                   if constexpr (N > 1)
                     if (mixed[0] > 0.0f) {
                       K[i] = Rgb(mixed[1], mixed[2], mixed[3]) / mixed[0];
                       S[i] = Rgb(mixed[4], mixed[5], mixed[6]) / mixed[0];
                     }
                 });
  tbb::parallel_for(size_t(0), count, [&](size_t i) {
    const MediaLayer* paint = layer.paint(i);
    if (paint && layer.strength(i, ControlledEffect::Bleeding, paint->effects.bleeding) > 0.0f)
      layer.thickness[i] = thickness[i];
  });
  if constexpr (N > 1) {
    layer.K = std::move(K);
    layer.S = std::move(S);
  }
}

}  // namespace

void bleed_layer(LayerBuffer& layer, const FrameGeometry& geometry, float pixel_scale) {
  const size_t count = layer.thickness.size();
  std::vector<float> wet_depth(count);
  tbb::parallel_for(size_t(0), count, [&](size_t i) {
    wet_depth[i] = layer.has(i) ? geometry.depth[i] : std::numeric_limits<float>::quiet_NaN();
  });
  // Where every object paints this layer with one pigment (and bleeding has
  // not mixed it yet), the mixed pigment is that pigment: only t spreads.
  bool one_paint = layer.K.empty();
  const MediaLayer* first = nullptr;
  for (const MediaLayer* paint : layer.paint_of_object) {
    if (!paint) continue;
    if (!first) first = paint;
    one_paint = one_paint && (paint->K == first->K).all() && (paint->S == first->S).all();
  }
  if (one_paint)
    bleed<1>(layer, geometry, wet_depth, pixel_scale);
  else
    bleed<7>(layer, geometry, wet_depth, pixel_scale);
}

}  // namespace limner
