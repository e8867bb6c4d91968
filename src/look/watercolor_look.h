// The `watercolor` look: E. B. Lum and K.-L. Ma, "Non-Photorealistic
// Rendering using Watercolor Inspired Textures and Illumination", Pacific
// Graphics 2001. Semitransparent paint layers, each with a thickness from
// the inverted lighting model (§5, watercolor_lighting.h) modulated by a
// texture made by line integral convolution of 3D Perlin noise along a
// principal curvature direction (§4, surface_preparation.h), composited
// with the Kubelka–Munk model over the paper (Curtis et al. 1997).
//
// AOVs: k1, k2 (principal curvatures, object-space surface divided by the
// transform's mean scale), dir1, dir2 (the oriented principal directions
// followed by "max" and "min", world space, unit), and per layer N (0 = the
// first listed) layerN.thickness (its KM thickness x) and layerN.texture
// (its texture t after gain_after; ½ for an untextured layer), then per
// layer and media effect its control drives, layerN.control.<effect> (the
// control's value, 1 where it leaves the strength as set). The media
// effects (look/layer_effects.h): turbulence here, the rest in media/.
//
// shade() runs the paper's steps as stages, in order, for every layer:
//   lighting   E and H_n at the point (§5, watercolor_lighting.h), or a back
//              face left bare;
//   texture    the layer's texture t, LIC of noise along a principal
//              direction (§4), ½ for an untextured layer;
//   thickness  its Kubelka–Munk thickness x from the lighting term, t and
//              the edge softening (§5), times the pigment turbulence;
//   mixing     its paint (K, S), named or inverted from the material's
//              colour, at that thickness: the stack the Kubelka–Munk
//              compositor mixes over the paper (§6, Curtis et al. 1997).
// The curvature and control AOVs are written before them (they hold on
// back faces too).
#pragma once

#include "look/look.h"
#include "look/shading_stages.h"
#include "look/surface_preparation.h"
#include "look/watercolor_parameters.h"

#include <memory>
#include <mutex>
#include <vector>

namespace limner {

class WatercolorLook final : public Look {
 public:
  explicit WatercolorLook(WatercolorParameters parameters);

  std::string name() const override { return "watercolor"; }
  std::vector<AovChannel> aov_channels() const override;
  std::vector<std::string> layer_names() const override;
  // lighting, texture, thickness, mixing (see the top).
  std::vector<std::string> stage_names() const override;
  std::vector<MediaLayer> media_layers() const override;
  void prepare(const PreparedObject& object) override;
  void shade(const ShadingPoint& point, std::span<const LightSample> lights, ShadeResult& result) const override;

  const WatercolorParameters& parameters() const { return parameters_; }
  // The surface prepared for object `index` (nullptr before prepare).
  std::shared_ptr<const PreparedSurface> surface(int object_index) const;

 private:
  // What shade() needs of one object.
  struct ObjectState {
    std::shared_ptr<const PreparedSurface> surface;
    std::vector<std::shared_ptr<const LicTexture>> textures;  // per layer; null unless textured with Fast LIC
    std::vector<ScalarField3D> exact_fields;                  // per layer; empty unless textured exactly
    std::vector<LicTextureKey> keys;                          // per layer: its texture in object units
    float curvature_scale = 1.0f;                             // 1 / the transform's mean scale
    std::vector<std::vector<float>> turbulence;               // per layer, per vertex; empty without turbulence
  };

  // What the stages have found at one point so far, per layer.
  struct Shading {
    const ObjectState* state = nullptr;
    float V_dot_N = 1.0f, lightness = 0.0f;  // of the normal turned toward the viewer; E
    std::vector<float> highlight;            // per layer: H_n, 0 without k_specular
    std::vector<float> texture;              // per layer: t
    std::vector<float> thickness;            // per layer: x
  };
  // The stages of shade(), in order; false: the point is finished.
  static const ShadingStage<WatercolorLook, Shading> kStages[4];
  bool lighting(const ShadingPoint& point, std::span<const LightSample> lights, Shading& shading, ShadeResult& result) const;
  bool texture(const ShadingPoint& point, std::span<const LightSample> lights, Shading& shading, ShadeResult& result) const;
  bool thickness(const ShadingPoint& point, std::span<const LightSample> lights, Shading& shading, ShadeResult& result) const;
  bool mixing(const ShadingPoint& point, std::span<const LightSample> lights, Shading& shading, ShadeResult& result) const;
  // k1, k2, dir1, dir2 and the effects' controls, before the stages.
  void write_surface_aovs(const ShadingPoint& point, Shading& shading, ShadeResult& result) const;

  float layer_texture(const ObjectState& state, size_t layer, const ShadingPoint& point) const;
  // A layer's control (r, g, b, a) at the point: its object's vertex colours or its image.
  Vec4f control_at(const EffectControl& control, const ObjectState& state, const ShadingPoint& point) const;

  WatercolorParameters parameters_;
  // Per layer, the media effects its control drives, each an AOV
  // layerN.control.<effect> after the thickness and texture channels.
  std::vector<std::vector<ControlledEffect>> controlled_;
  // The AOVs' slots (look/aov_slots.h), taken by name once.
  struct LayerSlots {
    AovSlot thickness, texture;
    std::vector<AovSlot> controls;  // one per controlled_ effect of the layer
  };
  struct Slots {
    AovSlot k1, k2, dir[2];
    std::vector<LayerSlots> layers;
  } slots_;
  std::mutex prepare_mutex_;
  std::vector<std::shared_ptr<const ObjectState>> objects_;  // by object index; written only in prepare
};

// Creates the look from a style's parameters (the factory's branch).
std::unique_ptr<Look> create_watercolor_look(const Parameters& params, const LookContext& context);

}  // namespace limner
