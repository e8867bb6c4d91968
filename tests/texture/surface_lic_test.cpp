// Surface LIC: streamlines against analytic curves on a plane and a cylinder,
// LIC of functions whose average along a line is known, the anisotropy LIC
// must create, Fast LIC against the exact per-point path, and the patches of
// coarse triangles (texture/lic_patches.h) against the analytic LIC of a
// constant-direction field on a plane (a 1-D box filter of the noise along
// it, summed here directly, without streamlines), seamless across an edge
// whose triangles have different resolutions, the same for any thread count.
#include "texture/lic_patches.h"
#include "texture/lic_texture.h"
#include "texture/noise_texture.h"
#include "texture/surface_lic.h"

#include "core/error.h"
#include "core/random.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <set>
#include <vector>

namespace limner {
namespace {

// The square [−1, 1]² in the plane z = 0, n × n quads; diagonals alternate
// so that streamlines meet edges of three directions.
TriangleMesh plane_mesh(int n) {
  TriangleMesh mesh;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) mesh.positions.emplace_back(-1.0f + 2.0f * i / n, -1.0f + 2.0f * j / n, 0.0f);
  auto index = [n](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = index(i, j), b = index(i + 1, j), c = index(i + 1, j + 1), d = index(i, j + 1);
      if ((i + j) % 2 == 0) {
        mesh.triangles.emplace_back(a, b, c);
        mesh.triangles.emplace_back(a, c, d);
      } else {
        mesh.triangles.emplace_back(a, b, d);
        mesh.triangles.emplace_back(b, c, d);
      }
    }
  return mesh;
}

// An open cylinder of radius R around the Y axis, y in [−1, 1]: `around`
// vertices per ring (the ring closes on itself), `rings` + 1 rings.
constexpr float kRadius = 1.0f;
TriangleMesh cylinder_mesh(int around, int rings) {
  TriangleMesh mesh;
  for (int j = 0; j <= rings; ++j)
    for (int i = 0; i < around; ++i) {
      const float theta = 2.0f * kPi * i / around;
      mesh.positions.emplace_back(kRadius * std::cos(theta), -1.0f + 2.0f * j / rings, kRadius * std::sin(theta));
    }
  auto index = [around](int i, int j) { return j * around + (i % around); };
  for (int j = 0; j < rings; ++j)
    for (int i = 0; i < around; ++i) {
      const int a = index(i, j), b = index(i + 1, j), c = index(i + 1, j + 1), d = index(i, j + 1);
      mesh.triangles.emplace_back(a, d, c);  // counter-clockwise seen from outside
      mesh.triangles.emplace_back(a, c, b);
    }
  return mesh;
}

std::vector<Vec3f> constant_field(const TriangleMesh& mesh, const Vec3f& direction) {
  return std::vector<Vec3f>(mesh.vertex_count(), direction.normalized());
}

float angle_of(const Vec3f& p) { return std::atan2(p.z(), p.x()); }

// The triangle of a plane mesh containing (x, y), with its barycentrics.
SurfaceLocation locate_on_plane(const TriangleMesh& mesh, float x, float y) {
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Vec3f p0 = mesh.positions[mesh.triangles[t][0]], p1 = mesh.positions[mesh.triangles[t][1]],
                p2 = mesh.positions[mesh.triangles[t][2]];
    Eigen::Matrix2f m;
    m << p1.x() - p0.x(), p2.x() - p0.x(), p1.y() - p0.y(), p2.y() - p0.y();
    const Vec2f uv = m.inverse() * Vec2f(x - p0.x(), y - p0.y());
    if (uv.x() >= 0.0f && uv.y() >= 0.0f && uv.x() + uv.y() <= 1.0f) return {int(t), uv};
  }
  ADD_FAILURE() << "no triangle at " << x << ", " << y;
  return {};
}

// Point on the cylinder at angle theta and height y, located by the mesh's layout.
SurfaceLocation locate_on_cylinder(const TriangleMesh& mesh, int around, int rings, float theta, float y) {
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    // Unroll the triangle into (angle, y) and solve there: cylinder triangles
    // are flat strips of the surface, so the chord's barycentrics are these.
    Vec2f q[3];
    for (int k = 0; k < 3; ++k) {
      const Vec3f& p = mesh.positions[mesh.triangles[t][k]];
      float a = angle_of(p);
      if (a < 0.0f) a += 2.0f * kPi;
      q[k] = Vec2f(a, p.y());
    }
    for (int k = 1; k < 3; ++k)  // the triangle across the seam
      if (q[k].x() - q[0].x() > kPi) q[k].x() -= 2.0f * kPi;
      else if (q[0].x() - q[k].x() > kPi) q[k].x() += 2.0f * kPi;
    for (float shift : {0.0f, 2.0f * kPi, -2.0f * kPi}) {
      Eigen::Matrix2f m;
      m << q[1].x() - q[0].x(), q[2].x() - q[0].x(), q[1].y() - q[0].y(), q[2].y() - q[0].y();
      const Vec2f uv = m.inverse() * Vec2f(theta + shift - q[0].x(), y - q[0].y());
      if (uv.x() >= 0.0f && uv.y() >= 0.0f && uv.x() + uv.y() <= 1.0f) return {int(t), uv};
    }
  }
  (void)around;
  (void)rings;
  ADD_FAILURE() << "no triangle at angle " << theta << ", y " << y;
  return {};
}

// ---------------------------------------------------------------- tracing

TEST(SurfaceStreamlines, ConstantFieldOnPlaneIsAStraightLineSampledEveryStep) {
  const TriangleMesh mesh = plane_mesh(20);
  const SurfaceStreamlines streamlines(mesh, constant_field(mesh, Vec3f(1, 0, 0)));
  const float x0 = -0.7f, y0 = 0.1234f, step = 0.013f, length = 1.2f;
  const SurfaceLocation start = locate_on_plane(mesh, x0, y0);
  for (float sign : {1.0f, -1.0f}) {
    const float reach = sign > 0 ? length : 1.0f + x0;  // backwards the plane ends at x = −1
    std::vector<StreamlineSample> samples;
    const int count =
        streamlines.trace(start, sign, step, length, [&](const StreamlineSample& s) { samples.push_back(s); });
    ASSERT_EQ(count, int(samples.size()));
    EXPECT_EQ(count, int(std::floor(reach / step))) << "sign " << sign;
    std::set<int> triangles;
    for (int k = 0; k < count; ++k) {
      const StreamlineSample& s = samples[k];
      EXPECT_NEAR(s.position.y(), y0, 1e-5f);
      EXPECT_NEAR(s.position.z(), 0.0f, 1e-6f);
      EXPECT_NEAR(s.position.x(), x0 + sign * step * (k + 1), 2e-5f * (k + 1));
      EXPECT_NEAR(s.arc_length, step * (k + 1), 1e-5f);
      if (k > 0) {
        EXPECT_NEAR((s.position - samples[k - 1].position).norm(), step, 1e-5f);
      }
      triangles.insert(s.triangle);
    }
    // Both triangles of every quad (0.1 wide) it crosses.
    EXPECT_GE(triangles.size(), size_t(2 * std::floor(reach / 0.1f))) << "sign " << sign;
  }
}

TEST(SurfaceStreamlines, StreamlinesAlongEdgesAndThroughVertices) {
  // Starting at a vertex, with the field along the grid lines or along the
  // diagonals some triangles use: the path runs along edges and through
  // vertices, where the side it is on is ambiguous.
  const int n = 16;
  const TriangleMesh mesh = plane_mesh(n);
  const int start_vertex = 4 * (n + 1) + 4;  // (−0.5, −0.5)
  const Vec3f p0 = mesh.positions[start_vertex];
  for (const Vec3f& direction : {Vec3f(1, 0, 0), Vec3f(0, 1, 0), Vec3f(1, 1, 0), Vec3f(1, -1, 0)}) {
    const SurfaceStreamlines streamlines(mesh, constant_field(mesh, direction));
    const Vec3f d = direction.normalized();
    const float step = 0.01f, length = 1.0f;
    std::vector<StreamlineSample> samples;
    streamlines.trace(streamlines.vertex_location(start_vertex), 1.0f, step, length,
                      [&](const StreamlineSample& s) { samples.push_back(s); });
    // Along (1, −1) the plane ends at y = −1, 0.5·√2 away.
    const float reach = direction.y() < 0 ? 0.5f * std::sqrt(2.0f) : length;
    EXPECT_EQ(int(samples.size()), int(std::floor(reach / step * (1 + 1e-4f)))) << direction.transpose();
    for (size_t k = 0; k < samples.size(); ++k) {
      const Vec3f expected = p0 + d * step * float(k + 1);
      EXPECT_LT((samples[k].position - expected).norm(), 1e-4f) << direction.transpose() << " sample " << k;
    }
  }
}

TEST(SurfaceStreamlines, AxialFieldOnCylinderFollowsAGenerator) {
  const int around = 48, rings = 20;
  const TriangleMesh mesh = cylinder_mesh(around, rings);
  const SurfaceStreamlines streamlines(mesh, constant_field(mesh, Vec3f(0, 1, 0)));
  const float theta = 0.37f, y0 = -0.6f, step = 0.01f;
  const SurfaceLocation start = locate_on_cylinder(mesh, around, rings, theta, y0);
  const Vec3f p_start = streamlines.position(start);
  // The chord's barycentrics are not linear in the angle: about there.
  EXPECT_NEAR(angle_of(p_start), theta, 1e-3f);
  std::vector<StreamlineSample> samples;
  streamlines.trace(start, 1.0f, step, 1.2f, [&](const StreamlineSample& s) { samples.push_back(s); });
  ASSERT_EQ(samples.size(), 120u);
  std::set<int> triangles;
  for (size_t k = 0; k < samples.size(); ++k) {
    const StreamlineSample& s = samples[k];
    EXPECT_NEAR(angle_of(s.position), angle_of(p_start), 1e-5f) << k;
    EXPECT_NEAR(Vec2f(s.position.x(), s.position.z()).norm(), Vec2f(p_start.x(), p_start.z()).norm(), 1e-5f);
    EXPECT_NEAR(s.position.y(), y0 + step * float(k + 1), 1e-4f) << k;
    // The reported triangle holds the point.
    const float w0 = 1.0f - s.barycentric.x() - s.barycentric.y();
    EXPECT_GE(std::min({w0, s.barycentric.x(), s.barycentric.y()}), -1e-5f);
    triangles.insert(s.triangle);
  }
  // 1.2 of height over rings of height 0.1, two triangles per ring.
  EXPECT_GE(triangles.size(), 24u);
}

TEST(SurfaceStreamlines, CircumferentialFieldOnCylinderFollowsACircle) {
  const int around = 64, rings = 10;
  const TriangleMesh mesh = cylinder_mesh(around, rings);
  std::vector<Vec3f> field;
  for (const Vec3f& p : mesh.positions) field.push_back(Vec3f(-p.z(), 0.0f, p.x()).normalized());
  const SurfaceStreamlines streamlines(mesh, field);
  const float y0 = 0.25f, step = 0.02f;
  const SurfaceLocation start = locate_on_cylinder(mesh, around, rings, 0.1f, y0);
  const float inscribed = kRadius * std::cos(kPi / around);  // the facets sag this far in
  // The facets' perimeter: an arc length s advances the angle by s / (R·sinc(π/M)), to first order.
  const float arc_per_radian = kRadius * std::sin(kPi / around) / (kPi / around);
  float previous_angle = angle_of(streamlines.position(start)), unwrapped = 0.0f;
  int count = 0;
  streamlines.trace(start, 1.0f, step, 7.0f, [&](const StreamlineSample& s) {
    ++count;
    EXPECT_NEAR(s.position.y(), y0, 1e-5f);
    const float r = Vec2f(s.position.x(), s.position.z()).norm();
    EXPECT_GE(r, inscribed - 1e-5f);
    EXPECT_LE(r, kRadius + 1e-5f);
    float delta = angle_of(s.position) - previous_angle;
    if (delta < -kPi) delta += 2.0f * kPi;
    EXPECT_GT(delta, 0.0f) << "turns one way (counter-clockwise seen from +Y... along the field)";
    unwrapped += delta;
    previous_angle = angle_of(s.position);
    EXPECT_NEAR(unwrapped, s.arc_length / arc_per_radian, 2e-3f * s.arc_length + 1e-3f);
  });
  EXPECT_EQ(count, 350);
  EXPECT_GT(unwrapped, 2.0f * kPi) << "went once around and on across the seam";
}

TEST(SurfaceStreamlines, StopsAtTheBoundary) {
  const int around = 32, rings = 8;
  const TriangleMesh mesh = cylinder_mesh(around, rings);
  const SurfaceStreamlines streamlines(mesh, constant_field(mesh, Vec3f(0, 1, 0)));
  const SurfaceLocation start = locate_on_cylinder(mesh, around, rings, 1.0f, 0.905f);
  for (float sign : {1.0f, -1.0f}) {
    float last_y = 0.905f;
    const int count = streamlines.trace(start, sign, 0.01f, 10.0f, [&](const StreamlineSample& s) {
      last_y = s.position.y();
    });
    // The rim is at y = ±1: 9 samples up (to 0.995), 190 down (to −0.995).
    EXPECT_EQ(count, sign > 0 ? 9 : 190);
    EXPECT_LE(std::abs(last_y), 1.0f);
    EXPECT_GT(std::abs(last_y), 0.99f);
  }
}

TEST(SurfaceStreamlines, VanishingFieldAndDegenerateTrianglesStopTheTrace) {
  TriangleMesh mesh = plane_mesh(4);
  const SurfaceStreamlines zero(mesh, std::vector<Vec3f>(mesh.vertex_count(), Vec3f::Zero()));
  const SurfaceLocation start = locate_on_plane(mesh, 0.1f, 0.2f);
  EXPECT_EQ(zero.trace(start, 1.0f, 0.01f, 1.0f, [](const StreamlineSample&) {}), 0);
  // LIC where nothing can be traced is the field at the point.
  const ScalarField3D f = [](const Vec3f& p) { return 3.0f * p.x() + p.y(); };
  EXPECT_NEAR(lic_at_point(zero, start, f, LicParams{}), 3.0f * 0.1f + 0.2f, 1e-5f);
  // A zero-area triangle (a repeated vertex) is a wall.
  mesh.triangles.emplace_back(0, 0, 1);
  const SurfaceStreamlines with_degenerate(mesh, constant_field(mesh, Vec3f(1, 0, 0)));
  EXPECT_EQ(with_degenerate.trace({int(mesh.triangles.size()) - 1, Vec2f(0.3f, 0.3f)}, 1.0f, 0.01f, 1.0f,
                                  [](const StreamlineSample&) {}),
            0);
}

TEST(SurfaceStreamlines, RejectsMismatchedInput) {
  const TriangleMesh mesh = plane_mesh(2);
  EXPECT_THROW(SurfaceStreamlines(mesh, std::vector<Vec3f>(3, Vec3f(1, 0, 0))), Error);
  TriangleMesh broken = mesh;
  broken.triangles.emplace_back(0, 1, 99);
  EXPECT_THROW(SurfaceStreamlines(broken, constant_field(broken, Vec3f(1, 0, 0))), Error);
  const SurfaceStreamlines streamlines(mesh, constant_field(mesh, Vec3f(1, 0, 0)));
  const ScalarField3D f = [](const Vec3f&) { return 0.0f; };
  EXPECT_THROW(lic_at_point(streamlines, {0, Vec2f(0.2f, 0.2f)}, f, LicParams{-1.0f}), Error);
  EXPECT_THROW(lic_at_point(streamlines, {0, Vec2f(0.2f, 0.2f)}, f, LicParams{0.5f, -0.1f}), Error);
  EXPECT_THROW(lic_at_point(streamlines, {99, Vec2f(0.2f, 0.2f)}, f, LicParams{}), Error);
}

// ---------------------------------------------------------------- LIC values

TEST(SurfaceLic, FunctionConstantAlongStreamlinesIsUnchanged) {
  const TriangleMesh mesh = plane_mesh(20);
  const SurfaceStreamlines streamlines(mesh, constant_field(mesh, Vec3f(1, 0, 0)));
  const ScalarField3D f = [](const Vec3f& p) { return std::sin(3.0f * p.y()) + 0.5f; };
  for (LicKernel kernel : {LicKernel::Box, LicKernel::Hann})
    for (float x : {-0.9f, 0.0f, 0.95f})  // the kernel is cut by the boundary at ±0.9
      for (float y : {-0.77f, 0.0513f, 0.6f}) {
        const float value = lic_at_point(streamlines, locate_on_plane(mesh, x, y), f, {0.5f, 0.0f, kernel});
        EXPECT_NEAR(value, std::sin(3.0f * y) + 0.5f, 1e-5f) << x << ", " << y;
      }
}

TEST(SurfaceLic, LinearFunctionAlongStreamlinesAveragesToTheCentre) {
  const TriangleMesh mesh = plane_mesh(20);
  const SurfaceStreamlines streamlines(mesh, constant_field(mesh, Vec3f(1, 0, 0)));
  const ScalarField3D f = [](const Vec3f& p) { return 2.0f + p.x(); };
  for (LicKernel kernel : {LicKernel::Box, LicKernel::Hann})
    for (float x : {-0.5f, 0.0f, 0.31f}) {
      const float value = lic_at_point(streamlines, locate_on_plane(mesh, x, 0.2f), f, {0.8f, 0.0f, kernel});
      EXPECT_NEAR(value, 2.0f + x, 1e-5f) << "symmetric kernel";
    }
  // Near the boundary x = 1 the forward half is cut: a box averages the
  // samples x0 + k·h, k = −n … K, where K = floor((1 − x0) / h).
  const float x0 = 0.8234f, length = 0.8f, step = 0.01f;
  const int n = 40, K = int(std::floor((1.0f - x0) / step));
  const float expected = 2.0f + x0 + step * float(K - n) / 2.0f;
  EXPECT_NEAR(lic_at_point(streamlines, locate_on_plane(mesh, x0, 0.2f), f, {length, step, LicKernel::Box}), expected,
              1e-4f);
}

TEST(SurfaceLic, NoiseBecomesSmoothAlongTheFieldOnly) {
  const TriangleMesh mesh = plane_mesh(40);
  const SurfaceStreamlines streamlines(mesh, constant_field(mesh, Vec3f(1, 0, 0)));
  const NoiseTexture noise({0.1f, 1, 3});
  const ScalarField3D f = [&](const Vec3f& p) { return noise.evaluate(p); };
  const LicParams params{0.5f, 0.0f, LicKernel::Hann};
  // Structure function D(δ) = mean (g(p + δ·e) − g(p))² at a lag of half the noise scale.
  const float lag = 0.05f;
  auto structure = [&](auto&& g, const Vec2f& offset) {
    double sum = 0.0;
    int count = 0;
    for (int j = 0; j < 12; ++j)
      for (int i = 0; i < 12; ++i) {
        const Vec2f p(-0.6f + 0.1f * i + 0.0031f, -0.6f + 0.1f * j + 0.0017f);
        const double d = g(p + lag * offset) - g(p);
        sum += d * d;
        ++count;
      }
    return sum / count;
  };
  auto lic = [&](const Vec2f& p) { return lic_at_point(streamlines, locate_on_plane(mesh, p.x(), p.y()), f, params); };
  auto raw = [&](const Vec2f& p) { return f(Vec3f(p.x(), p.y(), 0.0f)); };
  const double raw_along = structure(raw, Vec2f(1, 0)), raw_across = structure(raw, Vec2f(0, 1));
  const double lic_along = structure(lic, Vec2f(1, 0)), lic_across = structure(lic, Vec2f(0, 1));
  // The noise itself is isotropic; LIC keeps variation across the field and removes it along.
  EXPECT_GT(raw_along, 0.5 * raw_across);
  EXPECT_LT(raw_along, 2.0 * raw_across);
  EXPECT_LT(lic_along, 0.1 * lic_across) << lic_along << " vs " << lic_across;
  EXPECT_LT(lic_along, 0.1 * raw_along);
}

// ---------------------------------------------------------------- Fast LIC

// A helix field on the cylinder whose pitch changes with height, so
// streamlines curve and cross edges at every angle.
std::vector<Vec3f> helix_field(const TriangleMesh& mesh) {
  std::vector<Vec3f> field;
  for (const Vec3f& p : mesh.positions) {
    const float alpha = 0.6f + 0.5f * p.y();
    const Vec3f tangent = Vec3f(-p.z(), 0.0f, p.x()).normalized();
    field.push_back(std::cos(alpha) * Vec3f(0, 1, 0) + std::sin(alpha) * tangent);
  }
  return field;
}

// A vortex around the plane's centre; it vanishes at the centre vertex.
std::vector<Vec3f> vortex_field(const TriangleMesh& mesh) {
  std::vector<Vec3f> field;
  for (const Vec3f& p : mesh.positions) {
    const Vec3f d(-p.y(), p.x(), 0.0f);
    field.push_back(d.norm() > 0.0f ? Vec3f(d.normalized()) : Vec3f::Zero());
  }
  return field;
}

TEST(LicTexture, FastLicMatchesTheExactPathAtTheVertices) {
  // Each vertex takes the Fast LIC value of a sample within r = kCoverageRadius·h
  // of it (zero for seeds), on a streamline traced with the same steps, so
  // |fast − exact| ≤ r·|∇I| ≤ r·|∇f|, with |∇f| ≤ 0.5·G·(1 + 2·0.5) / noise_scale
  // for two octaves and G ≈ 2 bounding the gradient of improved noise.
  // Where the streamline runs into the boundary the window's length itself
  // jumps between neighbouring streamlines, so the bound is for vertices
  // whose exact streamline is full length both ways; the mean is over all.
  const float noise_scale = 0.3f;
  const NoiseTexture noise({noise_scale, 2, 11});
  const ScalarField3D f = [&](const Vec3f& p) { return noise.evaluate(p); };
  const double gradient_bound = 0.5 * 2.0 * (1.0 + 2.0 * 0.5) / noise_scale;
  struct Case {
    const char* name;
    TriangleMesh mesh;
    std::vector<Vec3f> field;
  };
  std::vector<Case> cases;
  {
    TriangleMesh cylinder = cylinder_mesh(96, 48);
    std::vector<Vec3f> field = helix_field(cylinder);
    cases.push_back({"cylinder, helix", std::move(cylinder), std::move(field)});
    TriangleMesh plane = plane_mesh(70);
    field = vortex_field(plane);
    cases.push_back({"plane, vortex", std::move(plane), std::move(field)});
  }
  for (const Case& c : cases) {
    const SurfaceStreamlines streamlines(c.mesh, c.field);
    for (LicKernel kernel : {LicKernel::Box, LicKernel::Hann}) {
      const LicParams params{0.6f, 0.0f, kernel};
      const float step = streamlines.resolved_step(params);
      const int n = streamlines.samples_per_side(params);
      LicBuildStats stats;
      const std::vector<float> fast = LicTexture::build(streamlines, f, params, &stats).vertex_values();
      const std::vector<float> exact = LicTexture::build_exact(streamlines, f, params).vertex_values();
      const double bound = LicTexture::kCoverageRadius * step * gradient_bound;
      double mean = 0.0, interior_max = 0.0;
      int interior = 0;
      for (size_t v = 0; v < fast.size(); ++v) {
        const double e = std::abs(double(fast[v]) - double(exact[v]));
        mean += e / double(fast.size());
        const SurfaceLocation at = streamlines.vertex_location(int(v));
        auto nothing = [](const StreamlineSample&) {};
        if (streamlines.trace(at, 1.0f, step, n * step, nothing) == n &&
            streamlines.trace(at, -1.0f, step, n * step, nothing) == n) {
          interior_max = std::max(interior_max, e);
          ++interior;
        }
      }
      EXPECT_GT(interior, int(fast.size() / 2)) << c.name;
      EXPECT_LT(interior_max, bound) << c.name << ", kernel " << int(kernel);
      EXPECT_LT(mean, 0.1 * bound) << c.name << ", kernel " << int(kernel);
      // Fast LIC's point: far fewer field evaluations than (2n + 1) per vertex.
      EXPECT_LT(double(stats.samples), 0.25 * double(2 * n + 1) * double(c.mesh.vertex_count())) << c.name;
      EXPECT_GT(stats.streamlines, 0u);
    }
  }
}

TEST(LicTexture, ScrambledFieldGivesAveragesOfTheField) {
  // Random, unoriented directions (not even tangent): the worst input the
  // tracer meets. Every LIC value is a weighted average of field values, so
  // it lies within the field's range, whatever the streamlines did.
  const TriangleMesh mesh = cylinder_mesh(80, 40);
  std::vector<Vec3f> field;
  HashRng rng(42);
  for (size_t v = 0; v < mesh.vertex_count(); ++v)
    field.push_back(Vec3f(rng.next_range(-1, 1), rng.next_range(-1, 1), rng.next_range(-1, 1)).normalized());
  const SurfaceStreamlines streamlines(mesh, field);
  const ScalarField3D f = [](const Vec3f& p) { return 0.25f + 0.5f * (0.5f + 0.5f * std::sin(9.0f * p.x() + 5.0f * p.y())); };
  for (LicKernel kernel : {LicKernel::Box, LicKernel::Hann}) {
    const LicParams params{0.5f, 0.0f, kernel};
    for (const LicTexture& texture :
         {LicTexture::build(streamlines, f, params), LicTexture::build_exact(streamlines, f, params)})
      for (float value : texture.vertex_values()) {
        EXPECT_GE(value, 0.25f - 1e-6f);
        EXPECT_LE(value, 0.75f + 1e-6f);
      }
  }
}

TEST(LicTexture, FastLicIsExactForFunctionsConstantAlongStreamlines) {
  const TriangleMesh mesh = cylinder_mesh(64, 32);
  const SurfaceStreamlines streamlines(mesh, constant_field(mesh, Vec3f(0, 1, 0)));
  const ScalarField3D f = [](const Vec3f& p) { return 0.5f + 0.4f * p.x() * p.z(); };  // constant along Y
  for (LicKernel kernel : {LicKernel::Box, LicKernel::Hann}) {
    const LicTexture texture = LicTexture::build(streamlines, f, {0.5f, 0.0f, kernel});
    for (size_t v = 0; v < mesh.vertex_count(); ++v)
      EXPECT_NEAR(texture.vertex_values()[v], f(mesh.positions[v]), 1e-5f) << v;
  }
}

TEST(LicTexture, InterpolatesVertexValues) {
  const TriangleMesh mesh = plane_mesh(8);
  const SurfaceStreamlines streamlines(mesh, constant_field(mesh, Vec3f(1, 0, 0)));
  const ScalarField3D f = [](const Vec3f& p) { return p.y() * p.y(); };
  const LicTexture texture = LicTexture::build(streamlines, f, LicParams{});
  const std::vector<float>& values = texture.vertex_values();
  for (int t : {0, 17, 101}) {
    const Vec3i tri = mesh.triangles[t];
    EXPECT_FLOAT_EQ(texture.evaluate(t, Vec2f(0, 0)), values[tri[0]]);
    EXPECT_FLOAT_EQ(texture.evaluate(t, Vec2f(1, 0)), values[tri[1]]);
    EXPECT_FLOAT_EQ(texture.evaluate(t, Vec2f(0, 1)), values[tri[2]]);
    EXPECT_NEAR(texture.evaluate(t, Vec2f(0.25f, 0.5f)),
                0.25f * values[tri[0]] + 0.25f * values[tri[1]] + 0.5f * values[tri[2]], 1e-6f);
  }
}

TEST(LicTexture, DeterministicAndIndependentOfThreadCount) {
  const TriangleMesh mesh = cylinder_mesh(256, 140);  // several blocks of vertices
  ASSERT_GT(mesh.vertex_count(), size_t(2 * LicTexture::kBlockSize));
  const SurfaceStreamlines streamlines(mesh, helix_field(mesh));
  const NoiseTexture noise({0.2f, 1, 5}), other({0.4f, 3, 6});
  const ScalarField3D f = [&](const Vec3f& p) { return noise.evaluate(p); };
  const ScalarField3D g = [&](const Vec3f& p) { return other.evaluate(p); };
  const LicParams params{0.4f, 0.0f, LicKernel::Hann};
  const std::vector<float> first = LicTexture::build(streamlines, f, params).vertex_values();
  const std::vector<float> second = LicTexture::build(streamlines, f, params).vertex_values();
  std::vector<float> serial;
  {
    tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
    serial = LicTexture::build(streamlines, f, params).vertex_values();
  }
  EXPECT_EQ(first, second);
  EXPECT_EQ(first, serial);
  // Several fields along shared streamlines give each field's own texture.
  const ScalarField3D both[] = {f, g};
  const std::vector<LicTexture> layers = LicTexture::build(streamlines, both, params);
  ASSERT_EQ(layers.size(), 2u);
  EXPECT_EQ(layers[0].vertex_values(), first);
  EXPECT_EQ(layers[1].vertex_values(), LicTexture::build(streamlines, g, params).vertex_values());
}

// ---------------------------------------------------------------- patches

struct Errors {
  double patched = 0.0, vertices_only = 0.0, exact = 0.0, deviation = 0.0;  // RMS
};

TEST(LicPatches, ConstantFieldOnACoarsePlaneIsABoxFilterOfTheNoiseAlongIt) {
  // 8 triangles with edges of 1 and 1.41 against a noise scale of 0.1: far too
  // coarse for vertex values. Along a constant field e_x, with a box kernel of
  // 2n + 1 samples h apart, LIC at (x, y) is (1 / (2n + 1)) Σ_j f(x + j·h, y),
  // for points whose streamline stays on the plane.
  const TriangleMesh mesh = plane_mesh(2);
  const SurfaceStreamlines streamlines(mesh, std::vector<Vec3f>(mesh.vertex_count(), Vec3f(1, 0, 0)));
  const float noise_scale = 0.1f;
  const NoiseTexture noise({noise_scale, 1, 7});
  const ScalarField3D f = [&](const Vec3f& p) { return noise.evaluate(p); };
  const float h = 0.01f;
  const int n = 20;
  const LicParams params{2.0f * n * h, h, LicKernel::Box};
  ASSERT_EQ(streamlines.samples_per_side(params), n);
  LicTexture texture = LicTexture::build(streamlines, f, params);
  const LicTexture vertices_only = texture;
  texture.add_patches(streamlines, f, params, 0.5f * noise_scale);
  ASSERT_NE(texture.patches(), nullptr);
  EXPECT_EQ(texture.patches()->patched_triangles(), mesh.triangle_count());
  EXPECT_EQ(texture.patches()->exact_triangles(), 0u);

  HashRng rng(3);
  Errors e;
  double sum = 0.0, sum_squares = 0.0;
  const int count = 2000;
  for (int k = 0; k < count; ++k) {
    const float x = rng.next_range(-0.75f, 0.75f), y = rng.next_range(-0.75f, 0.75f);
    double truth = 0.0;
    for (int j = -n; j <= n; ++j) truth += f(Vec3f(x + float(j) * h, y, 0.0f));
    truth /= double(2 * n + 1);
    const SurfaceLocation at = locate_on_plane(mesh, x, y);
    auto squared = [&](double value) { return (value - truth) * (value - truth) / count; };
    e.patched += squared(texture.evaluate(at.triangle, at.barycentric));
    e.vertices_only += squared(vertices_only.evaluate(at.triangle, at.barycentric));
    e.exact += squared(lic_at_point(streamlines, at, f, params));
    sum += truth;
    sum_squares += truth * truth;
  }
  e.patched = std::sqrt(e.patched);
  e.vertices_only = std::sqrt(e.vertices_only);
  e.exact = std::sqrt(e.exact);
  e.deviation = std::sqrt(sum_squares / count - (sum / count) * (sum / count));
  // The reference path is the analytic sum (up to float rounding); the LIC'd
  // noise has structure (σ 0.067); the patches' RMSE stays within 0.15 σ
  // (0.0065, 0.097 σ, when written), where the 9 vertices alone miss by more
  // than σ itself (1.3 σ).
  EXPECT_LT(e.exact, 1e-5);
  EXPECT_GT(e.deviation, 0.03);
  EXPECT_LT(e.patched, 0.15 * e.deviation) << "patched RMSE " << e.patched << ", deviation " << e.deviation;
  EXPECT_GT(e.vertices_only, e.deviation) << "vertex-only RMSE " << e.vertices_only;
}

TEST(LicPatches, SeamlessAcrossAnEdgeBetweenResolutions) {
  // Two triangles on the edge (0, 0)–(1, 0): a tall one (its long sides need
  // N = 64 at spacing 0.05) and a flat one (N = 32, from the shared edge).
  TriangleMesh mesh;
  mesh.positions = {Vec3f(0, 0, 0), Vec3f(1, 0, 0), Vec3f(0.5f, 2.0f, 0), Vec3f(0.5f, -0.1f, 0)};
  mesh.triangles = {Vec3i(0, 1, 2), Vec3i(1, 0, 3)};
  const std::vector<Vec3f> field = {Vec3f(0.6f, 0.8f, 0), Vec3f(0.8f, 0.6f, 0), Vec3f(0, 1, 0), Vec3f(1, 0, 0)};
  const SurfaceStreamlines streamlines(mesh, field);
  const NoiseTexture noise({0.1f, 2, 5});
  const ScalarField3D f = [&](const Vec3f& p) { return noise.evaluate(p); };
  const LicParams params{0.3f, 0.0f, LicKernel::Hann};
  LicTexture texture = LicTexture::build(streamlines, f, params);
  texture.add_patches(streamlines, f, params, 0.05f);
  ASSERT_EQ(texture.patches()->resolution(0), 64);
  ASSERT_EQ(texture.patches()->resolution(1), 32);
  double largest_jump = 0.0, largest_step = 0.0;
  float previous = texture.evaluate(0, Vec2f(0, 0));
  for (int k = 0; k <= 1000; ++k) {
    const float t = float(k) / 1000.0f;  // (t, 0): barycentric u = t in triangle 0, 1 − t from corner 1 in triangle 1
    const float tall = texture.evaluate(0, Vec2f(t, 0.0f));
    const float flat = texture.evaluate(1, Vec2f(1.0f - t, 0.0f));
    largest_jump = std::max(largest_jump, double(std::abs(tall - flat)));
    largest_step = std::max(largest_step, double(std::abs(tall - previous)));
    previous = tall;
  }
  EXPECT_LT(largest_jump, 1e-5);
  EXPECT_GT(largest_step, 0.0);  // the edge has texture, not a constant
}

TEST(LicPatches, SameValuesForAnyThreadCountAndFillingOrder) {
  const TriangleMesh mesh = plane_mesh(3);
  std::vector<Vec3f> field;
  for (const Vec3f& p : mesh.positions) field.push_back(Vec3f(-p.y() - 0.3f, p.x() + 0.2f, 0.0f).normalized());
  const SurfaceStreamlines streamlines(mesh, field);
  const NoiseTexture noise({0.08f, 2, 9});
  const ScalarField3D f = [&](const Vec3f& p) { return noise.evaluate(p); };
  const LicParams params{0.3f, 0.0f, LicKernel::Hann};
  const LicTexture base = LicTexture::build(streamlines, f, params);
  std::vector<SurfaceLocation> points;
  HashRng rng(11);
  for (int k = 0; k < 4000; ++k) points.push_back(locate_on_plane(mesh, rng.next_range(-0.99f, 0.99f), rng.next_range(-0.99f, 0.99f)));

  std::vector<float> serial(points.size()), parallel(points.size()), reversed(points.size());
  {
    tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
    LicTexture texture = base;
    texture.add_patches(streamlines, f, params, 0.04f);
    for (size_t k = 0; k < points.size(); ++k) serial[k] = texture.evaluate(points[k].triangle, points[k].barycentric);
  }
  {
    LicTexture texture = base;
    texture.add_patches(streamlines, f, params, 0.04f);
    tbb::parallel_for(size_t(0), points.size(), [&](size_t k) {
      parallel[k] = texture.evaluate(points[k].triangle, points[k].barycentric);
    });
  }
  {
    LicTexture texture = base;
    texture.add_patches(streamlines, f, params, 0.04f);
    for (size_t k = points.size(); k-- > 0;) reversed[k] = texture.evaluate(points[k].triangle, points[k].barycentric);
  }
  EXPECT_EQ(serial, parallel);
  EXPECT_EQ(serial, reversed);
}

TEST(LicPatches, TrianglesFineEnoughKeepTheVertexValues) {
  const TriangleMesh mesh = plane_mesh(40);  // edges of 0.05 and 0.07
  const SurfaceStreamlines streamlines(mesh, std::vector<Vec3f>(mesh.vertex_count(), Vec3f(1, 0, 0)));
  const ScalarField3D f = [](const Vec3f& p) { return 0.5f + 0.4f * std::sin(7.0f * p.y()); };
  LicTexture texture = LicTexture::build(streamlines, f, LicParams{});
  const LicTexture plain = texture;
  texture.add_patches(streamlines, f, LicParams{}, 0.1f);
  EXPECT_EQ(texture.patches(), nullptr);
  for (int t : {0, 333, 1999})
    EXPECT_EQ(texture.evaluate(t, Vec2f(0.2f, 0.3f)), plain.evaluate(t, Vec2f(0.2f, 0.3f)));
}

}  // namespace
}  // namespace limner
