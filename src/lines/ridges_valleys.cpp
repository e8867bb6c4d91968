#include "lines/ridges_valleys.h"

#include "lines/segment_chaining.h"
#include "lines/triangle_gradient.h"

#include <cmath>

namespace limner {

namespace {

// One of the two families: the principal curvature k with direction d, the
// sign that makes it an extremum of interest (+1: maxima of k1, ridges;
// −1: minima of k2, valleys, i.e. maxima of −k2).
struct Family {
  LineType type;
  const std::vector<float>* k;
  const std::vector<Vec3f>* d;
  float sign;
  float min_strength;
};

}  // namespace

std::vector<LineChain> extract_ridges_and_valleys(const TriangleMesh& mesh, const FeatureEdges& edges,
                                                  const CurvatureField& curvature, float min_ridge,
                                                  float min_valley) {
  const size_t count = size_t(edges.welded_count);
  std::vector<Vec3f> position(count);
  for (size_t v = 0; v < mesh.vertex_count(); ++v) position[size_t(edges.welded[v])] = mesh.positions[v];
  std::vector<Vec3i> welded_triangles;
  welded_triangles.reserve(mesh.triangle_count());
  for (const Vec3i& t : mesh.triangles) welded_triangles.emplace_back(edges.welded[t[0]], edges.welded[t[1]], edges.welded[t[2]]);

  std::vector<LineSegment> segments;
  // Crossing nodes per family, apart, so a ridge never chains into a valley.
  int64_t crossing_base = edges.welded_count;
  const Family families[2] = {{LineType::Ridge, &curvature.k1, &curvature.d1, 1.0f, min_ridge},
                              {LineType::Valley, &curvature.k2, &curvature.d2, -1.0f, min_valley}};
  for (const Family& family : families) {
    crossing_base += int64_t(edges.edges.size());
    if (family.min_strength < 0.0f) continue;
    // s·k, the curvature whose maxima are wanted, and its gradient per vertex:
    // the area-weighted mean of the linear interpolant's gradient on the faces around it.
    std::vector<float> k(count);
    for (size_t v = 0; v < count; ++v) k[v] = family.sign * (*family.k)[v];
    std::vector<Vec3f> gradient(count, Vec3f::Zero());
    for (const Vec3i& w : welded_triangles) {
      if (w[0] == w[1] || w[1] == w[2] || w[2] == w[0]) continue;
      const Vec3f& p0 = position[size_t(w[0])];
      const Vec3f& p1 = position[size_t(w[1])];
      const Vec3f& p2 = position[size_t(w[2])];
      Vec3f face_gradient, N;
      if (!triangle_gradient(p0, p1, p2, k[size_t(w[0])], k[size_t(w[1])], k[size_t(w[2])], face_gradient, N)) continue;
      // Weighted by area (the e's zeros do not depend on the overall scale).
      const float area = 0.5f * (p1 - p0).cross(p2 - p0).norm();
      for (int c = 0; c < 3; ++c) gradient[size_t(w[c])] += area * face_gradient;
    }
    std::vector<float> e(count);
    for (size_t v = 0; v < count; ++v) e[v] = gradient[v].dot((*family.d)[v]);  // the scale does not move zeros

    for (size_t t = 0; t < welded_triangles.size(); ++t) {
      const Vec3i& w = welded_triangles[t];
      if (w[0] == w[1] || w[1] == w[2] || w[2] == w[0]) continue;
      // A ridge of k1 where k1 dominates (k1 > |k2|), a valley of k2 where k2 does (−k2 > |k1|).
      bool dominant = true;
      for (int c = 0; c < 3; ++c) {
        const size_t v = size_t(w[c]);
        const float other = family.sign > 0.0f ? curvature.k2[v] : curvature.k1[v];
        dominant = dominant && k[v] > std::abs(other);
      }
      if (!dominant) continue;
      // Directions are lines: align all three to the first, flipping e with its direction.
      const Vec3f& d0 = (*family.d)[size_t(w[0])];
      float aligned[3];
      Vec3f direction = Vec3f::Zero();
      for (int c = 0; c < 3; ++c) {
        const Vec3f& dc = (*family.d)[size_t(w[c])];
        const float flip = dc.dot(d0) < 0.0f ? -1.0f : 1.0f;
        aligned[c] = flip * e[size_t(w[c])];
        direction += flip * dc;
      }
      const bool positive[3] = {aligned[0] >= 0.0f, aligned[1] >= 0.0f, aligned[2] >= 0.0f};
      if (positive[0] == positive[1] && positive[1] == positive[2]) continue;
      // A maximum: e (the slope of k along d) falls along d.
      Vec3f e_gradient, N;
      if (!triangle_gradient(position[size_t(w[0])], position[size_t(w[1])], position[size_t(w[2])], aligned[0],
                             aligned[1], aligned[2], e_gradient, N))
        continue;
      if (!(e_gradient.dot(direction) < 0.0f)) continue;
      LineSegment segment{};
      segment.type = family.type;
      int found = 0;
      float strength = 0.0f;
      for (int c = 0; c < 3 && found < 2; ++c) {
        if (positive[c] == positive[(c + 1) % 3]) continue;
        const int edge = edges.triangle_edges[3 * t + size_t(c)];
        if (edge < 0) continue;
        int ia = c, ib = (c + 1) % 3;
        if (w[ib] < w[ia]) std::swap(ia, ib);  // the same order on both faces of the edge
        const size_t a = size_t(w[ia]), b = size_t(w[ib]);
        const float s = aligned[ia] / (aligned[ia] - aligned[ib]);
        segment.node[found] = crossing_base + edge;
        segment.point[found] = position[a] + s * (position[b] - position[a]);
        const Vec3f n = (1.0f - s) * curvature.normals[a] + s * curvature.normals[b];
        segment.normal[found] = n.squaredNorm() > 0.0f ? Vec3f(n.normalized()) : N;
        strength += 0.5f * ((1.0f - s) * k[a] + s * k[b]);
        ++found;
      }
      if (found != 2 || segment.node[0] == segment.node[1] || strength < family.min_strength) continue;
      segment.edge_length = 0.0f;  // on the surface, not on its contour: no grazing ray to clear
      segments.push_back(segment);
    }
  }
  return chain_segments(segments);
}

}  // namespace limner
