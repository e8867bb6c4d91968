// Reading the watercolor look's style (see watercolor_parameters.h and docs/watercolor.md).
#include "look/watercolor_parameters.h"

#include "core/parameter_table.h"
#include "core/prepared_parameters.h"

#include <algorithm>

namespace limner {

namespace {

using namespace parameter;

// A gain and bias object at `scope`; `brush`: other defaults in brush layers
// (`kind` is the layer's kind as the object's conditions reach it).
ParameterTable gain_bias_table(const std::string& scope, const std::string& prefix, const GainBias& fallback,
                               const std::string& kind, std::optional<GainBias> brush, bool prepares,
                               const std::string& gain_text, const std::string& bias_text) {
  ParameterSpec gain = real("gain", fallback.gain).range(0, 1).slider(0, 1, 0.01).describe(gain_text);
  ParameterSpec bias = real("bias", fallback.bias).range(0, 1).slider(0, 1, 0.01).describe(bias_text);
  if (brush) {
    std::move(gain).default_when(kind, {"brush"}, json_number(brush->gain));
    std::move(bias).default_when(kind, {"brush"}, json_number(brush->bias));
  }
  if (prepares) {
    std::move(gain).prepared();
    std::move(bias).prepared();
  }
  (void)prefix;  // one row of its object in the docs, "{"gain": …, "bias": …}"
  return ParameterTable(scope, {}, {std::move(gain), std::move(bias)});
}

const GainBias kBrushBefore{0.9f, 0.5f};
const GainBias kWashAfter{0.75f, 0.5f};  // LIC averages contrast away; give some back
const GainBias kBrushAfter{0.85f, 0.45f};

const ParameterTable& gain_before_table() {
  static const ParameterTable table = gain_bias_table(
      "watercolor:layers[].texture.gain_before", "gain_before.", GainBias{}, "../../kind", kBrushBefore, true,
      "Gain on the noise before LIC: above ½ sharpens it into strokes.",
      "Bias on the noise before LIC: above ½ more paint, below ½ less.");
  return table;
}

const ParameterTable& gain_after_table() {
  static const ParameterTable table = gain_bias_table(
      "watercolor:layers[].texture.gain_after", "gain_after.", kWashAfter, "../../kind", kBrushAfter, false,
      "Gain on the LIC value: above ½ more contrast.", "Bias on the LIC value: above ½ thicker paint, below ½ thinner.");
  return table;
}

const ParameterTable& thickness_gain_table() {
  static const ParameterTable table = gain_bias_table(
      "watercolor:layers[].thickness_gain", "thickness_gain.", GainBias{}, "../kind", std::nullopt, false,
      "Above ½ sharpens the light-to-shade transition, below ½ softens it.",
      "Below ½ keeps thin paint out of the light, above ½ spreads it.");
  return table;
}

const ParameterTable& texture_table() {
  static const ParameterTable table(
      "watercolor:layers[].texture", {"docs/watercolor.md", "Texture", ""},
      {
          choice("units", "relative", {"relative", "absolute"}).prepared()
              .describe("relative: noise_scale, length and step are fractions of the object's size (half its bounding-box diagonal); absolute: object units."),
          real("noise_scale", kDefaultNoiseScale).default_when("units", {"absolute"}, json_number(kAbsoluteNoiseScale))
              .at_least(1e-6).slider(0.005, 0.5, 0.005).prepared().in("fractions of the object's size")
              .describe("Noise feature size, in object sizes (or object units with units absolute)."),
          integer("octaves", 2).range(1, NoiseTexture::kMaxOctaves).slider(1, 8, 1).prepared()
              .describe("Noise octaves, each half the size and amplitude of the previous."),
          derived(number("seed", 0)).range(0, 4294967295.0).slider(0, 100, 1).prepared()
              .describe("Picks independent noise; layers default to their index."),
          object("gain_before").prepared()
              .describe("Gain and bias on the noise before LIC: a high gain sharpens it into strokes."),
          choice("follow", "max", {"max", "min"}).prepared()
              .describe("The principal direction the streaks follow: max (k1, around a cylinder) or min (k2, along it)."),
          real("length", kDefaultLicLength).default_when("units", {"absolute"}, json_number(kAbsoluteLicLength))
              .at_least(1e-6).slider(0.01, 2, 0.01).prepared().in("fractions of the object's size")
              .describe("LIC kernel length: arc length in object sizes (or units), half each way."),
          real("step", 0.0f).at_least(0).slider(0, 0.05, 0.001).prepared().in("the texture's units")
              .describe("Arc length between LIC samples, in the texture's units; 0 is automatic."),
          choice("kernel", "hann", {"hann", "box"}).prepared().describe("The LIC kernel: hann or box."),
          object("gain_after").describe("Gain and bias on the LIC value, which gives back contrast LIC averaged away."),
          real("strength", 0.5f).default_when("../kind", {"brush"}, json_number(1.0f)).range(0, 1).slider(0, 1, 0.01)
              .describe("0 is untextured; thickness × (1 − s + 2·s·t) changes contrast, not amount."),
          choice("method", "fast", {"fast", "exact"}).prepared()
              .describe("fast: Fast LIC at the vertices during preparation; exact: LIC per shading point."),
      });
  return table;
}

const ParameterTable& edge_softening_table() {
  static const EdgeSoftening defaults;
  static const ParameterTable table(
      "watercolor:layers[].edge_softening", {"docs/watercolor.md", "Layer", "edge_softening."},
      {
          real("amount", 1.0f).range(0, 1).slider(0, 1, 0.01).describe("How much paint is removed at the silhouette."),
          real("power", defaults.power).range(1e-3, 1000).slider(0.1, 10, 0.1)
              .describe("Larger keeps the thinning closer to the silhouette."),
      });
  return table;
}

const ParameterTable& layer_table() {
  static const WatercolorLayer defaults;
  static const ParameterTable table(
      "watercolor:layers[]", {"docs/watercolor.md", "Layer", ""},
      {
          choice("kind", "", {"diffuse", "unlit", "brush"})
              .describe("diffuse (lit paint, bare in the highlight), unlit (paint where no light arrives) or brush."),
          choice("lighting", "unlit", {"unlit", "diffuse"}).when("kind", {"brush"})
              .describe("Brush layers: the thickness formula to use, unlit or diffuse."),
          paint("paint", kFromMaterialPaint)
              .describe("The layer's pigment: from_material (the object's colour made into paint), a built-in or scene paint, {K, S} or {over_white, over_black}."),
          object("texture").prepared()
              .describe("The layer's texture: noise smeared by LIC along a principal curvature direction."),
          real("k_diffuse", defaults.k_diffuse).at_least(0).slider(0, 2, 0.01)
              .when("kind", {"diffuse"}).when("kind", {"brush"}).and_when("lighting", {"diffuse"})
              .describe("Diffuse lighting: the thickness scale."),
          real("k_specular", defaults.k_specular).range(0, 1).slider(0, 1, 0.01)
              .when("kind", {"diffuse"}).when("kind", {"brush"}).and_when("lighting", {"diffuse"})
              .describe("Diffuse lighting: how much of the highlight is left unpainted."),
          real("shininess", defaults.shininess).range(0, 10000).slider(0, 100, 0.5)
              .when("kind", {"diffuse"}).when("kind", {"brush"}).and_when("lighting", {"diffuse"})
              .describe("Diffuse lighting: the exponent n of (V·R)ⁿ, the size of the bare highlight."),
          boolean("minimal_mixing", defaults.minimal_mixing)
              .when("kind", {"diffuse"}).when("kind", {"brush"}).and_when("lighting", {"diffuse"})
              .describe("Diffuse lighting: also scale by L·N, so the layer fades where the next takes over."),
          real("k_ambient", defaults.k_ambient).default_when("kind", {"brush"}, json_number(0.6f)).at_least(0)
              .slider(0, 3, 0.01).when("kind", {"unlit"}).when("kind", {"brush"}).and_when("lighting", {"unlit"})
              .describe("Unlit lighting: the thickness scale."),
          object("thickness_gain")
              .describe("Gain and bias on the lighting term: a gain above ½ makes the transition abrupt."),
          object("edge_softening").describe("Thins the paint toward the silhouette, so the object softens into the paper."),
          object("effects").describe("This layer's media effects, over the style's effects key by key."),
      });
  return table;
}

const ParameterTable& orientation_table() {
  static const OrientationOptions o;
  static const ParameterTable table(
      "watercolor:orientation", {"docs/watercolor.md", "Style", "orientation."},
      {
          integer("seeds", o.seeds).range(1, 1024).slider(1, 64, 1).prepared()
              .describe("Breadth-first searches per connected piece of the surface."),
          integer("smoothing_passes", o.smoothing_passes).range(0, 1000).slider(0, 32, 1).prepared()
              .describe("Neighbour-averaging passes after orientation."),
          number("seed", double(o.seed)).range(0, 9007199254740992.0).slider(0, 100, 1).prepared()
              .describe("Picks the random seed vertices of the orientation."),
          real("umbilic_anisotropy", o.umbilic_anisotropy).range(0, 1).slider(0, 1, 0.01).prepared()
              .describe("Anisotropy at or below which a direction is unreliable."),
          real("reliable_anisotropy", o.reliable_anisotropy).range(0, 1).slider(0, 1, 0.01).prepared()
              .describe("Anisotropy at or above which a direction is fully reliable."),
          integer("fill_passes", o.fill_passes).range(0, 10000).slider(0, 64, 1).prepared()
              .describe("Relaxation passes over the filled (unreliable) vertices."),
      });
  return table;
}

const ParameterTable& style_table() {
  static const WatercolorParameters defaults;
  static const ParameterTable table(
      "watercolor:", {"docs/watercolor.md", "Style", ""},
      {
          object("effects").describe("The media effects of every layer (docs/watercolor.md § Paper and media)."),
          array("layers").describe("The layers, bottom first; without them the demo's two."),
          object("orientation").prepared().describe("How principal directions are oriented and smoothed on each surface."),
          boolean("two_sided", defaults.two_sided)
              .describe("Paint back faces with the flipped normal; off leaves them bare paper."),
      });
  return table;
}

const char* kind_name(LayerKind kind) {
  switch (kind) {
    case LayerKind::Diffuse: return "diffuse";
    case LayerKind::Unlit: return "unlit";
    case LayerKind::Brush: return "brush";
  }
  return "?";
}

GainBias gain_bias_defaults(const ParameterTable& table, const ParameterContext& context) {
  return GainBias{table["gain"].fallback_in(context).get<float>(), table["bias"].fallback_in(context).get<float>()};
}

GainBias read_gain_bias(const Parameters& owner, const std::string& key, const ParameterTable& table,
                        const GainBias& fallback) {
  const std::optional<Parameters> object = owner.optional_child(key);
  if (!object) return fallback;
  GainBias result;
  result.gain = read_float(*object, table["gain"], fallback.gain);
  result.bias = read_float(*object, table["bias"], fallback.bias);
  object->finish();
  return result;
}

// The texture defaults of each kind, as declared: washes are smooth noise
// smeared along the direction; a brush layer sharpens the noise before LIC (Fig. 4/6).
LayerTexture default_texture(LayerKind kind, int layer_index) {
  const ParameterTable& keys = texture_table();
  const ParameterContext texture_kind{{"../kind", kind_name(kind)}};
  const ParameterContext gain_kind{{"../../kind", kind_name(kind)}};
  LayerTexture texture;
  texture.source.noise.noise_scale = keys["noise_scale"].fallback.get<float>();
  texture.source.noise.octaves = keys["octaves"].fallback.get<int>();
  texture.source.noise.seed = uint32_t(layer_index);
  texture.source.lic.length = keys["length"].fallback.get<float>();
  texture.source.lic.kernel = LicKernel::Hann;
  texture.source.before = gain_bias_defaults(gain_before_table(), gain_kind);
  texture.after = gain_bias_defaults(gain_after_table(), gain_kind);
  texture.strength = keys["strength"].fallback_in(texture_kind).get<float>();
  return texture;
}

LayerTexture read_texture(const Parameters& layer, LayerKind kind, int layer_index) {
  LayerTexture texture = default_texture(kind, layer_index);
  const std::optional<Parameters> p = layer.optional_child("texture");
  if (!p) return texture;
  const ParameterTable& keys = texture_table();
  const std::string units = read_choice(*p, keys["units"]);
  texture.units = units == "absolute" ? LengthUnits::Absolute : LengthUnits::Relative;
  const ParameterContext in_units{{"units", units}};
  NoiseTextureParams& noise = texture.source.noise;
  noise.noise_scale = read_float(*p, keys["noise_scale"], in_units);
  noise.octaves = read_int(*p, keys["octaves"]);
  // Its default, the layer's index, is derived.
  noise.seed = uint32_t(p->get_number("seed", noise.seed, keys["seed"].min.value(), keys["seed"].max.value()));
  texture.source.before = read_gain_bias(*p, "gain_before", gain_before_table(), texture.source.before);
  texture.after = read_gain_bias(*p, "gain_after", gain_after_table(), texture.after);
  const std::string follow = read_choice(*p, keys["follow"]);
  texture.source.follow = follow == "min" ? PrincipalDirection::Min : PrincipalDirection::Max;
  LicParams& lic = texture.source.lic;
  lic.length = read_float(*p, keys["length"], in_units);
  lic.step = read_float(*p, keys["step"]);
  const std::string kernel = read_choice(*p, keys["kernel"]);
  lic.kernel = kernel == "box" ? LicKernel::Box : LicKernel::Hann;
  texture.strength = read_float(*p, keys["strength"], texture.strength);
  const std::string method = read_choice(*p, keys["method"]);
  texture.method = method == "exact" ? LicMethod::Exact : LicMethod::Fast;
  p->finish();
  validate_lic_params(lic, p->location());
  return texture;
}

EdgeSoftening read_edge_softening(const Parameters& layer) {
  EdgeSoftening softening;
  const std::optional<Parameters> p = layer.optional_child("edge_softening");
  if (!p) return softening;
  softening.amount = read_float(*p, edge_softening_table()["amount"]);
  softening.power = read_float(*p, edge_softening_table()["power"]);
  p->finish();
  return softening;
}

const std::vector<std::string> kDiffuseKeys = {"k_diffuse", "k_specular", "shininess", "minimal_mixing"};
const std::vector<std::string> kUnlitKeys = {"k_ambient"};

WatercolorLayer read_layer(const Parameters& p, int index, const PaintLibrary& paints, const LayerEffects& effects) {
  WatercolorLayer layer;
  const ParameterTable& keys = layer_table();
  const std::string kind = read_choice(p, keys["kind"]);
  if (kind.empty()) p.fail("kind", "a watercolor layer needs a kind: \"diffuse\", \"unlit\" or \"brush\"");
  layer.kind = kind == "unlit" ? LayerKind::Unlit : kind == "brush" ? LayerKind::Brush : LayerKind::Diffuse;
  if (layer.kind == LayerKind::Brush) {
    const std::string lighting = read_choice(p, keys["lighting"]);
    layer.lighting = lighting == "diffuse" ? LayerLighting::Diffuse : LayerLighting::Unlit;
  } else {
    layer.lighting = layer.kind == LayerKind::Unlit ? LayerLighting::Unlit : LayerLighting::Diffuse;
  }

  const char* default_paint = layer.kind == LayerKind::Diffuse ? kDefaultDiffusePaint
                             : layer.kind == LayerKind::Unlit ? kDefaultUnlitPaint
                                                              : kDefaultBrushPaint;
  p.accept("paint");  // read by hand below, with its declared default
  const bool from_material = p.has("paint") && p.get_json("paint") == Json(kFromMaterialPaint);
  if (p.has("paint") && !from_material) {
    layer.paint = paints.resolve(p, "paint");
    layer.paint_source = PaintSource::Named;
  } else {
    layer.paint = paints.resolve(Json(default_paint), p.location(), default_paint);
    layer.paint_source = from_material ? PaintSource::FromMaterial : PaintSource::MaterialIfAny;
  }
  layer.texture = read_texture(p, layer.kind, index);

  const std::vector<std::string>& other = layer.lighting == LayerLighting::Diffuse ? kUnlitKeys : kDiffuseKeys;
  if (layer.lighting == LayerLighting::Diffuse) {
    layer.k_diffuse = read_float(p, keys["k_diffuse"]);
    layer.k_specular = read_float(p, keys["k_specular"]);
    layer.shininess = read_float(p, keys["shininess"]);
    layer.minimal_mixing = read_bool(p, keys["minimal_mixing"]);
  } else {
    layer.k_ambient = read_float(p, keys["k_ambient"], ParameterContext{{"kind", kind}});
  }
  const std::string article_kind = std::string(layer.kind == LayerKind::Unlit ? "an " : "a ") + kind_name(layer.kind);
  const char* lighting_name = layer.lighting == LayerLighting::Diffuse ? "diffuse" : "unlit";
  for (const std::string& key : other) {
    if (!p.has(key)) continue;
    const std::string what = layer.kind == LayerKind::Brush
                                 ? "a brush layer with \"lighting\": \"" + std::string(lighting_name) + "\""
                                 : article_kind + " layer";
    p.fail(key, key + " does not apply to " + what + " (it belongs to the " +
                    (layer.lighting == LayerLighting::Diffuse ? "unlit" : "diffuse") + " lighting)");
  }
  if (layer.kind != LayerKind::Brush && p.has("lighting"))
    p.fail("lighting", "lighting applies only to brush layers (" + article_kind + " layer always uses its own)");
  layer.thickness_gain = read_gain_bias(p, "thickness_gain", thickness_gain_table(), layer.thickness_gain);
  layer.edge_softening = read_edge_softening(p);
  const std::optional<Parameters> own_effects = p.optional_child("effects");
  layer.effects = own_effects ? read_layer_effects(*own_effects, effects) : effects;
  p.finish();
  return layer;
}

// Without `layers`: the demo's pair (Fig. 11), a warm diffuse wash left bare
// in the highlight under a cool unlit wash with an abrupt, hand-painted edge.
std::vector<WatercolorLayer> default_layers(const PaintLibrary& paints, const SourceLocation& where,
                                            const LayerEffects& effects) {
  WatercolorLayer diffuse;
  diffuse.kind = LayerKind::Diffuse;
  diffuse.lighting = LayerLighting::Diffuse;
  diffuse.paint = paints.resolve(Json(kDefaultDiffusePaint), where, kDefaultDiffusePaint);
  diffuse.texture = default_texture(LayerKind::Diffuse, 0);
  WatercolorLayer unlit;
  unlit.kind = LayerKind::Unlit;
  unlit.lighting = LayerLighting::Unlit;
  unlit.paint = paints.resolve(Json(kDefaultUnlitPaint), where, kDefaultUnlitPaint);
  unlit.texture = default_texture(LayerKind::Unlit, 1);
  unlit.texture.source.follow = PrincipalDirection::Min;
  unlit.thickness_gain = kDefaultUnlitThicknessGain;
  diffuse.effects = unlit.effects = effects;
  return {diffuse, unlit};
}

}  // namespace

LicTextureKey LayerTexture::resolved(float object_size) const {
  LicTextureKey key = source;
  if (units == LengthUnits::Absolute) return key;
  key.noise.noise_scale *= object_size;
  key.lic.length *= object_size;
  key.lic.step *= object_size;  // 0 (automatic) stays automatic
  return key;
}

Json default_watercolor_layers_json() {
  // What default_layers() builds, as a reader of explicit layers needs it
  // said: the texture seeds (layer indices), gains and strengths are those
  // layers' own defaults already.
  const Json unlit_gain = {{"gain", json_number(kDefaultUnlitThicknessGain.gain)},
                           {"bias", json_number(kDefaultUnlitThicknessGain.bias)}};
  return Json::array({
      {{"kind", "diffuse"}, {"paint", kFromMaterialPaint}, {"texture", {{"follow", "max"}}}},
      {{"kind", "unlit"}, {"paint", kFromMaterialPaint}, {"thickness_gain", unlit_gain}, {"texture", {{"follow", "min"}}}},
  });
}

WatercolorParameters read_watercolor_parameters(const Parameters& params, const PaintLibrary& paints, bool effects) {
  WatercolorParameters result;
  LayerEffects style_effects = style_layer_effects();
  if (const std::optional<Parameters> p = params.optional_child("effects"))
    style_effects = read_layer_effects(*p, style_effects);
  params.accept("layers");  // known even when absent, for "did you mean"
  if (params.has("layers")) {
    const std::vector<Parameters> layers = params.child_array("layers");
    for (size_t i = 0; i < layers.size(); ++i)
      result.layers.push_back(read_layer(layers[i], int(i), paints, style_effects));
  } else {
    result.layers = default_layers(paints, params.location(), style_effects);
  }
  if (!effects)
    for (WatercolorLayer& layer : result.layers) layer.effects = no_layer_effects();
  const std::optional<Parameters> orientation = params.optional_child("orientation");
  ContentHasher orientation_key;
  add_prepared_parameters(orientation_key, orientation_table(), orientation ? orientation->object() : Json());
  result.orientation_key = orientation_key.key();
  if (const std::optional<Parameters>& p = orientation) {
    OrientationOptions& o = result.orientation;
    const ParameterTable& keys = orientation_table();
    o.seeds = read_int(*p, keys["seeds"]);
    o.smoothing_passes = read_int(*p, keys["smoothing_passes"]);
    o.seed = uint64_t(read_number(*p, keys["seed"]));
    o.umbilic_anisotropy = read_float(*p, keys["umbilic_anisotropy"]);
    o.reliable_anisotropy = read_float(*p, keys["reliable_anisotropy"]);
    o.fill_passes = read_int(*p, keys["fill_passes"]);
    if (!(o.reliable_anisotropy > o.umbilic_anisotropy))
      p->fail("reliable_anisotropy", "reliable_anisotropy must be greater than umbilic_anisotropy");
    p->finish();
  }
  result.two_sided = read_bool(params, style_table()["two_sided"]);
  return result;
}

}  // namespace limner

namespace limner {

std::vector<ParameterTable> watercolor_parameter_tables() {
  std::vector<ParameterTable> tables = {style_table(),           layer_table(),       texture_table(),
                                        gain_before_table(),     gain_after_table(),  thickness_gain_table(),
                                        edge_softening_table(), orientation_table()};
  for (const char* scope : {"watercolor:effects", "watercolor:layers[].effects"})
    for (ParameterTable& table : layer_effects_parameter_tables(scope, std::string(scope) != "watercolor:effects"))
      tables.push_back(std::move(table));
  return tables;
}

}  // namespace limner
