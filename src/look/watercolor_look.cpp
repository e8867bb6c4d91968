// E. B. Lum and K.-L. Ma, "Non-Photorealistic Rendering using Watercolor
// Inspired Textures and Illumination", Pacific Graphics 2001: §4 textures
// (LIC of Perlin noise along a principal direction), §5 lighting (paint
// where the surface is dark), Kubelka–Munk compositing as in Curtis et al.
// 1997. See watercolor_look.h.
#include "look/watercolor_look.h"

#include "core/check.h"

#include "look/object_size.h"
#include "look/watercolor_lighting.h"
#include "texture/perlin_noise.h"
#include "material/material_paint.h"

#include <algorithm>
#include <cmath>

namespace limner {

namespace {

// Pigment turbulence (issue 13): low-frequency density variation in object
// space, so it sticks to the surface; two octaves of Perlin noise, each
// layer shifted to its own noise by its texture's seed, in about [−1, 1].
float turbulence_noise(const Vec3f& P_object, float scale, uint32_t seed) {
  const Vec3f p = P_object / scale + Vec3f(17.31f, 5.13f, 11.71f) * float(seed % 64u + 1u);
  return 0.8f * (perlin_noise(p) + 0.5f * perlin_noise(2.03f * p + Vec3f(3.7f, 1.9f, 8.3f))) / 0.75f;
}

}  // namespace

WatercolorLook::WatercolorLook(WatercolorParameters parameters) : parameters_(std::move(parameters)) {
  for (const WatercolorLayer& layer : parameters_.layers) {
    std::vector<ControlledEffect>& effects = controlled_.emplace_back();
    for (int e = 1; e < kControlledEffectCount; ++e)  // turbulence is applied here, not by the passes
      if (layer.effects.control.controls(ControlledEffect(e))) effects.push_back(ControlledEffect(e));
  }
  const AovLayout layout(aov_channels());
  slots_.k1 = layout.slot("k1");
  slots_.k2 = layout.slot("k2");
  slots_.dir[0] = layout.slot("dir1");
  slots_.dir[1] = layout.slot("dir2");
  for (size_t i = 0; i < parameters_.layers.size(); ++i) {
    const std::string layer = "layer" + std::to_string(i);
    LayerSlots& slots = slots_.layers.emplace_back();
    slots.thickness = layout.slot(layer + ".thickness");
    slots.texture = layout.slot(layer + ".texture");
    for (ControlledEffect effect : controlled_[i]) slots.controls.push_back(layout.slot(media_control_aov(int(i), effect)));
  }
}

std::vector<AovChannel> WatercolorLook::aov_channels() const {
  std::vector<AovChannel> channels = {{"k1", AovChannel::Kind::Scalar},
                                      {"k2", AovChannel::Kind::Scalar},
                                      {"dir1", AovChannel::Kind::Vector},
                                      {"dir2", AovChannel::Kind::Vector}};
  for (size_t i = 0; i < parameters_.layers.size(); ++i) {
    const std::string layer = "layer" + std::to_string(i);
    channels.push_back({layer + ".thickness", AovChannel::Kind::Scalar});
    channels.push_back({layer + ".texture", AovChannel::Kind::Scalar});
  }
  for (size_t i = 0; i < parameters_.layers.size(); ++i)
    for (ControlledEffect effect : controlled_[i])
      channels.push_back({media_control_aov(int(i), effect), AovChannel::Kind::Scalar});
  return channels;
}

std::vector<std::string> WatercolorLook::layer_names() const {
  std::vector<std::string> names;
  for (size_t i = 0; i < parameters_.layers.size(); ++i) {
    const WatercolorLayer& layer = parameters_.layers[i];
    const char* kind = layer.kind == LayerKind::Diffuse ? "diffuse" : layer.kind == LayerKind::Unlit ? "unlit" : "brush";
    std::string paint = layer.paint.name;
    if (layer.paint_source != PaintSource::Named) paint = "the material's colour (" + paint + " without one)";
    names.push_back(std::string(kind) + " wash of " + paint);
  }
  return names;
}

std::vector<MediaLayer> WatercolorLook::media_layers() const {
  std::vector<MediaLayer> layers;
  bool any = false;
  for (const WatercolorLayer& layer : parameters_.layers) {
    layers.push_back({layer.paint.K, layer.paint.S, layer.paint.granulation, layer.effects, layer.texture.source.noise.seed});
    any = any || layer.effects.needs_passes();
  }
  if (!any) layers.clear();
  return layers;
}

void WatercolorLook::prepare(const PreparedObject& object) {
  auto state = std::make_shared<ObjectState>();
  ContentKey surface_key;
  state->surface = prepare_object_surface(object, parameters_.orientation, parameters_.orientation_key, surface_key);
  if (object.desc) {
    const float determinant = std::abs(object.desc->transform.topLeftCorner<3, 3>().determinant());
    if (determinant > 0.0f && std::isfinite(determinant)) state->curvature_scale = 1.0f / std::cbrt(determinant);
  }
  const size_t count = parameters_.layers.size();
  const float size = object_size(object);
  state->textures.resize(count);
  state->exact_fields.resize(count);
  state->keys.resize(count);
  std::vector<LicTextureKey> fast_keys;
  std::vector<size_t> fast_layers;
  for (size_t i = 0; i < count; ++i) {
    const LayerTexture& texture = parameters_.layers[i].texture;
    if (!texture.enabled()) continue;
    const LicTextureKey key = texture.resolved(size);
    state->keys[i] = key;
    state->surface->streamlines(key.follow);  // built now, not during the first pixels
    if (texture.method == LicMethod::Fast) {
      fast_keys.push_back(key);
      fast_layers.push_back(i);
    } else {
      state->exact_fields[i] = lic_source_field(key);
    }
  }
  // Turbulence is low-frequency noise: evaluated once per vertex, interpolated per point.
  state->turbulence.resize(count);
  const std::vector<Vec3f>& vertices = state->surface->mesh().positions;
  for (size_t i = 0; i < count; ++i) {
    const WatercolorLayer& layer = parameters_.layers[i];
    if (layer.effects.turbulence <= 0.0f) continue;
    std::vector<float>& values = state->turbulence[i];
    values.resize(vertices.size());
    // In the layer's texture units, like its other lengths.
    const bool relative = layer.texture.units == LengthUnits::Relative;
    const float given = layer.effects.turbulence_scale;
    const float scale = given > 0.0f ? given * (relative ? size : 1.0f)
                                     : (relative ? kDefaultTurbulenceScale * size : kDefaultAbsoluteTurbulenceScale);
    for (size_t v = 0; v < vertices.size(); ++v)
      values[v] = std::max(0.0f, 1.0f + layer.effects.turbulence *
                                            turbulence_noise(vertices[v], scale, layer.texture.source.noise.seed));
  }
  const std::vector<std::shared_ptr<const LicTexture>> built =
      prepared_lic_textures(object.cache, surface_key, *state->surface, fast_keys);
  for (size_t k = 0; k < built.size(); ++k) state->textures[fast_layers[k]] = built[k];

  std::lock_guard<std::mutex> lock(prepare_mutex_);
  if (objects_.size() <= size_t(object.index)) objects_.resize(object.index + 1);
  objects_[object.index] = std::move(state);
}

std::shared_ptr<const PreparedSurface> WatercolorLook::surface(int object_index) const {
  if (object_index < 0 || size_t(object_index) >= objects_.size() || !objects_[object_index]) return nullptr;
  return objects_[object_index]->surface;
}

float WatercolorLook::layer_texture(const ObjectState& state, size_t layer, const ShadingPoint& point) const {
  const LayerTexture& texture = parameters_.layers[layer].texture;
  float t;
  if (texture.method == LicMethod::Fast) {
    t = state.textures[layer]->evaluate(int(point.triangle), point.barycentric);
  } else {
    const LicTextureKey& key = state.keys[layer];
    t = lic_at_point(state.surface->streamlines(key.follow), int(point.triangle), point.barycentric,
                     state.exact_fields[layer], key.lic);
  }
  t = clamp01(t);
  return texture.after.is_identity() ? t : texture.after.apply(t);
}

Vec4f WatercolorLook::control_at(const EffectControl& control, const ObjectState& state, const ShadingPoint& point) const {
  if (control.image) {
    const Vec4f texel = control.image->sample(point.uv, 0.0f, TextureWrap::Repeat, TextureWrap::Repeat);
    // The value as stored: 8-bit colour channels were decoded from sRGB.
    return {linear_to_srgb(texel[0]), linear_to_srgb(texel[1]), linear_to_srgb(texel[2]), texel[3]};
  }
  const TriangleMesh& mesh = state.surface->mesh();
  if (mesh.colors.empty()) return Vec4f::Ones();  // no vertex colours: the strengths as set
  const Vec3i& corners = mesh.triangles[point.triangle];
  const float u = point.barycentric.x(), v = point.barycentric.y(), w = 1.0f - u - v;
  return w * mesh.colors[corners[0]] + u * mesh.colors[corners[1]] + v * mesh.colors[corners[2]];
}

// Lum & Ma's order (watercolor_look.h).
const ShadingStage<WatercolorLook, WatercolorLook::Shading> WatercolorLook::kStages[4] = {
    {"lighting", &WatercolorLook::lighting},
    {"texture", &WatercolorLook::texture},
    {"thickness", &WatercolorLook::thickness},
    {"mixing", &WatercolorLook::mixing},
};

std::vector<std::string> WatercolorLook::stage_names() const { return stage_names_of(kStages); }

void WatercolorLook::shade(const ShadingPoint& point, std::span<const LightSample> lights, ShadeResult& result) const {
  result.stack.clear();
  result.stack.compositing = Compositing::KubelkaMunk;
  LIMNER_CHECK(point.object_index >= 0 && size_t(point.object_index) < objects_.size() && objects_[point.object_index],
               "watercolor: object " + std::to_string(point.object_index) + " was not prepared");
  // Per thread, so the per-layer values need no allocation per point.
  thread_local Shading shading;
  shading.state = objects_[point.object_index].get();
  const size_t layer_count = parameters_.layers.size();
  shading.highlight.assign(layer_count, 0.0f);
  shading.texture.assign(layer_count, 0.5f);
  shading.thickness.assign(layer_count, 0.0f);
  write_surface_aovs(point, shading, result);
  run_stages(*this, kStages, point, lights, shading, result);
}

void WatercolorLook::write_surface_aovs(const ShadingPoint& point, Shading& shading, ShadeResult& result) const {
  const ObjectState& state = *shading.state;
  const PreparedSurface& surface = *state.surface;
  // Curvature AOVs, interpolated from the vertices of the hit triangle.
  const Vec3i& corners = surface.mesh().triangles[point.triangle];
  const float u = point.barycentric.x(), v = point.barycentric.y(), w = 1.0f - u - v;
  const CurvatureField& curvature = surface.curvature();
  if (result.wants(slots_.k1))
    result.write(slots_.k1, (w * curvature.k1[corners[0]] + u * curvature.k1[corners[1]] + v * curvature.k1[corners[2]]) *
                                state.curvature_scale);
  if (result.wants(slots_.k2))
    result.write(slots_.k2, (w * curvature.k2[corners[0]] + u * curvature.k2[corners[1]] + v * curvature.k2[corners[2]]) *
                                state.curvature_scale);
  for (int which = 0; which < 2; ++which) {
    if (!result.wants(slots_.dir[which])) continue;
    const std::vector<Vec3f>& d = surface.direction(which == 0 ? PrincipalDirection::Max : PrincipalDirection::Min);
    Vec3f direction = w * d[corners[0]] + u * d[corners[1]] + v * d[corners[2]];
    direction -= direction.dot(point.N_paint()) * point.N_paint();
    if (point.object_to_world) direction = point.object_to_world->topLeftCorner<3, 3>() * direction;
    const float length = direction.norm();
    if (length > 1e-12f) direction /= length;
    else direction = Vec3f::Zero();
    result.write(slots_.dir[which], direction);
  }

  // The controls of the passes' effects (they hold wherever the object is, its back faces too).
  for (size_t i = 0; i < parameters_.layers.size(); ++i) {
    if (controlled_[i].empty()) continue;
    const EffectControl& control = parameters_.layers[i].effects.control;
    const Vec4f c = control_at(control, state, point);
    for (size_t k = 0; k < controlled_[i].size(); ++k)
      result.write(slots_.layers[i].controls[k], c[control.channel[int(controlled_[i][k])]]);
  }
}

bool WatercolorLook::lighting(const ShadingPoint& point, std::span<const LightSample> lights, Shading& shading,
                              ShadeResult& result) const {
  const size_t layer_count = parameters_.layers.size();
  Vec3f N = point.N;
  if (!point.front_facing) {
    if (!parameters_.two_sided) {
      for (size_t i = 0; i < layer_count; ++i) result.write(slots_.layers[i].texture, 0.5f);
      return false;  // bare paper
    }
    N = -N;
  }
  shading.V_dot_N = std::max(0.0f, N.dot(point.V));
  shading.lightness = watercolor_lightness(N, lights);
  // H_n per layer, computed once per shininess in a row.
  float highlight = 0.0f, highlight_shininess = -1.0f;
  for (size_t i = 0; i < layer_count; ++i) {
    const WatercolorLayer& layer = parameters_.layers[i];
    if (layer.lighting == LayerLighting::Diffuse && layer.k_specular > 0.0f && layer.shininess != highlight_shininess) {
      highlight = watercolor_highlight(N, point.V, lights, layer.shininess);
      highlight_shininess = layer.shininess;
    }
    shading.highlight[i] = layer.k_specular > 0.0f ? highlight : 0.0f;
  }
  return true;
}

bool WatercolorLook::texture(const ShadingPoint& point, std::span<const LightSample> lights, Shading& shading,
                             ShadeResult& result) const {
  (void)lights;
  for (size_t i = 0; i < parameters_.layers.size(); ++i) {
    shading.texture[i] = parameters_.layers[i].texture.enabled() ? layer_texture(*shading.state, i, point) : 0.5f;
    result.write(slots_.layers[i].texture, shading.texture[i]);
  }
  return true;
}

bool WatercolorLook::thickness(const ShadingPoint& point, std::span<const LightSample> lights, Shading& shading,
                               ShadeResult& result) const {
  (void)lights;
  const ObjectState& state = *shading.state;
  const Vec3i& corners = state.surface->mesh().triangles[point.triangle];
  const float u = point.barycentric.x(), v = point.barycentric.y(), w = 1.0f - u - v;
  for (size_t i = 0; i < parameters_.layers.size(); ++i) {
    const WatercolorLayer& layer = parameters_.layers[i];
    float thickness = layer_thickness(layer, shading.lightness, shading.highlight[i], shading.V_dot_N, shading.texture[i]);
    if (!state.turbulence[i].empty()) {
      // Pigment turbulence (issue 13): the low-frequency density variation, per vertex.
      const std::vector<float>& factor = state.turbulence[i];
      float f = w * factor[corners[0]] + u * factor[corners[1]] + v * factor[corners[2]];
      const EffectControl& control = layer.effects.control;
      if (control.controls(ControlledEffect::Turbulence)) {
        f = 1.0f + control_at(control, state, point)[control.channel[int(ControlledEffect::Turbulence)]] * (f - 1.0f);
      }
      thickness *= f;
    }
    shading.thickness[i] = thickness;
    result.write(slots_.layers[i].thickness, thickness);
  }
  return true;
}

bool WatercolorLook::mixing(const ShadingPoint& point, std::span<const LightSample> lights, Shading& shading,
                            ShadeResult& result) const {
  (void)lights;
  Rgb lit_K, lit_S, shadow_K, shadow_S;
  bool lit_made = false, shadow_made = false;
  for (size_t i = 0; i < parameters_.layers.size(); ++i) {
    const WatercolorLayer& layer = parameters_.layers[i];
    PaintLayer paint;
    if (layer.paint_source != PaintSource::Named && point.has_material) {
      // The material's paint, inverted from the base colour here (closed form, per point).
      Rgb& K = layer.lighting == LayerLighting::Diffuse ? lit_K : shadow_K;
      Rgb& S = layer.lighting == LayerLighting::Diffuse ? lit_S : shadow_S;
      bool& made = layer.lighting == LayerLighting::Diffuse ? lit_made : shadow_made;
      if (!made) {
        if (layer.lighting == LayerLighting::Diffuse) lit_paint_of(point.base_color, K, S);
        else shadow_paint_of(point.base_color, K, S);
        made = true;
      }
      paint.K = K;
      paint.S = S;
    } else {
      paint.K = layer.paint.K;
      paint.S = layer.paint.S;
    }
    paint.thickness = shading.thickness[i];
    result.stack.layers.push_back(paint);
  }
  return true;
}

std::unique_ptr<Look> create_watercolor_look(const Parameters& params, const LookContext& context) {
  PaintLibrary paints;
  if (context.scene && context.scene->paints) paints.add_scene_paints(*context.scene->paints);
  const bool effects = !context.scene || context.scene->render.effects;
  return std::make_unique<WatercolorLook>(read_watercolor_parameters(params, paints, effects));
}

}  // namespace limner
