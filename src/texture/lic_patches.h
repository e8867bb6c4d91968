// Texels inside triangles too coarse for a LIC texture's vertex values: a
// per-triangle patch, a regular barycentric grid of N × N sub-triangles
// (N a power of two), whose nodes hold the exact LIC (lic_at_point) at their
// points and which shading interpolates linearly per sub-triangle. It is the
// triangle-atlas idea of per-face texture maps (Burley & Lacewell, "Ptex:
// Per-Face Texture Mapping for Production Rendering", EGSR 2008: one texel
// grid per face, its resolution from the face's size, filtered seamlessly
// across edges), with LIC values at the texels: Lum & Ma 2001 §4 convolve at
// surface points, which the grid's nodes are.
//
// Resolution: an edge of length ℓ gets n_e = the smallest power of two with
// ℓ / n_e ≤ spacing (1: no node inside it), from its length alone, so both of
// its triangles agree; a triangle takes N = the largest n_e of its edges, so
// its nodes are at most `spacing` apart along every edge direction.
// Seamless edges: a node on an edge is the edge's own sample (exact LIC at
// that point, computed once per edge, in the lower-indexed of its two
// triangles, and read by both) or, where the
// edge has fewer samples than the triangle's N, the linear interpolation of
// the edge's samples (N is a multiple of n_e, so the edge's samples are nodes
// of both grids and the two sides interpolate the same values). Corner nodes
// are the texture's vertex values. So the texture is continuous across every
// manifold edge, whatever the resolutions on either side.
//
// A triangle that would need N > the resolution cap (kMaxResolution, lowered
// until every patch fits kMaxNodes) keeps the exact per-point path.
//
// Patches are filled on first use, one triangle at a time, so a render pays
// only for the triangles it sees. Values are pure functions of the node, so
// which thread fills a patch changes nothing: output is the same for any
// thread count and schedule. A thread that finds a patch being filled by
// another computes its own copy instead of waiting.
#pragma once

#include "texture/surface_lic.h"

#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

namespace limner {

class LicPatches {
 public:
  static constexpr int kMaxResolution = 64;            // N at most: 2145 nodes
  static constexpr size_t kMaxNodes = size_t(1) << 24;  // over every patch of one texture (64 MB)

  // For triangles with an edge longer than `spacing` (> 0). `streamlines`
  // must outlive the patches; `vertex_values` are the texture's, one per vertex.
  LicPatches(const SurfaceStreamlines& streamlines, ScalarField3D field, const LicParams& params, float spacing,
             std::vector<float> vertex_values);

  // N of triangle t: 1 = the vertex values suffice; 0 = too coarse for a
  // patch (exact per point).
  int resolution(int triangle) const { return resolution_[triangle]; }
  // The LIC value at barycentrics (u, v) of triangle t (Embree's convention).
  float evaluate(int triangle, const Vec2f& barycentric) const;
  // Triangles with a patch (N > 1) and those left to the exact path.
  size_t patched_triangles() const { return patched_; }
  size_t exact_triangles() const { return exact_; }
  float spacing() const { return spacing_; }

 private:
  void fill(int triangle, float* nodes) const;
  void fill_edge(int edge, float* samples) const;
  // The nodes of triangle t's patch, or the samples inside an edge, filled now if need be.
  const float* patch_nodes(int triangle, std::vector<float>& own) const;
  const float* edge_samples_of(int edge, std::vector<float>& own) const;
  float exact(int triangle, float u, float v) const;

  // An edge with samples inside it: n − 1 of them, from its lower-indexed
  // vertex, in its lower-indexed triangle (`owner`, side `side`).
  struct Edge {
    int owner, side, samples;
    size_t offset;
  };

  const SurfaceStreamlines& streamlines_;
  ScalarField3D field_;
  LicParams params_;
  float spacing_;
  std::vector<float> vertex_values_;
  std::vector<uint8_t> resolution_;  // per triangle: 0, 1 or a power of two up to kMaxResolution
  std::vector<size_t> offset_;       // per triangle: its first node in nodes_
  std::vector<Vec3i> side_edge_;     // per patched triangle's side: its index in edges_, or −1 (no samples inside)
  std::vector<Edge> edges_;
  mutable std::vector<float> nodes_, edge_values_;
  // Per triangle and per edge: 0 empty, 1 being filled, 2 filled (its values
  // readable after an acquire load).
  mutable std::unique_ptr<std::atomic<uint8_t>[]> state_, edge_state_;
  size_t patched_ = 0, exact_ = 0;
};

}  // namespace limner
