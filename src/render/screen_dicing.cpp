#include "render/screen_dicing.h"

#include <cmath>
#include <limits>

namespace limner {

float mean_world_edge(const TriangleMesh& control, const Mat4f& object_to_world) {
  if (control.triangles.empty()) return 0.0f;
  double sum = 0.0;
  for (const Vec3i& tri : control.triangles)
    for (int k = 0; k < 3; ++k) {
      const Vec3f a = transform_point(object_to_world, control.positions[tri[k]]);
      const Vec3f b = transform_point(object_to_world, control.positions[tri[(k + 1) % 3]]);
      sum += (a - b).norm();
    }
  return float(sum / (3.0 * double(control.triangles.size())));
}

float screen_edge_pixels(const TriangleMesh& control, const Mat4f& object_to_world, int level, const Camera& camera) {
  constexpr float infinity = std::numeric_limits<float>::infinity();
  if (control.positions.empty()) return infinity;
  Vec3f lower = Vec3f::Constant(infinity), upper = -lower;
  for (const Vec3f& p : control.positions) {
    const Vec3f w = transform_point(object_to_world, p);
    lower = lower.cwiseMin(w);
    upper = upper.cwiseMax(w);
  }
  const Vec3f center = 0.5f * (lower + upper);
  const float radius = 0.5f * (upper - lower).norm();
  const float nearest = (center - camera.eye()).norm() - radius;
  const float pixel = camera.pixel_width_at(nearest);
  if (!(nearest > 0.0f) || !(pixel > 0.0f) || !std::isfinite(pixel)) return infinity;
  return std::ldexp(mean_world_edge(control, object_to_world), -level) / pixel;
}

int screen_subdivision_level(const TriangleMesh& control, const Mat4f& object_to_world, int level,
                             const Camera& camera, float dicing_rate) {
  if (!(dicing_rate > 0.0f) || level <= 1) return level;
  const float level0 = screen_edge_pixels(control, object_to_world, 0, camera);
  for (int l = 1; l < level; ++l)
    if (std::ldexp(level0, -l) <= dicing_rate) return l;
  return level;
}

}  // namespace limner
