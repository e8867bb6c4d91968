#include "lines/suggestive_contours.h"

#include "lines/segment_chaining.h"
#include "lines/triangle_gradient.h"

namespace limner {

namespace {

Vec3f toward_eye(const LineView& view, const Vec3f& p) {
  return view.orthographic ? Vec3f(-view.direction) : Vec3f(view.eye - p);
}

// κ_r = k1 cos²φ + k2 sin²φ, φ the angle from d1 to w (Euler's formula).
float radial_curvature(const CurvatureField& field, size_t v, const Vec3f& view_vector) {
  const Vec3f& n = field.normals[v];
  const Vec3f w = view_vector - view_vector.dot(n) * n;
  if (!(w.squaredNorm() > 1e-12f * view_vector.squaredNorm())) return field.mean(v);  // looking straight down n
  const float c = w.dot(field.d1[v]), s = w.dot(field.d2[v]);
  return (field.k1[v] * c * c + field.k2[v] * s * s) / (c * c + s * s);
}

}  // namespace

CurvatureField welded_curvature(const TriangleMesh& mesh, const FeatureEdges& edges) {
  TriangleMesh welded;
  welded.positions.resize(size_t(edges.welded_count));
  for (size_t v = 0; v < mesh.vertex_count(); ++v) welded.positions[size_t(edges.welded[v])] = mesh.positions[v];
  if (mesh.has_normals()) {
    welded.normals.assign(size_t(edges.welded_count), Vec3f::Zero());
    for (size_t v = 0; v < mesh.vertex_count(); ++v) welded.normals[size_t(edges.welded[v])] += mesh.normals[v];
  }
  for (const Vec3i& t : mesh.triangles) {
    const Vec3i w(edges.welded[t[0]], edges.welded[t[1]], edges.welded[t[2]]);
    if (w[0] != w[1] && w[1] != w[2] && w[2] != w[0]) welded.triangles.push_back(w);
  }
  if (welded.triangles.empty()) {
    CurvatureField flat;
    flat.k1.assign(welded.positions.size(), 0.0f);
    flat.k2 = flat.k1;
    flat.d1.assign(welded.positions.size(), Vec3f::UnitX());
    flat.d2.assign(welded.positions.size(), Vec3f::UnitY());
    flat.normals.assign(welded.positions.size(), Vec3f::UnitZ());
    return flat;
  }
  if (mesh.has_normals())
    for (Vec3f& n : welded.normals) n = n.squaredNorm() > 0.0f ? Vec3f(n.normalized()) : Vec3f::UnitZ();
  return estimate_curvature(welded);
}

std::vector<LineChain> extract_suggestive_contours(const TriangleMesh& mesh, const FeatureEdges& edges,
                                                   const CurvatureField& curvature, const LineView& view,
                                                   float min_derivative) {
  const size_t count = size_t(edges.welded_count);
  std::vector<Vec3f> position(count);
  for (size_t v = 0; v < mesh.vertex_count(); ++v) position[size_t(edges.welded[v])] = mesh.positions[v];
  std::vector<float> kr(count);
  std::vector<uint8_t> front(count);
  for (size_t v = 0; v < count; ++v) {
    const Vec3f view_vector = toward_eye(view, position[v]);
    kr[v] = radial_curvature(curvature, v, view_vector);
    front[v] = curvature.normals[v].dot(view_vector) > 0.0f;
  }
  std::vector<LineSegment> segments;
  const int64_t crossing_base = edges.welded_count;
  for (size_t t = 0; t < mesh.triangle_count(); ++t) {
    const Vec3i& tri = mesh.triangles[t];
    const int w[3] = {edges.welded[tri[0]], edges.welded[tri[1]], edges.welded[tri[2]]};
    if (!front[size_t(w[0])] || !front[size_t(w[1])] || !front[size_t(w[2])]) continue;
    const bool positive[3] = {kr[size_t(w[0])] >= 0.0f, kr[size_t(w[1])] >= 0.0f, kr[size_t(w[2])] >= 0.0f};
    if (positive[0] == positive[1] && positive[1] == positive[2]) continue;
    // ∇κ_r of the linear interpolant.
    Vec3f gradient, N;
    if (!triangle_gradient(position[size_t(w[0])], position[size_t(w[1])], position[size_t(w[2])], kr[size_t(w[0])],
                           kr[size_t(w[1])], kr[size_t(w[2])], gradient, N))
      continue;
    LineSegment segment{};
    segment.type = LineType::Suggestive;
    int found = 0;
    for (int k = 0; k < 3 && found < 2; ++k) {
      if (positive[k] == positive[(k + 1) % 3]) continue;
      const int edge = edges.triangle_edges[3 * t + size_t(k)];
      if (edge < 0) continue;
      int a = w[k], b = w[(k + 1) % 3];
      if (b < a) std::swap(a, b);  // the same order on both faces of the edge
      const float s = kr[size_t(a)] / (kr[size_t(a)] - kr[size_t(b)]);
      segment.node[found] = crossing_base + edge;
      segment.point[found] = position[size_t(a)] + s * (position[size_t(b)] - position[size_t(a)]);
      const Vec3f n = (1.0f - s) * curvature.normals[size_t(a)] + s * curvature.normals[size_t(b)];
      segment.normal[found] = n.squaredNorm() > 0.0f ? Vec3f(n.normalized()) : N;
      ++found;
    }
    if (found != 2 || segment.node[0] == segment.node[1]) continue;
    // D_w κ_r > 0 (and above the threshold) at the segment's middle.
    const Vec3f middle = 0.5f * (segment.point[0] + segment.point[1]);
    const Vec3f n = (segment.normal[0] + segment.normal[1]).normalized();
    const Vec3f view_vector = toward_eye(view, middle);
    const Vec3f w_vector = view_vector - view_vector.dot(n) * n;
    if (!(w_vector.squaredNorm() > 0.0f)) continue;
    if (!(gradient.dot(w_vector.normalized()) > min_derivative)) continue;
    segment.edge_length = 0.0f;  // on the front-facing surface: no grazing ray to clear
    segments.push_back(segment);
  }
  return chain_segments(segments);
}

}  // namespace limner
