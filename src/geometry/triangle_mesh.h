// An indexed triangle mesh: what loaders and built-in primitives produce and
// what the renderer and the looks consume.
#pragma once

#include "core/error.h"
#include "core/math.h"

#include <cstdint>
#include <string>
#include <vector>

namespace limner {

struct TriangleMesh {
  std::string name;
  std::vector<Vec3f> positions;
  std::vector<Vec3i> triangles;  // counter-clockwise seen from outside (right-handed, glTF)
  std::vector<Vec3f> normals;    // per vertex, unit length; empty = compute from faces
  std::vector<Vec2f> uvs;        // per vertex; empty = the mesh has no texture coordinates
  std::vector<Vec2f> uvs1;       // a second set (glTF TEXCOORD_1) a material may use; usually empty
  std::vector<Vec4f> colors;     // per vertex linear RGBA (glTF COLOR_0, PLY/OBJ vertex colours); usually empty

  size_t vertex_count() const { return positions.size(); }
  size_t triangle_count() const { return triangles.size(); }
  bool has_normals() const { return !normals.empty(); }
  bool has_uvs() const { return !uvs.empty(); }

  // Axis-aligned bounds of the positions.
  void bounds(Vec3f& lower, Vec3f& upper) const;
};

// Throws a BadInput error at `where` for a mesh that cannot be rendered:
// no triangles, an index out of range, a NaN or infinite coordinate, array
// sizes that disagree, or every triangle degenerate (zero area).
void validate_mesh(const TriangleMesh& mesh, const SourceLocation& where);

// Area-weighted vertex normals from the faces (overwrites `normals`).
void compute_vertex_normals(TriangleMesh& mesh);

}  // namespace limner
