// The `phong` look: Phong (1975) shading with shadows, the photorealistic
// reference the watercolor paper compares against (Lum & Ma 2001, Fig. 10).
#pragma once

#include "core/parameter_table.h"
#include "look/look.h"

namespace limner {

struct PhongParameters {
  Rgb diffuse_color = Rgb(0.55f, 0.32f, 0.18f);
  // No `diffuse_color` in the style: an object with a material is shaded in
  // its base colour (ShadingPoint::base_color), the others in diffuse_color.
  bool diffuse_from_material = true;
  Rgb specular_color = Rgb(1.0f, 1.0f, 1.0f);
  float k_ambient = 1.0f;   // scales ambient lights
  float k_diffuse = 0.9f;
  float k_specular = 0.35f;
  float shininess = 40.0f;  // the Phong exponent n of (V·R)^n
  bool two_sided = true;    // shade back faces with the flipped normal (the inside of a cup)
};

PhongParameters read_phong_parameters(const Parameters& params);

class PhongLook final : public Look {
 public:
  explicit PhongLook(const PhongParameters& parameters) : parameters_(parameters) {}
  std::string name() const override { return "phong"; }
  std::vector<std::string> layer_names() const override { return {"Phong shading"}; }
  // One stage: Phong's illumination, ambient + Σ lights (diffuse + specular), as one opaque layer.
  std::vector<std::string> stage_names() const override { return {"illumination"}; }
  void shade(const ShadingPoint& point, std::span<const LightSample> lights, ShadeResult& result) const override;

  // The shaded colour alone, shared with tests.
  Rgb shade_color(const ShadingPoint& point, std::span<const LightSample> lights) const;

 private:
  PhongParameters parameters_;
};

// The phong style's keys, declared once (core/parameter_table.h).
const ParameterTable& phong_parameter_table();

}  // namespace limner
