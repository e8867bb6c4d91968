#include "render/ray_batch.h"

#include "render/light_sampling.h"

#include <limits>

namespace limner {

Vec3f geometric_normal_facing(const RenderScene& scene, const Ray& ray, const RayHit& hit) {
  const RenderObject& object = scene.objects()[hit.instance];
  const TriangleMesh& mesh = *object.prepared.render_mesh;
  const Vec3i& triangle = mesh.triangles[hit.triangle];
  const Vec3f& p0 = mesh.positions[triangle[0]];
  const Vec3f Ng = (object.normal_to_world * (mesh.positions[triangle[1]] - p0).cross(mesh.positions[triangle[2]] - p0)).normalized();
  return Ng.dot(ray.direction) < 0.0f ? Ng : Vec3f(-Ng);
}

void RayBatch::clear() { rays_.clear(); }

void RayBatch::trace(const RenderScene& scene, int width, bool lights) {
  const size_t count = rays_.size();
  queries_.resize(count);
  for (size_t i = 0; i < count; ++i)
    queries_[i] = RayQuery{rays_[i].origin, rays_[i].direction, 0.0f, std::numeric_limits<float>::infinity()};
  hits_.resize(count);
  scene.embree().intersect_packets(queries_, hits_, width);
  if (!lights) return;

  light_count_ = scene.desc().lights.size();
  lights_.resize(count * light_count_);
  shadow_ray_counts_.assign(count, 0);
  shadow_queries_.clear();
  shadow_sample_.clear();
  std::vector<Vec3f>& points = scratch_points_;
  std::vector<Vec3f>& normals = scratch_normals_;
  points.resize(count);
  normals.resize(count);
  for (size_t i = 0; i < count; ++i) {
    if (!hits_[i].hit) continue;
    points[i] = rays_[i].origin + hits_[i].t * rays_[i].direction;
    normals[i] = geometric_normal_facing(scene, rays_[i], hits_[i]);
  }
  // Light by light, so that a packet's shadow rays go the same way from neighbouring points.
  for (size_t light = 0; light < light_count_; ++light)
    for (size_t i = 0; i < count; ++i) {
      if (!hits_[i].hit) continue;
      const size_t sample = i * light_count_ + light;
      if (const std::optional<RayQuery> shadow = sample_light_unshadowed(scene, light, points[i], normals[i], lights_[sample])) {
        shadow_queries_.push_back(*shadow);
        shadow_sample_.push_back(uint32_t(sample));
        ++shadow_ray_counts_[i];
      }
    }
  occluded_.resize(shadow_queries_.size());
  scene.embree().occluded_packets(shadow_queries_, occluded_, width);
  for (size_t k = 0; k < shadow_queries_.size(); ++k)
    if (occluded_[k]) lights_[shadow_sample_[k]].visibility = 0.0f;
}

}  // namespace limner
