#include "geometry/direction_field.h"

#include "geometry/curvature.h"
#include "test_meshes.h"

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cmath>
#include <set>

namespace limner {
namespace {

struct Prepared {
  TriangleMesh mesh;
  MeshAdjacency adjacency;
  CurvatureField curvature;
};

Prepared prepare_subdivided(const TriangleMesh& control, int level) {
  SubdividedSurface surface = subdivide_with_curvature(control, level);
  Prepared prepared{std::move(surface.mesh), {}, std::move(surface.curvature)};
  prepared.adjacency = build_adjacency(prepared.mesh);
  return prepared;
}

Prepared prepare_raw(const TriangleMesh& mesh) {
  Prepared prepared{mesh, build_adjacency(mesh), {}};
  prepared.curvature = estimate_curvature(prepared.mesh, prepared.adjacency);
  return prepared;
}

OrientedField orient(const Prepared& p, const std::vector<Vec3f>& directions, const OrientationOptions& options = {}) {
  return orient_direction_field(p.mesh, p.adjacency, directions, p.curvature.normals, p.curvature.k1, p.curvature.k2,
                                options);
}

int flipped_edges(const MeshAdjacency& adjacency, const std::vector<Vec3f>& direction) {
  int flips = 0;
  for (const MeshEdge& edge : adjacency.edges) flips += direction[edge.v0].dot(direction[edge.v1]) <= 0.0f;
  return flips;
}

void expect_unit_tangent(const Prepared& p, const OrientedField& field) {
  ASSERT_EQ(field.direction.size(), p.mesh.vertex_count());
  ASSERT_EQ(field.reliability.size(), p.mesh.vertex_count());
  for (size_t v = 0; v < p.mesh.vertex_count(); ++v) {
    ASSERT_TRUE(field.direction[v].allFinite()) << "vertex " << v;
    EXPECT_NEAR(field.direction[v].norm(), 1.0f, 1e-4f);
    EXPECT_NEAR(field.direction[v].dot(p.curvature.normals[v]), 0.0f, 1e-4f);
    EXPECT_GE(field.reliability[v], 0.0f);
    EXPECT_LE(field.reliability[v], 1.0f);
  }
}

// Inputs with their signs scrambled, so that orientation has work to do.
std::vector<Vec3f> scrambled(const std::vector<Vec3f>& directions, uint64_t seed) {
  std::vector<Vec3f> result = directions;
  for (size_t v = 0; v < result.size(); ++v)
    if (hash_values({seed, v}) & 1u) result[v] = -result[v];
  return result;
}

TEST(DirectionField, TorusMaxAndMinFieldsHaveNoFlips) {
  // Both principal fields of a torus are orientable (around and along the
  // tube); after orientation no edge may join opposite directions.
  const Prepared regular = prepare_subdivided(test::torus(2.0, 0.5, 48, 16), 1);
  const Prepared irregular = prepare_subdivided(test::torus(2.0, 0.5, 48, 16, {0.2f, true, 3}), 1);
  const Prepared raw = prepare_raw(test::torus(2.0, 0.5, 96, 32, {0.3f, true, 4}));
  for (const Prepared* p : {&regular, &irregular, &raw}) {
    for (const auto* directions : {&p->curvature.d1, &p->curvature.d2}) {
      const OrientedField field = orient(*p, scrambled(*directions, 5));
      expect_unit_tangent(*p, field);
      EXPECT_EQ(flipped_edges(p->adjacency, field.direction), 0);
      // No umbilics on a torus (R > r): every vertex is reliable.
      for (float r : field.reliability) EXPECT_GT(r, 0.0f);
    }
  }
}

TEST(DirectionField, KeepsTheSmoothestSeed) {
  // An ellipsoid's principal line fields have four umbilics, so no
  // orientation is seamless and where the seams fall depends on the seed.
  const Prepared p = prepare_raw(test::ellipsoid(3.0, 2.0, 1.5, 4));
  const std::vector<Vec3f> input = scrambled(p.curvature.d1, 2);
  OrientationOptions single;
  single.seeds = 1;
  single.smoothing_passes = 0;
  single.fill_passes = 0;
  std::set<double> single_results;
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    single.seed = seed;
    single_results.insert(orient(p, input, single).smoothness);
  }
  ASSERT_GT(single_results.size(), 1u) << "every seed gives the same orientation: the test would prove nothing";
  // The first of the 8 seeds of `seed` is the single seed of `seed`.
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    single.seed = seed;
    OrientationOptions several = single;
    several.seeds = 8;
    const OrientedField one = orient(p, input, single);
    const OrientedField best = orient(p, input, several);
    EXPECT_GE(best.smoothness, one.smoothness) << "seed " << seed;
    // The smoothness reported is Σ_edges d_i·d_j of the field returned.
    double sum = 0.0;
    for (const MeshEdge& edge : p.adjacency.edges) sum += double(best.direction[edge.v0].dot(best.direction[edge.v1]));
    EXPECT_NEAR(best.smoothness, sum, 1e-6 * std::abs(sum));
    // Orientation only flips signs: without smoothing every reliable output is ± its input.
    for (size_t v = 0; v < input.size(); ++v)
      if (best.reliability[v] > 0.0f) {
        EXPECT_NEAR(std::abs(best.direction[v].dot(input[v].normalized())), 1.0f, 1e-5f);
      }
  }
}

TEST(DirectionField, DeterministicAndIndependentOfThreadCount) {
  const Prepared p = prepare_raw(test::torus(2.0, 0.5, 64, 24, {0.3f, true, 6}));
  const std::vector<Vec3f> input = scrambled(p.curvature.d2, 3);
  const OrientedField first = orient(p, input);
  const OrientedField second = orient(p, input);
  EXPECT_EQ(first.direction, second.direction);
  EXPECT_EQ(first.smoothness, second.smoothness);
  OrientedField serial;
  tbb::task_arena one_thread(1);
  one_thread.execute([&] { serial = orient(p, input); });
  EXPECT_EQ(first.direction, serial.direction);
  EXPECT_EQ(first.reliability, serial.reliability);
}

void expect_follows_a_coordinate_axis(const Prepared& p, const OrientedField& field) {
  // Which axis: the one whose projection the field follows where it is
  // well away from the axis' poles.
  Vec3f axis = Vec3f::Zero();
  for (const Vec3f a : {Vec3f::UnitX(), Vec3f::UnitY(), Vec3f::UnitZ()}) {
    int aligned = 0, equatorial = 0;
    for (size_t v = 0; v < p.mesh.vertex_count(); ++v) {
      if (std::abs(p.curvature.normals[v].dot(a)) > 0.5f) continue;
      ++equatorial;
      const Vec3f t = (a - a.dot(p.curvature.normals[v]) * p.curvature.normals[v]).normalized();
      aligned += std::abs(field.direction[v].dot(t)) > 0.99f;
    }
    if (aligned == equatorial) axis = a;
  }
  ASSERT_FALSE(axis.isZero()) << "the field follows no coordinate axis";
  int flips_away_from_poles = 0;
  for (const MeshEdge& edge : p.adjacency.edges) {
    if (std::abs(p.curvature.normals[edge.v0].dot(axis)) > 0.9f) continue;
    flips_away_from_poles += field.direction[edge.v0].dot(field.direction[edge.v1]) <= 0.0f;
  }
  EXPECT_EQ(flips_away_from_poles, 0);
}

TEST(DirectionField, SphereFallsBackToASmoothGlobalField) {
  // All umbilic: no reliable vertex; the field is the projection of one
  // coordinate axis (lines of longitude), smooth away from its two poles.
  const Prepared sphere = prepare_raw(test::icosphere(2.0, 4));
  // Loop's limit of an icosahedron is not quite a sphere (k1/k2 up to about
  // 1.2 near its valence-5 vertices) but close enough to count as one.
  const Prepared limit = prepare_subdivided(test::icosahedron(), 4);
  for (const Prepared* p : {&sphere, &limit}) {
    const OrientedField field = orient(*p, scrambled(p->curvature.d1, 1));
    expect_unit_tangent(*p, field);
    for (float r : field.reliability) EXPECT_EQ(r, 0.0f);
    expect_follows_a_coordinate_axis(*p, field);
  }
}

TEST(DirectionField, FlatPlaneGetsOneDirection) {
  const Prepared p = prepare_raw(test::height_field(1.0, 16, [](double, double) { return 0.0; }));
  const OrientedField field = orient(p, p.curvature.d1);
  expect_unit_tangent(p, field);
  // Normal +z: Y is tangent everywhere, so the field is ±Y, one sign throughout.
  for (size_t v = 0; v < p.mesh.vertex_count(); ++v) {
    EXPECT_GT(std::abs(field.direction[v].y()), 0.999f);
    EXPECT_EQ(field.direction[v].y() > 0.0f, field.direction[0].y() > 0.0f);
  }
}

TEST(DirectionField, FlatRegionsAreFilledFromTheCurvedOnes) {
  // A bump in the middle of a flat square: the flat border is unreliable and
  // takes its directions from the bump; the result is still oriented.
  const Prepared p = prepare_subdivided(test::height_field(2.0, 24, [](double x, double y) {
    const double r2 = x * x + y * y;
    return r2 < 1.0 ? 0.4 * (1.0 - r2) * (1.0 - r2) * (1.0 - r2) : 0.0;
  }), 1);
  const OrientedField field = orient(p, scrambled(p.curvature.d1, 9));
  expect_unit_tangent(p, field);
  int flat = 0, reliable = 0;
  for (size_t v = 0; v < p.mesh.vertex_count(); ++v) {
    const Vec3f q = p.mesh.positions[v];
    if (q.x() * q.x() + q.y() * q.y() > 1.3f * 1.3f && std::abs(q.x()) < 1.8f && std::abs(q.y()) < 1.8f) {
      ++flat;
      EXPECT_EQ(field.reliability[v], 0.0f) << "vertex " << v;
    }
    reliable += field.reliability[v] > 0.0f;
  }
  EXPECT_GT(flat, 100);
  EXPECT_GT(reliable, 100);
}

TEST(DirectionField, FlatFaceNextToACurvedOneGetsOneCoherentDirection) {
  // Flat for x < 0, a parabolic cylinder z = 0.3·x² beyond (curved across x,
  // straight along y), with round-off-sized noise (1e-6) on every height: the
  // flat half's curvature is noise, never trusted; its directions come from
  // the curved half's reliable ones and are one oriented direction throughout,
  // so a flat face gets one coherent streak direction.
  const Prepared p = prepare_raw(test::height_field(1.0, 32, [](double x, double y) {
    const double noise = 1e-6 * std::sin(91.7 * x + 13.1 * y) * std::cos(57.3 * y - 7.9 * x);
    return (x > 0.0 ? 0.3 * x * x : 0.0) + noise;
  }));
  const OrientedField field = orient(p, scrambled(p.curvature.d1, 3));
  expect_unit_tangent(p, field);
  Vec3f mean = Vec3f::Zero(), curved_mean = Vec3f::Zero();
  std::vector<int> flat;
  for (size_t v = 0; v < p.mesh.vertex_count(); ++v) {
    const Vec3f q = p.mesh.positions[v];
    if (std::abs(q.y()) > 0.9f || q.x() < -0.9f || q.x() > 0.9f) continue;  // away from the border
    if (q.x() < -0.15f) {
      flat.push_back(int(v));
      mean += field.direction[v];
    } else if (q.x() > 0.3f) {
      curved_mean += field.direction[v];
    }
  }
  ASSERT_GT(flat.size(), 200u);
  ASSERT_GT(mean.norm(), 0.0f);
  ASSERT_GT(curved_mean.norm(), 0.0f);
  mean.normalize();
  // The flat half follows the curved half's principal direction (a line: either sign)...
  EXPECT_GT(std::abs(mean.dot(curved_mean.normalized())), 0.98f);
  // ...one oriented direction at every vertex.
  for (int v : flat) EXPECT_GT(field.direction[v].dot(mean), 0.98f) << "vertex " << v;
}

TEST(DirectionField, CylinderAxisFieldIsOneWay) {
  const Prepared p = prepare_raw(test::cylinder(0.5, 4.0, 48, 24, {0.2f, true, 2}));
  const OrientedField field = orient(p, scrambled(p.curvature.d2, 4));
  expect_unit_tangent(p, field);
  const bool up = field.direction[0].z() > 0.0f;
  for (size_t v = 0; v < p.mesh.vertex_count(); ++v) {
    EXPECT_GT(std::abs(field.direction[v].z()), 0.95f);
    EXPECT_EQ(field.direction[v].z() > 0.0f, up) << "vertex " << v;
  }
}

TEST(DirectionField, EachComponentIsOriented) {
  TriangleMesh two = test::torus(2.0, 0.5, 48, 16, {0.2f, true, 1});
  const TriangleMesh second = test::torus(1.0, 0.3, 40, 12, {0.2f, true, 2});
  const int offset = int(two.positions.size());
  for (const Vec3f& q : second.positions) two.positions.push_back(q + Vec3f(5, 0, 0));
  for (const Vec3i& tri : second.triangles) two.triangles.push_back(tri + Vec3i::Constant(offset));
  two.positions.push_back(Vec3f(0, 0, 9));  // an isolated vertex too
  const Prepared p = prepare_raw(two);
  const OrientedField field = orient(p, scrambled(p.curvature.d1, 8));
  expect_unit_tangent(p, field);
  EXPECT_EQ(flipped_edges(p.adjacency, field.direction), 0);
}

TEST(DirectionField, RejectsMismatchedInput) {
  const Prepared p = prepare_raw(test::icosphere(1.0, 1));
  std::vector<Vec3f> short_directions(p.curvature.d1.begin(), p.curvature.d1.end() - 1);
  EXPECT_THROW(orient(p, short_directions), Error);
  OrientationOptions no_seeds;
  no_seeds.seeds = 0;
  EXPECT_THROW(orient(p, p.curvature.d1, no_seeds), Error);
}

}  // namespace
}  // namespace limner
