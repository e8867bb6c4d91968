// UV projections of Pal 2004, ch. III ("UV mapping", Fig. 17); conventions in uv_projection.h.
#include "geometry/uv_projection.h"

#include <cmath>
#include <limits>

namespace limner {

namespace {

constexpr float kTwoPi = 2.0f * kPi;
constexpr float kParallel = 0.999f;  // |a·e| above which a is taken to be along axis e

// s = φ/2π in [0, 1) about the frame's axis.
float azimuth(const ProjectionFrame& frame, const Vec3f& d) {
  float phi = std::atan2(d.dot(frame.quarter), d.dot(frame.reference));
  if (phi < 0.0f) phi += kTwoPi;
  const float s = phi / kTwoPi;
  return s < 1.0f ? s : 0.0f;
}

float normalized(float value, const Vec2f& range, bool reversed) {
  const float extent = range.y() - range.x();
  if (!(extent > 0.0f)) return 0.5f;
  return reversed ? (range.y() - value) / extent : (value - range.x()) / extent;
}

}  // namespace

std::vector<std::string> uv_projection_names() { return {"auto", "mesh", "planar", "cylindrical", "spherical", "box"}; }

std::string uv_projection_name(UvProjectionKind kind) {
  switch (kind) {
    case UvProjectionKind::Auto: return "auto";
    case UvProjectionKind::Mesh: return "mesh";
    case UvProjectionKind::Box: return "box";
    case UvProjectionKind::Planar: return "planar";
    case UvProjectionKind::Cylindrical: return "cylindrical";
    case UvProjectionKind::Spherical: return "spherical";
  }
  return "mesh";
}

Eigen::Matrix2f UvTransform::linear() const {
  const float angle = radians(rotate_degrees);
  const float c = std::cos(angle), s = std::sin(angle);
  Eigen::Matrix2f rotation;
  rotation << c, -s, s, c;
  return rotation * scale.asDiagonal();
}

Vec2f UvTransform::apply(const Vec2f& uv) const {
  if (rotate_degrees == 0.0f) return scale.cwiseProduct(uv) + offset;
  return linear() * uv + offset;
}

ProjectionFrame projection_frame(const Vec3f& axis) {
  ProjectionFrame frame;
  frame.axis = axis.normalized();
  const Vec3f& a = frame.axis;
  const Vec3f up0 = std::abs(a.y()) > kParallel ? Vec3f(-Vec3f::UnitZ()) : Vec3f(Vec3f::UnitY());
  frame.right = up0.cross(a).normalized();
  frame.up = a.cross(frame.right);
  const Vec3f reference0 = std::abs(a.z()) > kParallel ? Vec3f(-Vec3f::UnitY()) : Vec3f(-Vec3f::UnitZ());
  frame.reference = (reference0 - reference0.dot(a) * a).normalized();
  frame.quarter = a.cross(frame.reference);
  return frame;
}

UvProjection::UvProjection(const UvProjectionSpec& spec, const TriangleMesh& mesh) : spec_(spec) {
  if (spec_.kind == UvProjectionKind::Auto) spec_.kind = mesh.has_uvs() ? UvProjectionKind::Mesh : UvProjectionKind::Box;
  if (spec_.kind == UvProjectionKind::Mesh) return;
  frame_ = projection_frame(spec_.axis);
  Vec3f lower, upper;
  mesh.bounds(lower, upper);
  if (spec_.kind == UvProjectionKind::Box) {
    lower_ = lower;
    upper_ = upper;
    const float extent = (upper - lower).maxCoeff();
    box_extent_ = extent > 0.0f && std::isfinite(extent) ? extent : 1.0f;
    return;
  }
  center_ = spec_.center ? *spec_.center : Vec3f(0.5f * (lower + upper));
  constexpr float kInfinity = std::numeric_limits<float>::infinity();
  s_range_ = Vec2f(kInfinity, -kInfinity);
  t_range_ = Vec2f(kInfinity, -kInfinity);
  for (const Vec3f& p : mesh.positions) {
    const Vec3f d = p - center_;
    const float along_right = d.dot(frame_.right);
    const float along_t = spec_.kind == UvProjectionKind::Planar ? d.dot(frame_.up) : d.dot(frame_.axis);
    s_range_ = Vec2f(std::min(s_range_.x(), along_right), std::max(s_range_.y(), along_right));
    t_range_ = Vec2f(std::min(t_range_.x(), along_t), std::max(t_range_.y(), along_t));
  }
}

Vec2f UvProjection::project_untransformed(const Vec3f& p_object, const Vec2f& mesh_uv, const Vec3f& normal) const {
  const Vec3f d = p_object - center_;
  switch (spec_.kind) {
    case UvProjectionKind::Auto:
    case UvProjectionKind::Mesh: return mesh_uv;
    case UvProjectionKind::Box: {
      const Vec3f from_lower = (p_object - lower_) / box_extent_;
      const Vec3f from_upper = (upper_ - p_object) / box_extent_;
      const Vec3f a = normal.cwiseAbs();
      if (a.x() >= a.y() && a.x() >= a.z()) return Vec2f(from_lower.z(), from_upper.y());
      if (a.y() >= a.z()) return Vec2f(from_lower.x(), from_lower.z());
      return Vec2f(from_lower.x(), from_upper.y());
    }
    case UvProjectionKind::Planar:
      return Vec2f(normalized(d.dot(frame_.right), s_range_, false), normalized(d.dot(frame_.up), t_range_, true));
    case UvProjectionKind::Cylindrical:
      return Vec2f(azimuth(frame_, d), normalized(d.dot(frame_.axis), t_range_, true));
    case UvProjectionKind::Spherical: {
      const float length = d.norm();
      const float cos_polar = length > 0.0f ? std::clamp(d.dot(frame_.axis) / length, -1.0f, 1.0f) : 1.0f;
      return Vec2f(azimuth(frame_, d), std::acos(cos_polar) / kPi);
    }
  }
  return mesh_uv;
}

bool UvProjection::tangents(const TriangleMesh& mesh, uint32_t triangle, Vec3f& dP_ds, Vec3f& dP_dt) const {
  const Vec3i& corners = mesh.triangles[triangle];
  const Vec3f face_normal = (mesh.positions[corners[1]] - mesh.positions[corners[0]])
                                .cross(mesh.positions[corners[2]] - mesh.positions[corners[0]]);
  Vec2f uv[3];
  for (int k = 0; k < 3; ++k) {
    const Vec2f mesh_uv = mesh.has_uvs() ? mesh.uvs[corners[k]] : Vec2f::Zero();
    uv[k] = project_untransformed(mesh.positions[corners[k]], mesh_uv, face_normal);
  }
  if (periodic_s()) {
    // Unwrap s so that no edge crosses the seam the long way round.
    for (int k = 1; k < 3; ++k) {
      if (uv[k].x() - uv[0].x() > 0.5f) uv[k].x() -= 1.0f;
      if (uv[k].x() - uv[0].x() < -0.5f) uv[k].x() += 1.0f;
    }
  }
  const Eigen::Matrix2f linear = spec_.transform.linear();
  const Vec2f d1 = linear * (uv[1] - uv[0]), d2 = linear * (uv[2] - uv[0]);
  const float determinant = d1.x() * d2.y() - d2.x() * d1.y();
  if (!(std::abs(determinant) > 1e-12f)) return false;
  const Vec3f e1 = mesh.positions[corners[1]] - mesh.positions[corners[0]];
  const Vec3f e2 = mesh.positions[corners[2]] - mesh.positions[corners[0]];
  // [e1 e2] = [dP/ds dP/dt]·[d1 d2]  ⇒  [dP/ds dP/dt] = [e1 e2]·[d1 d2]⁻¹.
  dP_ds = (d2.y() * e1 - d1.y() * e2) / determinant;
  dP_dt = (-d2.x() * e1 + d1.x() * e2) / determinant;
  return dP_ds.allFinite() && dP_dt.allFinite();
}

}  // namespace limner
