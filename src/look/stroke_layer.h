// The brush-stroke layers of Pal 2004 (ch. III "Overpainting", Figs. 24–29):
// layer k tiles texture space k×k times (ss = mod(s·k, 1), tt = mod(t·k, 1));
// each tile holds one stroke whose brush is picked at random from the user's
// brushes and whose placement, scale, rotation and colour are jittered.
//
// Points are given in a layer's tile space q = (s, t)·k (+ noise): tile (i, j)
// covers [i, i+1) × [j, j+1). Randomness is a hash of (seed, layer, i, j)
// only, so a stroke is the same wherever and whenever it is evaluated.
// Unlike the thesis' mod(), a stroke may reach over its tile's border: the
// tiles around q whose strokes can reach it are all evaluated, so brush marks
// are never cut off at tile edges.
#pragma once

#include "core/color.h"
#include "core/math.h"
#include "core/random.h"
#include "look/painterly_parameters.h"
#include "texture/brush_image.h"

#include <cstdint>
#include <span>
#include <vector>

namespace limner {

// One stroke of a layer at the point asked about.
struct StrokeHit {
  float alpha = 0.0f;               // the brush's alpha there (before any opacity)
  Vec3f color_jitter = Vec3f::Zero(); // per channel, uniform in [−1, 1]
  float tone_dither = 0.0f;         // uniform in [0, 1): picks the stroke's tone when tones are discrete
  uint64_t order = 0;               // painting order within the layer (ascending)
};

// Where and how a tile's stroke is painted.
struct StrokePlacement {
  Vec2f center = Vec2f::Zero();     // tile space
  float angle_radians = 0.0f;       // counter-clockwise from +s towards +t
  float scale = 1.0f;               // the brush image's width, in tiles
  int brush = 0;
  Vec3f color_jitter = Vec3f::Zero();
  float tone_dither = 0.0f;
  uint64_t order = 0;
};

class StrokeLayers {
 public:
  static constexpr int kMaxHits = 64;  // strokes combined at one point of one layer

  StrokeLayers(const StrokeParameters& strokes, uint32_t seed);

  // The stroke of tile (i, j) of layer `layer` (1-based).
  StrokePlacement place(int layer, int64_t i, int64_t j) const;

  static constexpr int kMaxProbes = 4;

  // Strokes of `layer` with non-zero alpha at tile-space point q, in painting
  // order; returns how many were written to `hits` (at most kMaxHits). For
  // each of up to kMaxProbes offsets, probe_alpha receives the layer's
  // combined alpha at q + offset (the bump's finite differences), from the
  // same search of the tiles around q.
  // `period` (tiles; 0 = none) makes the tiles repeat along s and t: tile
  // i + period draws the same stroke as tile i, so a layer tiled over a
  // periodic coordinate has no seam.
  int gather(int layer, const Vec2f& q, StrokeHit* hits, std::span<const Vec2f> probes = {},
             float* probe_alpha = nullptr, const Eigen::Vector2i& period = Eigen::Vector2i::Zero()) const;

  // The layer's combined alpha at q: 1 − Π(1 − alpha_i) over its strokes.
  float alpha(int layer, const Vec2f& q, const Eigen::Vector2i& period = Eigen::Vector2i::Zero()) const;

  // How far, in tiles, from a tile's centre its stroke can reach (for tests).
  float tile_reach() const { return reach_ + 0.5f * jitter_.position; }

 private:
  template <typename Visit>
  void for_each_stroke(int layer, const Vec2f& q, float margin, const Eigen::Vector2i& period, Visit&& visit) const;

  uint64_t layer_hash(int layer) const { return hash_values({uint64_t(seed_), uint64_t(layer)}); }

  std::vector<const BrushImage*> brushes_;
  std::vector<float> brush_reach_;
  float size_;
  float rotate_radians_;
  StrokeJitter jitter_;
  float reach_;  // largest brush reach × largest scale, in tiles
  uint32_t seed_;
};

}  // namespace limner
