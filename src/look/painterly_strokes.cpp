// The painterly look's third stage, the strokes (Pal 2004, ch. IV, Figs.
// 24–29): for each overpainting layer k = 1..N, tiled k×k (stroke_layer.h),
// the strokes that cover the point. One search of the tiles around the point
// per layer gives them and, for the bump, the layer's alpha a little along s
// and along t. Their colours come later, from the light at the bumped normal
// (compositing).
#include "look/painterly_look.h"
#include "look/painterly_stages.h"

#include <array>
#include <cmath>
#include <vector>

namespace limner {

float stroke_layer_weight(const PainterlyParameters& p, int k, float depth) {
  if (!p.depth_cue.enabled || !p.depth_cue.fewer_strokes) return 1.0f;
  const int layers = p.strokes.layers;
  const float allowed = float(layers) - depth * float(layers - p.depth_cue.far_layers);
  return clamp01(allowed - float(k - 1));
}

bool PainterlyLook::strokes(const ShadingPoint& point, std::span<const LightSample> lights, PainterlyShading& shading,
                            ShadeResult& result) const {
  (void)lights;
  (void)result;
  const PainterlyParameters& p = parameters_;
  const int layers = p.strokes.layers;
  shading.stroke_opacity = p.strokes.opacity * p.underpainting.opacity;  // the thesis' final opacity
  shading.paint_strokes = layers > 0 && shading.stroke_opacity > 0.0f;
  shading.N_bumped = shading.N;
  if (!shading.paint_strokes) return true;

  Vec2f noise_offset = Vec2f::Zero();
  if (p.strokes.noise > 0.0f)
    noise_offset = p.strokes.noise * Vec2f(2.0f * stroke_noise_s_.evaluate(shading.noise_point) - 1.0f,
                                           2.0f * stroke_noise_t_.evaluate(shading.noise_point) - 1.0f);

  // A wrapping coordinate repeats every k·scale tiles on layer k: tiles wrap when that is whole.
  auto tile_period = [&](int k) {
    Eigen::Vector2i period = Eigen::Vector2i::Zero();
    const UvTransform& transform = p.uv.transform;
    if (transform.rotate_degrees != 0.0f) return period;
    const bool wraps[2] = {p.uv.wrap_s, p.uv.wrap_t};
    for (int axis = 0; axis < 2; ++axis) {
      const float tiles = std::abs(transform.scale[axis]) * float(k);
      const float whole = std::round(tiles);
      if (wraps[axis] && whole >= 1.0f && std::abs(tiles - whole) < 1e-3f) period[axis] = int(whole);
    }
    return period;
  };
  shading.bump = p.bump.strength > 0.0f && point.mesh &&
                 shading.projection->tangents(*point.mesh, point.triangle, shading.dP_ds, shading.dP_dt);
  const float step = 0.05f / float(layers);  // in UV: 5% of the finest layer's tile
  thread_local std::vector<StrokeHit> hits;
  thread_local std::vector<int> hit_counts;
  hits.resize(size_t(layers) * StrokeLayers::kMaxHits);
  hit_counts.assign(size_t(layers), 0);
  shading.hits = hits.data();
  shading.hit_counts = hit_counts.data();
  float height = 0.0f, height_s = 0.0f, height_t = 0.0f;
  for (int k = 1; k <= layers; ++k) {
    const float weight = stroke_layer_weight(p, k, shading.depth);
    if (weight <= 0.0f) continue;
    StrokeHit* layer_hits = &hits[size_t(k - 1) * StrokeLayers::kMaxHits];
    const Vec2f q = shading.uv * float(k) + noise_offset;
    const Eigen::Vector2i period = tile_period(k);
    if (!shading.bump) {
      hit_counts[k - 1] = strokes_.gather(k, q, layer_hits, {}, nullptr, period);
      continue;
    }
    const std::array<Vec2f, 2> probes = {Vec2f(step * float(k), 0.0f), Vec2f(0.0f, step * float(k))};
    std::array<float, 2> probe_alpha{};
    const int count = strokes_.gather(k, q, layer_hits, probes, probe_alpha.data(), period);
    hit_counts[k - 1] = count;
    float transmitted = 1.0f;
    for (int h = 0; h < count; ++h) transmitted *= 1.0f - layer_hits[h].alpha;
    height += weight * (1.0f - transmitted);
    height_s += weight * probe_alpha[0];
    height_t += weight * probe_alpha[1];
  }
  shading.height = height;
  shading.height_s = height_s;
  shading.height_t = height_t;
  return true;
}

}  // namespace limner
