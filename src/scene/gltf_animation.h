// glTF 2.0 node animation (specification §3.11 "Animations" and Appendix C
// "Interpolation"): samplers of key times (seconds) and values that drive a
// node's translation, rotation or scale.
//
// - STEP holds key k's value for t_k ≤ t < t_(k+1);
// - LINEAR interpolates linearly, rotations by spherical linear interpolation
//   (the shorter arc) of their unit quaternions;
// - CUBICSPLINE keys are triplets (in-tangent a_k, value v_k, out-tangent
//   b_k); with t_d = t_(k+1) − t_k and s = (t − t_k)/t_d
//   p(s) = (2s³ − 3s² + 1)v_k + t_d(s³ − 2s² + s)b_k + (−2s³ + 3s²)v_(k+1) + t_d(s³ − s²)a_(k+1),
//   a rotation normalised afterwards.
// Before the first key time the first value holds, after the last the last.
// Every animation of a file plays at once, from time 0; a later channel on
// the same node and property replaces an earlier one. Morph-target weights
// and nodes given by a `matrix` (which the specification forbids animating)
// are not animated.
#pragma once

#include "core/math.h"

#include <Eigen/Geometry>

#include <optional>
#include <vector>

namespace limner {

enum class GltfInterpolation { Linear, Step, CubicSpline };

struct GltfSampler {
  GltfInterpolation interpolation = GltfInterpolation::Linear;
  int components = 3;          // 3: translation, scale; 4: a rotation quaternion (x, y, z, w)
  std::vector<double> times;   // seconds, increasing
  std::vector<double> values;  // per key `components` numbers; ×3 per key for CUBICSPLINE (a, v, b)

  // The sampled value (components numbers; a rotation unit length).
  std::vector<double> sample(double seconds) const;
  double end_time() const { return times.empty() ? 0.0 : times.back(); }
};

struct GltfNodePose {
  std::optional<Mat4d> matrix;  // a node given by `matrix` (not animated)
  Vec3d translation = Vec3d::Zero();
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  Vec3d scale = Vec3d::Ones();
};

struct GltfNodeChannels {
  std::optional<GltfSampler> translation, rotation, scale;
  bool animated() const { return translation || rotation || scale; }
};

class GltfSceneAnimation {
 public:
  // Per node of the file: its rest pose, its parent (−1 for a root) and its channels.
  GltfSceneAnimation(std::vector<GltfNodePose> rest, std::vector<int> parents, std::vector<GltfNodeChannels> channels);

  // T·R·S of `node` at `seconds`, its animated properties sampled.
  Mat4d local_at(int node, double seconds) const;
  // The node's world matrix at `seconds` (its ancestors' animation included).
  Mat4d world_at(int node, double seconds) const;
  // The latest key time of any channel.
  double duration() const { return duration_; }
  // Whether `node` or one of its ancestors is animated.
  bool moves(int node) const;

 private:
  std::vector<GltfNodePose> rest_;
  std::vector<int> parents_;
  std::vector<GltfNodeChannels> channels_;
  double duration_ = 0.0;
};

}  // namespace limner
