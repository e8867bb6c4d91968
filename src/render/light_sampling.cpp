#include "render/light_sampling.h"

#include <cmath>
#include <limits>

namespace limner {

int sample_lights(const RenderScene& scene, const Vec3f& P, const Vec3f& Ng_facing, std::vector<LightSample>& samples) {
  const std::vector<LightDesc>& lights = scene.desc().lights;
  samples.resize(lights.size());
  const float epsilon = 1e-4f * scene.scene_scale();
  int shadow_rays = 0;
  for (size_t i = 0; i < lights.size(); ++i) {
    const LightDesc& light = lights[i];
    LightSample& sample = samples[i];
    sample.light_index = int(i);
    sample.ambient = light.type == LightType::Ambient;
    sample.visibility = 1.0f;
    sample.radiance = light.color * light.intensity;
    if (sample.ambient) {
      sample.L = Vec3f::Zero();
      continue;
    }
    float distance = std::numeric_limits<float>::infinity();
    if (light.type == LightType::Directional) {
      sample.L = -light.direction;
    } else {
      const Vec3f to_light = light.position - P;
      distance = to_light.norm();
      sample.L = distance > 0.0f ? Vec3f(to_light / distance) : Vec3f(Ng_facing);
      sample.radiance /= std::max(distance * distance, 1e-12f);
      if (light.type == LightType::Spot) {
        const float cos_angle = (-sample.L).dot(light.direction);
        const float cos_outer = std::cos(radians(light.outer_cone_degrees));
        const float cos_inner = std::cos(radians(std::min(light.inner_cone_degrees, light.outer_cone_degrees)));
        sample.radiance *= cos_inner > cos_outer ? smoothstep(cos_outer, cos_inner, cos_angle)
                                                 : (cos_angle >= cos_outer ? 1.0f : 0.0f);
      }
    }
    // Light from behind the visible side of the surface cannot reach it: no ray needed.
    if (sample.L.dot(Ng_facing) <= 0.0f || (sample.radiance <= 0.0f).all()) {
      sample.visibility = 0.0f;
      continue;
    }
    if (light.cast_shadows) {
      ++shadow_rays;
      const Vec3f origin = P + Ng_facing * epsilon;
      const float t_far = std::isinf(distance) ? std::numeric_limits<float>::infinity() : distance * (1.0f - 1e-4f);
      if (scene.embree().occluded(origin, sample.L, epsilon, t_far)) sample.visibility = 0.0f;
    }
  }
  return shadow_rays;
}

}  // namespace limner
