#include "geometry/mesh_content.h"

namespace limner {

ContentKey mesh_content_key(const TriangleMesh& mesh) {
  ContentHasher hasher;
  hasher.add_array(mesh.positions.data(), mesh.positions.size())
      .add_array(mesh.triangles.data(), mesh.triangles.size())
      .add_array(mesh.normals.data(), mesh.normals.size())
      .add_array(mesh.uvs.data(), mesh.uvs.size())
      .add_array(mesh.uvs1.data(), mesh.uvs1.size())
      .add_array(mesh.colors.data(), mesh.colors.size());
  return hasher.key();
}

size_t mesh_bytes(const TriangleMesh& mesh) {
  return mesh.positions.size() * sizeof(Vec3f) + mesh.triangles.size() * sizeof(Vec3i) +
         mesh.normals.size() * sizeof(Vec3f) + (mesh.uvs.size() + mesh.uvs1.size()) * sizeof(Vec2f) +
         mesh.colors.size() * sizeof(Vec4f);
}

}  // namespace limner
