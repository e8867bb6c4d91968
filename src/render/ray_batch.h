// Camera rays traced together (issue 16, "coherent rays"): the first surface
// each ray of a run of neighbouring pixel samples meets, found by Embree's
// ray packets, and, where shadows are opaque, the light reaching each of
// those points, its shadow rays traced as packets too (all toward one light,
// from neighbouring points). What a ray meets beyond its first surface
// (see-through paint or materials) is traced one ray at a time by the
// renderer. Every hit and every light sample equals what the one-ray path
// (EmbreeScene::intersect, sample_lights) gives for the same ray, so the
// image is the same byte for byte (tests/render/ray_packet_test.cpp).
#pragma once

#include "look/shading_point.h"
#include "render/camera.h"
#include "render/embree_scene.h"
#include "render/render_scene.h"

#include <cstdint>
#include <vector>

namespace limner {

// The geometric normal at a hit, turned toward the ray's origin: the normal
// the shadow rays start from (the renderer's make_shading_point gives the same).
Vec3f geometric_normal_facing(const RenderScene& scene, const Ray& ray, const RayHit& hit);

class RayBatch {
 public:
  // Starts a batch of rays (clears the last one).
  void clear();
  void add(const Ray& ray) { rays_.push_back(ray); }
  size_t size() const { return rays_.size(); }

  // Traces every ray's first hit in packets of `width` (kRayPacketWidths)
  // and, with `lights`, the light at each hit (shadow rays as occluded
  // tests: only for scenes without see-through materials).
  void trace(const RenderScene& scene, int width, bool lights);

  const Ray& ray(size_t i) const { return rays_[i]; }
  const RayHit& hit(size_t i) const { return hits_[i]; }
  // The light samples at ray i's hit, one per scene light (after trace with lights).
  const LightSample* lights(size_t i) const { return &lights_[i * light_count_]; }
  int shadow_rays(size_t i) const { return shadow_ray_counts_[i]; }

 private:
  std::vector<Ray> rays_;
  std::vector<RayQuery> queries_;
  std::vector<RayHit> hits_;
  size_t light_count_ = 0;
  std::vector<LightSample> lights_;
  std::vector<int> shadow_ray_counts_;
  std::vector<RayQuery> shadow_queries_;
  std::vector<uint32_t> shadow_sample_;  // index into lights_ of each shadow query
  std::vector<uint8_t> occluded_;
  std::vector<Vec3f> scratch_points_, scratch_normals_;
};

}  // namespace limner
