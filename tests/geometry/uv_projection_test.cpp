// UV projections against analytic values: points on a sphere and a cylinder
// given by their angles and heights, the built-in meshes' documented UVs, and
// exact tangents on a plane.
#include "geometry/uv_projection.h"
#include "scene/builtin_meshes.h"

#include <gtest/gtest.h>

#include <cmath>

namespace limner {
namespace {

constexpr float kTwoPi = 2.0f * kPi;

UvProjection fitted(UvProjectionKind kind, const Vec3f& axis, const TriangleMesh& mesh, UvTransform transform = {}) {
  UvProjectionSpec spec;
  spec.kind = kind;
  spec.axis = axis;
  spec.transform = transform;
  return UvProjection(spec, mesh);
}

// A point of the unit sphere at colatitude θ from +a and azimuth φ from f0 towards f1.
Vec3f on_sphere(const ProjectionFrame& frame, float theta, float phi) {
  return std::sin(theta) * (std::cos(phi) * frame.reference + std::sin(phi) * frame.quarter) +
         std::cos(theta) * frame.axis;
}

TEST(UvProjection, FramesAreRightHandedAndOrthonormal) {
  for (const Vec3f& axis : {Vec3f(1, 0, 0), Vec3f(0, 1, 0), Vec3f(0, 0, 1), Vec3f(0, -1, 0), Vec3f(1, 2, -0.5f)}) {
    const ProjectionFrame f = projection_frame(axis);
    EXPECT_NEAR(f.axis.dot(axis.normalized()), 1.0f, 1e-6f);
    EXPECT_NEAR(f.right.norm(), 1.0f, 1e-6f);
    EXPECT_NEAR(f.up.norm(), 1.0f, 1e-6f);
    EXPECT_NEAR(f.right.dot(f.axis), 0.0f, 1e-6f);
    EXPECT_NEAR(f.up.dot(f.axis), 0.0f, 1e-6f);
    EXPECT_NEAR(f.right.cross(f.up).dot(f.axis), 1.0f, 1e-6f);  // (right, up, axis) right-handed
    EXPECT_NEAR(f.reference.dot(f.axis), 0.0f, 1e-6f);
    EXPECT_NEAR(f.reference.cross(f.quarter).dot(f.axis), 1.0f, 1e-6f);
  }
  // The documented frames.
  const ProjectionFrame z = projection_frame(Vec3f::UnitZ());
  EXPECT_TRUE(z.right.isApprox(Vec3f::UnitX(), 1e-6f));
  EXPECT_TRUE(z.up.isApprox(Vec3f::UnitY(), 1e-6f));
  const ProjectionFrame y = projection_frame(Vec3f::UnitY());
  EXPECT_TRUE(y.right.isApprox(Vec3f::UnitX(), 1e-6f));
  EXPECT_TRUE(y.up.isApprox(-Vec3f::UnitZ(), 1e-6f));
  EXPECT_TRUE(y.reference.isApprox(-Vec3f::UnitZ(), 1e-6f));
  EXPECT_TRUE(y.quarter.isApprox(-Vec3f::UnitX(), 1e-6f));
}

TEST(UvProjection, SphericalOnASphereIsAzimuthAndColatitude) {
  const TriangleMesh sphere = make_uv_sphere(1.0f, 64, 32);
  for (const Vec3f& axis : {Vec3f(0, 1, 0), Vec3f(1, 0, 0), Vec3f(0, 0, 1)}) {
    const UvProjection projection = fitted(UvProjectionKind::Spherical, axis, sphere);
    EXPECT_LT(projection.center().norm(), 1e-5f);
    for (float theta : {0.3f, 1.0f, 1.5708f, 2.4f})
      for (float phi : {0.1f, 1.2f, 3.0f, 4.5f, 6.1f}) {
        const Vec3f p = on_sphere(projection.frame(), theta, phi);
        const Vec2f uv = projection.project(p, Vec2f::Zero());
        EXPECT_NEAR(uv.x(), phi / kTwoPi, 1e-5f) << "axis " << axis.transpose() << " θ " << theta << " φ " << phi;
        EXPECT_NEAR(uv.y(), theta / kPi, 1e-5f) << "axis " << axis.transpose() << " θ " << theta << " φ " << phi;
      }
  }
  // Radius does not matter, only direction from the centre.
  const UvProjection projection = fitted(UvProjectionKind::Spherical, Vec3f::UnitY(), sphere);
  EXPECT_NEAR(projection.project(Vec3f(0, 0.5f, 0), Vec2f::Zero()).y(), 0.0f, 1e-6f);
  EXPECT_NEAR(projection.project(Vec3f(0, -3.0f, 0), Vec2f::Zero()).y(), 1.0f, 1e-6f);
}

TEST(UvProjection, SphericalAboutYEqualsTheBuiltinSpheresUVs) {
  // builtin_meshes.h: u = azimuth/2π about +Y from −Z towards −X, v = colatitude/π.
  const TriangleMesh sphere = make_uv_sphere(1.0f, 64, 32);
  const UvProjection projection = fitted(UvProjectionKind::Spherical, Vec3f::UnitY(), sphere);
  int checked = 0;
  for (size_t v = 0; v < sphere.vertex_count(); ++v) {
    const Vec2f mesh_uv = sphere.uvs[v];
    if (mesh_uv.y() <= 0.0f || mesh_uv.y() >= 1.0f) continue;  // the poles have no azimuth
    const Vec2f uv = projection.project(sphere.positions[v], Vec2f::Zero());
    EXPECT_NEAR(uv.x(), mesh_uv.x(), 1e-4f) << "vertex " << v;
    EXPECT_NEAR(uv.y(), mesh_uv.y(), 1e-4f) << "vertex " << v;
    ++checked;
  }
  EXPECT_GT(checked, 1000);
}

TEST(UvProjection, CylindricalOnACylinderIsAngleAndHeight) {
  // The built-in cylinder: radius 0.5, y from −1 to 1; t = (1 − y)/2.
  const TriangleMesh cylinder = make_cylinder(0.5f, 2.0f, 48, 4, true);
  const UvProjection projection = fitted(UvProjectionKind::Cylindrical, Vec3f::UnitY(), cylinder);
  const ProjectionFrame& f = projection.frame();
  for (float phi : {0.0f, 0.7f, 2.0f, 3.5f, 5.9f})
    for (float y : {-1.0f, -0.4f, 0.0f, 0.8f}) {
      const Vec3f p = 0.5f * (std::cos(phi) * f.reference + std::sin(phi) * f.quarter) + y * Vec3f::UnitY();
      const Vec2f uv = projection.project(p, Vec2f::Zero());
      EXPECT_NEAR(uv.x(), phi / kTwoPi, 1e-5f) << "φ " << phi << " y " << y;
      EXPECT_NEAR(uv.y(), (1.0f - y) / 2.0f, 1e-5f) << "φ " << phi << " y " << y;
    }
  // And the built-in's own side UVs (v = 0 at the top), for vertices on the side.
  int checked = 0;
  for (size_t v = 0; v < cylinder.vertex_count(); ++v) {
    if (std::abs(cylinder.normals[v].y()) > 0.5f) continue;  // caps
    const Vec2f uv = projection.project(cylinder.positions[v], Vec2f::Zero());
    EXPECT_NEAR(uv.x(), cylinder.uvs[v].x(), 1e-4f) << "vertex " << v;
    EXPECT_NEAR(uv.y(), cylinder.uvs[v].y(), 1e-4f) << "vertex " << v;
    ++checked;
  }
  EXPECT_EQ(checked, 48 * 5);
}

TEST(UvProjection, PlanarFitsTheBoundsWithTDownwards) {
  const TriangleMesh sphere = make_uv_sphere(1.0f, 64, 32);
  const UvProjection front = fitted(UvProjectionKind::Planar, Vec3f::UnitZ(), sphere);
  // Seen from +Z: s = (x + 1)/2 to the right, t = (1 − y)/2 downwards.
  for (const Vec3f& p : {Vec3f(0.3f, 0.4f, 0.866f), Vec3f(-0.9f, 0.1f, -0.3f), Vec3f(0, -1, 0)}) {
    const Vec2f uv = front.project(p, Vec2f::Zero());
    EXPECT_NEAR(uv.x(), (p.x() + 1.0f) / 2.0f, 1e-5f);
    EXPECT_NEAR(uv.y(), (1.0f - p.y()) / 2.0f, 1e-5f);
  }
  // Along +Y on the built-in plane it is the plane's own UVs.
  const TriangleMesh plane = make_plane(2.0f, 4);
  const UvProjection top = fitted(UvProjectionKind::Planar, Vec3f::UnitY(), plane);
  for (size_t v = 0; v < plane.vertex_count(); ++v)
    EXPECT_TRUE(top.project(plane.positions[v], Vec2f::Zero()).isApprox(plane.uvs[v], 1e-5f)) << "vertex " << v;
}

TEST(UvProjection, MeshProjectionPassesTheMeshUVsThroughTheTransform) {
  const TriangleMesh plane = make_plane(2.0f, 1);
  UvTransform transform;
  transform.scale = Vec2f(2.0f, 3.0f);
  transform.rotate_degrees = 90.0f;
  transform.offset = Vec2f(0.25f, -1.0f);
  const UvProjection projection = fitted(UvProjectionKind::Mesh, Vec3f::UnitY(), plane, transform);
  // (0.5, 0.25) scaled → (1, 0.75), rotated 90° counter-clockwise → (−0.75, 1), offset → (−0.5, 0).
  const Vec2f uv = projection.project(Vec3f(9, 9, 9), Vec2f(0.5f, 0.25f));
  EXPECT_NEAR(uv.x(), -0.5f, 1e-5f);
  EXPECT_NEAR(uv.y(), 0.0f, 1e-5f);
}

TEST(UvProjection, TangentsOnAPlaneAreExact) {
  const TriangleMesh plane = make_plane(2.0f, 2);
  UvTransform transform;
  transform.scale = Vec2f(4.0f, 4.0f);
  for (UvProjectionKind kind : {UvProjectionKind::Mesh, UvProjectionKind::Planar}) {
    const UvProjection projection = fitted(kind, Vec3f::UnitY(), plane, transform);
    for (uint32_t t = 0; t < plane.triangle_count(); ++t) {
      Vec3f dP_ds, dP_dt;
      ASSERT_TRUE(projection.tangents(plane, t, dP_ds, dP_dt));
      // s = 4(x + 1)/2 ⇒ dx/ds = 1/2; likewise z along t.
      EXPECT_TRUE(dP_ds.isApprox(Vec3f(0.5f, 0, 0), 1e-5f)) << dP_ds.transpose();
      EXPECT_TRUE(dP_dt.isApprox(Vec3f(0, 0, 0.5f), 1e-5f)) << dP_dt.transpose();
    }
  }
}

TEST(UvProjection, TangentsOnASphereFollowAzimuthAndColatitudeAcrossTheSeam) {
  const TriangleMesh sphere = make_uv_sphere(1.0f, 64, 32);
  const UvProjection projection = fitted(UvProjectionKind::Spherical, Vec3f::UnitY(), sphere);
  int checked = 0, seam = 0;
  for (uint32_t t = 0; t < sphere.triangle_count(); ++t) {
    const Vec3i& c = sphere.triangles[t];
    const Vec3f centroid = (sphere.positions[c[0]] + sphere.positions[c[1]] + sphere.positions[c[2]]) / 3.0f;
    const float theta = std::acos(std::clamp(centroid.normalized().y(), -1.0f, 1.0f));
    if (theta < 0.3f || theta > kPi - 0.3f) continue;
    Vec3f dP_ds, dP_dt;
    ASSERT_TRUE(projection.tangents(sphere, t, dP_ds, dP_dt));
    // dP/ds = 2π sin θ · (direction of increasing φ), dP/dt = π · (direction of increasing θ).
    const Vec3f n = centroid.normalized();
    const Vec3f along_phi = Vec3f::UnitY().cross(n).normalized();
    const Vec3f along_theta = along_phi.cross(n).normalized();
    EXPECT_NEAR(dP_ds.normalized().dot(along_phi), 1.0f, 2e-3f) << "triangle " << t;
    EXPECT_NEAR(dP_dt.normalized().dot(along_theta), 1.0f, 2e-3f) << "triangle " << t;
    // A flat triangle's |dP/ds| is that of one of its rings: between its vertices' 2π sin θ.
    float low = 1e9f, high = 0.0f;
    for (int k = 0; k < 3; ++k) {
      const float ring = kTwoPi * std::sin(std::acos(std::clamp(sphere.positions[c[k]].y(), -1.0f, 1.0f)));
      low = std::min(low, ring), high = std::max(high, ring);
    }
    EXPECT_GE(dP_ds.norm(), 0.99f * low) << "triangle " << t;
    EXPECT_LE(dP_ds.norm(), 1.01f * high) << "triangle " << t;
    EXPECT_NEAR(dP_dt.norm(), kPi, 0.03f * kPi) << "triangle " << t;
    const float s0 = projection.project(sphere.positions[c[0]], Vec2f::Zero()).x();
    for (int k = 1; k < 3; ++k)
      if (std::abs(projection.project(sphere.positions[c[k]], Vec2f::Zero()).x() - s0) > 0.5f) ++seam;
    ++checked;
  }
  EXPECT_GT(checked, 1000);
  EXPECT_GT(seam, 0);  // some triangles did straddle the seam and still passed
}

}  // namespace
}  // namespace limner
