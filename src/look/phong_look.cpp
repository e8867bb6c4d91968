#include "look/phong_look.h"

#include <cmath>

namespace limner {

const ParameterTable& phong_parameter_table() {
  using namespace parameter;
  static const PhongParameters d;
  static const ParameterTable table(
      "phong:", {"docs/scene-format.md", "`phong`", ""},
      {
          color("diffuse_color", d.diffuse_color).describe("The diffuse colour, also lit by ambient lights."),
          color("specular_color", d.specular_color).describe("The colour of the highlight."),
          real("k_ambient", d.k_ambient).at_least(0).slider(0, 2, 0.01).describe("Scales ambient lights."),
          real("k_diffuse", d.k_diffuse).at_least(0).slider(0, 2, 0.01).describe("Scales the diffuse term N·L."),
          real("k_specular", d.k_specular).at_least(0).slider(0, 2, 0.01).describe("Scales the highlight (R·V)^shininess."),
          real("shininess", d.shininess).range(0, 10000).slider(1, 200, 1)
              .describe("The Phong exponent n: larger is a smaller, sharper highlight."),
          boolean("two_sided", d.two_sided).describe("Shade back faces with the flipped normal (the inside of a cup)."),
      });
  return table;
}

PhongParameters read_phong_parameters(const Parameters& params) {
  const ParameterTable& keys = phong_parameter_table();
  PhongParameters p;
  p.diffuse_from_material = !params.has("diffuse_color");
  p.diffuse_color = read_color(params, keys["diffuse_color"]);
  p.specular_color = read_color(params, keys["specular_color"]);
  p.k_ambient = read_float(params, keys["k_ambient"]);
  p.k_diffuse = read_float(params, keys["k_diffuse"]);
  p.k_specular = read_float(params, keys["k_specular"]);
  p.shininess = read_float(params, keys["shininess"]);
  p.two_sided = read_bool(params, keys["two_sided"]);
  return p;
}

Rgb PhongLook::shade_color(const ShadingPoint& point, std::span<const LightSample> lights) const {
  const PhongParameters& p = parameters_;
  Vec3f N = point.N;
  if (!point.front_facing) {
    if (!p.two_sided) return Rgb::Zero();
    N = -N;
  }
  const Rgb diffuse_color = p.diffuse_from_material && point.has_material ? point.base_color : p.diffuse_color;
  Rgb color = Rgb::Zero();
  for (const LightSample& light : lights) {
    if (light.ambient) {
      color += p.k_ambient * light.radiance * diffuse_color;
      continue;
    }
    const float N_dot_L = N.dot(light.L);
    if (N_dot_L <= 0.0f || light.visibility <= 0.0f) continue;
    const Vec3f R = reflect(light.L, N);
    const float R_dot_V = std::max(0.0f, R.dot(point.V));
    const Rgb diffuse = p.k_diffuse * N_dot_L * diffuse_color;
    const Rgb specular = p.k_specular * std::pow(R_dot_V, p.shininess) * p.specular_color;
    color += light.visibility * light.radiance * (diffuse + specular);
  }
  return color;
}

void PhongLook::shade(const ShadingPoint& point, std::span<const LightSample> lights, ShadeResult& result) const {
  result.stack.clear();
  result.stack.compositing = Compositing::Blend;
  PaintLayer layer;
  layer.color = shade_color(point, lights);
  layer.opacity = 1.0f;
  result.stack.layers.push_back(layer);
}

}  // namespace limner
