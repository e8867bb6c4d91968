// Reading the media effects of a watercolor layer (see layer_effects.h).
#include "look/layer_effects.h"

#include "core/json_document.h"
#include "core/parameter_table.h"

#include <algorithm>
#include <optional>

namespace limner {

namespace {

EffectControl read_effect_control(const Parameters& p) {
  static const ParameterTable keys = layer_effects_parameter_tables("effects", false)[1];
  EffectControl control;
  const std::string from = p.has("from") ? read_required_string(p, keys["from"]) : std::string();
  if (from.empty()) p.fail("from", "a control needs \"from\": \"vertex_colors\" or an image file");
  if (from == "vertex_colors")
    control.vertex_colors = true;
  else
    control.image = read_texture_image(p.document()->resolve_file(from, p.location("from")), p.location("from"));
  const char* channels[4] = {"r", "g", "b", "a"};
  for (int c = 0; c < 4; ++c) {
    if (!p.has(channels[c])) continue;
    const std::vector<std::string>& names = keys[channels[c]].choices;
    const std::string effect = read_choice(p, keys[channels[c]]);
    const int e = int(std::find(names.begin(), names.end(), effect) - names.begin());
    if (control.channel[e] >= 0) p.fail(channels[c], effect + " is already driven by another channel");
    control.channel[e] = c;
  }
  p.finish();
  return control;
}

}  // namespace

LayerEffects style_layer_effects() {
  // A style's defaults are moderate, so a default render reads as watercolor
  // without looking like a demonstration of granulation: half of the full
  // settling (LayerEffects' own 1), a γ of ½ for French ultramarine.
  LayerEffects effects;
  effects.granulation = 0.5f;
  return effects;
}

std::vector<ParameterTable> layer_effects_parameter_tables(const std::string& scope, bool per_layer) {
  using namespace parameter;
  const LayerEffects d = style_layer_effects();
  // A layer's effects default to its style's, key by key.
  auto of_style = [&](ParameterSpec spec) { return per_layer ? derived(std::move(spec)) : std::move(spec); };
  const ParameterDocs docs{"docs/watercolor.md", "Effects", ""};
  ParameterTable effects(
      scope, docs,
      {
          of_style(real("turbulence", d.turbulence)).range(0, 4).slider(0, 1, 0.01)
              .describe("Pigment density varying with object-space noise: thickness × (1 ± this)."),
          of_style(real("turbulence_scale", d.turbulence_scale)).at_least(0).slider(0.01, 4, 0.01)
              .in("the layer texture's units")
              .describe("The turbulence noise's feature size, in the layer texture's units: default 0.44 object sizes (0.6 with units absolute), also for 0."),
          of_style(real("granulation", d.granulation)).range(0, 4).slider(0, 2, 0.01)
              .describe("Pigment settling in the paper's valleys, times the paint's granulation."),
          of_style(real("edge_darkening", d.edge_darkening)).range(0, 8).slider(0, 2, 0.01)
              .describe("Pigment carried to where the wash ends: thickness × (1 + this) at the edge."),
          of_style(real("edge_width", d.edge_width)).range(0.1, 256).slider(0.5, 16, 0.5).in("pixels")
              .describe("How far into the wash its edge darkens, in pixels."),
          of_style(real("edge_threshold", d.edge_threshold)).at_least(0).slider(0, 0.3, 0.005)
              .describe("The thickness below which the wash has ended."),
          of_style(real("dry_brush", d.dry_brush)).range(0, 1).slider(0, 1, 0.01)
              .describe("Paper peaks left bare where the layer is thin; 0 is off."),
          of_style(real("dry_brush_threshold", d.dry_brush_threshold)).at_least(1e-4).slider(0.01, 1, 0.01)
              .describe("The thickness below which dry brush leaves paper."),
          of_style(real("bleeding", d.bleeding)).range(0, 1).slider(0, 1, 0.01)
              .describe("Wet-in-wet: how much pigment spreads to its neighbours; 0 is off."),
          of_style(real("bleeding_radius", d.bleeding_radius)).range(0.5, 64).slider(1, 32, 0.5).in("pixels")
              .describe("How far pigment bleeds, in pixels."),
          of_style(real("bleeding_depth", d.bleeding_depth)).at_least(0).slider(0, 0.2, 0.005)
              .in("fractions of the distance").describe("The depth step, relative to the distance, that stops bleeding."),
          of_style(real("wobble", d.wobble)).range(0, 64).slider(0, 8, 0.1).in("pixels")
              .describe("Wash boundaries displaced by up to this many pixels; 0 is off."),
          of_style(real("wobble_scale", d.wobble_scale)).range(1, 4096).slider(4, 200, 1).in("pixels")
              .describe("The wobble's feature size in pixels."),
          of_style(real("overlap", d.overlap)).range(0, 4).slider(0, 2, 0.01)
              .describe("The wash runs over a neighbouring object's paint with this × its thickness; 0 is off."),
          of_style(real("overlap_width", d.overlap_width)).range(0.5, 64).slider(0.5, 16, 0.5).in("pixels")
              .describe("How far past the object's boundary the wash runs, in pixels."),
          object("control").describe("Art direction: effect strengths scaled per point by vertex colours or a texture."),
      });
  const std::vector<std::string> names(kControlledEffectNames.begin(), kControlledEffectNames.end());
  std::vector<ParameterSpec> control_keys = {
      derived(text("from", "")).describe("\"vertex_colors\" (COLOR_0) or an image file, looked up at the UVs."),
  };
  for (const char* channel : {"r", "g", "b", "a"})
    control_keys.push_back(choice(channel, "", names).describe("The effect this channel scales: 0 turns it off there, 1 leaves it."));
  ParameterTable control(parameter_pattern(scope, "control"), {"docs/watercolor.md", "Art direction", ""},
                         std::move(control_keys));
  return {effects, control};
}

const ParameterTable& layer_effects_parameter_table() {
  static const ParameterTable table = layer_effects_parameter_tables("effects", false)[0];
  return table;
}

LayerEffects read_layer_effects(const Parameters& p, const LayerEffects& fallback) {
  const ParameterTable& keys = layer_effects_parameter_table();
  LayerEffects e = fallback;
  for (const auto& [key, value] : std::initializer_list<std::pair<const char*, float*>>{
           {"turbulence", &e.turbulence},
           {"turbulence_scale", &e.turbulence_scale},  // 0: the default
           {"granulation", &e.granulation},
           {"edge_darkening", &e.edge_darkening},
           {"edge_width", &e.edge_width},
           {"edge_threshold", &e.edge_threshold},
           {"dry_brush", &e.dry_brush},
           {"dry_brush_threshold", &e.dry_brush_threshold},
           {"bleeding", &e.bleeding},
           {"bleeding_radius", &e.bleeding_radius},
           {"bleeding_depth", &e.bleeding_depth},
           {"wobble", &e.wobble},
           {"wobble_scale", &e.wobble_scale},
           {"overlap", &e.overlap},
           {"overlap_width", &e.overlap_width},
       })
    *value = read_float(p, keys[key], *value);
  if (const std::optional<Parameters> control = p.optional_child("control")) e.control = read_effect_control(*control);
  p.finish();
  return e;
}

LayerEffects no_layer_effects() {
  LayerEffects e;
  e.turbulence = e.granulation = e.edge_darkening = e.dry_brush = e.bleeding = e.wobble = e.overlap = 0.0f;
  e.control = EffectControl{};
  return e;
}

}  // namespace limner
