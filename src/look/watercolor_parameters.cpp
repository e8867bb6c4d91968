// Reading the watercolor look's style (see watercolor_parameters.h and docs/watercolor.md).
#include "look/watercolor_parameters.h"

#include "core/parameter_recorder.h"

#include <algorithm>

namespace limner {

namespace {

GainBias read_gain_bias(const Parameters& owner, const std::string& key, const GainBias& fallback) {
  const std::optional<Parameters> object = owner.optional_child(key);
  if (!object) return fallback;
  GainBias result;
  result.gain = object->get_float("gain", fallback.gain, 0.0f, 1.0f);
  result.bias = object->get_float("bias", fallback.bias, 0.0f, 1.0f);
  object->finish();
  return result;
}

// The texture defaults of each kind: washes are smooth noise smeared along
// the direction; a brush layer sharpens the noise before LIC (Fig. 4/6).
LayerTexture default_texture(LayerKind kind, int layer_index) {
  LayerTexture texture;
  texture.source.noise.noise_scale = kDefaultNoiseScale;
  texture.source.noise.octaves = 2;
  texture.source.noise.seed = uint32_t(layer_index);
  texture.source.lic.length = kDefaultLicLength;
  texture.source.lic.kernel = LicKernel::Hann;
  texture.after = GainBias{0.75f, 0.5f};  // LIC averages contrast away; give some back
  texture.strength = 0.5f;
  if (kind == LayerKind::Brush) {
    texture.source.before = GainBias{0.9f, 0.5f};
    texture.after = GainBias{0.85f, 0.45f};
    texture.strength = 1.0f;
  }
  return texture;
}

LayerTexture read_texture(const Parameters& layer, LayerKind kind, int layer_index) {
  LayerTexture texture = default_texture(kind, layer_index);
  const std::optional<Parameters> p = layer.optional_child("texture");
  if (!p) return texture;
  const std::string units = p->get_choice("units", "relative", {"relative", "absolute"});
  texture.units = units == "absolute" ? LengthUnits::Absolute : LengthUnits::Relative;
  if (texture.units == LengthUnits::Absolute) {
    texture.source.noise.noise_scale = kAbsoluteNoiseScale;
    texture.source.lic.length = kAbsoluteLicLength;
  }
  NoiseTextureParams& noise = texture.source.noise;
  noise.noise_scale = p->get_float("noise_scale", noise.noise_scale, 1e-6f);
  noise.octaves = p->get_int("octaves", noise.octaves, 1, NoiseTexture::kMaxOctaves);
  noise.seed = uint32_t(p->get_number("seed", noise.seed, 0.0, 4294967295.0));
  texture.source.before = read_gain_bias(*p, "gain_before", texture.source.before);
  texture.after = read_gain_bias(*p, "gain_after", texture.after);
  const std::string follow = p->get_choice("follow", "max", {"max", "min"});
  texture.source.follow = follow == "min" ? PrincipalDirection::Min : PrincipalDirection::Max;
  LicParams& lic = texture.source.lic;
  lic.length = p->get_float("length", lic.length, 1e-6f);
  lic.step = p->get_float("step", lic.step, 0.0f);
  const std::string kernel = p->get_choice("kernel", "hann", {"hann", "box"});
  lic.kernel = kernel == "box" ? LicKernel::Box : LicKernel::Hann;
  texture.strength = p->get_float("strength", texture.strength, 0.0f, 1.0f);
  const std::string method = p->get_choice("method", "fast", {"fast", "exact"});
  texture.method = method == "exact" ? LicMethod::Exact : LicMethod::Fast;
  p->finish();
  validate_lic_params(lic, p->location());
  return texture;
}

EdgeSoftening read_edge_softening(const Parameters& layer) {
  EdgeSoftening softening;
  const std::optional<Parameters> p = layer.optional_child("edge_softening");
  if (!p) return softening;
  softening.amount = p->get_float("amount", 1.0f, 0.0f, 1.0f);
  softening.power = p->get_float("power", softening.power, 1e-3f, 1000.0f);
  p->finish();
  return softening;
}

const char* kind_name(LayerKind kind) {
  switch (kind) {
    case LayerKind::Diffuse: return "diffuse";
    case LayerKind::Unlit: return "unlit";
    case LayerKind::Brush: return "brush";
  }
  return "?";
}

const std::vector<std::string> kDiffuseKeys = {"k_diffuse", "k_specular", "shininess", "minimal_mixing"};
const std::vector<std::string> kUnlitKeys = {"k_ambient"};

WatercolorLayer read_layer(const Parameters& p, int index, const PaintLibrary& paints, const LayerEffects& effects) {
  WatercolorLayer layer;
  const std::string kind = p.get_choice("kind", "", {"diffuse", "unlit", "brush"});
  if (kind.empty()) p.fail("kind", "a watercolor layer needs a kind: \"diffuse\", \"unlit\" or \"brush\"");
  layer.kind = kind == "unlit" ? LayerKind::Unlit : kind == "brush" ? LayerKind::Brush : LayerKind::Diffuse;
  if (layer.kind == LayerKind::Brush) {
    const std::string lighting = p.get_choice("lighting", "unlit", {"unlit", "diffuse"});
    layer.lighting = lighting == "diffuse" ? LayerLighting::Diffuse : LayerLighting::Unlit;
  } else {
    layer.lighting = layer.kind == LayerKind::Unlit ? LayerLighting::Unlit : LayerLighting::Diffuse;
  }

  const char* default_paint = layer.kind == LayerKind::Diffuse ? kDefaultDiffusePaint
                             : layer.kind == LayerKind::Unlit ? kDefaultUnlitPaint
                                                              : kDefaultBrushPaint;
  record_parameter(p, "paint", "paint", kFromMaterialPaint);  // read by hand below: the getters never see the default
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
    layer.k_diffuse = p.get_float("k_diffuse", layer.k_diffuse, 0.0f);
    layer.k_specular = p.get_float("k_specular", layer.k_specular, 0.0f, 1.0f);
    layer.shininess = p.get_float("shininess", layer.shininess, 0.0f, 10000.0f);
    layer.minimal_mixing = p.get_bool("minimal_mixing", layer.minimal_mixing);
  } else {
    if (layer.kind == LayerKind::Brush) layer.k_ambient = 0.6f;
    layer.k_ambient = p.get_float("k_ambient", layer.k_ambient, 0.0f);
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
  layer.thickness_gain = read_gain_bias(p, "thickness_gain", layer.thickness_gain);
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
  // A style's defaults are moderate, so a default render reads as watercolor
  // without looking like a demonstration of granulation: half of the full
  // settling (LayerEffects' own 1), a γ of ½ for French ultramarine.
  LayerEffects style_effects;
  style_effects.granulation = 0.5f;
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
  if (const std::optional<Parameters> p = params.optional_child("orientation")) {
    OrientationOptions& o = result.orientation;
    o.seeds = p->get_int("seeds", o.seeds, 1, 1024);
    o.smoothing_passes = p->get_int("smoothing_passes", o.smoothing_passes, 0, 1000);
    o.seed = uint64_t(p->get_number("seed", double(o.seed), 0.0, 9007199254740992.0));
    o.umbilic_anisotropy = p->get_float("umbilic_anisotropy", o.umbilic_anisotropy, 0.0f, 1.0f);
    o.reliable_anisotropy = p->get_float("reliable_anisotropy", o.reliable_anisotropy, 0.0f, 1.0f);
    o.fill_passes = p->get_int("fill_passes", o.fill_passes, 0, 10000);
    if (!(o.reliable_anisotropy > o.umbilic_anisotropy))
      p->fail("reliable_anisotropy", "reliable_anisotropy must be greater than umbilic_anisotropy");
    p->finish();
  }
  result.two_sided = params.get_bool("two_sided", result.two_sided);
  return result;
}

}  // namespace limner
