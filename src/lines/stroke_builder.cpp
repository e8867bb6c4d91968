#include "lines/stroke_builder.h"

#include "texture/perlin_noise.h"

#include <algorithm>
#include <cmath>

namespace limner {

namespace {

struct RunPoint {
  Vec2f film;
  float distance;
  Vec3f object_point;
  float width_scale;
};

RunPoint mix(const RunPoint& a, const RunPoint& b, float t) {
  return {a.film + t * (b.film - a.film), lerp(a.distance, b.distance, t),
          a.object_point + t * (b.object_point - a.object_point), lerp(a.width_scale, b.width_scale, t)};
}

RunPoint point_of(const ChainSample& sample) {
  return {sample.film, sample.distance, sample.object_point, sample.width_scale};
}

std::vector<float> arc_lengths(const std::vector<RunPoint>& points) {
  std::vector<float> s(points.size(), 0.0f);
  for (size_t i = 1; i < points.size(); ++i) s[i] = s[i - 1] + (points[i].film - points[i - 1].film).norm();
  return s;
}

// The part of an open run between arc lengths s0 < s1, end points interpolated.
std::vector<RunPoint> cut(const std::vector<RunPoint>& points, const std::vector<float>& s, float s0, float s1) {
  std::vector<RunPoint> piece;
  for (size_t i = 1; i < points.size(); ++i) {
    const float a = s[i - 1], b = s[i];
    if (b < s0 || a > s1 || b <= a) continue;
    if (piece.empty()) piece.push_back(mix(points[i - 1], points[i], std::max(0.0f, (s0 - a) / (b - a))));
    piece.push_back(b <= s1 ? points[i] : mix(points[i - 1], points[i], (s1 - a) / (b - a)));
  }
  return piece;
}

// A noise value in about [−1, 1] at an object-space point; `pass` picks independent noise.
float surface_noise(const Vec3f& object_point, float scale, int pass) {
  const Vec3f shift = Vec3f(17.13f, 31.71f, 5.37f) * float(pass);
  return perlin_noise(Vec3f(object_point / scale + shift)) * 1.6f;
}

// The width noise's own noise, apart from the wobble's passes.
constexpr int kWidthNoisePass = 101;

// Width by curvature: the curvature is that of the circle through the
// points kCurvatureReach pixels before and after along the line (one-sided
// near an open end), so pixel steps and mesh facets do not make it noisy;
// the factor is bounded to [1/kCurvatureBound, kCurvatureBound].
constexpr float kCurvatureReach = 8.0f;
constexpr float kCurvatureBound = 4.0f;

// The film point at arc length `at` along `points` (arc lengths `s`; a
// closed line wraps through its closing segment of length `closing`).
Vec2f point_at_length(const std::vector<RunPoint>& points, const std::vector<float>& s, float at, bool closed,
                      float closing) {
  const float length = s.back() + (closed ? closing : 0.0f);
  if (closed && length > 0.0f) at = std::fmod(std::fmod(at, length) + length, length);
  else at = std::clamp(at, 0.0f, s.back());
  if (at >= s.back()) {  // on the closing segment (or the open end)
    const float t = closing > 0.0f && closed ? (at - s.back()) / closing : 0.0f;
    return points.back().film + t * (points.front().film - points.back().film);
  }
  const size_t i = size_t(std::upper_bound(s.begin(), s.end(), at) - s.begin());  // s[i − 1] ≤ at < s[i]
  const float span = s[i] - s[i - 1];
  const float t = span > 0.0f ? (at - s[i - 1]) / span : 0.0f;
  return points[i - 1].film + t * (points[i].film - points[i - 1].film);
}

// κ of the circle through a, b, c: 2·|(b − a) × (c − b)| / (|b − a|·|c − b|·|c − a|).
float circle_curvature(const Vec2f& a, const Vec2f& b, const Vec2f& c) {
  const Vec2f ab = b - a, bc = c - b, ac = c - a;
  const float denominator = ab.norm() * bc.norm() * ac.norm();
  if (!(denominator > 0.0f)) return 0.0f;
  return 2.0f * std::abs(ab.x() * bc.y() - ab.y() * bc.x()) / denominator;
}

float curvature_factor(float curvature, float radius_pixels, float exponent) {
  const float relative = std::max(curvature * radius_pixels, 1e-3f);
  return std::clamp(std::pow(relative, exponent), 1.0f / kCurvatureBound, kCurvatureBound);
}

struct RunStyle {
  float width;     // full width in pixels before taper and depth
  float opacity;
  float displacement;  // pixels of sideways noise
  int pass;
};

Stroke make_stroke(const std::vector<RunPoint>& points, bool closed, bool hidden, LineType type,
                   const LineTypeStyle& type_style, const LineStyle& style, const StrokeContext& context,
                   const RunStyle& run) {
  Stroke stroke;
  stroke.object = context.object;
  stroke.type = type;
  stroke.hidden = hidden;
  stroke.closed = closed;
  stroke.color = style.color_source == LineColorSource::Material ? Rgb(context.material_color * style.darken)
                                                                 : type_style.color;
  stroke.opacity = run.opacity;
  stroke.color_from_surface = style.color_source == LineColorSource::Surface;
  stroke.darken = style.darken;
  stroke.compositing = style.compositing;
  stroke.K = style.paint.K;
  stroke.S = style.paint.S;
  stroke.thickness = style.thickness;
  const size_t n = points.size();
  const std::vector<float> s = arc_lengths(points);
  const float length = s.empty() ? 0.0f : s.back();
  const float closing = n >= 2 ? (points.front().film - points.back().film).norm() : 0.0f;
  stroke.points.resize(n);
  stroke.widths.resize(n);
  for (size_t i = 0; i < n; ++i) {
    float width = run.width * points[i].width_scale;
    if (style.width_noise > 0.0f)
      width *= std::max(0.0f, 1.0f + style.width_noise * surface_noise(points[i].object_point,
                                                                        style.width_noise_scale * context.object_size,
                                                                        kWidthNoisePass + run.pass));
    if (style.curvature != 0.0f && n >= 3) {
      const Vec2f before = point_at_length(points, s, s[i] - kCurvatureReach, closed, closing);
      const Vec2f after = point_at_length(points, s, s[i] + kCurvatureReach, closed, closing);
      width *= curvature_factor(circle_curvature(before, points[i].film, after), context.object_radius_pixels,
                                style.curvature);
    }
    if (style.depth > 0.0f && points[i].distance > 0.0f)
      width *= std::pow(context.object_distance / points[i].distance, style.depth);
    // A short stroke tapers over a third of its length at most, so it keeps a body.
    if (style.taper > 0.0f && !closed)
      width *= smoothstep(0.0f, std::min(style.taper, length / 3.0f), std::min(s[i], length - s[i]));
    stroke.widths[i] = width;
    Vec2f position = points[i].film;
    if (run.displacement > 0.0f && n >= 2) {
      const size_t before = i == 0 ? (closed ? n - 1 : 0) : i - 1;
      const size_t after = i + 1 == n ? (closed ? 0 : n - 1) : i + 1;
      Vec2f tangent = points[after].film - points[before].film;
      if (tangent.squaredNorm() > 0.0f) {
        tangent.normalize();
        position += run.displacement * surface_noise(points[i].object_point, style.wobble_scale, run.pass) *
                    Vec2f(-tangent.y(), tangent.x());
      }
    }
    stroke.points[i] = position;
  }
  return stroke;
}

}  // namespace

void build_strokes(const SampledChain& chain, const LineStyle& style, const StrokeContext& context,
                   std::vector<Stroke>& strokes) {
  const LineTypeStyle& type_style = style.of(chain.type);
  if (!type_style.enabled || type_style.opacity <= 0.0f || type_style.width <= 0.0f) return;
  const std::vector<ChainSample>& samples = chain.samples;
  const size_t m = samples.size();
  if (m < 2) return;
  // Visibility per sample, with runs of fewer than three samples (a pixel or
  // two where a ray grazed an edge) taking their neighbours' state.
  std::vector<uint8_t> hidden(m);
  for (size_t i = 0; i < m; ++i) hidden[i] = samples[i].invisibility > 0;
  for (size_t i = 0; i < m;) {
    size_t j = i;
    while (j < m && hidden[j] == hidden[i]) ++j;
    const bool inner = chain.closed || (i > 0 && j < m);
    if (inner && j - i < 3 && !(i == 0 && j == m))
      for (size_t k = i; k < j; ++k) hidden[k] = !hidden[k];
    i = j;
  }
  auto hidden_at = [&](size_t i) { return hidden[i % m] != 0; };

  // Runs of equal visibility, each ending halfway to the next run's first sample.
  struct Run {
    std::vector<RunPoint> points;
    bool hidden;
    bool closed;
  };
  std::vector<Run> runs;
  size_t start = 0;
  bool uniform = true;
  for (size_t i = 1; i < m; ++i) uniform = uniform && hidden_at(i) == hidden_at(0);
  if (chain.closed && uniform) {
    Run run{{}, hidden_at(0), true};
    for (const ChainSample& sample : samples) run.points.push_back(point_of(sample));
    runs.push_back(std::move(run));
  } else {
    if (chain.closed)  // start at a change, so no run wraps around
      while (hidden_at(start) == hidden_at(start + m - 1)) ++start;
    const size_t count = chain.closed ? m + 1 : m;  // a closed chain comes back to its start
    Run run{{point_of(samples[start])}, hidden_at(start), false};
    for (size_t k = 1; k < count; ++k) {
      const ChainSample& sample = samples[(start + k) % m];
      const bool sample_hidden = hidden_at(start + k);
      if (sample_hidden != run.hidden) {
        const RunPoint middle = mix(run.points.back(), point_of(sample), 0.5f);
        run.points.push_back(middle);
        runs.push_back(std::move(run));
        run = Run{{middle}, sample_hidden, false};
      }
      run.points.push_back(point_of(sample));
    }
    runs.push_back(std::move(run));
  }

  const float unit = style.width_unit == WidthUnit::Object ? context.object_radius_pixels : 1.0f;
  for (const Run& run : runs) {
    if (run.points.size() < 2) continue;
    if (run.hidden && style.hidden == HiddenLines::None) continue;
    RunStyle run_style{type_style.width * unit, type_style.opacity, style.wobble, 0};
    if (run.hidden) {
      run_style.width *= style.hidden_width;
      run_style.opacity *= style.hidden_opacity;
    }
    std::vector<std::vector<RunPoint>> pieces;
    bool closed = run.closed;
    if (run.hidden && style.hidden == HiddenLines::Dashed) {
      const std::vector<float> s = arc_lengths(run.points);
      for (float at = 0.0f; at < s.back(); at += style.dash + style.gap) {
        std::vector<RunPoint> dash = cut(run.points, s, at, std::min(s.back(), at + style.dash));
        if (dash.size() >= 2) pieces.push_back(std::move(dash));
      }
      closed = false;
    } else {
      pieces.push_back(run.points);
    }
    for (const std::vector<RunPoint>& piece : pieces) {
      strokes.push_back(make_stroke(piece, closed, run.hidden, chain.type, type_style, style, context, run_style));
      for (int pass = 1; pass <= style.overdraw; ++pass) {
        RunStyle sketch = run_style;
        sketch.displacement = std::max(style.wobble, style.overdraw_offset);
        sketch.pass = pass;
        strokes.push_back(make_stroke(piece, closed, run.hidden, chain.type, type_style, style, context, sketch));
      }
    }
  }
}

}  // namespace limner
