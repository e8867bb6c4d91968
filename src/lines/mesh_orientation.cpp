#include "lines/mesh_orientation.h"

#include <algorithm>

namespace limner {

bool is_inside_out(const TriangleMesh& mesh, const FeatureEdges& edges) {
  if (mesh.triangles.empty()) return false;
  if (std::any_of(edges.edges.begin(), edges.edges.end(), [](const FeatureEdge& e) { return e.border; })) return false;
  // Six times the signed volume, about the first vertex (so far meshes keep their precision).
  const Vec3f origin = mesh.positions[size_t(mesh.triangles.front()[0])];
  double volume = 0.0;
  for (const Vec3i& t : mesh.triangles) {
    const Vec3f a = mesh.positions[size_t(t[0])] - origin, b = mesh.positions[size_t(t[1])] - origin,
                c = mesh.positions[size_t(t[2])] - origin;
    volume += double(a.dot(b.cross(c)));
  }
  return volume < 0.0;
}

TriangleMesh turned_outward(const TriangleMesh& mesh) {
  TriangleMesh turned = mesh;
  for (Vec3i& t : turned.triangles) std::swap(t[1], t[2]);
  for (Vec3f& n : turned.normals) n = -n;
  return turned;
}

}  // namespace limner
