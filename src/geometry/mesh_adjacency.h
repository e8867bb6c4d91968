// Vertex one-rings, vertex → triangle incidence and the edge list of a
// triangle mesh, stored as flat arrays (compressed rows) so that a
// million-triangle mesh costs a few arrays rather than millions of vectors.
//
// Every list is sorted by index, so results built on top of it do not depend
// on the order in which threads ran.
#pragma once

#include "geometry/triangle_mesh.h"

#include <cstdint>
#include <span>
#include <vector>

namespace limner {

struct MeshEdge {
  int v0 = -1, v1 = -1;          // v0 < v1
  int triangles[2] = {-1, -1};   // the first two triangles using the edge (ascending); -1 = none
  int triangle_count = 0;        // 1 = boundary edge, 2 = interior, > 2 = non-manifold
  bool is_boundary() const { return triangle_count == 1; }
};

struct MeshAdjacency {
  // One-ring of vertex v: vertices sharing an edge with it, ascending
  // (not in cyclic order): neighbors[neighbor_offsets[v] .. neighbor_offsets[v + 1]).
  std::vector<int> neighbor_offsets;  // vertex_count + 1 entries
  std::vector<int> neighbors;

  // Triangles using vertex v, ascending.
  std::vector<int> vertex_triangle_offsets;  // vertex_count + 1 entries
  std::vector<int> vertex_triangles;

  // Every undirected edge once, sorted by (v0, v1).
  std::vector<MeshEdge> edges;
  // Edge index of triangle t's side k, the side from corner k to corner (k + 1) % 3.
  std::vector<Vec3i> triangle_edges;

  // A vertex is on a boundary when one of its edges has one triangle, and
  // non-manifold when one of its edges has more than two.
  std::vector<uint8_t> boundary_vertex;
  std::vector<uint8_t> non_manifold_vertex;

  size_t vertex_count() const { return neighbor_offsets.empty() ? 0 : neighbor_offsets.size() - 1; }

  std::span<const int> one_ring(int v) const {
    return {neighbors.data() + neighbor_offsets[v], size_t(neighbor_offsets[v + 1] - neighbor_offsets[v])};
  }
  std::span<const int> triangles_of(int v) const {
    return {vertex_triangles.data() + vertex_triangle_offsets[v],
            size_t(vertex_triangle_offsets[v + 1] - vertex_triangle_offsets[v])};
  }
};

// Builds the adjacency of `mesh`. Triangles that repeat a vertex index
// contribute no edge between the repeated index and itself. Indices are not
// range-checked here: call validate_mesh first for untrusted meshes.
MeshAdjacency build_adjacency(const TriangleMesh& mesh);

// Connected components over the edges: component[v] in [0, count), numbered
// in order of each component's lowest vertex index. Isolated vertices are
// components of their own.
struct MeshComponents {
  std::vector<int> component;
  int count = 0;
};
MeshComponents connected_components(const MeshAdjacency& adjacency);

}  // namespace limner
