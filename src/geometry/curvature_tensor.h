// Internal to the geometry module: the second fundamental form as a
// symmetric 2×2 tensor in a tangent frame, its principal values and
// directions, and the tangent frames it is written in.
#pragma once

#include "core/math.h"
#include "geometry/curvature.h"

#include <cmath>

namespace limner {

// Some orthonormal (e1, e2) with (e1, e2, n) right-handed, for a unit n;
// continuous except where n crosses the plane that switches the helper axis.
inline void tangent_frame(const Vec3d& n, Vec3d& e1, Vec3d& e2) {
  const Vec3d helper = std::abs(n.x()) < 0.6 ? Vec3d::UnitX() : Vec3d::UnitY();
  e1 = (helper - helper.dot(n) * n).normalized();
  e2 = n.cross(e1);
}

// The tensor [[a, b], [b, c]] in the frame (e1, e2).
struct CurvatureTensor {
  double a = 0.0, b = 0.0, c = 0.0;
};

struct PrincipalCurvatures {
  double k1 = 0.0, k2 = 0.0;  // k1 >= k2
  Vec3d d1 = Vec3d::UnitX();  // direction of k1
};

inline PrincipalCurvatures principal_curvatures(const CurvatureTensor& t, const Vec3d& e1, const Vec3d& e2) {
  const double mean = 0.5 * (t.a + t.c);
  const double radius = std::hypot(0.5 * (t.a - t.c), t.b);
  // The eigenvector of the larger eigenvalue is at angle θ with tan 2θ = 2b / (a − c).
  const double theta = 0.5 * std::atan2(2.0 * t.b, t.a - t.c);
  return {mean + radius, mean - radius, std::cos(theta) * e1 + std::sin(theta) * e2};
}

// Writes vertex v of `field`: d1 re-projected onto the tangent plane of the
// stored normal, d2 = N × d1.
inline void store_principal_curvatures(CurvatureField& field, size_t v, const PrincipalCurvatures& principal,
                                       const Vec3f& normal) {
  field.k1[v] = float(principal.k1);
  field.k2[v] = float(principal.k2);
  const Vec3d n = normal.cast<double>();
  Vec3d d1 = principal.d1 - principal.d1.dot(n) * n;
  if (!(d1.squaredNorm() > 1e-24)) {
    Vec3d e2;
    tangent_frame(n, d1, e2);
  }
  d1.normalize();
  field.d1[v] = d1.cast<float>();
  field.d2[v] = n.cross(d1).cast<float>();
  field.normals[v] = normal;
}

// The tensor k1·d1d1ᵀ + k2·d2d2ᵀ of vertex v read in the tangent frame (e1, e2).
inline CurvatureTensor tensor_in_frame(const CurvatureField& field, size_t v, const Vec3d& e1, const Vec3d& e2) {
  const Vec3d d1 = field.d1[v].cast<double>(), d2 = field.d2[v].cast<double>();
  const double u1 = d1.dot(e1), u2 = d1.dot(e2), w1 = d2.dot(e1), w2 = d2.dot(e2);
  return {field.k1[v] * u1 * u1 + field.k2[v] * w1 * w1, field.k1[v] * u1 * u2 + field.k2[v] * w1 * w2,
          field.k1[v] * u2 * u2 + field.k2[v] * w2 * w2};
}

inline void resize_field(CurvatureField& field, size_t vertex_count) {
  field.k1.assign(vertex_count, 0.0f);
  field.k2.assign(vertex_count, 0.0f);
  field.d1.assign(vertex_count, Vec3f::UnitX());
  field.d2.assign(vertex_count, Vec3f::UnitY());
  field.normals.assign(vertex_count, Vec3f::UnitZ());
}

}  // namespace limner
