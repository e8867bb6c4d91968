// Pinhole perspective and orthographic cameras with glTF's conventions: the
// camera looks down its −Z axis, +Y up; `fov` is vertical. Film coordinates
// are continuous pixels, x to the right, y down, (0, 0) the top-left corner.
#pragma once

#include "core/math.h"
#include "scene/scene_desc.h"

#include <optional>

namespace limner {

struct Ray {
  Vec3f origin;
  Vec3f direction;  // unit length
};

class Camera {
 public:
  Camera(const CameraDesc& desc, int width, int height);

  Ray generate_ray(float film_x, float film_y) const;
  // Film coordinates where a world point appears; nullopt behind a perspective camera.
  std::optional<Vec2f> project(const Vec3f& world_point) const;

  // Width of one pixel in world units at `distance` from the eye, across the
  // viewing direction (the pixel-footprint estimate filtered texture lookups use).
  float pixel_width_at(float distance) const;

  Vec3f eye() const { return camera_to_world_.block<3, 1>(0, 3); }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  CameraType type_;
  Mat4f camera_to_world_;
  Mat4f world_to_camera_;
  int width_, height_;
  float half_height_;  // tan(fov/2) for perspective, world height/2 for orthographic
  float half_width_;
};

}  // namespace limner
