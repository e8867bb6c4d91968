#include "geometry/loop_subdivision.h"

#include "geometry/mesh_adjacency.h"
#include "test_meshes.h"

#include <gtest/gtest.h>

#include <tbb/task_arena.h>

#include <cmath>

namespace limner {
namespace {

// Loop's limit position of a vertex of valence n from its one-ring
// (Loop 1987; e.g. Hoppe et al. 1994, eq. for the limit mask):
// v∞ = (1 − nγ)·v + γ·Σ v_j, γ = 1 / (n + 3 / (8β)),
// β = (5/8 − (3/8 + cos(2π/n)/4)²) / n.
Vec3d loop_limit_position(const TriangleMesh& mesh, const MeshAdjacency& adjacency, int v) {
  const auto ring = adjacency.one_ring(v);
  const double n = double(ring.size());
  const double c = 3.0 / 8.0 + std::cos(2.0 * std::numbers::pi / n) / 4.0;
  const double beta = (5.0 / 8.0 - c * c) / n;
  const double gamma = 1.0 / (n + 3.0 / (8.0 * beta));
  Vec3d sum = Vec3d::Zero();
  for (int w : ring) sum += mesh.positions[w].cast<double>();
  return (1.0 - n * gamma) * mesh.positions[v].cast<double>() + gamma * sum;
}

TEST(LoopSubdivision, CountsPerLevel) {
  // A closed triangle mesh: V' = V + E, F' = 4F, E' = 2E + 3F.
  const TriangleMesh icosahedron = test::icosahedron();
  long vertices = 12, edges = 30, faces = 20;
  for (int level = 1; level <= 4; ++level) {
    vertices += edges;
    edges = 2 * edges + 3 * faces;
    faces *= 4;
    const TriangleMesh refined = loop_subdivide(icosahedron, level);
    EXPECT_EQ(long(refined.vertex_count()), vertices) << "level " << level;
    EXPECT_EQ(long(refined.triangle_count()), faces) << "level " << level;
    EXPECT_EQ(long(build_adjacency(refined).edges.size()), edges) << "level " << level;
    EXPECT_EQ(refined.normals.size(), refined.positions.size());
  }
  const TriangleMesh cylinder = test::cylinder(1.0, 2.0, 12, 3);
  EXPECT_EQ(loop_subdivide(cylinder, 2).triangle_count(), 16 * cylinder.triangle_count());
}

TEST(LoopSubdivision, LevelZeroIsACopyWithNormals) {
  const TriangleMesh mesh = test::icosphere(1.0, 1);
  const TriangleMesh copy = loop_subdivide(mesh, 0);
  EXPECT_EQ(copy.positions, mesh.positions);
  EXPECT_EQ(copy.triangles, mesh.triangles);
  ASSERT_EQ(copy.normals.size(), mesh.positions.size());
  for (size_t v = 0; v < copy.vertex_count(); ++v) EXPECT_GT(copy.normals[v].dot(mesh.positions[v]), 0.9f);
}

TEST(LoopSubdivision, InputVerticesGoToLoopsLimitPositions) {
  // The first vertex_count() refined vertices are the limits of the input
  // vertices, given by Loop's limit mask on the input's one-rings — at every level.
  for (const TriangleMesh& mesh : {test::icosahedron(), test::icosphere(1.0, 2, 0.3f), test::uv_sphere(1.0, 10, 7),
                                   test::torus(2.0, 0.7, 12, 7, {0.3f, true, 5})}) {
    const MeshAdjacency adjacency = build_adjacency(mesh);
    for (int level = 1; level <= 3; ++level) {
      const TriangleMesh refined = loop_subdivide(mesh, level);
      for (int v = 0; v < int(mesh.vertex_count()); ++v) {
        const Vec3d expected = loop_limit_position(mesh, adjacency, v);
        EXPECT_LT((refined.positions[v].cast<double>() - expected).norm(), 2e-6) << "vertex " << v << " level " << level;
      }
    }
  }
}

TEST(LoopSubdivision, IcosahedronLimitIsNearlyASphere) {
  // Loop's limit of the unit icosahedron: its vertices go to radius
  // 0.70781 (limit mask above, n = 5); the whole surface stays within 1.5% of it.
  const TriangleMesh refined = loop_subdivide(test::icosahedron(), 4);
  for (size_t v = 0; v < refined.vertex_count(); ++v) {
    const Vec3f p = refined.positions[v];
    EXPECT_NEAR(p.norm(), 0.70781f, 0.015f * 0.70781f);
    EXPECT_NEAR(refined.normals[v].norm(), 1.0f, 1e-5f);
    EXPECT_GT(refined.normals[v].dot(p.normalized()), 0.995f) << "normal not radial at " << v;
  }
  // A denser control mesh on the unit sphere has a limit within 1% of it,
  // and inside it (the limit lies in the convex hull of the control points).
  const TriangleMesh dense = loop_subdivide(test::icosphere(1.0, 3), 2);
  for (const Vec3f& p : dense.positions) {
    EXPECT_GT(p.norm(), 0.99f);
    EXPECT_LE(p.norm(), 1.0f + 1e-6f);
  }
}

TEST(LoopSubdivision, NormalsAreTheLimitSurfaceNormals) {
  // At level 4 the refined triangles are small, so the area-weighted face
  // normals approximate the limit normals closely.
  const TriangleMesh refined = loop_subdivide(test::torus(2.0, 0.5, 12, 6, {0.3f, true, 2}), 4);
  TriangleMesh from_faces = refined;
  compute_vertex_normals(from_faces);
  for (size_t v = 0; v < refined.vertex_count(); ++v)
    EXPECT_GT(refined.normals[v].dot(from_faces.normals[v]), 0.995f) << "vertex " << v;
}

TEST(LoopSubdivision, FlippedWindingFlipsNormals) {
  const TriangleMesh refined = loop_subdivide(test::flipped(test::icosphere(1.0, 1)), 2);
  for (size_t v = 0; v < refined.vertex_count(); ++v)
    EXPECT_LT(refined.normals[v].dot(refined.positions[v].normalized()), -0.99f);
}

TEST(LoopSubdivision, BoundariesStaySharpAndPlanar) {
  // Edge-only boundary interpolation: the open cylinder's rims are the cubic
  // B-splines of the rim polygons — they stay in the planes z = ±1.
  const int nu = 16;
  const TriangleMesh cylinder = test::cylinder(1.0, 2.0, nu, 4);
  const int level = 3;
  const TriangleMesh refined = loop_subdivide(cylinder, level);
  const MeshAdjacency adjacency = build_adjacency(refined);
  int rim_vertices = 0;
  for (size_t v = 0; v < refined.vertex_count(); ++v) {
    if (!adjacency.boundary_vertex[v]) continue;
    ++rim_vertices;
    EXPECT_NEAR(std::abs(refined.positions[v].z()), 1.0f, 1e-5f);
  }
  EXPECT_EQ(rim_vertices, 2 * nu << level);
}

TEST(LoopSubdivision, UvsFollowTheLimitLikePositions) {
  // UVs equal to (x, y) on a plane are a linear function of position, and
  // Loop's limit (inside and along the sharp boundary) preserves linear
  // functions: the refined UVs equal the refined (x, y).
  TriangleMesh plane = test::height_field(1.0, 6, [](double, double) { return 0.0; });
  plane.uvs.clear();
  for (const Vec3f& p : plane.positions) plane.uvs.push_back(Vec2f(p.x(), p.y()));
  const TriangleMesh refined = loop_subdivide(plane, 2);
  ASSERT_EQ(refined.uvs.size(), refined.vertex_count());
  for (size_t v = 0; v < refined.vertex_count(); ++v) {
    EXPECT_NEAR(refined.uvs[v].x(), refined.positions[v].x(), 1e-5f);
    EXPECT_NEAR(refined.uvs[v].y(), refined.positions[v].y(), 1e-5f);
    EXPECT_NEAR(refined.positions[v].z(), 0.0f, 1e-6f);
    EXPECT_NEAR(refined.normals[v].z(), 1.0f, 1e-5f);
  }
}

TEST(LoopSubdivision, EveryAttributeFollowsTheLimitForAnyThreadCount) {
  // The primvars go through the levels side by side (one task each): with
  // both UV sets and the colours linear in position they all come out as the
  // refined positions say, and the same bytes for 1, 2 and 8 threads.
  TriangleMesh plane = test::height_field(1.0, 6, [](double, double) { return 0.0; });
  plane.uvs.clear();
  for (const Vec3f& p : plane.positions) {
    plane.uvs.push_back(Vec2f(p.x(), p.y()));
    plane.uvs1.push_back(Vec2f(p.y(), 2.0f * p.x()));
    plane.colors.push_back(Vec4f(p.x(), p.y(), p.x() + p.y(), 1.0f));
  }
  std::vector<TriangleMesh> refined;
  for (int threads : {1, 2, 8}) {
    tbb::task_arena arena(threads);
    arena.execute([&] { refined.push_back(loop_subdivide(plane, 3)); });
  }
  const TriangleMesh& mesh = refined[0];
  ASSERT_EQ(mesh.uvs1.size(), mesh.vertex_count());
  ASSERT_EQ(mesh.colors.size(), mesh.vertex_count());
  for (size_t v = 0; v < mesh.vertex_count(); ++v) {
    const Vec3f& p = mesh.positions[v];
    EXPECT_NEAR(mesh.uvs1[v].x(), p.y(), 1e-5f);
    EXPECT_NEAR(mesh.uvs1[v].y(), 2.0f * p.x(), 1e-5f);
    EXPECT_NEAR(mesh.colors[v].z(), p.x() + p.y(), 1e-5f);
    EXPECT_NEAR(mesh.colors[v].w(), 1.0f, 1e-6f);
  }
  for (size_t k = 1; k < refined.size(); ++k) {
    EXPECT_EQ(refined[k].positions, mesh.positions);
    EXPECT_EQ(refined[k].normals, mesh.normals);
    EXPECT_EQ(refined[k].uvs, mesh.uvs);
    EXPECT_EQ(refined[k].uvs1, mesh.uvs1);
    EXPECT_EQ(refined[k].colors, mesh.colors);
  }
}

TEST(LoopSubdivision, DropsTrianglesThatRepeatAVertex) {
  TriangleMesh mesh = test::icosahedron();
  mesh.triangles.push_back(Vec3i(0, 0, 1));
  EXPECT_EQ(loop_subdivide(mesh, 2).triangle_count(), 20u * 16u);
}

TEST(LoopSubdivision, RejectsBadInput) {
  const TriangleMesh icosahedron = test::icosahedron();
  auto expect_bad_input = [](auto&& call) {
    try {
      call();
      ADD_FAILURE() << "no error";
    } catch (const Error& error) {
      EXPECT_EQ(error.kind(), ErrorKind::BadInput);
    }
  };
  expect_bad_input([&] { loop_subdivide(icosahedron, -1); });
  expect_bad_input([&] { loop_subdivide(icosahedron, 12); });  // 20·4^12 > 2^26 triangles
  expect_bad_input([&] { loop_subdivide(TriangleMesh{}, 1); });
  TriangleMesh not_finite = icosahedron;
  not_finite.positions[3].x() = std::nanf("");
  expect_bad_input([&] { loop_subdivide(not_finite, 1); });
  TriangleMesh out_of_range = icosahedron;
  out_of_range.triangles[0][1] = 12;
  expect_bad_input([&] { loop_subdivide(out_of_range, 1); });
}

}  // namespace
}  // namespace limner
