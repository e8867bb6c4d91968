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
#include <string>
#include <vector>

namespace limner {

enum class GltfInterpolation { Linear, Step, CubicSpline };

struct GltfSampler {
  GltfInterpolation interpolation = GltfInterpolation::Linear;
  int components = 3;          // 3: translation, scale; 4: a rotation quaternion (x, y, z, w); morph weights: one per target
  bool morph_weights = false;  // plain numbers (never slerped or normalised), whatever their count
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
  std::optional<GltfSampler> weights;  // morph-target weights (components = the number of targets)
  bool animated() const { return translation || rotation || scale; }
};

// One glTF animation: its channels per node of the file, and its key-time span.
struct GltfClip {
  std::string name;                       // as the file names it (may be empty)
  std::vector<GltfNodeChannels> channels;  // per node of the file
  double start = 0.0, end = 0.0;          // earliest and latest key time of any channel, seconds
};

// Which clips a pose samples: one clip by index, or every clip at once.
inline constexpr int kAllClips = -1;

class GltfSceneAnimation {
 public:
  // Per node of the file: its rest pose and its parent (−1 for a root); the file's clips.
  GltfSceneAnimation(std::vector<GltfNodePose> rest, std::vector<int> parents, std::vector<GltfClip> clips);

  // T·R·S of `node` at `seconds`, its properties animated by `clip` sampled.
  Mat4d local_at(int node, double seconds, int clip = kAllClips) const;
  // The node's world matrix at `seconds` (its ancestors' animation included).
  Mat4d world_at(int node, double seconds, int clip = kAllClips) const;
  // The morph weights of `node` at `seconds`: `rest` unless `clip` animates them.
  std::vector<double> weights_at(int node, double seconds, int clip, const std::vector<double>& rest) const;
  const std::vector<GltfClip>& clips() const { return clips_; }
  // The earliest and latest key time of `clip` (of all clips for kAllClips); 0 without clips.
  double start(int clip = kAllClips) const;
  double end(int clip = kAllClips) const;
  double duration() const { return end(); }
  // Whether `node` or one of its ancestors is moved by `clip`.
  bool moves(int node, int clip = kAllClips) const;
  // Whether two clips animate the same property of the same node (alternative takes, not parts of one motion).
  bool clips_overlap() const;

 private:
  // The channel for `node`'s `property` in `clip`: the last clip's that has one for kAllClips.
  const GltfSampler* channel(int node, int clip, std::optional<GltfSampler> GltfNodeChannels::*property) const;

  std::vector<GltfNodePose> rest_;
  std::vector<int> parents_;
  std::vector<GltfClip> clips_;
};

}  // namespace limner
