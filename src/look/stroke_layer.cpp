// Tiled, jittered brush-stroke layers: Pal 2004, ch. III "Overpainting" and
// ch. IV "Layers and Compositing" (repeat(x, f) = mod(x·f, 1), Figs. 24–26, 29).
#include "look/stroke_layer.h"

#include "core/random.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace limner {

namespace {

// The stroke generator of one tile: draws in a fixed order so that a
// placement can be cut short once its centre is known to be too far away.
// Seeded by one mix of the tile indices into the layer's hash of (seed, layer).
struct TileDraw {
  HashRng rng;
  TileDraw(uint64_t layer_hash, int64_t i, int64_t j)
      : rng(mix64(layer_hash + uint64_t(i) * 0x9e3779b97f4a7c15ull + uint64_t(j) * 0xc2b2ae3d27d4eb4full)) {}
  float symmetric() { return 2.0f * rng.next_float() - 1.0f; }  // [−1, 1)
};

// What decides whether a tile's stroke can reach a point, from one 64-bit draw
// split into four 16-bit fields (ample for placing a stroke within its tile):
// the brush, the centre's jitter along s and t, and the scale's jitter.
struct TileShape {
  int brush;
  float jitter_s, jitter_t, jitter_scale;  // each in [−1, 1)
  TileShape(TileDraw& draw, size_t brush_count) {
    const uint64_t bits = draw.rng.next_bits();
    auto field = [&](int k) { return (bits >> (16 * k)) & 0xffffu; };
    brush = int((field(0) * brush_count) >> 16);
    jitter_s = float(field(1)) * 0x1.0p-15f - 1.0f;
    jitter_t = float(field(2)) * 0x1.0p-15f - 1.0f;
    jitter_scale = float(field(3)) * 0x1.0p-15f - 1.0f;
  }
};

}  // namespace

StrokeLayers::StrokeLayers(const StrokeParameters& strokes, uint32_t seed)
    : size_(strokes.size),
      rotate_radians_(radians(strokes.rotate_degrees)),
      jitter_(strokes.jitter),
      seed_(seed) {
  float largest_reach = 0.0f;
  for (const auto& brush : strokes.brushes) {
    brushes_.push_back(brush.get());
    brush_reach_.push_back(brush->reach());
    largest_reach = std::max(largest_reach, brush->reach());
  }
  reach_ = largest_reach * size_ * (1.0f + jitter_.scale);
}

StrokePlacement StrokeLayers::place(int layer, int64_t i, int64_t j) const {
  TileDraw draw(layer_hash(layer), i, j);
  const TileShape shape(draw, brushes_.size());
  StrokePlacement placement;
  placement.brush = shape.brush;
  placement.center = Vec2f(float(i) + 0.5f + 0.5f * jitter_.position * shape.jitter_s,
                           float(j) + 0.5f + 0.5f * jitter_.position * shape.jitter_t);
  placement.scale = size_ * (1.0f + jitter_.scale * shape.jitter_scale);
  placement.angle_radians = rotate_radians_ + radians(jitter_.rotation_degrees) * draw.symmetric();
  placement.color_jitter = Vec3f(draw.symmetric(), draw.symmetric(), draw.symmetric());
  placement.tone_dither = draw.rng.next_float();
  placement.order = draw.rng.next_bits();
  return placement;
}

namespace {

// A tile index taken modulo a period (0: no period).
int64_t wrapped(int64_t index, int period) {
  if (period <= 0) return index;
  const int64_t r = index % period;
  return r < 0 ? r + period : r;
}

}  // namespace

// Calls visit(brush, centre, cos, sin, scale, draw) for each stroke whose reach,
// widened by `margin`, covers q. The tile search and the stroke's placement
// are done once however many points near q are then sampled.
template <typename Visit>
void StrokeLayers::for_each_stroke(int layer, const Vec2f& q, float margin, const Eigen::Vector2i& period,
                                   Visit&& visit) const {
  if (brushes_.empty()) return;
  // Tiles whose stroke centre can lie within reach of q: centre ∈ tile centre ± position/2.
  const float reach = tile_reach() + margin;
  const int64_t i0 = int64_t(std::ceil(q.x() - 0.5f - reach)), i1 = int64_t(std::floor(q.x() - 0.5f + reach));
  const int64_t j0 = int64_t(std::ceil(q.y() - 0.5f - reach)), j1 = int64_t(std::floor(q.y() - 0.5f + reach));
  const uint64_t hash = layer_hash(layer);
  const float half_position = 0.5f * jitter_.position;
  for (int64_t j = j0; j <= j1; ++j)
    for (int64_t i = i0; i <= i1; ++i) {
      TileDraw draw(hash, wrapped(i, period.x()), wrapped(j, period.y()));
      const TileShape shape(draw, brushes_.size());
      const int brush = shape.brush;
      const Vec2f center(float(i) + 0.5f + half_position * shape.jitter_s, float(j) + 0.5f + half_position * shape.jitter_t);
      const float scale = size_ * (1.0f + jitter_.scale * shape.jitter_scale);
      const float stroke_reach = brush_reach_[brush] * scale + margin;
      if ((q - center).squaredNorm() >= stroke_reach * stroke_reach) continue;
      const float angle = rotate_radians_ + radians(jitter_.rotation_degrees) * draw.symmetric();
      if (!visit(*brushes_[brush], center, std::cos(angle), std::sin(angle), scale, draw)) return;
    }
}

namespace {

// A stroke's alpha at q: into the brush image by rotating by −angle, dividing by the scale, centring at (½, ½).
float stroke_alpha(const BrushImage& brush, const Vec2f& center, float c, float s, float scale, const Vec2f& q) {
  const Vec2f d = q - center;
  const float inverse_scale = 1.0f / scale;
  return brush.sample(0.5f + (c * d.x() + s * d.y()) * inverse_scale, 0.5f + (-s * d.x() + c * d.y()) * inverse_scale);
}

}  // namespace

int StrokeLayers::gather(int layer, const Vec2f& q, StrokeHit* hits, std::span<const Vec2f> probes,
                         float* probe_alpha, const Eigen::Vector2i& period) const {
  int count = 0;
  float margin = 0.0f;
  for (const Vec2f& probe : probes) margin = std::max(margin, probe.norm());
  std::array<float, kMaxProbes> transmitted;
  transmitted.fill(1.0f);
  const size_t probe_count = std::min(probes.size(), size_t(kMaxProbes));
  for_each_stroke(layer, q, margin, period, [&](const BrushImage& brush, const Vec2f& center, float c, float s, float scale,
                                        TileDraw& draw) {
    for (size_t p = 0; p < probe_count; ++p)
      transmitted[p] *= 1.0f - stroke_alpha(brush, center, c, s, scale, q + probes[p]);
    const float alpha = stroke_alpha(brush, center, c, s, scale, q);
    if (alpha <= 0.0f || count == kMaxHits) return true;
    StrokeHit& hit = hits[count++];
    hit.alpha = alpha;
    hit.color_jitter = Vec3f(draw.symmetric(), draw.symmetric(), draw.symmetric());
    hit.tone_dither = draw.rng.next_float();
    hit.order = draw.rng.next_bits();
    return true;
  });
  for (size_t p = 0; p < probe_count; ++p) probe_alpha[p] = 1.0f - transmitted[p];
  // Painting order: a pair of overlapping strokes is composited the same way at every point.
  for (int a = 1; a < count; ++a)
    for (int b = a; b > 0 && hits[b].order < hits[b - 1].order; --b) std::swap(hits[b], hits[b - 1]);
  return count;
}

float StrokeLayers::alpha(int layer, const Vec2f& q, const Eigen::Vector2i& period) const {
  float transmitted = 1.0f;
  for_each_stroke(layer, q, 0.0f, period, [&](const BrushImage& brush, const Vec2f& center, float c, float s, float scale,
                                      TileDraw&) {
    transmitted *= 1.0f - stroke_alpha(brush, center, c, s, scale, q);
    return true;
  });
  return 1.0f - transmitted;
}

}  // namespace limner
