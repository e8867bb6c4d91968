#include "geometry/triangle_mesh.h"

#include <cmath>

namespace limner {

void TriangleMesh::bounds(Vec3f& lower, Vec3f& upper) const {
  lower = Vec3f::Constant(std::numeric_limits<float>::infinity());
  upper = -lower;
  for (const Vec3f& p : positions) {
    lower = lower.cwiseMin(p);
    upper = upper.cwiseMax(p);
  }
}

void validate_mesh(const TriangleMesh& mesh, const SourceLocation& where) {
  const std::string label = mesh.name.empty() ? std::string("mesh") : "mesh '" + mesh.name + "'";
  if (mesh.positions.empty() || mesh.triangles.empty())
    throw_input_error(where, label + " has no triangles");
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    if (!mesh.positions[i].allFinite())
      throw_input_error(where, label + " has a non-finite coordinate at vertex " + std::to_string(i));
  }
  if (!mesh.normals.empty() && mesh.normals.size() != mesh.positions.size())
    throw_input_error(where, label + " has " + std::to_string(mesh.normals.size()) + " normals for " +
                                 std::to_string(mesh.positions.size()) + " vertices");
  if (!mesh.uvs.empty() && mesh.uvs.size() != mesh.positions.size())
    throw_input_error(where, label + " has " + std::to_string(mesh.uvs.size()) + " texture coordinates for " +
                                 std::to_string(mesh.positions.size()) + " vertices");
  if (!mesh.uvs1.empty() && mesh.uvs1.size() != mesh.positions.size())
    throw_input_error(where, label + " has " + std::to_string(mesh.uvs1.size()) + " second texture coordinates for " +
                                 std::to_string(mesh.positions.size()) + " vertices");
  if (!mesh.colors.empty() && mesh.colors.size() != mesh.positions.size())
    throw_input_error(where, label + " has " + std::to_string(mesh.colors.size()) + " vertex colours for " +
                                 std::to_string(mesh.positions.size()) + " vertices");
  for (const Vec4f& color : mesh.colors)
    if (!color.allFinite()) throw_input_error(where, label + " has a non-finite vertex colour");
  const int vertex_count = int(mesh.positions.size());
  size_t degenerate = 0;
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Vec3i& tri = mesh.triangles[t];
    for (int k = 0; k < 3; ++k) {
      if (tri[k] < 0 || tri[k] >= vertex_count)
        throw_input_error(where, label + ": triangle " + std::to_string(t) + " refers to vertex " +
                                     std::to_string(tri[k]) + " of " + std::to_string(vertex_count));
    }
    const Vec3f e1 = mesh.positions[tri[1]] - mesh.positions[tri[0]];
    const Vec3f e2 = mesh.positions[tri[2]] - mesh.positions[tri[0]];
    if (!(e1.cross(e2).norm() > 0.0f)) ++degenerate;
  }
  if (degenerate == mesh.triangles.size())
    throw_input_error(where, label + " is degenerate: every triangle has zero area");
  for (const Vec3f& n : mesh.normals) {
    if (!n.allFinite()) throw_input_error(where, label + " has a non-finite normal");
  }
  for (const Vec2f& uv : mesh.uvs) {
    if (!uv.allFinite()) throw_input_error(where, label + " has a non-finite texture coordinate");
  }
}

void compute_vertex_normals(TriangleMesh& mesh) {
  mesh.normals.assign(mesh.positions.size(), Vec3f::Zero());
  for (const Vec3i& tri : mesh.triangles) {
    const Vec3f e1 = mesh.positions[tri[1]] - mesh.positions[tri[0]];
    const Vec3f e2 = mesh.positions[tri[2]] - mesh.positions[tri[0]];
    const Vec3f area_normal = e1.cross(e2);  // length = twice the area: area weighting
    for (int k = 0; k < 3; ++k) mesh.normals[tri[k]] += area_normal;
  }
  for (Vec3f& n : mesh.normals) {
    const float length = n.norm();
    n = length > 0.0f ? Vec3f(n / length) : Vec3f(0.0f, 1.0f, 0.0f);
  }
}

}  // namespace limner
