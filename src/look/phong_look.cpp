#include "look/phong_look.h"

#include <cmath>

namespace limner {

PhongParameters read_phong_parameters(const Parameters& params) {
  PhongParameters p;
  p.diffuse_from_material = !params.has("diffuse_color");
  p.diffuse_color = params.get_color("diffuse_color", p.diffuse_color);
  p.specular_color = params.get_color("specular_color", p.specular_color);
  p.k_ambient = params.get_float("k_ambient", p.k_ambient, 0.0f);
  p.k_diffuse = params.get_float("k_diffuse", p.k_diffuse, 0.0f);
  p.k_specular = params.get_float("k_specular", p.k_specular, 0.0f);
  p.shininess = params.get_float("shininess", p.shininess, 0.0f, 10000.0f);
  p.two_sided = params.get_bool("two_sided", p.two_sided);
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
