#include "render/camera.h"

#include <cmath>

namespace limner {

Camera::Camera(const CameraDesc& desc, int width, int height)
    : type_(desc.type), camera_to_world_(desc.to_world()), width_(width), height_(height) {
  // Remove any scale so directions stay unit length.
  for (int axis = 0; axis < 3; ++axis) camera_to_world_.block<3, 1>(0, axis).normalize();
  world_to_camera_ = camera_to_world_.inverse();
  const float aspect = float(width) / float(height);
  half_height_ = type_ == CameraType::Perspective ? std::tan(radians(desc.fov_degrees) * 0.5f)
                                                  : desc.ortho_height * 0.5f;
  half_width_ = half_height_ * aspect;
}

Ray Camera::generate_ray(float film_x, float film_y) const {
  const float sx = (2.0f * film_x / float(width_) - 1.0f) * half_width_;
  const float sy = (1.0f - 2.0f * film_y / float(height_)) * half_height_;
  Ray ray;
  if (type_ == CameraType::Perspective) {
    ray.origin = eye();
    ray.direction = transform_vector(camera_to_world_, Vec3f(sx, sy, -1.0f)).normalized();
  } else {
    ray.origin = transform_point(camera_to_world_, Vec3f(sx, sy, 0.0f));
    ray.direction = transform_vector(camera_to_world_, Vec3f(0.0f, 0.0f, -1.0f));
  }
  return ray;
}

std::optional<Vec2f> Camera::project(const Vec3f& world_point) const {
  const Vec3f p = transform_point(world_to_camera_, world_point);
  float sx, sy;
  if (type_ == CameraType::Perspective) {
    if (p.z() >= 0.0f) return std::nullopt;
    sx = p.x() / -p.z();
    sy = p.y() / -p.z();
  } else {
    sx = p.x();
    sy = p.y();
  }
  return Vec2f((sx / half_width_ + 1.0f) * 0.5f * float(width_), (1.0f - sy / half_height_) * 0.5f * float(height_));
}

float Camera::pixel_width_at(float distance) const {
  const float per_unit = 2.0f * half_height_ / float(height_);
  return type_ == CameraType::Perspective ? per_unit * distance : per_unit;
}

}  // namespace limner
