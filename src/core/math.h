// Small math vocabulary on top of Eigen shared by every module.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace limner {

using Vec2f = Eigen::Vector2f;
using Vec3f = Eigen::Vector3f;
using Vec4f = Eigen::Vector4f;
using Vec2d = Eigen::Vector2d;
using Vec3d = Eigen::Vector3d;
using Vec3i = Eigen::Vector3i;
using Mat3f = Eigen::Matrix3f;
using Mat4f = Eigen::Matrix4f;
using Mat3d = Eigen::Matrix3d;
using Mat4d = Eigen::Matrix4d;

inline constexpr float kPi = std::numbers::pi_v<float>;

inline float radians(float degrees) { return degrees * (kPi / 180.0f); }
inline float degrees(float radians) { return radians * (180.0f / kPi); }

template <typename T>
inline T clamp01(T x) { return std::clamp(x, T(0), T(1)); }

inline float lerp(float a, float b, float t) { return a + (b - a) * t; }

inline float smoothstep(float edge0, float edge1, float x) {
  const float t = clamp01((x - edge0) / (edge1 - edge0));
  return t * t * (3.0f - 2.0f * t);
}

// Point and direction transforms by a 4x4 affine matrix.
inline Vec3f transform_point(const Mat4f& m, const Vec3f& p) {
  return (m * p.homogeneous()).head<3>();
}
inline Vec3f transform_vector(const Mat4f& m, const Vec3f& v) {
  return m.topLeftCorner<3, 3>() * v;
}
// Normals transform by the inverse transpose of the linear part.
inline Vec3f transform_normal(const Mat4f& m, const Vec3f& n) {
  return (m.topLeftCorner<3, 3>().inverse().transpose() * n).normalized();
}

// Reflect incident direction I about the unit normal N (both pointing away for R = 2(N·L)N − L).
inline Vec3f reflect(const Vec3f& L, const Vec3f& N) { return 2.0f * N.dot(L) * N - L; }

}  // namespace limner
