// The painterly look: Pal 2004, ch. III "Shader strategy" and ch. IV
// (underpainting Figs. 22–23, overpainting Figs. 24–29, illumination Fig. 30,
// bump mapping Fig. 31); the symbols V, N, L, Cs and blend() are the thesis'.
#include "look/painterly_look.h"

#include "core/random.h"
#include "look/object_size.h"
#include "pigment/kubelka_munk.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>

namespace limner {

namespace {

constexpr int kEdgeNoiseOctaves = 2;  // ragged rims and outlines; the strokes' wobble has one
constexpr float kOpaqueThickness = 1000.0f;     // a KM layer this thick hides what is under it
// The box projection's seams: the normal that picks a side is moved by up to
// ±kBoxSeamJitter per component, by noise of this size (in object sizes).
constexpr float kBoxSeamJitter = 0.3f;
constexpr float kBoxSeamNoiseScale = 0.12f;

// Independent noise seeds for the look's textures.
uint32_t noise_seed(uint32_t seed, uint32_t purpose) { return uint32_t(hash_values({seed, purpose}) >> 32); }

NoiseTexture make_noise(float scale, uint32_t seed, uint32_t purpose, int octaves) {
  return NoiseTexture(NoiseTextureParams{scale, octaves, noise_seed(seed, purpose)});
}

// The Kubelka–Munk remission function inverted: the K, S (S = 1) whose
// infinitely thick layer reflects `color`, K/S = (1 − R)²/(2R).
Paint paint_reflecting(const Rgb& color, const std::string& name) {
  Paint paint;
  paint.name = name;
  const Rgb R = color.max(1e-4f).min(1.0f - 1e-4f);
  paint.S = Rgb::Ones();
  paint.K = (1.0f - R).square() / (2.0f * R);
  return paint;
}

// Piecewise-linear tone: shadow at E = 0, base at ½, diffuse at 1 (per channel).
Rgb tone(const Rgb& shadow, const Rgb& base, const Rgb& diffuse, const Rgb& E) {
  Rgb color;
  for (int c = 0; c < 3; ++c) {
    const float e = E[c];
    color[c] = e < 0.5f ? lerp(shadow[c], base[c], 2.0f * e) : lerp(base[c], diffuse[c], 2.0f * e - 1.0f);
  }
  return color;
}

// A light level of `tones` discrete levels (0: continuous). Each stroke rounds up or down by its
// own dither in [0, 1), so strokes keep one tone each while their average stays E (unbiased).
float quantized(float e, int tones, float dither) {
  if (tones < 2) return e;
  const float steps = float(tones - 1);
  return std::min(1.0f, std::floor(e * steps + dither) / steps);
}

// A stroke's colour jitter as a factor per channel: mostly value (lighter or
// darker, 70%), a little hue (30%, shifting channels against each other);
// within 1 ± amount in every channel.
Rgb jitter_factor(const Vec3f& random, float amount) {
  const Rgb hue(random.y(), random.z(), -0.5f * (random.y() + random.z()));
  return Rgb::Ones() + amount * (0.7f * random.x() + 0.3f * hue);
}

// Weights of the shadow, base and diffuse paints for a light amount e (the same ramp as tone()).
std::array<float, 3> tone_weights(float e) {
  e = clamp01(e);
  if (e < 0.5f) return {1.0f - 2.0f * e, 2.0f * e, 0.0f};
  return {0.0f, 2.0f - 2.0f * e, 2.0f * e - 1.0f};
}

// The light a point receives from all lights (the thesis' illuminance loop,
// Fig. 30), per channel, clamped to [0, 1]. Lights behind the viewer's side of
// the surface (L·Ng ≤ 0: the renderer traced no shadow ray for them) add
// `transmission` × their light through the surface, unshadowed.
Rgb illuminance(const Vec3f& N, const Vec3f& Ng, std::span<const LightSample> lights, float transmission) {
  Rgb E = Rgb::Zero();
  for (const LightSample& light : lights) {
    if (light.ambient) {
      E += light.radiance;
      continue;
    }
    if (light.L.dot(Ng) > 0.0f) {
      const float N_dot_L = N.dot(light.L);
      if (N_dot_L > 0.0f && light.visibility > 0.0f) E += light.visibility * N_dot_L * light.radiance;
    } else if (transmission > 0.0f) {
      const float through = -N.dot(light.L);
      if (through > 0.0f) E += transmission * through * light.radiance;
    }
  }
  return E.max(0.0f).min(1.0f);
}

// The distance along the surface from the point to the silhouette (where
// V·N = 0), to first order: f / |∇f| for f = V·N of the normal interpolated
// over the hit triangle, in object space (V taken there by the inverse of
// the object's linear transform, which keeps V·N's sign and zero set).
// Infinite where the normal does not vary over the triangle (a flat face,
// a faceted mesh without normals), 0 where f ≤ 0 (the shading normal
// already turned away) and for a point without a mesh (a look used
// directly), which keeps the thesis' rule of the normal alone.
float silhouette_distance(const ShadingPoint& point, bool flipped) {
  constexpr float kFar = std::numeric_limits<float>::infinity();
  if (!point.mesh) return 0.0f;
  if (!point.mesh->has_normals()) return kFar;
  const TriangleMesh& mesh = *point.mesh;
  const Vec3i& c = mesh.triangles[point.triangle];
  Vec3f V = point.V;
  if (point.object_to_world) {
    const Eigen::Matrix3f linear = point.object_to_world->topLeftCorner<3, 3>();
    V = linear.inverse() * V;
    if (!V.allFinite() || !(V.squaredNorm() > 0.0f)) return kFar;
    V.normalize();
  }
  const float sign = flipped ? -1.0f : 1.0f;
  const Vec3f n0 = sign * mesh.normals[c[0]], a = sign * (mesh.normals[c[1]] - mesh.normals[c[0]]),
              b = sign * (mesh.normals[c[2]] - mesh.normals[c[0]]);
  const float u = point.barycentric.x(), v = point.barycentric.y();
  const Vec3f N = n0 + u * a + v * b;
  const float length = N.norm();
  if (!(length > 0.0f)) return kFar;
  const float f = V.dot(N) / length;
  if (!(f > 0.0f)) return 0.0f;
  // ∂f/∂u, ∂f/∂v of V·N/|N|, then |∇f|² through the inverse metric of (e1, e2).
  const float fu = (V.dot(a) - f * N.dot(a) / length) / length;
  const float fv = (V.dot(b) - f * N.dot(b) / length) / length;
  const Vec3f e1 = mesh.positions[c[1]] - mesh.positions[c[0]], e2 = mesh.positions[c[2]] - mesh.positions[c[0]];
  const float E = e1.dot(e1), F = e1.dot(e2), G = e2.dot(e2);
  const float determinant = E * G - F * F;
  if (!(determinant > 0.0f)) return kFar;
  const float gradient_squared = (G * fu * fu - 2.0f * F * fu * fv + E * fv * fv) / determinant;
  if (!(gradient_squared > 0.0f) || !std::isfinite(gradient_squared)) return kFar;
  return f / std::sqrt(gradient_squared);
}

}  // namespace

PainterlyLook::PainterlyLook(PainterlyParameters parameters)
    : parameters_(std::move(parameters)),
      strokes_(parameters_.strokes, parameters_.seed),
      underpainting_noise_(make_noise(parameters_.underpainting.noise_scale, parameters_.seed, 1, kEdgeNoiseOctaves)),
      outline_noise_(make_noise(parameters_.outline.noise_scale, parameters_.seed, 2, kEdgeNoiseOctaves)),
      stroke_noise_s_(make_noise(parameters_.strokes.noise_scale, parameters_.seed, 3, 1)),
      stroke_noise_t_(make_noise(parameters_.strokes.noise_scale, parameters_.seed, 4, 1)),
      box_seam_noise_(make_noise(kBoxSeamNoiseScale, parameters_.seed, 5, kEdgeNoiseOctaves)),
      depth_cue_paint_(paint_reflecting(parameters_.depth_cue.color, "depth_cue")) {
  // Objects never prepared (a look used directly) project as if fitted to the cube [−1, 1]³.
  TriangleMesh cube;
  cube.positions = {Vec3f(-1, -1, -1), Vec3f(1, 1, 1)};
  // Auto takes the points' own UVs there: an unprepared object's mesh is unknown.
  UvProjectionSpec unprepared_uv = parameters_.uv;
  if (unprepared_uv.kind == UvProjectionKind::Auto) unprepared_uv.kind = UvProjectionKind::Mesh;
  unprepared_.projection = UvProjection(unprepared_uv, cube);
  unprepared_.size = std::sqrt(3.0f);
  const AovLayout layout(aov_channels());
  slots_.uv = layout.slot("painterly_uv");
  slots_.N = layout.slot("painterly_N");
  slots_.underpainting_alpha = layout.slot("underpainting.alpha");
  slots_.underpainting_color = layout.slot("underpainting.color");
  slots_.outline_alpha = layout.slot("outline.alpha");
  slots_.outline_color = layout.slot("outline.color");
  for (int k = 1; k <= parameters_.strokes.layers; ++k) {
    slots_.layer_alpha.push_back(layout.slot("layer" + std::to_string(k) + ".alpha"));
    slots_.layer_color.push_back(layout.slot("layer" + std::to_string(k) + ".color"));
  }
}

std::vector<AovChannel> PainterlyLook::aov_channels() const {
  std::vector<AovChannel> channels = {
      {"painterly_uv", AovChannel::Kind::UV},       {"painterly_N", AovChannel::Kind::Vector},
      {"underpainting.alpha", AovChannel::Kind::Scalar}, {"underpainting.color", AovChannel::Kind::Color},
      {"outline.alpha", AovChannel::Kind::Scalar},  {"outline.color", AovChannel::Kind::Color},
  };
  for (int k = 1; k <= parameters_.strokes.layers; ++k) {
    channels.push_back({"layer" + std::to_string(k) + ".alpha", AovChannel::Kind::Scalar});
    channels.push_back({"layer" + std::to_string(k) + ".color", AovChannel::Kind::Color});
  }
  return channels;
}

std::vector<std::string> PainterlyLook::layer_names() const {
  const PainterlyParameters& p = parameters_;
  std::vector<std::string> names;
  const bool km = p.compositing == Compositing::KubelkaMunk;
  if (km) {
    names.push_back("ground: base colour, underpainting and outline as one paint");
  } else {
    names.push_back("base colour");
    names.push_back("underpainting");
    if (!p.outline.above_strokes) names.push_back("outline");
  }
  for (int k = 1; k <= p.strokes.layers; ++k)
    names.push_back("stroke layer " + std::to_string(k) + " (" + std::to_string(k) + "x" + std::to_string(k) + " tiles)");
  if (!km && p.outline.above_strokes) names.push_back("outline");
  return names;
}

void PainterlyLook::prepare(const PreparedObject& object) {
  if (!object.render_mesh) return;
  if (parameters_.uv.kind == UvProjectionKind::Mesh && !object.render_mesh->has_uvs()) {
    const std::string name = object.desc && !object.desc->name.empty() ? object.desc->name : "#" + std::to_string(object.index);
    throw_input_error(parameters_.where,
                      "object '" + name + "' has no texture coordinates, which uv.projection \"mesh\" needs; leave "
                      "projection out (auto: a box projection where there are no UVs) or give \"box\", \"planar\", "
                      "\"cylindrical\" or \"spherical\"");
  }
  PreparedSurface surface;
  // Fitted to the rest mesh of a deforming object, so the strokes stick to its surface.
  surface.projection = UvProjection(parameters_.uv, object.paint_mesh());
  surface.size = object_size(object);
  const std::lock_guard<std::mutex> lock(prepare_mutex_);
  surfaces_[object.index] = std::move(surface);
}

const PainterlyLook::PreparedSurface& PainterlyLook::surface_for(int object_index) const {
  const auto found = surfaces_.find(object_index);
  return found != surfaces_.end() ? found->second : unprepared_;
}

void PainterlyLook::shade(const ShadingPoint& point, std::span<const LightSample> lights, ShadeResult& result) const {
  const PainterlyParameters& p = parameters_;
  LayerStack& stack = result.stack;
  stack.clear();
  stack.compositing = Compositing::Blend;
  // Unpainted points report zeros: the AOVs start at 0 (ShadeResult::begin_aovs), and only painting writes them.

  const PreparedSurface& surface = surface_for(point.object_index);
  const UvProjection& projection = surface.projection;
  // Noise is sampled in units of the object's size, so its scales mean the same on an apple and a hill.
  const Vec3f noise_point = point.P_paint() / surface.size;
  Vec3f side_normal = point.N_paint();
  if (projection.spec().kind == UvProjectionKind::Box)
    side_normal += kBoxSeamJitter * Vec3f(2.0f * box_seam_noise_.evaluate(noise_point) - 1.0f,
                                          2.0f * box_seam_noise_.evaluate(noise_point + Vec3f(17.3f, 0, 0)) - 1.0f,
                                          2.0f * box_seam_noise_.evaluate(noise_point + Vec3f(0, 31.7f, 0)) - 1.0f);
  const Vec2f uv = projection.project(point.P_paint(), point.uv, side_normal);
  result.write(slots_.uv, uv);

  // Sides (Fig. 15): a single-sided surface is not painted from behind.
  Vec3f N = point.N, Ng = point.Ng;
  if (!point.front_facing) {
    if (p.sides == PaintedSides::Single) {
      stack.coverage = 0.0f;
      stack.see_through = true;  // not painted from behind: what lies further on shows
      return;
    }
    N = -N;
    Ng = -Ng;
  }

  // Underpainting region (Figs. 22–23): angle(V, N) < threshold + noise, else the canvas shows.
  const float V_dot_N = std::clamp(point.V.dot(N), -1.0f, 1.0f);
  const float view_angle = degrees(std::acos(V_dot_N));
  float threshold = p.underpainting.threshold_degrees;
  // The noise is evaluated only where it can decide (within ±noise of the threshold).
  if (p.underpainting.noise_degrees > 0.0f && std::abs(view_angle - threshold) < p.underpainting.noise_degrees)
    threshold += p.underpainting.noise_degrees * (2.0f * underpainting_noise_.evaluate(noise_point) - 1.0f);
  // Only near a silhouette (estimated once, where a rim or an outline could be).
  std::optional<bool> near_silhouette;
  auto is_near_silhouette = [&] {
    if (!near_silhouette)
      near_silhouette = silhouette_distance(point, !point.front_facing) < p.silhouette_band * surface.size;
    return *near_silhouette;
  };
  bool broken_edge = false;
  if (p.underpainting.edge == EdgeSource::Lines) {
    // Pal's rim beyond the angle, but only within a band of the silhouette lines measured on
    // the film: at most edge_width pixels wide, so bumps that turn away inside the outline stay
    // painted, and thin parts keep their paint where Pal's rim is thinner than the band.
    const float d = point.silhouette_pixels;
    float band = p.underpainting.edge_width;
    if (p.underpainting.edge_noise > 0.0f && std::abs(d - band) < p.underpainting.edge_noise)
      band += p.underpainting.edge_noise * (2.0f * underpainting_noise_.evaluate(noise_point) - 1.0f);
    broken_edge = d < band && !(view_angle < threshold);
  } else {
    broken_edge = !(view_angle < threshold) && is_near_silhouette();
  }
  if (broken_edge) {
    // The broken edge: the canvas where nothing is behind, else what is behind.
    stack.coverage = 0.0f;
    stack.see_through = true;
    return;
  }
  stack.coverage = 1.0f;

  // Depth cue (Fig. 20): colours shift toward the cue colour with distance.
  float cue = 0.0f, depth = 0.0f;
  if (p.depth_cue.enabled) {
    depth = clamp01((point.distance - p.depth_cue.near) / (p.depth_cue.far - p.depth_cue.near));
    cue = p.depth_cue.amount * depth;
  }
  auto cued = [&](const Rgb& color) -> Rgb { return cue > 0.0f ? Rgb(color + (p.depth_cue.color - color) * cue) : color; };

  // Cs is the material's base colour unless the style sets base_color; the
  // colours the style leaves unset follow Cs as they follow base_color.
  const bool from_material = point.has_material && p.from_material.base;
  const Rgb base_color = from_material ? point.base_color : p.base_color;
  const Rgb diffuse_color = from_material && p.from_material.diffuse ? painterly_diffuse_color_of(base_color) : p.diffuse_color;
  const Rgb shadow_color = from_material && p.from_material.shadow ? painterly_shadow_color_of(base_color) : p.shadow_color;

  // Layer 0 (Cs), the underpainting, the outline.
  stack.layers.push_back(PaintLayer{cued(base_color), 1.0f});
  const Rgb underpainting_color = cued(from_material && p.from_material.underpainting
                                           ? painterly_underpainting_color_of(base_color)
                                           : p.underpainting.color);
  stack.layers.push_back(PaintLayer{underpainting_color, p.underpainting.opacity});
  float outline_threshold = p.outline.threshold;
  if (p.outline.source == EdgeSource::Normal && p.outline.noise > 0.0f && p.outline.opacity > 0.0f &&
      std::abs(V_dot_N - outline_threshold) < p.outline.noise)
    outline_threshold += p.outline.noise * (2.0f * outline_noise_.evaluate(noise_point) - 1.0f);
  // With `source: "lines"` the outline is the silhouette strokes drawn over the image (painterly_outline_style).
  const bool normal_outline = p.outline.source == EdgeSource::Normal && p.outline.opacity > 0.0f;
  const float outline_alpha =
      normal_outline && V_dot_N < outline_threshold && is_near_silhouette() ? p.outline.opacity : 0.0f;
  const PaintLayer outline_layer{cued(p.outline.color), outline_alpha};
  if (!p.outline.above_strokes || p.compositing == Compositing::KubelkaMunk) stack.layers.push_back(outline_layer);
  result.write(slots_.underpainting_alpha, p.underpainting.opacity);
  result.write(slots_.underpainting_color, underpainting_color);
  result.write(slots_.outline_alpha, outline_alpha);
  result.write(slots_.outline_color, outline_layer.color);

  // Brush-stroke layers 1..N (Figs. 24–29). One search of the tiles around the
  // point per layer gives its strokes there and, for the bump, the layer's
  // alpha a little along s and along t.
  const int layers = p.strokes.layers;
  const float stroke_opacity = p.strokes.opacity * p.underpainting.opacity;  // the thesis' final opacity
  const bool paint_strokes = layers > 0 && stroke_opacity > 0.0f;
  Vec3f N_bumped = N;
  if (paint_strokes) {
    // The depth fade of "fewer strokes in the distance": the finest layers go first.
    auto layer_weight = [&](int k) {
      if (!p.depth_cue.enabled || !p.depth_cue.fewer_strokes) return 1.0f;
      const float allowed = float(layers) - depth * float(layers - p.depth_cue.far_layers);
      return clamp01(allowed - float(k - 1));
    };
    Vec2f noise_offset = Vec2f::Zero();
    if (p.strokes.noise > 0.0f)
      noise_offset = p.strokes.noise * Vec2f(2.0f * stroke_noise_s_.evaluate(noise_point) - 1.0f,
                                             2.0f * stroke_noise_t_.evaluate(noise_point) - 1.0f);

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
    Vec3f dP_ds, dP_dt;
    const bool bump = p.bump.strength > 0.0f && point.mesh && projection.tangents(*point.mesh, point.triangle, dP_ds, dP_dt);
    const float step = 0.05f / float(layers);  // in UV: 5% of the finest layer's tile
    thread_local std::vector<StrokeHit> hits;
    thread_local std::vector<int> hit_counts;
    hits.resize(size_t(layers) * StrokeLayers::kMaxHits);
    hit_counts.assign(size_t(layers), 0);
    float height = 0.0f, height_s = 0.0f, height_t = 0.0f;
    for (int k = 1; k <= layers; ++k) {
      const float weight = layer_weight(k);
      if (weight <= 0.0f) continue;
      StrokeHit* layer_hits = &hits[size_t(k - 1) * StrokeLayers::kMaxHits];
      const Vec2f q = uv * float(k) + noise_offset;
      const Eigen::Vector2i period = tile_period(k);
      if (!bump) {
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

    // Bump (Fig. 31): the overpainting's gray value, Σ_k weight·alpha_k, displaces the normal;
    // slopes are per width of the finest tile, along unit tangents in the tangent plane.
    if (bump) {
      const float slope_s = (height_s - height) / 0.05f, slope_t = (height_t - height) / 0.05f;
      const Mat4f& to_world = point.object_to_world ? *point.object_to_world : Mat4f::Identity();
      Vec3f T = transform_vector(to_world, dP_ds), B = transform_vector(to_world, dP_dt);
      T = (T - T.dot(N) * N).normalized();
      B = (B - B.dot(N) * N - B.dot(T) * T).normalized();
      const Vec3f bumped = (N - p.bump.strength * (slope_s * T + slope_t * B)).normalized();
      if (bumped.allFinite()) N_bumped = bumped;
    }

    // Stroke colours from the light at the point (with the bumped normal: the lighting is recomputed).
    const Rgb E = illuminance(N_bumped, Ng, lights, p.transmission);
    const bool km = p.compositing == Compositing::KubelkaMunk;
    const Rgb lit = km ? Rgb::Zero() : tone(shadow_color, base_color, diffuse_color, E);
    const float light_amount = luminance(E);
    const float color_jitter = p.strokes.jitter.color;
    for (int k = 1; k <= layers; ++k) {
      const float weight = layer_weight(k);
      const StrokeHit* layer_hits = &hits[size_t(k - 1) * StrokeLayers::kMaxHits];
      const int count = hit_counts[k - 1];
      PaintLayer layer;
      float transmitted = 1.0f;
      if (!km) {
        // The layer's strokes one over another, as one blend: colour and alpha such
        // that blend(x, colour, alpha) equals blending each stroke in turn.
        Rgb accumulated = Rgb::Zero();
        for (int h = 0; h < count; ++h) {
          const StrokeHit& hit = layer_hits[h];
          const float alpha = hit.alpha * stroke_opacity * weight;
          Rgb stroke_lit = lit;
          if (p.strokes.tones >= 2) {
            // The light's brightness takes a level; its colour (the ratio of channels) is kept.
            const float level = quantized(light_amount, p.strokes.tones, hit.tone_dither);
            const Rgb E_level = light_amount > 0.0f ? Rgb((E * (level / light_amount)).min(1.0f)) : Rgb::Constant(level);
            stroke_lit = tone(shadow_color, base_color, diffuse_color, E_level);
          }
          const Rgb jittered = (stroke_lit * jitter_factor(hit.color_jitter, color_jitter)).max(0.0f);
          accumulated = accumulated * (1.0f - alpha) + cued(jittered) * alpha;
          transmitted *= 1.0f - alpha;
        }
        layer.opacity = 1.0f - transmitted;
        layer.color = layer.opacity > 0.0f ? Rgb(accumulated / layer.opacity) : cued(lit);
      } else {
        // Pigments mix (Curtis et al. 1997 §5): each stroke's paint is the
        // shadow/base/diffuse mixture for its light amount; a layer is their
        // alpha-weighted mixture, as thick as the layer's alpha.
        Rgb K = Rgb::Zero(), S = Rgb::Zero();
        float weights = 0.0f;
        for (int h = 0; h < count; ++h) {
          const StrokeHit& hit = layer_hits[h];
          const float alpha = hit.alpha * stroke_opacity * weight;
          const float level = quantized(clamp01(light_amount + color_jitter * hit.color_jitter.x()), p.strokes.tones,
                                        hit.tone_dither);
          const auto w = tone_weights(level);
          K += alpha * (w[0] * p.paints.shadow.K + w[1] * p.paints.base.K + w[2] * p.paints.diffuse.K);
          S += alpha * (w[0] * p.paints.shadow.S + w[1] * p.paints.base.S + w[2] * p.paints.diffuse.S);
          weights += alpha;
          transmitted *= 1.0f - alpha;
        }
        if (weights > 0.0f) {
          K /= weights;
          S /= weights;
        }
        if (cue > 0.0f) {
          K = K * (1.0f - cue) + depth_cue_paint_.K * cue;
          S = S * (1.0f - cue) + depth_cue_paint_.S * cue;
        }
        layer.K = K;
        layer.S = S;
        layer.opacity = 1.0f - transmitted;
        layer.thickness = layer.opacity * p.strokes.thickness;
        layer.color = weights > 0.0f ? km_over_paper(km_layer(K, S, layer.thickness), Rgb::Ones()) : Rgb::Zero();
      }
      result.write(slots_.layer_alpha[size_t(k - 1)], layer.opacity);
      result.write(slots_.layer_color[size_t(k - 1)], layer.color);
      stack.layers.push_back(layer);
    }
  }
  result.write(slots_.N, N_bumped);
  if (p.outline.above_strokes && p.compositing == Compositing::Blend) stack.layers.push_back(outline_layer);

  if (p.compositing == Compositing::KubelkaMunk) {
    // The blended layers below the strokes become one opaque paint of their
    // colour; the stroke layers then go on top as Kubelka–Munk paint.
    Rgb bottom = Rgb::Zero();
    const size_t blended = 3;
    for (size_t i = 0; i < blended; ++i) {
      const PaintLayer& layer = stack.layers[i];
      bottom = bottom * (1.0f - layer.opacity) + layer.color * layer.opacity;
    }
    const Paint ground = paint_reflecting(bottom, "ground");
    PaintLayer ground_layer;
    ground_layer.K = ground.K;
    ground_layer.S = ground.S;
    ground_layer.thickness = kOpaqueThickness;
    stack.layers.erase(stack.layers.begin(), stack.layers.begin() + blended);
    stack.layers.insert(stack.layers.begin(), ground_layer);
    stack.compositing = Compositing::KubelkaMunk;
  }
}

float PainterlyLook::silhouette_reach_pixels() const {
  const UnderpaintingParameters& u = parameters_.underpainting;
  return u.edge == EdgeSource::Lines ? u.edge_width + u.edge_noise + 1.0f : 0.0f;
}

LineStyle painterly_outline_style(const PainterlyParameters& parameters) {
  const OutlineParameters& outline = parameters.outline;
  LineStyle style;
  for (LineTypeStyle& type : style.types) type.enabled = false;
  LineTypeStyle& silhouette = style.types[int(LineType::Silhouette) - 1];
  silhouette.enabled = true;
  silhouette.width = outline.width;
  silhouette.color = outline.color;
  silhouette.opacity = outline.opacity;
  // V·N < threshold ± noise: the band's width varies by about ± noise/threshold of itself.
  style.width_noise = outline.threshold > 0.0f ? std::min(outline.noise / outline.threshold, 2.0f) : 0.0f;
  style.width_noise_scale = outline.noise_scale;
  style.compositing = LineCompositing::Blend;
  return style;
}

std::unique_ptr<Look> create_painterly_look(const Parameters& params, const LookContext& context) {
  return std::make_unique<PainterlyLook>(read_painterly_parameters(params, context.scene));
}

}  // namespace limner
