#include "lines/intersection_lines.h"

#include "lines/segment_chaining.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

namespace limner {

namespace {

// A crossing pair of triangles, the lower object first.
using PairKey = std::array<int, 4>;  // object, triangle, object, triangle

struct PairPierce {
  PairKey pair;
  int pierce;
};

// Signed distances of a and b from the plane of `mesh`'s triangle placed by `to_world`; false if degenerate.
bool plane_distances(const TriangleMesh& mesh, const Mat4f& to_world, int triangle, const Vec3f& a, const Vec3f& b,
                     float& da, float& db) {
  const Vec3i& corners = mesh.triangles[size_t(triangle)];
  Vec3f p[3];
  for (int k = 0; k < 3; ++k) p[k] = transform_point(to_world, mesh.positions[size_t(corners[k])]);
  const Vec3f normal = (p[1] - p[0]).cross(p[2] - p[0]);
  const float length = normal.norm();
  if (!(length > 0.0f)) return false;
  da = normal.dot(a - p[0]) / length;
  db = normal.dot(b - p[0]) / length;
  return true;
}

}  // namespace

bool segment_crosses_surface(const PlacedEdges& other, int triangle, const Vec2f& barycentric, const Vec3f& a,
                             const Vec3f& b, float tolerance) {
  if (!other.mesh) return true;
  float da = 0.0f, db = 0.0f;
  if (!plane_distances(*other.mesh, other.object_to_world, triangle, a, b, da, db)) return false;
  if (!((da < -tolerance && db > tolerance) || (da > tolerance && db < -tolerance))) return false;
  if (!other.edges) return true;
  // Side k runs from corner k to corner k + 1; on it the barycentric weight of the third corner is 0.
  const float u = barycentric.x(), v = barycentric.y();
  const float opposite[3] = {v, 1.0f - u - v, u};
  constexpr float kOnEdge = 1e-4f;
  for (int side = 0; side < 3; ++side) {
    if (opposite[side] > kOnEdge) continue;
    const size_t corner = size_t(3 * triangle + side);
    if (corner >= other.edges->triangle_edges.size()) continue;
    const FeatureEdge& edge = other.edges->edges[size_t(other.edges->triangle_edges[corner])];
    const int beyond = edge.corner0 / 3 == triangle ? edge.corner1 : edge.corner0;
    if (beyond < 0) continue;
    float ea = 0.0f, eb = 0.0f;
    if (plane_distances(*other.mesh, other.object_to_world, beyond / 3, a, b, ea, eb) &&
        std::abs(ea) <= tolerance && std::abs(eb) <= tolerance)
      return false;  // along the neighbouring face: touching it, not crossing
  }
  return true;
}

std::vector<IntersectionChain> extract_intersection_lines(const std::vector<PlacedEdges>& objects,
                                                          const std::vector<bool>& draws, const SegmentHits& hits,
                                                          const std::function<Vec3f(const Vec3f&)>& toward_eye) {
  std::vector<IntersectionChain> result;
  if (objects.size() < 2 || std::none_of(draws.begin(), draws.end(), [](bool b) { return b; })) return result;
  std::vector<Vec3f> pierces;
  std::vector<float> pierce_edge_length;
  std::vector<PairPierce> pairs;
  std::vector<SegmentHit> found;
  for (int i = 0; i < int(objects.size()); ++i) {
    const PlacedEdges& object = objects[size_t(i)];
    if (!object.mesh || !object.edges) continue;
    for (size_t e = 0; e < object.edges->edges.size(); ++e) {
      const FeatureEdge& edge = object.edges->edges[e];
      // A border another object shares touches it all along: no crossing there.
      if (object.shared && !object.shared->empty() && (*object.shared)[e] >= 0) continue;
      const Vec3i& tri = object.mesh->triangles[size_t(edge.corner0 / 3)];
      const int side = edge.corner0 % 3;
      const Vec3f a = transform_point(object.object_to_world, object.mesh->positions[size_t(tri[side])]);
      const Vec3f b = transform_point(object.object_to_world, object.mesh->positions[size_t(tri[(side + 1) % 3])]);
      found.clear();
      hits(i, a, b, found);
      for (const SegmentHit& hit : found) {
        if (hit.object == i || !(draws[size_t(i)] || draws[size_t(hit.object)])) continue;
        const int pierce = int(pierces.size());
        pierces.push_back(hit.point);
        pierce_edge_length.push_back((b - a).norm());
        for (const int corner : {edge.corner0, edge.corner1}) {
          if (corner < 0) continue;
          const PairKey key = i < hit.object ? PairKey{i, corner / 3, hit.object, hit.triangle}
                                             : PairKey{hit.object, hit.triangle, i, corner / 3};
          pairs.push_back({key, pierce});
        }
      }
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const PairPierce& x, const PairPierce& y) {
    return x.pair != y.pair ? x.pair < y.pair : x.pierce < y.pierce;
  });
  // Per pair of objects, the segments of the triangle pairs with two pierce points.
  std::map<std::pair<int, int>, std::vector<LineSegment>> segments;
  for (size_t k = 0; k < pairs.size();) {
    size_t end = k;
    while (end < pairs.size() && pairs[end].pair == pairs[k].pair) ++end;
    if (end - k == 2) {
      LineSegment segment{};
      segment.type = LineType::Intersection;
      for (int e = 0; e < 2; ++e) {
        const int pierce = pairs[k + size_t(e)].pierce;
        segment.node[e] = pierce;
        segment.point[e] = pierces[size_t(pierce)];
        segment.normal[e] = toward_eye(pierces[size_t(pierce)]);
        segment.edge_length = std::max(segment.edge_length, pierce_edge_length[size_t(pierce)]);
      }
      segments[{pairs[k].pair[0], pairs[k].pair[2]}].push_back(segment);
    }
    k = end;
  }
  for (const auto& [objects_pair, of_pair] : segments) {
    // A pair of triangles whose curve passes exactly through an edge of one of
    // them loses its segment: ends closer than a typical mesh edge are joined.
    double mean_edge = 0.0;
    for (const LineSegment& segment : of_pair) mean_edge += segment.edge_length / double(of_pair.size());
    std::vector<LineChain> chains = chain_segments(of_pair);
    join_chain_ends(chains, float(mean_edge));
    for (LineChain& chain : chains) result.push_back({objects_pair.first, objects_pair.second, std::move(chain)});
  }
  return result;
}

}  // namespace limner
