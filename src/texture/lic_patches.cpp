// Per-triangle LIC patches for coarse triangles; see lic_patches.h.
#include "texture/lic_patches.h"

#include "core/check.h"

#include <algorithm>
#include <cmath>

namespace limner {

namespace {

// Nodes of an N × N barycentric grid: rows j = 0..N of N + 1 − j nodes.
inline size_t node_count(int n) { return size_t(n + 1) * size_t(n + 2) / 2; }
inline int node_index(int n, int i, int j) { return j * (n + 1) - j * (j - 1) / 2 + i; }

// The smallest power of two n with length / n ≤ spacing, or kMaxResolution + 1 beyond the cap.
int samples_along(const Vec3f& a, const Vec3f& b, float spacing) {
  const float ratio = (a - b).norm() / spacing;
  if (!(ratio <= float(LicPatches::kMaxResolution))) return ratio > 0.0f ? LicPatches::kMaxResolution + 1 : 1;
  int n = 1;
  while (float(n) < ratio) n *= 2;
  return n;
}

}  // namespace

LicPatches::LicPatches(const SurfaceStreamlines& streamlines, ScalarField3D field, const LicParams& params,
                       float spacing, std::vector<float> vertex_values)
    : streamlines_(streamlines),
      field_(std::move(field)),
      params_(params),
      spacing_(spacing),
      vertex_values_(std::move(vertex_values)) {
  LIMNER_CHECK(spacing > 0.0f && std::isfinite(spacing), "LIC patches: the spacing must be positive");
  LIMNER_CHECK(vertex_values_.size() == streamlines.vertex_count(), "LIC patches: one value per vertex");
  const std::vector<Vec3i>& triangles = streamlines.triangles();
  const std::vector<Vec3f>& positions = streamlines.positions();
  const size_t count = triangles.size();
  std::vector<int> wanted(count, 1);
  for (size_t t = 0; t < count; ++t)
    for (int k = 0; k < 3; ++k) {
      const int a = std::min(triangles[t][k], triangles[t][(k + 1) % 3]);
      const int b = std::max(triangles[t][k], triangles[t][(k + 1) % 3]);
      wanted[t] = std::max(wanted[t], samples_along(positions[a], positions[b], spacing));
    }
  // The cap, lowered until every patch fits the node budget.
  resolution_.assign(count, 1);
  if (std::all_of(wanted.begin(), wanted.end(), [](int n) { return n == 1; })) return;  // a fine mesh
  int cap = kMaxResolution;
  for (;;) {
    size_t total = 0;
    for (int n : wanted)
      if (n > 1 && n <= cap) total += node_count(n);
    if (total <= kMaxNodes || cap <= 2) break;
    cap /= 2;
  }
  offset_.resize(count);
  size_t total = 0;
  for (size_t t = 0; t < count; ++t) {
    const int n = wanted[t] > cap ? 0 : wanted[t];
    resolution_[t] = uint8_t(n);
    offset_[t] = total;
    if (n > 1) {
      total += node_count(n);
      ++patched_;
    } else if (n == 0) {
      ++exact_;
    }
  }
  nodes_.assign(total, 0.0f);
  state_ = std::make_unique<std::atomic<uint8_t>[]>(count);
  for (size_t t = 0; t < count; ++t) state_[t].store(0, std::memory_order_relaxed);
  if (patched_ == 0) return;

  // One entry per edge with samples inside, made by its lower-indexed triangle.
  side_edge_.assign(count, Vec3i::Constant(-1));
  size_t edge_total = 0;
  for (size_t t = 0; t < count; ++t)
    for (int k = 0; k < 3; ++k) {
      const int a = std::min(triangles[t][k], triangles[t][(k + 1) % 3]);
      const int b = std::max(triangles[t][k], triangles[t][(k + 1) % 3]);
      const int samples = samples_along(positions[a], positions[b], spacing);
      if (samples <= 1 || samples > cap) continue;
      const int neighbor = streamlines.neighbor(int(t), k);
      if (neighbor >= 0 && neighbor < int(t)) {
        for (int j = 0; j < 3; ++j) {
          const Vec3i& other = triangles[neighbor];
          if (std::min(other[j], other[(j + 1) % 3]) == a && std::max(other[j], other[(j + 1) % 3]) == b &&
              streamlines.neighbor(neighbor, j) == int(t))
            side_edge_[t][k] = side_edge_[neighbor][j];
        }
        if (side_edge_[t][k] >= 0) continue;
      }
      side_edge_[t][k] = int(edges_.size());
      edges_.push_back(Edge{int(t), k, samples, edge_total});
      edge_total += size_t(samples - 1);
    }
  edge_values_.assign(edge_total, 0.0f);
  edge_state_ = std::make_unique<std::atomic<uint8_t>[]>(edges_.size());
  for (size_t e = 0; e < edges_.size(); ++e) edge_state_[e].store(0, std::memory_order_relaxed);
}

namespace {

// The values at `storage` once filled: filled now by the first caller (state
// 0 → 1 → 2), or, while another thread fills them, computed into `own`
// (the same values: they are pure functions of the points).
template <class Fill>
const float* filled_once(std::atomic<uint8_t>& state, float* storage, size_t count, std::vector<float>& own,
                         Fill&& fill) {
  if (state.load(std::memory_order_acquire) == 2) return storage;
  uint8_t empty = 0;
  if (state.compare_exchange_strong(empty, 1, std::memory_order_acq_rel)) {
    fill(storage);
    state.store(2, std::memory_order_release);
    return storage;
  }
  if (state.load(std::memory_order_acquire) == 2) return storage;
  own.resize(count);
  fill(own.data());
  return own.data();
}

}  // namespace

const float* LicPatches::patch_nodes(int triangle, std::vector<float>& own) const {
  return filled_once(state_[triangle], nodes_.data() + offset_[triangle], node_count(resolution_[triangle]), own,
                     [&](float* nodes) { fill(triangle, nodes); });
}

const float* LicPatches::edge_samples_of(int edge, std::vector<float>& own) const {
  const Edge& e = edges_[edge];
  return filled_once(edge_state_[edge], edge_values_.data() + e.offset, size_t(e.samples - 1), own,
                     [&](float* samples) { fill_edge(edge, samples); });
}

float LicPatches::exact(int triangle, float u, float v) const {
  return lic_at_point(streamlines_, SurfaceLocation{triangle, Vec2f(u, v)}, field_, params_);
}

// The samples inside an edge, from its lower-indexed vertex: exact LIC at
// the same float barycentrics of its owner, whichever triangle asks.
void LicPatches::fill_edge(int edge, float* samples) const {
  const Edge& e = edges_[edge];
  const Vec3i& corners = streamlines_.triangles()[e.owner];
  const int low = std::min(corners[e.side], corners[(e.side + 1) % 3]);
  for (int s = 1; s < e.samples; ++s) {
    float w[3] = {0.0f, 0.0f, 0.0f};
    for (int k = 0; k < 3; ++k) {
      if (k != e.side && k != (e.side + 1) % 3) continue;
      w[k] = corners[k] == low ? float(e.samples - s) / float(e.samples) : float(s) / float(e.samples);
    }
    samples[s - 1] = exact(e.owner, w[1], w[2]);
  }
}

void LicPatches::fill(int triangle, float* nodes) const {
  const int n = resolution_[triangle];
  const Vec3i& tri = streamlines_.triangles()[triangle];
  std::vector<float> own[3];
  const float* inside[3];
  int samples[3];
  for (int k = 0; k < 3; ++k) {
    const int e = side_edge_[triangle][k];
    samples[k] = e < 0 ? 1 : edges_[e].samples;  // ≤ n, which is their maximum
    inside[k] = e < 0 ? nullptr : edge_samples_of(e, own[k]);
  }
  // Sample q of side k (corner k → corner k + 1), counted from corner k.
  auto sample = [&](int k, int q) {
    const int a = tri[k], b = tri[(k + 1) % 3];
    const int s = a < b ? q : samples[k] - q;  // from the lower vertex
    if (s == 0) return vertex_values_[std::min(a, b)];
    if (s == samples[k]) return vertex_values_[std::max(a, b)];
    return inside[k][s - 1];
  };
  // Node p of n along side k: the edge's sample, or between two of them.
  auto on_side = [&](int k, int p) {
    const int ratio = n / samples[k];
    const int q = p / ratio, r = p % ratio;
    if (r == 0) return sample(k, q);
    const float t = float(r) / float(ratio);
    return (1.0f - t) * sample(k, q) + t * sample(k, q + 1);
  };
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i + j <= n; ++i) {
      float value;
      if (i == 0 && j == 0) value = vertex_values_[tri[0]];
      else if (i == n) value = vertex_values_[tri[1]];
      else if (j == n) value = vertex_values_[tri[2]];
      else if (j == 0) value = on_side(0, i);      // corner 0 → corner 1
      else if (i + j == n) value = on_side(1, j);  // corner 1 → corner 2
      else if (i == 0) value = on_side(2, n - j);  // corner 2 → corner 0
      else value = exact(triangle, float(i) / float(n), float(j) / float(n));
      nodes[node_index(n, i, j)] = value;
    }
}

float LicPatches::evaluate(int triangle, const Vec2f& barycentric) const {
  const int n = resolution_[triangle];
  float u = std::max(barycentric.x(), 0.0f), v = std::max(barycentric.y(), 0.0f);
  if (u + v > 1.0f) {
    const float sum = u + v;
    u /= sum;
    v /= sum;
  }
  if (n == 0) return exact(triangle, u, v);
  const Vec3i& tri = streamlines_.triangles()[triangle];
  if (n == 1)
    return (1.0f - u - v) * vertex_values_[tri[0]] + u * vertex_values_[tri[1]] + v * vertex_values_[tri[2]];

  std::vector<float> own;
  const float* nodes = patch_nodes(triangle, own);

  // The sub-triangle of the grid holding (u, v), and linear interpolation in it.
  const float x = u * float(n), y = v * float(n);
  int i = std::min(int(x), n - 1), j = std::min(int(y), n - 1);
  if (i + j > n - 1) {
    if (i > 0) --i;
    else --j;
  }
  const float fx = x - float(i), fy = y - float(j);
  const float a = nodes[node_index(n, i + 1, j)], b = nodes[node_index(n, i, j + 1)];
  if (fx + fy <= 1.0f || i + j + 1 >= n) return (1.0f - fx - fy) * nodes[node_index(n, i, j)] + fx * a + fy * b;
  return (fx + fy - 1.0f) * nodes[node_index(n, i + 1, j + 1)] + (1.0f - fy) * a + (1.0f - fx) * b;
}

}  // namespace limner
