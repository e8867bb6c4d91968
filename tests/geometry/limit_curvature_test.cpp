// subdivide_with_curvature: curvature of the Loop limit surface, checked
// where the limit surface is known exactly (Loop reproduces quadratics), on
// dense control meshes whose limit is close to the analytic surface, and on
// irregular meshes against an independent estimate of the same surface.
#include "geometry/curvature.h"

#include "geometry/loop_subdivision.h"
#include "geometry/mesh_adjacency.h"
#include "test_meshes.h"

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cmath>

namespace limner {
namespace {

void expect_orthonormal_frames(const SubdividedSurface& surface) {
  const CurvatureField& field = surface.curvature;
  ASSERT_EQ(field.k1.size(), surface.mesh.vertex_count());
  for (size_t v = 0; v < field.k1.size(); ++v) {
    ASSERT_TRUE(std::isfinite(field.k1[v]) && std::isfinite(field.k2[v])) << "vertex " << v;
    EXPECT_GE(field.k1[v], field.k2[v]);
    EXPECT_NEAR(field.d1[v].norm(), 1.0f, 1e-4f);
    EXPECT_NEAR(field.d1[v].dot(field.normals[v]), 0.0f, 1e-4f);
    EXPECT_LT((field.d2[v] - field.normals[v].cross(field.d1[v])).norm(), 1e-4f);
    EXPECT_EQ(field.normals[v], surface.mesh.normals[v]);
  }
}

TEST(LimitCurvature, ExactOnAQuadraticHeightField) {
  // On a regular three-direction grid, control points sampled from a
  // quadratic z = f(x, y) have as limit surface the graph of f plus a
  // constant (the quartic box spline reproduces quadratics), so its
  // curvature is known exactly. Normals point up (+z), so a bowl opening
  // upwards is concave: the sign convention gives k = −(graph curvature
  // with the upward normal).
  const double a = 0.3, b = 0.1, c = -0.2;
  const TriangleMesh control = test::height_field(1.0, 20, [=](double x, double y) { return a * x * x + b * x * y + c * y * y; });
  for (int level = 1; level <= 2; ++level) {
    const SubdividedSurface surface = subdivide_with_curvature(control, level);
    expect_orthonormal_frames(surface);
    int checked = 0;
    for (size_t v = 0; v < surface.mesh.vertex_count(); ++v) {
      const Vec3d p = surface.mesh.positions[v].cast<double>();
      if (std::abs(p.x()) > 0.6 || std::abs(p.y()) > 0.6) continue;  // away from the boundary rules
      const double fx = 2 * a * p.x() + b * p.y(), fy = b * p.x() + 2 * c * p.y();
      const double fxx = 2 * a, fxy = b, fyy = 2 * c, w = 1 + fx * fx + fy * fy;
      const double K = (fxx * fyy - fxy * fxy) / (w * w);
      const double H = -((1 + fy * fy) * fxx - 2 * fx * fy * fxy + (1 + fx * fx) * fyy) / (2 * std::pow(w, 1.5));
      const double root = std::sqrt(std::max(H * H - K, 0.0));
      EXPECT_NEAR(surface.curvature.k1[v], H + root, 1e-5);
      EXPECT_NEAR(surface.curvature.k2[v], H - root, 1e-5);
      // The normal curvature −II(t, t)/I(t, t) along t = α X_x + β X_y (α, β
      // = t.x, t.y) must be k1 along d1 and k2 along d2.
      auto normal_curvature = [&](const Vec3f& t) {
        const double alpha = t.x(), beta = t.y();
        const double first = alpha * alpha * (1 + fx * fx) + 2 * alpha * beta * fx * fy + beta * beta * (1 + fy * fy);
        const double second = (alpha * alpha * fxx + 2 * alpha * beta * fxy + beta * beta * fyy) / std::sqrt(w);
        return -second / first;
      };
      EXPECT_NEAR(normal_curvature(surface.curvature.d1[v]), H + root, 1e-4);
      EXPECT_NEAR(normal_curvature(surface.curvature.d2[v]), H - root, 1e-4);
      ++checked;
    }
    EXPECT_GT(checked, 100);
  }
}

const double kTorusR = 2.0, kTorusr = 0.5;

TEST(LimitCurvature, DenseTorusMatchesTheAnalyticTorus) {
  // 96 × 32 regular grid (valence 6 everywhere): the limit surface is within
  // a fraction of a percent of the torus it samples.
  const SubdividedSurface surface = subdivide_with_curvature(test::torus(kTorusR, kTorusr, 96, 32), 1);
  expect_orthonormal_frames(surface);
  double k1_error = 0.0, k2_error = 0.0;
  for (size_t v = 0; v < surface.mesh.vertex_count(); ++v) {
    const Vec3d p = surface.mesh.positions[v].cast<double>();
    const auto uv = test::torus_parameters(kTorusR, p);
    const double around = 1.0 / kTorusr, along = std::cos(uv[1]) / (kTorusR + kTorusr * std::cos(uv[1]));
    k1_error += std::abs(surface.curvature.k1[v] - around);
    k2_error += std::abs(surface.curvature.k2[v] - along);
    EXPECT_NEAR(surface.curvature.k1[v], around, 0.02 * around);
    EXPECT_NEAR(surface.curvature.k2[v], along, 0.01);
    const Vec3d around_tube(-std::sin(uv[1]) * std::cos(uv[0]), -std::sin(uv[1]) * std::sin(uv[0]), std::cos(uv[1]));
    EXPECT_GT(std::abs(surface.curvature.d1[v].cast<double>().dot(around_tube)), 0.99);
  }
  EXPECT_LT(k1_error / double(surface.mesh.vertex_count()), 0.01 * 2.0);
  EXPECT_LT(k2_error / double(surface.mesh.vertex_count()), 0.005);
}

TEST(LimitCurvature, CylinderMinDirectionAlongTheAxis) {
  const double r = 0.5, height = 4.0;
  const SubdividedSurface surface = subdivide_with_curvature(test::cylinder(r, height, 64, 32), 2);
  expect_orthonormal_frames(surface);
  for (size_t v = 0; v < surface.mesh.vertex_count(); ++v) {
    const Vec3f p = surface.mesh.positions[v];
    if (std::abs(p.z()) > height / 2 - 0.5) continue;  // away from the rims
    EXPECT_NEAR(surface.curvature.k1[v], 1.0 / r, 0.005 * 2.0);
    EXPECT_NEAR(surface.curvature.k2[v], 0.0, 1e-3);
    EXPECT_GT(std::abs(surface.curvature.d2[v].z()), 0.99f);
  }
}

TEST(LimitCurvature, SphereLikeLimitSurface) {
  // An icosphere's limit is nearly its sphere (k = 0.5), with 12 valence-5
  // vertices whose curvature is filled from their neighbours.
  for (const float jitter : {0.0f, 0.3f}) {
    const SubdividedSurface surface = subdivide_with_curvature(test::icosphere(2.0, 4, jitter), 1);
    expect_orthonormal_frames(surface);
    double error = 0.0;
    for (size_t v = 0; v < surface.mesh.vertex_count(); ++v) {
      error += std::abs(surface.curvature.k1[v] - 0.5) + std::abs(surface.curvature.k2[v] - 0.5);
      EXPECT_GT(surface.curvature.k2[v], 0.0f);
    }
    error /= 2.0 * double(surface.mesh.vertex_count());
    // Jitter makes the control mesh, hence its limit, bumpy: a looser bound.
    EXPECT_LT(error, jitter == 0.0f ? 0.03 * 0.5 : 0.4 * 0.5) << "jitter " << jitter;
  }
}

TEST(LimitCurvature, EllipsoidGaussianAndMeanCurvature) {
  // The limit of a dense control mesh on the ellipsoid, compared at the
  // ellipsoid point radially (in the ellipsoid's own coordinates) below it.
  const double a = 3.0, b = 2.0, c = 1.5;
  const SubdividedSurface surface = subdivide_with_curvature(test::ellipsoid(a, b, c, 5), 1);
  double K_error = 0.0, H_error = 0.0;
  for (size_t v = 0; v < surface.mesh.vertex_count(); ++v) {
    const Vec3d q = surface.mesh.positions[v].cast<double>();
    const Vec3d unit = Vec3d(q.x() / a, q.y() / b, q.z() / c).normalized();
    const Vec3d p(unit.x() * a, unit.y() * b, unit.z() * c);
    const double K = test::ellipsoid_gaussian_curvature(a, b, c, p), H = test::ellipsoid_mean_curvature(a, b, c, p);
    K_error += std::abs(surface.curvature.gaussian(v) - K) / K;
    H_error += std::abs(surface.curvature.mean(v) - H) / H;
  }
  EXPECT_LT(K_error / double(surface.mesh.vertex_count()), 0.03);
  EXPECT_LT(H_error / double(surface.mesh.vertex_count()), 0.015);
}

TEST(LimitCurvature, IrregularMeshesAgreeWithAFineEstimateOfTheSameSurface) {
  // An irregular control mesh's limit is not the surface it sampled, but it
  // is a surface: the exact limit curvature at level 1 must agree with
  // Rusinkiewicz's estimate on the level-4 refinement (vertex v of level 1 is
  // vertex v of level 4) — two independent methods on one surface.
  for (const TriangleMesh& control :
       {test::torus(kTorusR, kTorusr, 48, 16, {0.3f, false, 5}), test::torus(kTorusR, kTorusr, 48, 16, {0.3f, true, 5}),
        test::icosphere(2.0, 3, 0.3f), test::ellipsoid(3.0, 2.0, 1.5, 3, 0.3f),
        test::cylinder(0.5, 4.0, 32, 16, {0.3f, true, 7})}) {
    const SubdividedSurface surface = subdivide_with_curvature(control, 1);
    expect_orthonormal_frames(surface);
    const TriangleMesh fine = loop_subdivide(control, 4);
    const CurvatureField estimate = estimate_curvature(fine);
    const MeshAdjacency adjacency = build_adjacency(surface.mesh);
    double scale = 0.0;
    for (size_t v = 0; v < surface.mesh.vertex_count(); ++v)
      scale = std::max({scale, double(std::abs(surface.curvature.k1[v])), double(std::abs(surface.curvature.k2[v]))});
    double difference = 0.0;
    int count = 0;
    for (int v = 0; v < int(surface.mesh.vertex_count()); ++v) {
      ASSERT_LT((surface.mesh.positions[v] - fine.positions[v]).norm(), 1e-5f);
      const size_t valence = adjacency.one_ring(v).size();
      if (adjacency.boundary_vertex[v] || valence != 6) continue;  // no limit curvature at these
      const double k1_difference = std::abs(surface.curvature.k1[v] - estimate.k1[v]);
      const double k2_difference = std::abs(surface.curvature.k2[v] - estimate.k2[v]);
      difference += std::max(k1_difference, k2_difference);
      EXPECT_LT(std::max(k1_difference, k2_difference), 0.06 * scale) << "vertex " << v;
      if (surface.curvature.k1[v] - surface.curvature.k2[v] > 0.2 * scale) {
        EXPECT_GT(std::abs(surface.curvature.d1[v].dot(estimate.d1[v])), 0.99f) << "vertex " << v;
      }
      ++count;
    }
    EXPECT_LT(difference / count, 0.01 * scale);
  }
}

TEST(LimitCurvature, SignFollowsTheWinding) {
  const SubdividedSurface inward = subdivide_with_curvature(test::flipped(test::icosphere(2.0, 3)), 1);
  for (size_t v = 0; v < inward.mesh.vertex_count(); ++v) {
    EXPECT_LT(inward.curvature.k1[v], 0.0f);
    EXPECT_LT(inward.curvature.normals[v].dot(inward.mesh.positions[v]), 0.0f);
  }
}

TEST(LimitCurvature, MeshIsLoopSubdivideAndLevelZeroIsTheRawEstimate) {
  const TriangleMesh control = test::torus(kTorusR, kTorusr, 24, 8, {0.2f, true, 1});
  const SubdividedSurface surface = subdivide_with_curvature(control, 2);
  const TriangleMesh refined = loop_subdivide(control, 2);
  EXPECT_EQ(surface.mesh.positions, refined.positions);
  EXPECT_EQ(surface.mesh.triangles, refined.triangles);
  EXPECT_EQ(surface.mesh.normals, refined.normals);
  const SubdividedSurface level0 = subdivide_with_curvature(control, 0);
  TriangleMesh with_normals = control;
  compute_vertex_normals(with_normals);
  const CurvatureField raw = estimate_curvature(with_normals);
  EXPECT_EQ(level0.mesh.positions, control.positions);
  EXPECT_EQ(level0.curvature.k1, raw.k1);
  EXPECT_EQ(level0.curvature.d1, raw.d1);
}

TEST(LimitCurvature, IndependentOfThreadCount) {
  const TriangleMesh control = test::torus(kTorusR, kTorusr, 32, 12, {0.3f, true, 8});
  const SubdividedSurface parallel = subdivide_with_curvature(control, 2);
  SubdividedSurface serial;
  tbb::task_arena one_thread(1);
  one_thread.execute([&] { serial = subdivide_with_curvature(control, 2); });
  EXPECT_EQ(parallel.mesh.positions, serial.mesh.positions);
  EXPECT_EQ(parallel.curvature.k1, serial.curvature.k1);
  EXPECT_EQ(parallel.curvature.k2, serial.curvature.k2);
  EXPECT_EQ(parallel.curvature.d1, serial.curvature.d1);
}

TEST(LimitCurvature, AwkwardTopologyStaysFinite) {
  // One triangle (corners), an edge shared by three triangles, two fans
  // sharing a vertex, an isolated vertex, a face wound against its neighbours.
  TriangleMesh triangle;
  triangle.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  triangle.triangles = {{0, 1, 2}};
  TriangleMesh non_manifold;
  non_manifold.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}};
  non_manifold.triangles = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
  TriangleMesh bowtie;
  bowtie.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {-1, 0, 0}, {-1, -1, 0}};
  bowtie.triangles = {{0, 1, 2}, {0, 3, 4}};
  TriangleMesh isolated = test::icosahedron();
  isolated.positions.push_back(Vec3f(3, 3, 3));
  TriangleMesh misoriented = test::icosahedron();
  std::swap(misoriented.triangles[3][1], misoriented.triangles[3][2]);
  for (const TriangleMesh& control : {triangle, non_manifold, bowtie, isolated, misoriented}) {
    for (int level = 1; level <= 2; ++level) {
      const SubdividedSurface surface = subdivide_with_curvature(control, level);
      for (size_t v = 0; v < surface.mesh.vertex_count(); ++v) {
        ASSERT_TRUE(std::isfinite(surface.curvature.k1[v]) && std::isfinite(surface.curvature.k2[v]));
        ASSERT_TRUE(surface.curvature.d1[v].allFinite() && surface.mesh.normals[v].allFinite());
        EXPECT_NEAR(surface.curvature.d1[v].norm(), 1.0f, 1e-4f);
      }
    }
  }
}

TEST(LimitCurvature, RejectsBadInput) {
  EXPECT_THROW(subdivide_with_curvature(test::icosahedron(), -1), Error);
  EXPECT_THROW(subdivide_with_curvature(TriangleMesh{}, 1), Error);
}

}  // namespace
}  // namespace limner
