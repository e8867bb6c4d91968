// The frame's image-space media passes and the final Kubelka–Munk mixing
// over the paper (see media_passes.h).
#include "media/media_passes.h"

#include "media/pixels_beside.h"
#include "core/check.h"
#include "core/stop_request.h"

#include "media/bleeding.h"
#include "media/distance_transform.h"
#include "media/overlap.h"
#include "media/paper_grain.h"
#include "media/pass_clock.h"
#include "media/pixels_beside.h"
#include "media/thickness_effects.h"
#include "media/wobble.h"
#include "pigment/kubelka_munk.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <optional>

namespace limner {

namespace {

int channel_or_fail(const ImageBuffer& film, const std::string& name) {
  const int index = film.channel_index(name);
  LIMNER_CHECK(index >= 0, "media passes: the film has no channel '" + name + "'");
  return index;
}

std::string layer_aov(int layer, const char* what) { return "layer" + std::to_string(layer) + "." + what; }

// The window of the frame where objects are seen, one pixel of background
// around it (where a wash's end or a silhouette is found), and its geometry.
FrameGeometry read_geometry(const ImageBuffer& film) {
  FrameGeometry g;
  g.frame_width = film.width();
  g.frame_height = film.height();
  const int id = channel_or_fail(film, "objectid"), z = channel_or_fail(film, "Z");
  // Per row, the first and one past the last column that shows an object.
  std::vector<int> first(g.frame_height, g.frame_width), end(g.frame_height, 0);
  tbb::parallel_for(0, g.frame_height, [&](int y) {
    throw_if_stop_requested();
    for (int x = 0; x < g.frame_width; ++x)
      if (film.at(x, y, id) >= 0.5f) {
        first[y] = std::min(first[y], x);
        end[y] = x + 1;
      }
  });
  int x0 = g.frame_width, x1 = 0, y0 = g.frame_height, y1 = 0;
  for (int y = 0; y < g.frame_height; ++y)
    if (end[y] > 0) {
      x0 = std::min(x0, first[y]);
      x1 = std::max(x1, end[y]);
      y0 = std::min(y0, y);
      y1 = y + 1;
    }
  if (x1 <= x0) return g;  // nothing seen: an empty window
  g.left = std::max(0, x0 - 1);
  g.top = std::max(0, y0 - 1);
  g.width = std::min(g.frame_width, x1 + 1) - g.left;
  g.height = std::min(g.frame_height, y1 + 1) - g.top;
  g.object.resize(size_t(g.width) * g.height);
  g.depth.resize(g.object.size());
  tbb::parallel_for(0, g.height, [&](int y) {
    throw_if_stop_requested();
    for (int x = 0; x < g.width; ++x) {
      const size_t i = g.index(x, y);
      const float* pixel = film.pixel(x + g.left, y + g.top);
      g.object[i] = int(std::lround(pixel[id])) - 1;
      g.depth[i] = pixel[z];
    }
  });
  return g;
}

// Whether some object's paint of layer n has its `effect` driven by a control.
bool layer_controls(const MediaFrame& frame, int n, ControlledEffect effect) {
  for (const std::vector<MediaLayer>& paints : frame.object_layers)
    if (size_t(n) < paints.size() && paints[n].effects.control.controls(effect)) return true;
  return false;
}

const MediaLayer* media_layer_at(const MediaFrame& frame, int object, int layer) {
  if (object < 0 || size_t(object) >= frame.object_layers.size()) return nullptr;
  const std::vector<MediaLayer>& layers = frame.object_layers[object];
  return size_t(layer) < layers.size() ? &layers[layer] : nullptr;
}

// Per pixel, 1 where a nearer object (or the same object nearer) is beside
// it: a silhouette, where a wash on this side ends; the nearer side finds
// this pixel one away. The same for every layer, so found once per frame.
std::vector<uint8_t> silhouettes(const FrameGeometry& g) {
  return pixels_beside(g, [&](size_t i, size_t q) {
    return (g.object[q] != g.object[i] && g.depth[q] < g.depth[i]) || g.nearer(q, i);
  });
}

// Edge darkening: how far each pixel lies inside its wash, and the thickness raised near the end.
// `widest`: the largest edge width of the layer's paints, in this image's pixels (0: none darkens).
// `silhouette`: silhouettes(g).
void darken_edges(LayerBuffer& layer, const FrameGeometry& g, const std::vector<uint8_t>& silhouette, float pixel_scale,
                  float widest, std::vector<float>* weights_out) {
  if (widest <= 0.0f) return;
  std::vector<uint8_t> seeds(layer.thickness.size());
  tbb::parallel_for(0, g.height, [&](int y) {
    throw_if_stop_requested();
    for (int x = 0; x < g.width; ++x) {
      const size_t i = g.index(x, y);
      const MediaLayer* paint = layer.paint(i);
      // Outside the wash, or where it ends at a silhouette.
      seeds[i] = !paint || !(layer.thickness[i] > paint->effects.edge_threshold) || silhouette[i];
    }
  });
  // The distance is needed only inside washes that darken: the column half of the transform runs there alone.
  const SeedRows rows(seeds, g.width, g.height, widest);
  tbb::parallel_for(0, g.height, [&](int y) {
    throw_if_stop_requested();
    for (int x = 0; x < g.width; ++x) {
      const size_t i = g.index(x, y);
      const MediaLayer* paint = layer.paint(i);
      if (!paint) continue;
      const LayerEffects& e = paint->effects;
      const float darkening = layer.strength(i, ControlledEffect::EdgeDarkening, e.edge_darkening);
      if (!(darkening > 0.0f) || !(layer.thickness[i] > e.edge_threshold)) continue;
      const float weight = edge_weight(rows.distance(x, y), e.edge_width / pixel_scale);
      layer.thickness[i] *= 1.0f + darkening * weight;
      if (weights_out) (*weights_out)[i] = weight;
    }
  });
}

// Optional AOV output over the window: a channel index and the values to copy into it (0 outside).
struct AovOut {
  int channel = -1;
  std::vector<float> values;

  AovOut(const ImageBuffer& film, const std::string& name, size_t count) : channel(film.channel_index(name)) {
    if (channel >= 0) values.assign(count, 0.0f);
  }
  std::vector<float>* target() { return channel >= 0 ? &values : nullptr; }
  void write(ImageBuffer& film, const FrameGeometry& g) const {
    if (channel < 0) return;
    for (int y = 0; y < film.height(); ++y)
      for (int x = 0; x < film.width(); ++x) {
        const int wx = x - g.left, wy = y - g.top;
        const bool inside = wx >= 0 && wy >= 0 && wx < g.width && wy < g.height;
        film.at(x, y, channel) = inside ? values[g.index(wx, wy)] : 0.0f;
      }
  }
};

// R and T of one paint as functions of thickness, tabulated over [0, kTableEnd]
// and interpolated linearly (errors ~1e-6), since the mixing below evaluates
// two stacks per pixel; thicker layers are evaluated exactly.
class KmTable {
 public:
  static constexpr int kSteps = 1024;
  static constexpr float kTableEnd = 4.0f;

  KmTable(const Rgb& K, const Rgb& S) : K_(K), S_(S) {
    for (int k = 0; k <= kSteps + 1; ++k) {
      const KmLayer layer = km_layer(K, S, kTableEnd * float(k) / float(kSteps));
      R_.push_back(layer.R);
      T_.push_back(layer.T);
    }
  }
  KmLayer operator()(float t) const {
    const float position = t * (float(kSteps) / kTableEnd);
    if (!(position < float(kSteps))) return km_layer(K_, S_, t);
    const int k = int(position);
    const float f = position - float(k);
    return {R_[k] + f * (R_[k + 1] - R_[k]), T_[k] + f * (T_[k + 1] - T_[k])};
  }

 private:
  Rgb K_, S_;
  std::vector<Rgb> R_, T_;
};

// R ← R_i + T_i²·R/(1 − R_i·R): one layer over what is already on the paper.
Rgb over(const KmLayer& layer, const Rgb& below) {
  return layer.R + layer.T * layer.T * below / (Rgb::Ones() - layer.R * below).max(1e-30f);
}

// Kubelka–Munk from the paper upward over the layers present at pixel i
// (of object `object`, whose paints `tables` holds). `traced`: the film's
// pixel, to mix the thickness and paint the tile loop mixed (layer n's at
// channel traced_channels[n]); null for the layers after the effects.
// `glazes`: the layers' overlaps, each under its own layer, or over it where
// the neighbour is nearer (after the effects only).
Rgb mix_layers(const std::vector<LayerBuffer>& layers, const std::vector<OverlapGlaze>& glazes,
               const std::vector<KmTable>& tables, size_t i, const Rgb& paper, int solo_layer, const float* traced,
               const std::vector<int>& traced_channels) {
  Rgb reflectance = paper;
  for (size_t n = 0; n < layers.size(); ++n) {
    if (solo_layer >= 0 && int(n) != solo_layer) continue;
    const LayerBuffer& layer = layers[n];
    const OverlapGlaze* glaze = !traced && !glazes[n].empty() && glazes[n].thickness[i] > 0.0f ? &glazes[n] : nullptr;
    auto lay_glaze = [&] {
      const size_t from = size_t(glaze->from[i]);
      reflectance = over(km_layer(layer.K_at(from), layer.S_at(from), glaze->thickness[i]), reflectance);
    };
    // The neighbour's wash under this one's: it was painted first and ran over the boundary.
    if (glaze && !glaze->over[i]) lay_glaze();
    const MediaLayer* paint = layer.paint(i);
    const float t = !paint ? 0.0f : traced ? traced[traced_channels[n]] : layer.thickness[i];
    if (t > 0.0f) {
      const bool own_paint =
          traced || layer.K.empty() || ((layer.K[i] == paint->K).all() && (layer.S[i] == paint->S).all());
      reflectance = over(own_paint ? tables[n](t) : km_layer(layer.K[i], layer.S[i], t), reflectance);
    }
    // A nearer neighbour's wash, painted after this farther one, runs over it.
    if (glaze && glaze->over[i]) lay_glaze();
  }
  return reflectance;
}

void run_passes(ImageBuffer& film, const MediaFrame& frame, const PaperField& paper, int layer_count) {
  std::optional<PassClock> clock(std::in_place, frame.pass_seconds, "window");
  const FrameGeometry g = read_geometry(film);
  const size_t count = size_t(g.width) * g.height;
  clock.emplace(frame.pass_seconds, "inputs");
  std::vector<LayerBuffer> layers(layer_count);
  std::vector<int> thickness_channels(layer_count);  // the thickness as the tile loop mixed it, kept in the film
  for (int n = 0; n < layer_count; ++n) {
    LayerBuffer& layer = layers[n];
    const int channel = thickness_channels[n] = channel_or_fail(film, layer_aov(n, "thickness"));
    layer.object = &g.object;
    for (size_t object = 0; object < frame.object_layers.size(); ++object)
      layer.paint_of_object.push_back(media_layer_at(frame, int(object), n));
    layer.thickness.resize(count);
    tbb::parallel_for(0, g.height, [&](int y) {
      throw_if_stop_requested();
      for (int x = 0; x < g.width; ++x) {
        const size_t i = g.index(x, y);
        layer.thickness[i] = layer.has(i) ? film.at(x + g.left, y + g.top, channel) : 0.0f;
      }
    });
    // The art direction's factors, where some paint of the layer has a control (1 where its paint has none).
    for (int e = 1; e < kControlledEffectCount; ++e) {
      const ControlledEffect effect = ControlledEffect(e);
      if (!layer_controls(frame, n, effect)) continue;
      const int control = channel_or_fail(film, media_control_aov(n, effect));
      std::vector<float>& factor = layer.control[e];
      factor.resize(count);
      tbb::parallel_for(0, g.height, [&](int y) {
        throw_if_stop_requested();
        for (int x = 0; x < g.width; ++x) {
          const size_t i = g.index(x, y);
          const MediaLayer* paint = layer.paint(i);
          factor[i] = paint && paint->effects.control.controls(effect) ? film.at(x + g.left, y + g.top, control) : 1.0f;
        }
      });
    }
  }

  clock.reset();
  const float scale = frame.pixel_scale;
  std::vector<bool> painted(frame.object_layers.size());
  for (size_t object = 0; object < painted.size(); ++object) painted[object] = !frame.object_layers[object].empty();
  std::vector<OverlapGlaze> glazes(layer_count);
  std::vector<uint8_t> silhouette;  // found when a layer darkens its edges
  for (int n = 0; n < layer_count; ++n) {
    LayerBuffer& layer = layers[n];
    // Which passes this layer needs, from the paints of the objects that have it.
    bool wobble = false, bleeding = false;
    float widest = 0.0f;
    for (const std::vector<MediaLayer>& paints : frame.object_layers) {
      if (size_t(n) >= paints.size()) continue;
      const LayerEffects& e = paints[n].effects;
      wobble = wobble || e.wobble > 0.0f;
      bleeding = bleeding || e.bleeding > 0.0f;
      if (e.edge_darkening > 0.0f) widest = std::max(widest, e.edge_width / scale);
    }
    if (wobble) {
      const PassClock wobble_clock(frame.pass_seconds, "wobble");
      wobble_layer(layer, g, scale, frame.cache);
    }
    AovOut bled(film, layer_aov(n, "bleeding"), count);
    if (bleeding) {
      if (bled.target()) bled.values = layer.thickness;
      const PassClock bleeding_clock(frame.pass_seconds, "bleeding");
      bleed_layer(layer, g, scale);
      if (bled.target())
        for (size_t i = 0; i < count; ++i) bled.values[i] = layer.thickness[i] - bled.values[i];
    }
    AovOut edge(film, layer_aov(n, "edge"), count);
    clock.emplace(frame.pass_seconds, "edge darkening");
    if (widest > 0.0f && silhouette.empty()) silhouette = silhouettes(g);
    darken_edges(layer, g, silhouette, scale, widest, edge.target());
    clock.emplace(frame.pass_seconds, "granulation, dry brush");
    AovOut granulation(film, layer_aov(n, "granulation"), count);
    AovOut dry(film, layer_aov(n, "dry_brush"), count);
    AovOut pigment(film, layer_aov(n, "pigment"), count);
    tbb::parallel_for(0, g.height, [&](int y) {
      throw_if_stop_requested();
      for (int x = 0; x < g.width; ++x) {
        const size_t i = g.index(x, y);
        const MediaLayer* media = layer.paint(i);
        if (!media) continue;
        const float h = paper.height_field[g.frame_index(x, y)];
        const float factor = granulation_factor(
            h, layer.strength(i, ControlledEffect::Granulation, media->effects.granulation) * media->granulation);
        layer.thickness[i] *= factor;
        if (granulation.target()) granulation.values[i] = factor;
        if (dry_brush_bare(layer.thickness[i], h, layer.strength(i, ControlledEffect::DryBrush, media->effects.dry_brush),
                           media->effects.dry_brush_threshold)) {
          layer.thickness[i] = 0.0f;
          if (dry.target()) dry.values[i] = 1.0f;
        }
        if (pigment.target()) pigment.values[i] = layer.thickness[i];
      }
    });
    clock.emplace(frame.pass_seconds, "overlap");
    glazes[n] = overlap_glaze(layer, g, scale, painted);
    AovOut overlap(film, layer_aov(n, "overlap"), count);
    if (overlap.target() && !glazes[n].empty()) overlap.values = glazes[n].thickness;
    clock.emplace(frame.pass_seconds, "AOVs");
    for (const AovOut* out : {&bled, &edge, &granulation, &dry, &pigment, &overlap}) out->write(film, g);
    clock.reset();
  }

  clock.emplace(frame.pass_seconds, "mixing");
  // Mix again where a media layer is: add coverage × (new − as traced).
  std::vector<std::vector<KmTable>> tables(frame.object_layers.size());
  for (size_t object = 0; object < tables.size(); ++object)
    for (const MediaLayer& media : frame.object_layers[object]) tables[object].emplace_back(media.K, media.S);
  const Rgb flat = frame.settings->paper;
  tbb::parallel_for(0, g.height, [&](int y) {
    throw_if_stop_requested();
    for (int x = 0; x < g.width; ++x) {
      const size_t i = g.index(x, y);
      if (g.object[i] < 0 || size_t(g.object[i]) >= frame.object_layers.size() ||
          frame.object_layers[g.object[i]].empty())
        continue;
      const Rgb sheet = (flat * paper.shade[g.frame_index(x, y)]).cwiseMin(1.0f);
      const std::vector<KmTable>& paints = tables[g.object[i]];
      float* out = film.pixel(x + g.left, y + g.top);
      const Rgb after = mix_layers(layers, glazes, paints, i, sheet, frame.solo_layer, nullptr, thickness_channels);
      const Rgb before = mix_layers(layers, glazes, paints, i, flat, frame.solo_layer, out, thickness_channels);
      const float coverage = out[3];
      for (int c = 0; c < 3; ++c) out[c] += coverage * (after[c] - before[c]);
    }
  });
}

}  // namespace

int media_layer_count(const MediaFrame& frame) {
  size_t count = 0;
  for (const std::vector<MediaLayer>& layers : frame.object_layers) count = std::max(count, layers.size());
  return int(count);
}

std::vector<std::string> media_input_aovs(const MediaFrame& frame) {
  std::vector<std::string> names = {"Z", "objectid"};
  const int layer_count = media_layer_count(frame);
  for (int n = 0; n < layer_count; ++n) names.push_back(layer_aov(n, "thickness"));
  for (int n = 0; n < layer_count; ++n)
    for (int e = 1; e < kControlledEffectCount; ++e)
      if (layer_controls(frame, n, ControlledEffect(e))) names.push_back(media_control_aov(n, ControlledEffect(e)));
  return names;
}

std::vector<std::string> media_aov_names(int layer_count) {
  std::vector<std::string> names = {"paper.height", "paper.shade"};
  for (int n = 0; n < layer_count; ++n)
    for (const char* what : {"edge", "granulation", "dry_brush", "bleeding", "pigment", "overlap"}) names.push_back(layer_aov(n, what));
  return names;
}

void run_media_passes(ImageBuffer& film, const MediaFrame& frame) {
  const RenderSettings& settings = *frame.settings;
  if (!settings.effects) return;
  const int layer_count = media_layer_count(frame);
  const bool paper_aovs = film.channel_index("paper.height") >= 0 || film.channel_index("paper.shade") >= 0;
  if (layer_count == 0 && !paper_aovs) return;
  std::shared_ptr<const PaperField> paper;
  {
    const PassClock clock(frame.pass_seconds, "paper");
    paper = paper_field(settings.paper_sheet, film.width(), film.height(), frame.pixel_scale, frame.cache);
  }
  if (layer_count > 0) run_passes(film, frame, *paper, layer_count);
  if (paper_aovs)
    for (const auto& [name, values] : {std::pair{"paper.height", &paper->height_field}, std::pair{"paper.shade", &paper->shade}}) {
      const int channel = film.channel_index(name);
      if (channel < 0) continue;
      for (int y = 0; y < film.height(); ++y)
        for (int x = 0; x < film.width(); ++x) film.at(x, y, channel) = (*values)[size_t(y) * film.width() + x];
    }
}

void composite_background(ImageBuffer& image, const MediaFrame& frame) {
  const RenderSettings& settings = *frame.settings;
  const float alpha = frame.background_alpha;
  if (alpha <= 0.0f) return;
  // The paper (with its relief) when effects are on: the same sheet the passes mixed on (kept, not made again).
  const std::shared_ptr<const PaperField> paper =
      settings.effects ? paper_field(settings.paper_sheet, image.width(), image.height(), frame.pixel_scale, frame.cache) : nullptr;
  const PassClock clock(frame.pass_seconds, "background");
  tbb::parallel_for(0, image.height(), [&](int y) {
    throw_if_stop_requested();
    for (int x = 0; x < image.width(); ++x) {
      float* out = image.pixel(x, y);
      const float behind = (1.0f - out[3]) * alpha;
      if (behind <= 0.0f) continue;
      const Rgb background = paper ? Rgb((settings.background * paper->shade_at(x, y)).cwiseMin(1.0f)) : settings.background;
      for (int c = 0; c < 3; ++c) out[c] += behind * background[c];
      out[3] += behind;
    }
  });
}

void finish_media_frame(ImageBuffer& film, const MediaFrame& frame) {
  run_media_passes(film, frame);
  composite_background(film, frame);
}

}  // namespace limner
