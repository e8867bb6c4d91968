#include "scene/scene_desc.h"

namespace limner {

Mat4f CameraDesc::to_world() const {
  if (camera_to_world) return *camera_to_world;
  // Right-handed look-at: the camera looks down its −Z axis with +Y up.
  const Vec3f forward = (look_at - position).normalized();
  const Vec3f right = forward.cross(up).normalized();
  const Vec3f true_up = right.cross(forward);
  Mat4f m = Mat4f::Identity();
  m.block<3, 1>(0, 0) = right;
  m.block<3, 1>(0, 1) = true_up;
  m.block<3, 1>(0, 2) = -forward;
  m.block<3, 1>(0, 3) = position;
  return m;
}

const StyleDesc* SceneDesc::find_style(const std::string& name) const {
  for (const StyleDesc& style : styles)
    if (style.name == name) return &style;
  return nullptr;
}

}  // namespace limner
