// The painterly look's fourth stage, the bump (Pal 2004, ch. IV, Fig. 31):
// the overpainting's gray value, Σ_k weight·alpha_k (the strokes stage),
// displaces the normal the strokes are then lit with (compositing).
#include "look/painterly_look.h"
#include "look/painterly_stages.h"

namespace limner {

bool PainterlyLook::bump(const ShadingPoint& point, std::span<const LightSample> lights, PainterlyShading& shading,
                         ShadeResult& result) const {
  (void)lights;
  (void)result;
  if (!shading.bump) return true;
  // Slopes are per width of the finest tile, along unit tangents in the tangent plane.
  const Vec3f& N = shading.N;
  const float slope_s = (shading.height_s - shading.height) / 0.05f,
              slope_t = (shading.height_t - shading.height) / 0.05f;
  const Mat4f& to_world = point.object_to_world ? *point.object_to_world : Mat4f::Identity();
  Vec3f T = transform_vector(to_world, shading.dP_ds), B = transform_vector(to_world, shading.dP_dt);
  T = (T - T.dot(N) * N).normalized();
  B = (B - B.dot(N) * N - B.dot(T) * T).normalized();
  const Vec3f bumped = (N - parameters_.bump.strength * (slope_s * T + slope_t * B)).normalized();
  if (bumped.allFinite()) shading.N_bumped = bumped;
  return true;
}

}  // namespace limner
