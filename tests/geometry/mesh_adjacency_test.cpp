#include "geometry/mesh_adjacency.h"

#include "test_meshes.h"

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <set>

namespace limner {
namespace {

std::pair<int, int> ordered(int a, int b) { return {std::min(a, b), std::max(a, b)}; }

// Checks the invariants every adjacency must satisfy against a brute-force
// reading of the triangles.
void expect_consistent(const TriangleMesh& mesh, const MeshAdjacency& adjacency) {
  ASSERT_EQ(adjacency.vertex_count(), mesh.vertex_count());
  std::set<std::pair<int, int>> edges;
  for (const Vec3i& tri : mesh.triangles)
    for (int k = 0; k < 3; ++k)
      if (tri[k] != tri[(k + 1) % 3]) edges.insert(ordered(tri[k], tri[(k + 1) % 3]));
  ASSERT_EQ(adjacency.edges.size(), edges.size());
  size_t i = 0;
  for (const auto& [a, b] : edges) {  // std::set order = sorted by (v0, v1)
    EXPECT_EQ(adjacency.edges[i].v0, a);
    EXPECT_EQ(adjacency.edges[i].v1, b);
    ++i;
  }
  for (size_t v = 0; v < mesh.vertex_count(); ++v) {
    const auto ring = adjacency.one_ring(int(v));
    EXPECT_TRUE(std::is_sorted(ring.begin(), ring.end()));
    for (int w : ring) EXPECT_TRUE(edges.count(ordered(int(v), w)));
    const auto triangles = adjacency.triangles_of(int(v));
    EXPECT_TRUE(std::is_sorted(triangles.begin(), triangles.end()));
    for (int t : triangles) EXPECT_TRUE((mesh.triangles[t].array() == int(v)).any());
  }
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Vec3i& tri = mesh.triangles[t];
    for (int k = 0; k < 3; ++k) {
      const int e = adjacency.triangle_edges[t][k];
      if (tri[k] == tri[(k + 1) % 3]) {
        EXPECT_EQ(e, -1);
        continue;
      }
      ASSERT_GE(e, 0);
      EXPECT_EQ(ordered(tri[k], tri[(k + 1) % 3]), std::make_pair(adjacency.edges[e].v0, adjacency.edges[e].v1));
      const MeshEdge& edge = adjacency.edges[e];
      EXPECT_TRUE(edge.triangles[0] == int(t) || edge.triangles[1] == int(t) || edge.triangle_count > 2);
    }
  }
}

TEST(MeshAdjacency, IcosahedronIsClosedWithValenceFive) {
  const TriangleMesh mesh = test::icosahedron();
  const MeshAdjacency adjacency = build_adjacency(mesh);
  expect_consistent(mesh, adjacency);
  EXPECT_EQ(adjacency.edges.size(), 30u);
  for (int v = 0; v < 12; ++v) {
    EXPECT_EQ(adjacency.one_ring(v).size(), 5u);
    EXPECT_EQ(adjacency.triangles_of(v).size(), 5u);
    EXPECT_FALSE(adjacency.boundary_vertex[v]);
  }
  for (const MeshEdge& edge : adjacency.edges) {
    EXPECT_EQ(edge.triangle_count, 2);
    EXPECT_LT(edge.triangles[0], edge.triangles[1]);
  }
}

TEST(MeshAdjacency, TorusEulerCharacteristicIsZero) {
  const TriangleMesh mesh = test::torus(2.0, 0.5, 24, 12, {0.2f, true, 3});
  const MeshAdjacency adjacency = build_adjacency(mesh);
  expect_consistent(mesh, adjacency);
  EXPECT_EQ(int(mesh.vertex_count()) - int(adjacency.edges.size()) + int(mesh.triangle_count()), 0);
  int valence_sum = 0;
  for (size_t v = 0; v < mesh.vertex_count(); ++v) valence_sum += int(adjacency.one_ring(int(v)).size());
  EXPECT_EQ(valence_sum, 2 * int(adjacency.edges.size()));
}

TEST(MeshAdjacency, OpenCylinderHasTwoBoundaryRims) {
  const int nu = 16, nv = 5;
  const TriangleMesh mesh = test::cylinder(1.0, 2.0, nu, nv);
  const MeshAdjacency adjacency = build_adjacency(mesh);
  expect_consistent(mesh, adjacency);
  int boundary_edges = 0, boundary_vertices = 0;
  for (const MeshEdge& edge : adjacency.edges) boundary_edges += edge.is_boundary();
  for (size_t v = 0; v < mesh.vertex_count(); ++v) {
    boundary_vertices += adjacency.boundary_vertex[v];
    const bool on_rim = std::abs(std::abs(mesh.positions[v].z()) - 1.0f) < 1e-5f;
    EXPECT_EQ(bool(adjacency.boundary_vertex[v]), on_rim) << "vertex " << v;
  }
  EXPECT_EQ(boundary_edges, 2 * nu);
  EXPECT_EQ(boundary_vertices, 2 * nu);
}

TEST(MeshAdjacency, NonManifoldEdgeAndRepeatedIndices) {
  TriangleMesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {5, 5, 5}};
  mesh.triangles = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}, {2, 2, 4}};  // edge 0-1 used three times
  const MeshAdjacency adjacency = build_adjacency(mesh);
  expect_consistent(mesh, adjacency);
  const auto found = std::find_if(adjacency.edges.begin(), adjacency.edges.end(),
                                  [](const MeshEdge& e) { return e.v0 == 0 && e.v1 == 1; });
  ASSERT_NE(found, adjacency.edges.end());
  EXPECT_EQ(found->triangle_count, 3);
  EXPECT_TRUE(adjacency.non_manifold_vertex[0] && adjacency.non_manifold_vertex[1]);
  EXPECT_FALSE(adjacency.non_manifold_vertex[2]);
  // Vertex 2 of the triangle (2, 2, 4) is listed once, with no self-edge.
  EXPECT_EQ(adjacency.triangles_of(2).size(), 2u);
  for (int w : adjacency.one_ring(2)) EXPECT_NE(w, 2);
  // Vertex 5 is on no triangle.
  EXPECT_TRUE(adjacency.one_ring(5).empty());
  EXPECT_TRUE(adjacency.triangles_of(5).empty());
}

TEST(MeshAdjacency, ConnectedComponents) {
  TriangleMesh mesh = test::icosahedron();
  const TriangleMesh second = test::icosahedron();
  const int offset = int(mesh.positions.size());
  mesh.positions.push_back(Vec3f(9, 9, 9));  // isolated, between the two
  for (const Vec3f& p : second.positions) mesh.positions.push_back(p + Vec3f(3, 0, 0));
  for (const Vec3i& tri : second.triangles) mesh.triangles.push_back(tri + Vec3i::Constant(offset + 1));
  const MeshComponents components = connected_components(build_adjacency(mesh));
  EXPECT_EQ(components.count, 3);
  for (int v = 0; v < offset; ++v) EXPECT_EQ(components.component[v], 0);
  EXPECT_EQ(components.component[offset], 1);
  for (int v = offset + 1; v < int(mesh.positions.size()); ++v) EXPECT_EQ(components.component[v], 2);
}

TEST(MeshAdjacency, IndependentOfThreadCount) {
  const TriangleMesh mesh = test::torus(2.0, 0.5, 64, 32, {0.3f, true, 9});
  const MeshAdjacency parallel = build_adjacency(mesh);
  MeshAdjacency serial;
  tbb::task_arena one_thread(1);
  one_thread.execute([&] { serial = build_adjacency(mesh); });
  EXPECT_EQ(parallel.neighbors, serial.neighbors);
  EXPECT_EQ(parallel.vertex_triangles, serial.vertex_triangles);
  ASSERT_EQ(parallel.edges.size(), serial.edges.size());
  for (size_t e = 0; e < parallel.edges.size(); ++e) {
    EXPECT_EQ(parallel.edges[e].triangles[0], serial.edges[e].triangles[0]);
    EXPECT_EQ(parallel.edges[e].triangles[1], serial.edges[e].triangles[1]);
  }
  EXPECT_EQ(parallel.triangle_edges, serial.triangle_edges);
}

// The generators themselves: points on the surface, triangles outward.
TEST(TestMeshes, AreOnTheirSurfacesAndFaceOutward) {
  auto outward_fraction = [](const TriangleMesh& mesh, auto&& outward_at) {
    int outward = 0;
    for (const Vec3i& tri : mesh.triangles) {
      const Vec3f a = mesh.positions[tri[0]], b = mesh.positions[tri[1]], c = mesh.positions[tri[2]];
      outward += (b - a).cross(c - a).dot(outward_at(Vec3f((a + b + c) / 3.0f))) > 0.0f;
    }
    return double(outward) / double(mesh.triangles.size());
  };
  auto radial = [](const Vec3f& p) { return p; };
  for (const TriangleMesh& sphere : {test::icosphere(2.0, 3), test::icosphere(2.0, 3, 0.3f), test::uv_sphere(2.0, 24, 12),
                                     test::uv_sphere(2.0, 24, 12, {0.2f, true, 2})}) {
    EXPECT_EQ(outward_fraction(sphere, radial), 1.0);
    for (const Vec3f& p : sphere.positions) EXPECT_NEAR(p.norm(), 2.0f, 1e-5f);
  }
  const TriangleMesh torus = test::torus(2.0, 0.5, 32, 16, {0.3f, true, 4});
  EXPECT_EQ(outward_fraction(torus, [](const Vec3f& p) {
              const Vec3f centre = 2.0f * Vec3f(p.x(), p.y(), 0.0f).normalized();
              return Vec3f(p - centre);
            }), 1.0);
  for (const Vec3f& p : torus.positions)
    EXPECT_NEAR(std::hypot(std::hypot(p.x(), p.y()) - 2.0f, p.z()), 0.5f, 1e-5f);
  const TriangleMesh cylinder = test::cylinder(0.5, 2.0, 16, 4, {0.3f, true, 4});
  EXPECT_EQ(outward_fraction(cylinder, [](const Vec3f& p) { return Vec3f(p.x(), p.y(), 0.0f); }), 1.0);
  const TriangleMesh ellipsoid = test::ellipsoid(3.0, 2.0, 1.0, 2, 0.2f);
  for (const Vec3f& p : ellipsoid.positions)
    EXPECT_NEAR(p.x() * p.x() / 9.0f + p.y() * p.y() / 4.0f + p.z() * p.z(), 1.0f, 1e-5f);
}

}  // namespace
}  // namespace limner
