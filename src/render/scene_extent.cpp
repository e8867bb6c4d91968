#include "render/scene_extent.h"

#include <array>
#include <charconv>
#include <cmath>

namespace limner {

namespace {

// The largest |coordinate| of the points, or infinity when one is not finite.
double reach(std::initializer_list<Vec3f> points) {
  double farthest = 0.0;
  for (const Vec3f& p : points)
    for (int axis = 0; axis < 3; ++axis) {
      const double value = std::abs(double(p[axis]));
      if (!std::isfinite(value)) return INFINITY;
      farthest = std::max(farthest, value);
    }
  return farthest;
}

bool within_limit(double farthest) { return farthest <= kMaxSceneCoordinate; }

std::string shown(double value) {
  if (!std::isfinite(value)) return "infinitely far (a value overflowed)";
  std::array<char, 32> text{};
  const auto written = std::to_chars(text.data(), text.data() + text.size(), value, std::chars_format::general, 3);
  return std::string(text.data(), written.ptr) + " from the origin";
}

std::string limit_sentence() {
  return "; limner traces scenes whose coordinates lie within ±1e12 (so that the ray tracer's arithmetic stays finite)";
}

}  // namespace

void world_bounds(const TriangleMesh& mesh, const Mat4f& transform, Vec3f& lower, Vec3f& upper) {
  Vec3f mesh_lower, mesh_upper;
  mesh.bounds(mesh_lower, mesh_upper);
  lower = Vec3f::Constant(std::numeric_limits<float>::infinity());
  upper = -lower;
  for (int corner = 0; corner < 8; ++corner) {
    const Vec3f p((corner & 1) ? mesh_upper.x() : mesh_lower.x(), (corner & 2) ? mesh_upper.y() : mesh_lower.y(),
                  (corner & 4) ? mesh_upper.z() : mesh_lower.z());
    const Vec3f world = transform_point(transform, p);
    lower = lower.cwiseMin(world);
    upper = upper.cwiseMax(world);
  }
  // cwiseMin/Max drop a NaN corner; keep it visible to the caller.
  if (!transform.allFinite()) lower = upper = Vec3f::Constant(std::numeric_limits<float>::quiet_NaN());
}

void check_scene_extent(const SceneDesc& scene, const Camera& camera) {
  // Objects first: a camera framed automatically around a far object would
  // otherwise be reported, without a location of its own.
  for (const ObjectDesc& object : scene.objects) {
    Vec3f lower, upper;
    world_bounds(*object.mesh, object.transform, lower, upper);
    const double object_reach = reach({lower, upper});
    if (!within_limit(object_reach))
      throw_input_error(object.where, "object '" + object.name + "' reaches " + shown(object_reach) + limit_sentence());
  }
  for (const LightDesc& light : scene.lights) {
    if (light.type != LightType::Point && light.type != LightType::Spot) continue;
    const double light_reach = reach({light.position});
    if (!within_limit(light_reach))
      throw_input_error(light.where, (light.name.empty() ? std::string("a light") : "light '" + light.name + "'") + " lies " +
                                         shown(light_reach) + limit_sentence());
  }
  // The rays at the four corners of the film: for an orthographic camera
  // their origins span the whole window, for a perspective one they all start at the eye.
  const float w = float(camera.width()), h = float(camera.height());
  const Ray corners[] = {camera.generate_ray(0, 0), camera.generate_ray(w, 0), camera.generate_ray(0, h),
                         camera.generate_ray(w, h)};
  const double camera_reach = reach({corners[0].origin, corners[1].origin, corners[2].origin, corners[3].origin});
  const double direction_reach =
      reach({corners[0].direction, corners[1].direction, corners[2].direction, corners[3].direction});
  if (!within_limit(camera_reach) || !std::isfinite(direction_reach)) {
    const std::string what = scene.camera.type == CameraType::Orthographic
                                 ? "the orthographic camera's view (its position and height) reaches "
                                 : "the camera lies ";
    throw_input_error(scene.camera.where, what + shown(camera_reach) + limit_sentence());
  }
}

}  // namespace limner
