// The painterly look's last stage, the compositing (Pal 2004, ch. IV "Layers
// and Compositing", Figs. 27–28, and the illuminance loop, Fig. 30): each
// stroke layer's strokes coloured from the base, diffuse and shadow colours by
// the light at the bumped normal, with colour jitter, one over another as one
// layer; the layers stacked over the underpainting back to front with
// blend(a, b, x) = a(1 − x) + b·x, the outline under or above them; or, with
// `compositing: "km"`, the strokes as Kubelka–Munk paint over one opaque ground.
#include "look/painterly_look.h"
#include "look/painterly_stages.h"

#include "pigment/kubelka_munk.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace limner {

namespace {

constexpr float kOpaqueThickness = 1000.0f;  // a KM layer this thick hides what is under it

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

}  // namespace

// The Kubelka–Munk remission function inverted: K/S = (1 − R)²/(2R).
Paint paint_reflecting(const Rgb& color, const std::string& name) {
  Paint paint;
  paint.name = name;
  const Rgb R = color.max(1e-4f).min(1.0f - 1e-4f);
  paint.S = Rgb::Ones();
  paint.K = (1.0f - R).square() / (2.0f * R);
  return paint;
}

bool PainterlyLook::compositing(const ShadingPoint& point, std::span<const LightSample> lights,
                                PainterlyShading& shading, ShadeResult& result) const {
  (void)point;
  const PainterlyParameters& p = parameters_;
  LayerStack& stack = result.stack;
  const int layers = p.strokes.layers;
  const Rgb& base_color = shading.base_color;
  const Rgb& diffuse_color = shading.diffuse_color;
  const Rgb& shadow_color = shading.shadow_color;
  const float cue = shading.cue;
  auto cued = [&](const Rgb& color) { return shading.cued(color, p.depth_cue.color); };
  if (shading.paint_strokes) {
    const float stroke_opacity = shading.stroke_opacity;
    // Stroke colours from the light at the point (with the bumped normal: the lighting is recomputed).
    const Rgb E = illuminance(shading.N_bumped, shading.Ng, lights, p.transmission);
    const bool km = p.compositing == Compositing::KubelkaMunk;
    const Rgb lit = km ? Rgb::Zero() : tone(shadow_color, base_color, diffuse_color, E);
    const float light_amount = luminance(E);
    const float color_jitter = p.strokes.jitter.color;
    for (int k = 1; k <= layers; ++k) {
      const float weight = stroke_layer_weight(p, k, shading.depth);
      const StrokeHit* layer_hits = &shading.hits[size_t(k - 1) * StrokeLayers::kMaxHits];
      const int count = shading.hit_counts[k - 1];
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
  result.write(slots_.N, shading.N_bumped);
  if (p.outline.above_strokes && p.compositing == Compositing::Blend) stack.layers.push_back(shading.outline_layer);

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
  return true;
}

}  // namespace limner
