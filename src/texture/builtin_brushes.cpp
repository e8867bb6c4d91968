// Procedural default brushes for the painterly look (Pal 2004, Fig. 21 shows
// the kind of stroke images the shader expects: soft dabs and bristly strokes).
#include "texture/builtin_brushes.h"

#include "core/json_document.h"
#include "core/math.h"
#include "texture/perlin_noise.h"

#include <cmath>
#include <functional>

namespace limner {

namespace {

// Perlin noise remapped to [0, 1].
float noise01(double x, double y, double z) { return float(0.5 + 0.5 * perlin_noise(x, y, z)); }

// 1 inside [start, end] along s, with soft shoulders of the given widths.
float span(float s, float start, float start_soft, float end, float end_soft) {
  return smoothstep(start, start + start_soft, s) * (1.0f - smoothstep(end - end_soft, end, s));
}

float round_dab(float s, float t) {
  // A dab slightly longer than wide (a round brush pressed and pulled a little along s).
  const float dx = (s - 0.5f) / 1.1f, dy = t - 0.5f;
  const float r = std::sqrt(dx * dx + dy * dy);
  const float angle = std::atan2(dy, dx);
  // An irregular rim: the radius wobbles with noise around the circle.
  const float rim = 0.36f * (1.0f + 0.14f * (noise01(2.0 * std::cos(angle) + 7.3, 2.0 * std::sin(angle) + 1.1, 0.5) - 0.5f));
  const float body = 1.0f - smoothstep(0.8f * rim, rim, r);
  // Bristle marks along the pull.
  const float grain = 0.7f + 0.3f * smoothstep(0.3f, 0.7f, noise01(t * 30.0, s * 2.5, 2.5));
  return clamp01(body * grain);
}

float flat_bristle(float s, float t) {
  // A band of half-height ~0.2 whose edges waver a little along the stroke.
  const float half = 0.15f + 0.02f * (noise01(s * 3.0, 0.5, 4.2) - 0.5f) * 2.0f;
  const float across = std::abs(t - 0.5f);
  const float band = 1.0f - smoothstep(half - 0.025f, half, across);
  // Bristle streaks: noise that varies fast across the stroke and slowly along it.
  const float streak = noise01(t * 26.0, s * 1.6, 3.7);
  const float bristles = smoothstep(0.28f, 0.62f, streak);
  // Loaded at the start (left), drying out towards the end, the dry end ragged per streak.
  const float dry_end = 0.86f + 0.10f * (streak - 0.5f) * 2.0f;
  const float along = span(s, 0.06f, 0.07f, dry_end, 0.30f);
  return clamp01(band * along * (0.35f + 0.65f * bristles));
}

float tapered_stroke(float s, float t) {
  const float u = (s - 0.04f) / 0.92f;  // 0..1 along the stroke
  if (u <= 0.0f || u >= 1.0f) return 0.0f;
  const float centre = 0.5f + 0.05f * std::sin(kPi * (u - 0.5f));  // a gentle curve
  const float width = 0.15f * std::sin(kPi * u);
  const float across = std::abs(t - centre);
  const float body = 1.0f - smoothstep(0.75f * width, width, across);
  const float streak = noise01(t * 30.0, s * 2.0, 5.9);
  return clamp01(body * (0.7f + 0.3f * smoothstep(0.3f, 0.7f, streak)));
}

float dry_brush(float s, float t) {
  const float half = 0.19f;
  const float across = std::abs(t - 0.5f);
  const float band = 1.0f - smoothstep(half - 0.06f, half, across);
  // Hard-thresholded streaks with breaks along the stroke: the paper shows through.
  const float streak = noise01(t * 34.0, s * 4.0, 8.1);
  const float breaks = noise01(t * 9.0, s * 7.0, 11.3);
  const float marks = smoothstep(0.48f, 0.58f, streak) * smoothstep(0.30f, 0.45f, breaks);
  const float along = span(s, 0.05f, 0.12f, 0.95f, 0.20f);
  return clamp01(band * along * marks);
}

using BrushShape = std::function<float(float, float)>;

BrushShape shape_for(const std::string& name) {
  if (name == "round") return round_dab;
  if (name == "flat") return flat_bristle;
  if (name == "tapered") return tapered_stroke;
  if (name == "dry") return dry_brush;
  return {};
}

}  // namespace

std::vector<std::string> builtin_brush_names() { return {"round", "flat", "tapered", "dry"}; }

BrushImage make_builtin_brush(const std::string& name, const SourceLocation& where, int size) {
  const BrushShape shape = shape_for(name);
  if (!shape) {
    std::string message = "unknown built-in brush 'builtin:" + name + "'";
    const std::string suggestion = closest_match(name, builtin_brush_names());
    if (!suggestion.empty()) message += " — did you mean 'builtin:" + suggestion + "'?";
    message += " (built-in brushes:";
    for (const std::string& known : builtin_brush_names()) message += " builtin:" + known;
    throw_input_error(where, message + ")");
  }
  if (size < 4) throw_input_error(where, "a brush needs at least 4×4 texels");
  std::vector<float> alpha(size_t(size) * size);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x)
      alpha[size_t(y) * size + x] = shape((float(x) + 0.5f) / float(size), (float(y) + 0.5f) / float(size));
  return BrushImage("builtin:" + name, size, size, std::move(alpha));
}

}  // namespace limner
