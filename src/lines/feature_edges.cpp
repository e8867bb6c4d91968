#include "lines/feature_edges.h"

#include <algorithm>
#include <cstring>
#include <unordered_map>

namespace limner {

namespace {

struct PositionKey {
  uint32_t bits[3];
  bool operator==(const PositionKey& other) const { return std::memcmp(bits, other.bits, sizeof bits) == 0; }
};

struct PositionHash {
  size_t operator()(const PositionKey& key) const {
    uint64_t h = 1469598103934665603ull;
    for (uint32_t b : key.bits) h = (h ^ b) * 1099511628211ull;
    return size_t(h);
  }
};

PositionKey key_of(const Vec3f& p) {
  PositionKey key;
  for (int k = 0; k < 3; ++k) {
    const float value = p[k] == 0.0f ? 0.0f : p[k];  // −0 and +0 weld
    std::memcpy(&key.bits[k], &value, sizeof(float));
  }
  return key;
}

// Split normals make a hard edge even where the faces are nearly coplanar
// (glTF and OBJ write hard edges that way); a UV seam alone does not.
bool normals_differ(const TriangleMesh& mesh, int a, int b) {
  if (!mesh.has_normals() || a == b) return false;
  return mesh.normals[a].dot(mesh.normals[b]) < 0.9995f;
}

}  // namespace

FeatureEdges build_feature_edges(const TriangleMesh& mesh, float crease_angle_degrees) {
  FeatureEdges result;
  const int vertex_count = int(mesh.vertex_count());
  result.welded.resize(vertex_count);
  std::unordered_map<PositionKey, int, PositionHash> ids;
  ids.reserve(size_t(vertex_count));
  for (int v = 0; v < vertex_count; ++v)
    result.welded[v] = ids.emplace(key_of(mesh.positions[v]), int(ids.size())).first->second;
  result.welded_count = int(ids.size());

  const int triangle_count = int(mesh.triangle_count());
  result.face_normals.resize(triangle_count);
  for (int t = 0; t < triangle_count; ++t) {
    const Vec3i& tri = mesh.triangles[t];
    const Vec3f n = (mesh.positions[tri[1]] - mesh.positions[tri[0]]).cross(mesh.positions[tri[2]] - mesh.positions[tri[0]]);
    result.face_normals[t] = n.squaredNorm() > 0.0f ? Vec3f(n.normalized()) : Vec3f::Zero();
  }

  // Every triangle side keyed by its welded end points, sorted: equal keys are one edge.
  struct Side {
    uint64_t key;
    int corner;
  };
  std::vector<Side> sides;
  sides.reserve(size_t(triangle_count) * 3);
  for (int t = 0; t < triangle_count; ++t)
    for (int k = 0; k < 3; ++k) {
      const int a = result.welded[mesh.triangles[t][k]], b = result.welded[mesh.triangles[t][(k + 1) % 3]];
      if (a == b) continue;
      sides.push_back({(uint64_t(std::min(a, b)) << 32) | uint32_t(std::max(a, b)), 3 * t + k});
    }
  std::sort(sides.begin(), sides.end(), [](const Side& x, const Side& y) {
    return x.key != y.key ? x.key < y.key : x.corner < y.corner;
  });

  const float cos_crease = std::cos(radians(crease_angle_degrees));
  result.triangle_edges.assign(size_t(triangle_count) * 3, -1);
  for (size_t i = 0; i < sides.size();) {
    size_t j = i;
    while (j < sides.size() && sides[j].key == sides[i].key) ++j;
    FeatureEdge edge;
    edge.v0 = int(sides[i].key >> 32);
    edge.v1 = int(sides[i].key & 0xffffffffu);
    edge.corner0 = sides[i].corner;
    const int faces = int(j - i);
    if (faces == 1) {
      edge.border = true;
    } else {
      edge.corner1 = sides[i + 1].corner;
      const int t0 = edge.corner0 / 3, t1 = edge.corner1 / 3;
      const Vec3f& n0 = result.face_normals[t0];
      const Vec3f& n1 = result.face_normals[t1];
      // The two faces' mesh vertices at each welded end point.
      auto vertex_at = [&](int corner, int welded_id) {
        const Vec3i& tri = mesh.triangles[corner / 3];
        for (int k = 0; k < 3; ++k)
          if (result.welded[tri[k]] == welded_id) return tri[k];
        return tri[0];
      };
      const bool split = normals_differ(mesh, vertex_at(edge.corner0, edge.v0), vertex_at(edge.corner1, edge.v0)) ||
                         normals_differ(mesh, vertex_at(edge.corner0, edge.v1), vertex_at(edge.corner1, edge.v1));
      const bool dihedral = n0.dot(n1) < cos_crease;
      edge.crease = faces > 2 || dihedral || split;
      edge.smooth = !edge.crease && mesh.has_normals();
    }
    const int index = int(result.edges.size());
    for (size_t s = i; s < j; ++s) result.triangle_edges[size_t(sides[s].corner)] = index;
    result.edges.push_back(edge);
    i = j;
  }
  return result;
}

}  // namespace limner
