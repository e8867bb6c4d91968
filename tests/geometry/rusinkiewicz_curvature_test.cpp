// estimate_curvature (Rusinkiewicz 2004) against analytic curvature on
// regular and irregular triangulations.
#include "geometry/curvature.h"

#include "test_meshes.h"

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cmath>
#include <functional>

namespace limner {
namespace {

struct Errors {
  double mean_k1 = 0.0, mean_k2 = 0.0, max = 0.0;
  double min_direction = 1.0;  // min |d1·expected d1|
  int count = 0;
};

// Compares vertex curvatures with (k1, k2, d1) known at each point, over
// the vertices `use` accepts.
Errors compare(const TriangleMesh& mesh, const CurvatureField& field,
               const std::function<std::array<double, 2>(const Vec3d&)>& truth,
               const std::function<Vec3d(const Vec3d&)>& direction,
               const std::function<bool(const Vec3d&)>& use = [](const Vec3d&) { return true; }) {
  Errors errors;
  for (size_t v = 0; v < mesh.vertex_count(); ++v) {
    const Vec3d p = mesh.positions[v].cast<double>();
    if (!use(p)) continue;
    const auto k = truth(p);
    const double e1 = std::abs(field.k1[v] - k[0]), e2 = std::abs(field.k2[v] - k[1]);
    errors.mean_k1 += e1;
    errors.mean_k2 += e2;
    errors.max = std::max({errors.max, e1, e2});
    if (direction) errors.min_direction = std::min(errors.min_direction, std::abs(field.d1[v].cast<double>().dot(direction(p))));
    ++errors.count;
  }
  errors.mean_k1 /= errors.count;
  errors.mean_k2 /= errors.count;
  return errors;
}

void expect_orthonormal_frames(const CurvatureField& field) {
  for (size_t v = 0; v < field.k1.size(); ++v) {
    ASSERT_TRUE(std::isfinite(field.k1[v]) && std::isfinite(field.k2[v])) << "vertex " << v;
    EXPECT_GE(field.k1[v], field.k2[v]);
    EXPECT_NEAR(field.d1[v].norm(), 1.0f, 1e-4f);
    EXPECT_NEAR(field.normals[v].norm(), 1.0f, 1e-4f);
    EXPECT_NEAR(field.d1[v].dot(field.normals[v]), 0.0f, 1e-4f);
    EXPECT_LT((field.d2[v] - field.normals[v].cross(field.d1[v])).norm(), 1e-4f);
  }
}

const double kR = 2.0;  // sphere radius: k = 0.5
std::array<double, 2> sphere_truth(const Vec3d&) { return {1.0 / kR, 1.0 / kR}; }

TEST(RusinkiewiczCurvature, SphereRegularAndIrregular) {
  for (const TriangleMesh& mesh : {test::icosphere(kR, 4), test::icosphere(kR, 4, 0.3f),
                                   test::uv_sphere(kR, 64, 32), test::uv_sphere(kR, 64, 32, {0.2f, true, 3})}) {
    const CurvatureField field = estimate_curvature(mesh);
    expect_orthonormal_frames(field);
    const Errors errors = compare(mesh, field, sphere_truth, nullptr);
    // Max's normals are exact on a sphere, and so then is the estimate.
    EXPECT_LT(errors.mean_k1, 0.001 * 0.5);
    EXPECT_LT(errors.max, 0.01 * 0.5);
  }
  // With area-weighted normals the estimate inherits their error: a few percent.
  TriangleMesh with_normals = test::icosphere(kR, 4);
  compute_vertex_normals(with_normals);
  const Errors errors = compare(with_normals, estimate_curvature(with_normals), sphere_truth, nullptr);
  EXPECT_LT(errors.mean_k1, 0.03 * 0.5);
  EXPECT_LT(errors.mean_k2, 0.03 * 0.5);
  EXPECT_LT(errors.max, 0.10 * 0.5);
}

TEST(RusinkiewiczCurvature, SignFollowsTheNormals) {
  // Convex positive with outward normals, negative with inward ones.
  const TriangleMesh outward = test::icosphere(kR, 3);
  const CurvatureField inward_winding = estimate_curvature(test::flipped(outward));
  TriangleMesh inward_normals = outward;
  inward_normals.normals.clear();
  for (const Vec3f& p : outward.positions) inward_normals.normals.push_back(-p.normalized());
  const CurvatureField inward_given = estimate_curvature(inward_normals);
  for (size_t v = 0; v < outward.vertex_count(); ++v) {
    EXPECT_NEAR(inward_winding.k1[v], -0.5f, 0.005f);
    EXPECT_NEAR(inward_winding.k2[v], -0.5f, 0.005f);
    EXPECT_NEAR(inward_given.k1[v], -0.5f, 0.005f);
    EXPECT_LT(inward_winding.normals[v].dot(outward.positions[v]), 0.0f);
  }
}

const double kCylinderRadius = 0.5, kCylinderHeight = 4.0;

TEST(RusinkiewiczCurvature, CylinderMinDirectionAlongTheAxis) {
  auto truth = [](const Vec3d&) { return std::array<double, 2>{1.0 / kCylinderRadius, 0.0}; };
  auto around = [](const Vec3d& p) { return Vec3d(-p.y(), p.x(), 0.0).normalized(); };
  auto inside = [](const Vec3d& p) { return std::abs(p.z()) < kCylinderHeight / 2 - 0.5; };  // away from the rims
  const TriangleMesh regular = test::cylinder(kCylinderRadius, kCylinderHeight, 64, 32);
  const TriangleMesh irregular = test::cylinder(kCylinderRadius, kCylinderHeight, 64, 32, {0.2f, true, 7});
  const CurvatureField regular_field = estimate_curvature(regular);
  const CurvatureField irregular_field = estimate_curvature(irregular);
  expect_orthonormal_frames(regular_field);
  expect_orthonormal_frames(irregular_field);
  const Errors regular_errors = compare(regular, regular_field, truth, around, inside);
  EXPECT_LT(regular_errors.mean_k1, 0.005 * 2.0);
  EXPECT_LT(regular_errors.mean_k2, 0.005);
  const Errors irregular_errors = compare(irregular, irregular_field, truth, around, inside);
  EXPECT_LT(irregular_errors.mean_k1, 0.04 * 2.0);
  EXPECT_LT(irregular_errors.mean_k2, 0.01);
  for (size_t v = 0; v < regular.vertex_count(); ++v) {
    if (inside(regular.positions[v].cast<double>())) {
      EXPECT_GT(std::abs(regular_field.d2[v].z()), 0.99f);
    }
  }
  for (size_t v = 0; v < irregular.vertex_count(); ++v) {
    if (inside(irregular.positions[v].cast<double>())) {
      EXPECT_GT(std::abs(irregular_field.d2[v].z()), 0.95f);
    }
  }
}

const double kTorusR = 2.0, kTorusr = 0.5;

// Around the tube k = 1/r (the larger); along it cos v / (R + r cos v).
std::array<double, 2> torus_truth(const Vec3d& p) {
  const auto uv = test::torus_parameters(kTorusR, p);
  return {1.0 / kTorusr, std::cos(uv[1]) / (kTorusR + kTorusr * std::cos(uv[1]))};
}
Vec3d torus_around_tube(const Vec3d& p) {
  const auto uv = test::torus_parameters(kTorusR, p);
  return Vec3d(-std::sin(uv[1]) * std::cos(uv[0]), -std::sin(uv[1]) * std::sin(uv[0]), std::cos(uv[1]));
}

TEST(RusinkiewiczCurvature, TorusRegularAndIrregular) {
  const TriangleMesh regular = test::torus(kTorusR, kTorusr, 96, 32);
  const Errors regular_errors = compare(regular, estimate_curvature(regular), torus_truth, torus_around_tube);
  EXPECT_LT(regular_errors.mean_k1, 0.005 * 2.0);
  EXPECT_LT(regular_errors.mean_k2, 0.01);
  EXPECT_LT(regular_errors.max, 0.01);
  EXPECT_GT(regular_errors.min_direction, 0.99);
  const TriangleMesh irregular = test::torus(kTorusR, kTorusr, 96, 32, {0.3f, true, 5});
  const CurvatureField field = estimate_curvature(irregular);
  expect_orthonormal_frames(field);
  const Errors irregular_errors = compare(irregular, field, torus_truth, torus_around_tube);
  EXPECT_LT(irregular_errors.mean_k1, 0.04 * 2.0);
  EXPECT_LT(irregular_errors.mean_k2, 0.05);
  EXPECT_GT(irregular_errors.min_direction, 0.95);
}

TEST(RusinkiewiczCurvature, EllipsoidGaussianAndMeanCurvature) {
  const double a = 3.0, b = 2.0, c = 1.5;
  for (const float jitter : {0.0f, 0.3f}) {
    const TriangleMesh mesh = test::ellipsoid(a, b, c, 5, jitter);
    const CurvatureField field = estimate_curvature(mesh);
    double K_error = 0.0, H_error = 0.0;
    for (size_t v = 0; v < mesh.vertex_count(); ++v) {
      const Vec3d p = mesh.positions[v].cast<double>();
      const double K = test::ellipsoid_gaussian_curvature(a, b, c, p), H = test::ellipsoid_mean_curvature(a, b, c, p);
      K_error += std::abs(field.gaussian(v) - K) / K;
      H_error += std::abs(field.mean(v) - H) / H;
    }
    K_error /= double(mesh.vertex_count());
    H_error /= double(mesh.vertex_count());
    EXPECT_LT(K_error, jitter == 0.0f ? 0.01 : 0.04) << "jitter " << jitter;
    EXPECT_LT(H_error, jitter == 0.0f ? 0.005 : 0.025) << "jitter " << jitter;
  }
}

TEST(RusinkiewiczCurvature, PlaneIsFlatAndIsolatedVerticesAreZero) {
  TriangleMesh plane = test::height_field(1.0, 8, [](double, double) { return 0.0; });
  plane.positions.push_back(Vec3f(5, 5, 5));  // on no triangle
  const CurvatureField field = estimate_curvature(plane);
  expect_orthonormal_frames(field);
  for (size_t v = 0; v < plane.vertex_count(); ++v) {
    EXPECT_NEAR(field.k1[v], 0.0f, 1e-5f);
    EXPECT_NEAR(field.k2[v], 0.0f, 1e-5f);
  }
}

TEST(RusinkiewiczCurvature, IndependentOfThreadCount) {
  const TriangleMesh mesh = test::torus(kTorusR, kTorusr, 64, 24, {0.3f, true, 11});
  const CurvatureField parallel = estimate_curvature(mesh);
  CurvatureField serial;
  tbb::task_arena one_thread(1);
  one_thread.execute([&] { serial = estimate_curvature(mesh); });
  EXPECT_EQ(parallel.k1, serial.k1);
  EXPECT_EQ(parallel.k2, serial.k2);
  EXPECT_EQ(parallel.d1, serial.d1);
  EXPECT_EQ(parallel.normals, serial.normals);
}

TEST(RusinkiewiczCurvature, RejectsInvalidMeshes) {
  TriangleMesh mesh = test::icosahedron();
  mesh.normals.assign(3, Vec3f::UnitZ());  // wrong count
  EXPECT_THROW(estimate_curvature(mesh), Error);
  EXPECT_THROW(estimate_curvature(TriangleMesh{}), Error);
}

}  // namespace
}  // namespace limner
