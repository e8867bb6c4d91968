// The gradient of a value interpolated linearly over a triangle: what
// suggestive contours, ridges and valleys take derivatives of curvature with.
#pragma once

#include "core/math.h"

namespace limner {

// ∇f of the linear interpolant of f0, f1, f2 at p0, p1, p2 (in the triangle's
// plane): Σ f_i (N × e_i) / 2A over the edges e_i opposite each vertex.
// False for a degenerate triangle; `normal` gets the unit face normal.
inline bool triangle_gradient(const Vec3f& p0, const Vec3f& p1, const Vec3f& p2, float f0, float f1, float f2,
                              Vec3f& gradient, Vec3f& normal) {
  const Vec3f area_normal = (p1 - p0).cross(p2 - p0);
  const float twice_area = area_normal.norm();
  if (!(twice_area > 0.0f)) return false;
  normal = area_normal / twice_area;
  gradient = ((f1 - f0) * normal.cross(p0 - p2) + (f2 - f0) * normal.cross(p1 - p0)) / twice_area;
  return true;
}

}  // namespace limner
