#include "render/light_sampling.h"

#include "material/material.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace limner {

namespace {

// At most this many see-through surfaces are passed along one shadow ray.
constexpr int kMaxShadowSurfaces = 32;

// The fraction of light passing the surfaces between t_near and t_far: 0 at
// an opaque one, 1 − alpha at a MASK or BLEND surface (alpha from the
// material at the finest texels: a shadow ray has no pixel footprint).
float shadow_transmittance(const RenderScene& scene, const Vec3f& origin, const Vec3f& L, float t_near, float t_far) {
  float transmittance = 1.0f;
  const float offset = 1e-6f * scene.scene_scale();
  for (int surface = 0; surface < kMaxShadowSurfaces; ++surface) {
    const RayHit hit = scene.embree().intersect(origin, L, t_near, t_far);
    if (!hit.hit) return transmittance;
    const RenderObject& object = scene.objects()[hit.instance];
    const Material* material = object.prepared.desc ? object.prepared.desc->material.get() : nullptr;
    if (!material || material->alpha_mode == AlphaMode::Opaque) return 0.0f;
    const MaterialLookup lookup{object.prepared.render_mesh.get(), hit.triangle, hit.barycentric, &object.object_to_world, 0.0f};
    const float alpha = material_base_color(*material, lookup).w();
    transmittance *= 1.0f - std::clamp(alpha, 0.0f, 1.0f);
    if (transmittance < 1e-3f) return 0.0f;
    t_near = hit.t * (1.0f + 1e-6f) + offset;
  }
  return 0.0f;
}

}  // namespace

bool has_see_through_materials(const RenderScene& scene) {
  for (const RenderObject& object : scene.objects()) {
    const Material* material = object.prepared.desc ? object.prepared.desc->material.get() : nullptr;
    if (material && material->alpha_mode != AlphaMode::Opaque) return true;
  }
  return false;
}

std::optional<RayQuery> sample_light_unshadowed(const RenderScene& scene, size_t light_index, const Vec3f& P,
                                                const Vec3f& Ng_facing, LightSample& sample) {
  const LightDesc& light = scene.desc().lights[light_index];
  const float epsilon = 1e-4f * scene.scene_scale();
  sample.light_index = int(light_index);
  sample.ambient = light.type == LightType::Ambient;
  sample.visibility = 1.0f;
  sample.radiance = light.color * light.intensity;
  if (sample.ambient) {
    sample.L = Vec3f::Zero();
    return std::nullopt;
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
    return std::nullopt;
  }
  if (!light.cast_shadows) return std::nullopt;
  const float t_far = std::isinf(distance) ? std::numeric_limits<float>::infinity() : distance * (1.0f - 1e-4f);
  return RayQuery{P + Ng_facing * epsilon, sample.L, epsilon, t_far};
}

int sample_lights(const RenderScene& scene, const Vec3f& P, const Vec3f& Ng_facing, std::vector<LightSample>& samples,
                  bool see_through_shadows) {
  samples.resize(scene.desc().lights.size());
  int shadow_rays = 0;
  for (size_t i = 0; i < samples.size(); ++i) {
    LightSample& sample = samples[i];
    const std::optional<RayQuery> shadow = sample_light_unshadowed(scene, i, P, Ng_facing, sample);
    if (!shadow) continue;
    ++shadow_rays;
    if (see_through_shadows)
      sample.visibility = shadow_transmittance(scene, shadow->origin, shadow->direction, shadow->t_near, shadow->t_far);
    else if (scene.embree().occluded(shadow->origin, shadow->direction, shadow->t_near, shadow->t_far))
      sample.visibility = 0.0f;
  }
  return shadow_rays;
}

}  // namespace limner
