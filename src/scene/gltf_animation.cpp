#include "scene/gltf_animation.h"

#include <algorithm>
#include <cmath>

namespace limner {

namespace {

Eigen::Quaterniond quaternion(const double* xyzw) {
  // glTF stores x, y, z, w; Eigen's constructor takes w first.
  return Eigen::Quaterniond(xyzw[3], xyzw[0], xyzw[1], xyzw[2]);
}

}  // namespace

std::vector<double> GltfSampler::sample(double seconds) const {
  const size_t n = times.size();
  const int c = components;
  const bool rotation = c == 4 && !morph_weights;
  const size_t stride = interpolation == GltfInterpolation::CubicSpline ? 3 * c : c;
  const size_t value_offset = interpolation == GltfInterpolation::CubicSpline ? c : 0;  // v_k within a triplet
  auto value = [&](size_t key) { return &values[key * stride + value_offset]; };
  std::vector<double> out(c, 0.0);
  if (n == 0) return out;
  size_t k = 0;
  double s = 0.0;
  if (seconds <= times.front() || n == 1) {
    std::copy_n(value(0), c, out.begin());
  } else if (seconds >= times.back()) {
    std::copy_n(value(n - 1), c, out.begin());
  } else {
    k = size_t(std::upper_bound(times.begin(), times.end(), seconds) - times.begin()) - 1;
    const double span = times[k + 1] - times[k];
    s = span > 0.0 ? (seconds - times[k]) / span : 0.0;
    if (interpolation == GltfInterpolation::Step) {
      std::copy_n(value(k), c, out.begin());
    } else if (interpolation == GltfInterpolation::Linear) {
      if (rotation) {
        const Eigen::Quaterniond q = quaternion(value(k)).normalized().slerp(s, quaternion(value(k + 1)).normalized());
        out = {q.x(), q.y(), q.z(), q.w()};
      } else {
        for (int i = 0; i < c; ++i) out[i] = value(k)[i] + s * (value(k + 1)[i] - value(k)[i]);
      }
    } else {
      const double* b = &values[k * stride + 2 * c];      // out-tangent of key k
      const double* a = &values[(k + 1) * stride];        // in-tangent of key k + 1
      const double s2 = s * s, s3 = s2 * s;
      for (int i = 0; i < c; ++i)
        out[i] = (2 * s3 - 3 * s2 + 1) * value(k)[i] + span * (s3 - 2 * s2 + s) * b[i] +
                 (-2 * s3 + 3 * s2) * value(k + 1)[i] + span * (s3 - s2) * a[i];
    }
  }
  if (rotation) {
    const double length = std::sqrt(out[0] * out[0] + out[1] * out[1] + out[2] * out[2] + out[3] * out[3]);
    if (length > 0.0)
      for (double& x : out) x /= length;
  }
  return out;
}

GltfSceneAnimation::GltfSceneAnimation(std::vector<GltfNodePose> rest, std::vector<int> parents,
                                       std::vector<GltfClip> clips)
    : rest_(std::move(rest)), parents_(std::move(parents)), clips_(std::move(clips)) {
  parents_.resize(rest_.size(), -1);
  for (GltfClip& clip : clips_) {
    clip.channels.resize(rest_.size());
    bool any = false;
    for (const GltfNodeChannels& node : clip.channels)
      for (const auto* sampler : {&node.translation, &node.rotation, &node.scale, &node.weights})
        if (*sampler && !(*sampler)->times.empty()) {
          clip.start = any ? std::min(clip.start, (*sampler)->times.front()) : (*sampler)->times.front();
          clip.end = any ? std::max(clip.end, (*sampler)->end_time()) : (*sampler)->end_time();
          any = true;
        }
  }
}

double GltfSceneAnimation::start(int clip) const {
  if (clip >= 0) return clip < int(clips_.size()) ? clips_[clip].start : 0.0;
  double t = 0.0;
  for (size_t c = 0; c < clips_.size(); ++c) t = c == 0 ? clips_[c].start : std::min(t, clips_[c].start);
  return t;
}

double GltfSceneAnimation::end(int clip) const {
  if (clip >= 0) return clip < int(clips_.size()) ? clips_[clip].end : 0.0;
  double t = 0.0;
  for (const GltfClip& c : clips_) t = std::max(t, c.end);
  return t;
}

const GltfSampler* GltfSceneAnimation::channel(int node, int clip,
                                               std::optional<GltfSampler> GltfNodeChannels::*property) const {
  if (clip >= 0) {
    if (clip >= int(clips_.size())) return nullptr;
    const std::optional<GltfSampler>& sampler = clips_[clip].channels[node].*property;
    return sampler ? &*sampler : nullptr;
  }
  for (auto c = clips_.rbegin(); c != clips_.rend(); ++c)
    if (const std::optional<GltfSampler>& sampler = c->channels[node].*property; sampler) return &*sampler;
  return nullptr;
}

Mat4d GltfSceneAnimation::local_at(int node, double seconds, int clip) const {
  const GltfNodePose& pose = rest_[node];
  if (pose.matrix) return *pose.matrix;
  Vec3d translation = pose.translation, scale = pose.scale;
  Eigen::Quaterniond rotation = pose.rotation;
  if (const GltfSampler* sampler = channel(node, clip, &GltfNodeChannels::translation)) {
    const std::vector<double> t = sampler->sample(seconds);
    translation = Vec3d(t[0], t[1], t[2]);
  }
  if (const GltfSampler* sampler = channel(node, clip, &GltfNodeChannels::rotation))
    rotation = quaternion(sampler->sample(seconds).data());
  if (const GltfSampler* sampler = channel(node, clip, &GltfNodeChannels::scale)) {
    const std::vector<double> s = sampler->sample(seconds);
    scale = Vec3d(s[0], s[1], s[2]);
  }
  Eigen::Affine3d local = Eigen::Affine3d::Identity();
  local.translate(translation);
  if (rotation.norm() > 0.0) local.rotate(rotation.normalized());
  local.scale(scale);
  return local.matrix();
}

std::vector<double> GltfSceneAnimation::weights_at(int node, double seconds, int clip,
                                                   const std::vector<double>& rest) const {
  if (node < 0 || node >= int(rest_.size())) return rest;
  const GltfSampler* sampler = channel(node, clip, &GltfNodeChannels::weights);
  if (!sampler || sampler->components != int(rest.size())) return rest;
  return sampler->sample(seconds);
}

Mat4d GltfSceneAnimation::world_at(int node, double seconds, int clip) const {
  Mat4d world = Mat4d::Identity();
  // Parents are walked upwards; a cycle cannot occur (the importer rejects it), but the walk is bounded anyway.
  for (size_t steps = 0; node >= 0 && steps <= rest_.size(); ++steps) {
    world = local_at(node, seconds, clip) * world;
    node = parents_[node];
  }
  return world;
}

bool GltfSceneAnimation::moves(int node, int clip) const {
  for (size_t steps = 0; node >= 0 && steps <= rest_.size(); ++steps) {
    if (!rest_[node].matrix)
      for (size_t c = 0; c < clips_.size(); ++c)
        if ((clip == kAllClips || clip == int(c)) && clips_[c].channels[node].animated()) return true;
    node = parents_[node];
  }
  return false;
}

bool GltfSceneAnimation::clips_overlap() const {
  for (size_t node = 0; node < rest_.size(); ++node)
    for (auto property : {&GltfNodeChannels::translation, &GltfNodeChannels::rotation, &GltfNodeChannels::scale,
                          &GltfNodeChannels::weights}) {
      int users = 0;
      for (const GltfClip& clip : clips_) users += (clip.channels[node].*property).has_value();
      if (users > 1) return true;
    }
  return false;
}

}  // namespace limner
