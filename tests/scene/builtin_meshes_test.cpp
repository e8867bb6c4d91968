// The built-in primitives against their analytic shapes and topology, and the
// teapot against what is known of the Newell data set.
#include "scene/builtin_meshes.h"

#include "scene/teapot_patches.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <numbers>
#include <numeric>
#include <set>
#include <thread>

namespace limner {
namespace {

Vec3d vertex(const TriangleMesh& mesh, int index) { return mesh.positions[index].cast<double>(); }

Vec3d face_normal(const TriangleMesh& mesh, const Vec3i& t) {
  return (vertex(mesh, t[1]) - vertex(mesh, t[0])).cross(vertex(mesh, t[2]) - vertex(mesh, t[0]));
}

Vec3d centroid(const TriangleMesh& mesh, const Vec3i& t) {
  return (vertex(mesh, t[0]) + vertex(mesh, t[1]) + vertex(mesh, t[2])) / 3.0;
}

// Divergence theorem: the volume enclosed by a closed, outward-wound surface.
double signed_volume(const TriangleMesh& mesh, const std::vector<int>& triangles) {
  double volume = 0.0;
  for (int k : triangles) {
    const Vec3i& t = mesh.triangles[k];
    volume += vertex(mesh, t[0]).dot(vertex(mesh, t[1]).cross(vertex(mesh, t[2]))) / 6.0;
  }
  return volume;
}

std::vector<int> all_triangles(const TriangleMesh& mesh) {
  std::vector<int> all(mesh.triangle_count());
  std::iota(all.begin(), all.end(), 0);
  return all;
}

double signed_volume(const TriangleMesh& mesh) { return signed_volume(mesh, all_triangles(mesh)); }

struct Topology {
  int vertices = 0, edges = 0, faces = 0;
  int boundary_edges = 0;             // used by one triangle
  int non_manifold_edges = 0;         // used by more than two
  int edges_run_the_same_way = 0;     // a directed edge used twice: inconsistent winding
  std::vector<std::pair<int, int>> boundary;
  int euler() const { return vertices - edges + faces; }
  bool closed() const { return boundary_edges == 0 && non_manifold_edges == 0 && edges_run_the_same_way == 0; }
};

Topology topology(const TriangleMesh& mesh, const std::vector<int>& triangles) {
  Topology result;
  std::map<std::pair<int, int>, int> directed, undirected;
  std::set<int> used;
  for (int k : triangles) {
    const Vec3i& t = mesh.triangles[k];
    for (int e = 0; e < 3; ++e) {
      const int a = t[e], b = t[(e + 1) % 3];
      ++directed[{a, b}];
      ++undirected[{std::min(a, b), std::max(a, b)}];
      used.insert(a);
    }
  }
  result.vertices = int(used.size());
  result.edges = int(undirected.size());
  result.faces = int(triangles.size());
  for (const auto& [edge, count] : undirected) {
    if (count == 1) {
      ++result.boundary_edges;
      result.boundary.push_back(edge);
    }
    if (count > 2) ++result.non_manifold_edges;
  }
  for (const auto& [edge, count] : directed)
    if (count > 1) ++result.edges_run_the_same_way;
  return result;
}

Topology topology(const TriangleMesh& mesh) { return topology(mesh, all_triangles(mesh)); }

// Triangles grouped by connected pieces (sharing vertices).
std::vector<std::vector<int>> connected_pieces(const TriangleMesh& mesh) {
  std::vector<int> parent(mesh.vertex_count());
  std::iota(parent.begin(), parent.end(), 0);
  std::function<int(int)> root = [&](int v) { return parent[v] == v ? v : parent[v] = root(parent[v]); };
  for (const Vec3i& t : mesh.triangles) {
    parent[root(t[1])] = root(t[0]);
    parent[root(t[2])] = root(t[0]);
  }
  std::map<int, std::vector<int>> pieces;
  for (size_t k = 0; k < mesh.triangle_count(); ++k) pieces[root(mesh.triangles[k][0])].push_back(int(k));
  std::vector<std::vector<int>> result;
  for (auto& [r, triangles] : pieces) result.push_back(std::move(triangles));
  return result;
}

// Generalised winding number (Jacobson et al. 2013): about 1 inside an
// outward-wound closed surface, 0 outside, from the solid angles of the
// triangles (Van Oosterom & Strackee 1983).
double winding_number(const TriangleMesh& mesh, const Vec3d& q) {
  double total = 0.0;
  for (const Vec3i& t : mesh.triangles) {
    const Vec3d a = vertex(mesh, t[0]) - q, b = vertex(mesh, t[1]) - q, c = vertex(mesh, t[2]) - q;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    total += 2.0 * std::atan2(a.dot(b.cross(c)), la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la);
  }
  return total / (4.0 * std::numbers::pi);
}

// Every triangle's winding agrees with its vertices' normals.
void expect_normals_agree_with_winding(const TriangleMesh& mesh) {
  ASSERT_EQ(mesh.normals.size(), mesh.positions.size());
  int disagreeing = 0;
  for (const Vec3i& t : mesh.triangles) {
    const Vec3d n = face_normal(mesh, t).normalized();
    for (int k = 0; k < 3; ++k)
      if (n.dot(mesh.normals[t[k]].cast<double>()) <= 0.0) ++disagreeing;
  }
  EXPECT_EQ(disagreeing, 0) << mesh.name;
  for (const Vec3f& n : mesh.normals) EXPECT_NEAR(n.norm(), 1.0f, 1e-5f);
}

// Cyclic distance between two u values (u wraps at the seam).
double cyclic(double a, double b) {
  const double d = std::abs(a - b);
  return std::min(d, 1.0 - d);
}

TEST(BuiltinSphere, VerticesAndNormalsLieOnTheSphere) {
  const float radius = 1.7f;
  const int segments = 24, rings = 12;
  const TriangleMesh mesh = make_uv_sphere(radius, segments, rings);
  validate_mesh(mesh, SourceLocation{});
  ASSERT_EQ(mesh.vertex_count(), size_t(2 + segments * (rings - 1)));
  for (size_t v = 0; v < mesh.vertex_count(); ++v) {
    const Vec3d p = vertex(mesh, int(v));
    EXPECT_NEAR(p.norm(), radius, 1e-5);
    EXPECT_LT((mesh.normals[v].cast<double>() - p / radius).norm(), 1e-5);
  }
  // The poles are single vertices.
  int north = 0, south = 0;
  for (const Vec3f& p : mesh.positions) {
    north += std::abs(p.y() - radius) < 1e-6f;
    south += std::abs(p.y() + radius) < 1e-6f;
  }
  EXPECT_EQ(north, 1);
  EXPECT_EQ(south, 1);
}

TEST(BuiltinSphere, ClosedOutwardAndGenusZero) {
  const float radius = 1.7f;
  const TriangleMesh mesh = make_uv_sphere(radius, 24, 12);
  for (const Vec3i& t : mesh.triangles) EXPECT_GT(face_normal(mesh, t).dot(centroid(mesh, t)), 0.0);
  const Topology topo = topology(mesh);
  EXPECT_TRUE(topo.closed());
  EXPECT_EQ(topo.euler(), 2);
  // An inscribed polyhedron: a little less than the ball.
  const double ball = 4.0 / 3.0 * std::numbers::pi * std::pow(radius, 3);
  EXPECT_LT(signed_volume(mesh), ball);
  EXPECT_GT(signed_volume(mesh), 0.95 * ball);
  expect_normals_agree_with_winding(mesh);
}

TEST(BuiltinSphere, UvIsLongitudeAndLatitude) {
  const TriangleMesh mesh = make_uv_sphere(1.0f, 24, 12);
  for (size_t v = 0; v < mesh.vertex_count(); ++v) {
    const Vec3d p = vertex(mesh, int(v));
    // v: 0 at the north pole, 1 at the south (glTF: v down).
    EXPECT_NEAR(mesh.uvs[v].y(), std::acos(std::clamp(p.y(), -1.0, 1.0)) / std::numbers::pi, 1e-5);
    if (std::abs(std::abs(p.y()) - 1.0) < 1e-6) continue;
    // u: the angle about Y from the back (−Z), growing through −X to the front (+Z), as 2π u.
    double longitude = std::atan2(-p.x(), -p.z());
    if (longitude < -1e-6) longitude += 2.0 * std::numbers::pi;
    EXPECT_NEAR(cyclic(mesh.uvs[v].x(), longitude / (2.0 * std::numbers::pi)), 0.0, 1e-5);
  }
  // Seen from the front (+Z), u grows to the right (+X).
  float u_front = -1.0f, u_right_of_front = -1.0f;
  for (size_t v = 0; v < mesh.vertex_count(); ++v) {
    const Vec3f& p = mesh.positions[v];
    if (std::abs(p.y()) > 1e-6f) continue;
    if ((p - Vec3f(0, 0, 1)).norm() < 1e-5f) u_front = mesh.uvs[v].x();
    const float step = 2.0f * float(std::numbers::pi) / 24.0f;
    if ((p - Vec3f(std::sin(step), 0, std::cos(step))).norm() < 1e-5f) u_right_of_front = mesh.uvs[v].x();
  }
  EXPECT_FLOAT_EQ(u_front, 0.5f);
  EXPECT_GT(u_right_of_front, u_front);
}

TEST(BuiltinTorus, VerticesSatisfyTheImplicitEquation) {
  const double R = 1.2, r = 0.4;
  const TriangleMesh mesh = make_torus(float(R), float(r), 24, 12);
  validate_mesh(mesh, SourceLocation{});
  for (size_t v = 0; v < mesh.vertex_count(); ++v) {
    const Vec3d p = vertex(mesh, int(v));
    const double distance_from_axis = std::hypot(p.x(), p.z());
    EXPECT_NEAR(std::pow(distance_from_axis - R, 2) + p.y() * p.y(), r * r, 1e-5);
    // The normal points from the tube's centre circle to the vertex.
    const Vec3d tube_centre = R * Vec3d(p.x(), 0.0, p.z()) / distance_from_axis;
    EXPECT_LT((mesh.normals[v].cast<double>() - (p - tube_centre) / r).norm(), 1e-5);
  }
}

TEST(BuiltinTorus, ClosedOutwardGenusOne) {
  const double R = 1.2, r = 0.4;
  const TriangleMesh mesh = make_torus(float(R), float(r), 24, 12);
  for (const Vec3i& t : mesh.triangles) {
    const Vec3d c = centroid(mesh, t);
    const Vec3d tube_centre = R * Vec3d(c.x(), 0.0, c.z()).normalized();
    EXPECT_GT(face_normal(mesh, t).dot(c - tube_centre), 0.0);
  }
  const Topology topo = topology(mesh);
  EXPECT_TRUE(topo.closed());
  EXPECT_EQ(topo.euler(), 0);
  const double solid = 2.0 * std::numbers::pi * std::numbers::pi * R * r * r;  // Pappus
  EXPECT_LT(signed_volume(mesh), solid);
  EXPECT_GT(signed_volume(mesh), 0.9 * solid);
  expect_normals_agree_with_winding(mesh);
}

TEST(BuiltinTorus, UvRunsAroundBothCircles) {
  const double R = 1.0, r = 0.35;
  const TriangleMesh mesh = make_torus(float(R), float(r), 32, 16);
  for (size_t v = 0; v < mesh.vertex_count(); ++v) {
    const Vec3d p = vertex(mesh, int(v));
    double major = std::atan2(-p.x(), -p.z());
    if (major < 0) major += 2 * std::numbers::pi;
    EXPECT_NEAR(cyclic(mesh.uvs[v].x(), major / (2 * std::numbers::pi)), 0.0, 1e-5);
    // v = 0 on the inner equator, growing once around the tube.
    const double out = std::hypot(p.x(), p.z()) - R;
    double minor = std::atan2(-p.y(), -out);
    if (minor < 0) minor += 2 * std::numbers::pi;
    EXPECT_NEAR(cyclic(mesh.uvs[v].y(), minor / (2 * std::numbers::pi)), 0.0, 1e-5);
  }
}

TEST(BuiltinCylinder, RadiusHeightAndCaps) {
  const double radius = 0.7, height = 2.5;
  const int segments = 20, rings = 3;
  const TriangleMesh mesh = make_cylinder(float(radius), float(height), segments, rings, true);
  validate_mesh(mesh, SourceLocation{});
  int side = 0, cap = 0;
  for (size_t v = 0; v < mesh.vertex_count(); ++v) {
    const Vec3d p = vertex(mesh, int(v));
    const Vec3d n = mesh.normals[v].cast<double>();
    EXPECT_LE(std::abs(p.y()), height / 2 + 1e-6);
    if (std::abs(n.y()) > 0.5) {  // a cap vertex
      ++cap;
      EXPECT_NEAR(std::abs(p.y()), height / 2, 1e-6);
      EXPECT_NEAR(n.y(), p.y() > 0 ? 1.0 : -1.0, 1e-6);
      EXPECT_LE(std::hypot(p.x(), p.z()), radius + 1e-6);
    } else {
      ++side;
      EXPECT_NEAR(std::hypot(p.x(), p.z()), radius, 1e-6);
      EXPECT_LT((n - Vec3d(p.x(), 0, p.z()) / radius).norm(), 1e-5);
      EXPECT_NEAR(mesh.uvs[v].y(), (height / 2 - p.y()) / height, 1e-5);  // v down the side
    }
  }
  EXPECT_EQ(side, segments * (rings + 1));
  EXPECT_GT(cap, 2 * segments);
  // Each directed edge once: consistent winding. The caps are separate
  // pieces (the rim is a crease), so the side's two rims and the caps' two
  // rims are boundaries, closing each other geometrically.
  const Topology topo = topology(mesh);
  EXPECT_EQ(topo.edges_run_the_same_way, 0);
  EXPECT_EQ(topo.non_manifold_edges, 0);
  EXPECT_EQ(topo.boundary_edges, 4 * segments);
  EXPECT_EQ(topo.euler(), 0 + 1 + 1);  // a tube and two discs
  // A prism over the inscribed polygon, exactly.
  const double prism = 0.5 * segments * radius * radius * std::sin(2 * std::numbers::pi / segments) * height;
  EXPECT_NEAR(signed_volume(mesh), prism, 1e-4 * prism);
  expect_normals_agree_with_winding(mesh);
}

TEST(BuiltinCylinder, OpenTubeWithoutCaps) {
  const TriangleMesh mesh = make_cylinder(0.5f, 2.0f, 16, 4, false);
  const Topology topo = topology(mesh);
  EXPECT_EQ(topo.boundary_edges, 2 * 16);
  EXPECT_EQ(topo.euler(), 0);
  EXPECT_EQ(topo.edges_run_the_same_way, 0);
  for (const Vec3i& t : mesh.triangles) {
    const Vec3d c = centroid(mesh, t);
    EXPECT_GT(face_normal(mesh, t).dot(Vec3d(c.x(), 0, c.z())), 0.0);
  }
}

TEST(BuiltinPlane, FlatSquareFacingUp) {
  const double size = 3.0;
  const int divisions = 4;
  const TriangleMesh mesh = make_plane(float(size), divisions);
  validate_mesh(mesh, SourceLocation{});
  double area = 0.0;
  for (const Vec3i& t : mesh.triangles) {
    const Vec3d n = face_normal(mesh, t);
    EXPECT_GT(n.y(), 0.0);
    area += 0.5 * n.norm();
  }
  EXPECT_NEAR(area, size * size, 1e-5);
  for (size_t v = 0; v < mesh.vertex_count(); ++v) {
    const Vec3d p = vertex(mesh, int(v));
    EXPECT_EQ(p.y(), 0.0);
    EXPECT_LE(std::abs(p.x()), size / 2 + 1e-6);
    EXPECT_LE(std::abs(p.z()), size / 2 + 1e-6);
    EXPECT_EQ(mesh.normals[v], Vec3f::UnitY());
    EXPECT_NEAR(mesh.uvs[v].x(), (p.x() + size / 2) / size, 1e-6);
    EXPECT_NEAR(mesh.uvs[v].y(), (p.z() + size / 2) / size, 1e-6);
  }
  const Topology topo = topology(mesh);
  EXPECT_EQ(topo.boundary_edges, 4 * divisions);
  EXPECT_EQ(topo.euler(), 1);
}

TEST(BuiltinCube, VolumeAreaAndFaces) {
  const double size = 1.5;
  const TriangleMesh mesh = make_cube(float(size));
  validate_mesh(mesh, SourceLocation{});
  EXPECT_EQ(mesh.vertex_count(), 24u);
  EXPECT_EQ(mesh.triangle_count(), 12u);
  EXPECT_NEAR(signed_volume(mesh), size * size * size, 1e-5);  // fails if any face is wound inward
  double area = 0.0;
  for (const Vec3i& t : mesh.triangles) {
    const Vec3d n = face_normal(mesh, t);
    area += 0.5 * n.norm();
    // Each face's normal is an axis pointing away from the centre, and its vertices' normals are that axis.
    EXPECT_NEAR(n.normalized().cwiseAbs().maxCoeff(), 1.0, 1e-6);
    EXPECT_GT(n.dot(centroid(mesh, t)), 0.0);
    for (int k = 0; k < 3; ++k) {
      EXPECT_LT((mesh.normals[t[k]].cast<double>() - n.normalized()).norm(), 1e-6);
      EXPECT_NEAR(vertex(mesh, t[k]).dot(n.normalized()), size / 2, 1e-6);
    }
  }
  EXPECT_NEAR(area, 6 * size * size, 1e-5);
  for (const Vec3f& p : mesh.positions) EXPECT_NEAR(p.cwiseAbs().maxCoeff(), size / 2, 1e-6);
  // Each face spans the whole texture.
  for (int face = 0; face < 6; ++face) {
    std::set<std::pair<float, float>> corners;
    for (int c = 0; c < 4; ++c) corners.insert({mesh.uvs[4 * face + c].x(), mesh.uvs[4 * face + c].y()});
    EXPECT_EQ(corners, (std::set<std::pair<float, float>>{{0, 0}, {0, 1}, {1, 0}, {1, 1}}));
  }
  EXPECT_EQ(topology(mesh).edges_run_the_same_way, 0);
}

// --- the teapot ------------------------------------------------------------

// Output coordinates back to the data's (Z up, original size).
Vec3d original(const Vec3d& p) { return Vec3d(3.0 * p.x(), -3.0 * p.z(), 3.0 * p.y()); }
Vec3d from_original(const Vec3d& p) { return Vec3d(p.x(), p.z(), -p.y()) / 3.0; }

TEST(TeapotData, ThirtyTwoPatchesOverTheClassicPoints) {
  std::map<std::string, int> parts;
  std::set<int> used;
  for (const TeapotPatch& patch : kTeapotPatches) {
    ++parts[patch.part];
    for (int index : patch.control_points) {
      EXPECT_GE(index, 0);
      EXPECT_LT(index, kTeapotControlPointCount);
      used.insert(index);
    }
  }
  EXPECT_EQ(parts, (std::map<std::string, int>{{"rim", 4}, {"upper body", 4}, {"lower body", 4}, {"bottom", 4},
                                               {"lid top", 4}, {"lid bottom", 4}, {"handle", 4}, {"spout", 4}}));
  EXPECT_EQ(used.size(), size_t(kTeapotControlPointCount - 4));  // four nudged knob points go unused
}

TEST(TeapotData, MirrorAndQuarterSymmetric) {
  // The teapot is symmetric about the XZ plane; the pot and lid are also
  // unchanged by a quarter turn about Z. A mistyped coordinate breaks one of these.
  auto key = [](double x, double y, double z) {
    return std::array<long, 3>{std::lround(x * 1e4), std::lround(y * 1e4), std::lround(z * 1e4)};
  };
  std::set<std::array<long, 3>> all, pot_and_lid;
  for (const TeapotPatch& patch : kTeapotPatches)
    for (int index : patch.control_points) {
      const auto& p = kTeapotControlPoints[index];
      all.insert(key(p[0], p[1], p[2]));
      if (patch.surface == TeapotSurface::Pot || patch.surface == TeapotSurface::Lid)
        pot_and_lid.insert(key(p[0], p[1], p[2]));
    }
  for (const TeapotPatch& patch : kTeapotPatches)
    for (int index : patch.control_points) {
      const auto& p = kTeapotControlPoints[index];
      EXPECT_TRUE(all.count(key(p[0], -p[1], p[2]))) << "point " << index;
      if (patch.surface == TeapotSurface::Pot || patch.surface == TeapotSurface::Lid) {
        EXPECT_TRUE(pot_and_lid.count(key(-p[1], p[0], p[2]))) << "point " << index;
      }
    }
}

TEST(Teapot, BoundsOfTheKnownShape) {
  const TriangleMesh mesh = make_teapot(10);
  validate_mesh(mesh, SourceLocation{});
  Vec3f lower, upper;
  mesh.bounds(lower, upper);
  // In the data: bottom z = 0, knob z = 3.15, body radius 2 (the y extent),
  // handle back x = −3, spout lip x ≈ 3.43. Here at 1/3 scale, Y up.
  EXPECT_NEAR(lower.y(), 0.0, 1e-6);
  EXPECT_NEAR(upper.y(), 3.15 / 3, 1e-5);
  EXPECT_NEAR(lower.z(), -2.0 / 3, 1e-5);
  EXPECT_NEAR(upper.z(), 2.0 / 3, 1e-5);
  EXPECT_NEAR(lower.x(), -3.0 / 3, 1e-5);
  EXPECT_NEAR(upper.x(), 3.434 / 3, 0.01);
  // The body's widest ring, z = 0.9 and radius 2 in the data, where the
  // profile is vertical: the normals there are horizontal and (the sections
  // being Bézier quarter circles, not circles) within a few thousandths of radial.
  int on_ring = 0, horizontal_outward = 0;
  for (size_t v = 0; v < mesh.vertex_count(); ++v) {
    const Vec3d p = original(vertex(mesh, int(v)));
    const double r = std::hypot(p.x(), p.y());
    if (std::abs(p.z() - 0.9) > 1e-4 || r < 1.9) continue;
    ++on_ring;
    EXPECT_NEAR(r, 2.0, 0.01);
    const Vec3d n = original(mesh.normals[v].cast<double>()).normalized();
    horizontal_outward += std::abs(n.z()) < 1e-4 && n.dot(Vec3d(p.x(), p.y(), 0) / r) > 0.9999;
  }
  // The pot's ring of 4 × 10 welded vertices, and the handle's lower end,
  // which touches the body at (−2, 0, 0.9) as a vertex of its own.
  EXPECT_EQ(on_ring, 4 * 10 + 1);
  EXPECT_EQ(horizontal_outward, 4 * 10);
}

TEST(Teapot, WeldedIntoFourSurfacesWithOnlyTheirOpenings) {
  const int divisions = 6;
  const TriangleMesh mesh = make_teapot(divisions);
  const Topology topo = topology(mesh);
  EXPECT_EQ(topo.non_manifold_edges, 0);
  EXPECT_EQ(topo.edges_run_the_same_way, 0) << "patches disagree in winding";
  // Pot (a sphere with one opening, χ = 1), lid (a disc, 1), handle and spout (tubes, 0 each).
  EXPECT_EQ(topo.euler(), 2);
  // Openings: the pot's and the lid's (4 patches around each), the spout's two
  // ends and the handle's two ends (2 patches around each).
  EXPECT_EQ(topo.boundary_edges, (4 + 4 + 2 + 2 + 2 + 2) * divisions);
  for (const auto& [a, b] : topo.boundary)
    for (int index : {a, b}) {
      const Vec3d p = original(vertex(mesh, index));
      const double r = std::hypot(p.x(), p.y());
      const bool pot_opening = std::abs(p.z() - 2.4) < 1e-4 && r > 1.39 && r < 1.41;
      const bool lid_edge = std::abs(p.z() - 2.4) < 1e-4 && r > 1.29 && r < 1.31;
      const bool spout_tip = std::abs(p.z() - 2.4) < 1e-4 && p.x() > 2.79 && p.x() < 3.21;
      const bool spout_base = std::abs(p.x() - 1.7) < 1e-4;
      const bool handle_top = std::abs(0.225 * (p.x() + 1.6) - 0.1 * (p.z() - 2.025)) < 1e-4;
      const bool handle_bottom = std::abs(0.3 * (p.x() + 2.0) + 0.1 * (p.z() - 0.9)) < 1e-4;
      EXPECT_TRUE(pot_opening || lid_edge || spout_tip || spout_base || handle_top || handle_bottom)
          << "unexpected open edge at " << p.transpose();
    }
  EXPECT_EQ(mesh.triangle_count(), size_t(32 * 2 * divisions * divisions - 8 * divisions));  // poles' slivers dropped
}

TEST(Teapot, WoundOutward) {
  const TriangleMesh mesh = make_teapot(6);
  expect_normals_agree_with_winding(mesh);
  // Inside the pot, the handle and the spout the winding number is 1, outside 0.
  // Points from the data: the pot's axis; halfway along the handle and the
  // spout, midway between the ridges of their cross-sections (Bézier at s = ½).
  EXPECT_NEAR(winding_number(mesh, from_original(Vec3d(0, 0, 1.2))), 1.0, 0.1);
  EXPECT_NEAR(winding_number(mesh, from_original(Vec3d(-2.51875, 0, 2.0953))), 1.0, 0.1);
  EXPECT_NEAR(winding_number(mesh, from_original(Vec3d(2.5375, 0, 1.6219))), 1.0, 0.1);
  EXPECT_NEAR(winding_number(mesh, Vec3d(0, 3, 0)), 0.0, 0.1);
  EXPECT_NEAR(winding_number(mesh, Vec3d(0, 0.5, 3)), 0.0, 0.1);
  // Just behind every triangle the surface encloses something. Any patch
  // wound inward fails this for its triangles (1/32 of them).
  int inside_behind = 0;
  for (const Vec3i& t : mesh.triangles) {
    const Vec3d behind = centroid(mesh, t) - 1e-4 * face_normal(mesh, t).normalized();
    if (winding_number(mesh, behind) > 0.5) ++inside_behind;
  }
  EXPECT_GE(inside_behind, int(0.99 * mesh.triangle_count()));
}

TEST(Teapot, PolesHaveVerticalNormals) {
  const TriangleMesh mesh = make_teapot(8);
  int poles = 0;
  for (size_t v = 0; v < mesh.vertex_count(); ++v) {
    const Vec3f& p = mesh.positions[v];
    if (std::hypot(p.x(), p.z()) > 1e-6f) continue;
    if (std::abs(p.y() - 1.05f) < 1e-5f) {
      EXPECT_LT((mesh.normals[v] - Vec3f::UnitY()).norm(), 1e-3f);
      ++poles;
    } else if (std::abs(p.y()) < 1e-6f) {
      EXPECT_LT((mesh.normals[v] + Vec3f::UnitY()).norm(), 1e-3f);
      ++poles;
    }
  }
  EXPECT_EQ(poles, 2);  // each a single welded vertex
}

TEST(Teapot, TextureCoordinatesAreContinuousAwayFromThePoles) {
  const TriangleMesh mesh = make_teapot(6);
  int jumps = 0;
  for (const Vec3i& t : mesh.triangles) {
    bool at_pole = false;
    for (int k = 0; k < 3; ++k) {
      const Vec3f& p = mesh.positions[t[k]];
      at_pole |= std::hypot(p.x(), p.z()) < 1e-6f;
    }
    if (at_pole) continue;
    for (int a = 0; a < 3; ++a)
      for (int b = a + 1; b < 3; ++b) {
        const Vec2f& ua = mesh.uvs[t[a]];
        const Vec2f& ub = mesh.uvs[t[b]];
        if (cyclic(ua.x(), ub.x()) > 0.2 || std::abs(ua.y() - ub.y()) > 0.2) ++jumps;
      }
  }
  EXPECT_EQ(jumps, 0);
  for (const Vec2f& uv : mesh.uvs) {
    EXPECT_GE(uv.minCoeff(), 0.0f);
    EXPECT_LE(uv.maxCoeff(), 1.0f);
  }
}

// --- the cup ---------------------------------------------------------------

TEST(Cup, BodyAndHandleAreClosedAndOutward) {
  const int segments = 32;
  const TriangleMesh mesh = make_cup(segments);
  validate_mesh(mesh, SourceLocation{});
  expect_normals_agree_with_winding(mesh);
  const auto pieces = connected_pieces(mesh);
  ASSERT_EQ(pieces.size(), 2u);
  for (const auto& piece : pieces) {
    const Topology topo = topology(mesh, piece);
    EXPECT_TRUE(topo.closed());
    EXPECT_EQ(topo.euler(), 2);
    EXPECT_GT(signed_volume(mesh, piece), 0.0);
  }
  // The larger piece is the body: a wall of 0.06 around a cavity, base 0.08,
  // outer radius 0.5, height 1.1 (less a little for the rounded rim and fillets
  // and the inscribed polygon).
  const auto& body = pieces[0].size() > pieces[1].size() ? pieces[0] : pieces[1];
  const double Ro = 0.5, Ri = 0.44, H = 1.1, base = 0.08;
  const double wall_volume = std::numbers::pi * (Ro * Ro * H - Ri * Ri * (H - base));
  EXPECT_NEAR(signed_volume(mesh, body), wall_volume, 0.03 * wall_volume);
}

TEST(Cup, BodyIsASurfaceOfRevolution) {
  const int segments = 32;
  const TriangleMesh mesh = make_cup(segments);
  const auto pieces = connected_pieces(mesh);
  ASSERT_EQ(pieces.size(), 2u);
  const auto& body = pieces[0].size() > pieces[1].size() ? pieces[0] : pieces[1];
  const auto& handle = pieces[0].size() > pieces[1].size() ? pieces[1] : pieces[0];
  std::set<int> body_vertices, handle_vertices;
  for (int k : body)
    for (int c = 0; c < 3; ++c) body_vertices.insert(mesh.triangles[k][c]);
  for (int k : handle)
    for (int c = 0; c < 3; ++c) handle_vertices.insert(mesh.triangles[k][c]);
  // A turn by one segment maps the body's vertices onto themselves: every ring
  // is a regular polygon about the axis.
  auto key = [](const Vec3d& p) {
    return std::array<long, 3>{std::lround(p.x() * 1e4), std::lround(p.y() * 1e4), std::lround(p.z() * 1e4)};
  };
  std::set<std::array<long, 3>> positions;
  for (int v : body_vertices) positions.insert(key(vertex(mesh, v)));
  const double turn = 2 * std::numbers::pi / segments;
  int unmatched = 0;
  for (int v : body_vertices) {
    const Vec3d p = vertex(mesh, v);
    const Vec3d turned(std::cos(turn) * p.x() + std::sin(turn) * p.z(), p.y(),
                       -std::sin(turn) * p.x() + std::cos(turn) * p.z());
    unmatched += !positions.count(key(turned));
    // Normals of a surface of revolution lie in the plane through the axis.
    const Vec3d n = mesh.normals[v].cast<double>();
    const Vec3d around = Vec3d(-p.z(), 0, p.x());
    if (around.norm() > 1e-6) {
      EXPECT_NEAR(n.dot(around.normalized()), 0.0, 1e-5);
    }
  }
  EXPECT_EQ(unmatched, 0);
  // Standing on y = 0, 1.1 high, radius 0.5; a single vertex at each pole.
  int poles = 0;
  for (int v : body_vertices) {
    const Vec3d p = vertex(mesh, v);
    EXPECT_GE(p.y(), -1e-6);
    EXPECT_LE(p.y(), 1.1 + 1e-6);
    EXPECT_LE(std::hypot(p.x(), p.z()), 0.5 + 1e-6);
    poles += std::hypot(p.x(), p.z()) < 1e-9;
  }
  EXPECT_EQ(poles, 2);
  // The handle is on the +X side, never inside the cup's cavity, and reaches out to 0.85.
  double reach = 0.0;
  for (int v : handle_vertices) {
    const Vec3d p = vertex(mesh, v);
    EXPECT_GT(p.x(), 0.0);
    EXPECT_GT(std::hypot(p.x(), p.z()), 0.44);
    reach = std::max(reach, p.x());
  }
  EXPECT_NEAR(reach, 0.85, 1e-3);
}

// --- names and the cache ---------------------------------------------------

TEST(BuiltinMesh, EveryNameMakesAValidMeshOnce) {
  for (const std::string& name : builtin_mesh_names()) {
    const auto mesh = builtin_mesh(name, SourceLocation{});
    ASSERT_TRUE(mesh);
    EXPECT_EQ(mesh->name, name);
    EXPECT_NO_THROW(validate_mesh(*mesh, SourceLocation{}));
    EXPECT_TRUE(mesh->has_normals());
    EXPECT_TRUE(mesh->has_uvs());
    EXPECT_EQ(builtin_mesh(name, SourceLocation{}).get(), mesh.get());
  }
  const size_t teapot_triangles = builtin_mesh("teapot", SourceLocation{})->triangle_count();
  EXPECT_GT(teapot_triangles, 2000u);
  EXPECT_LT(teapot_triangles, 12000u);
}

TEST(BuiltinMesh, SharedAcrossThreads) {
  std::vector<const TriangleMesh*> seen(8, nullptr);
  std::vector<std::thread> threads;
  for (size_t k = 0; k < seen.size(); ++k)
    threads.emplace_back([&seen, k] { seen[k] = builtin_mesh("torus", SourceLocation{}).get(); });
  for (std::thread& thread : threads) thread.join();
  for (const TriangleMesh* mesh : seen) EXPECT_EQ(mesh, seen[0]);
}

TEST(BuiltinMesh, UnknownNameSuggestsTheClosest) {
  SourceLocation where;
  where.file = "scene.json";
  where.line = 12;
  where.column = 15;
  where.path = "objects[0].mesh";
  try {
    builtin_mesh("teapto", where);
    FAIL() << "no error";
  } catch (const Error& error) {
    EXPECT_EQ(error.kind(), ErrorKind::BadInput);
    EXPECT_EQ(error.where().line, 12);
    EXPECT_EQ(error.where().path, "objects[0].mesh");
    EXPECT_NE(error.message().find("'teapto'"), std::string::npos) << error.message();
    EXPECT_NE(error.message().find("did you mean 'teapot'?"), std::string::npos) << error.message();
    EXPECT_NE(error.message().find("teapot, sphere, torus, cylinder, plane, cube, cup"), std::string::npos);
  }
  try {
    builtin_mesh("dodecahedron", where);
    FAIL() << "no error";
  } catch (const Error& error) {
    EXPECT_EQ(error.message().find("did you mean"), std::string::npos) << error.message();
  }
}

TEST(BuiltinMesh, BadShapeParametersAreErrors) {
  EXPECT_THROW(make_uv_sphere(1.0f, 2, 8), Error);
  EXPECT_THROW(make_torus(0.5f, 1.0f, 16, 8), Error);
  EXPECT_THROW(make_cylinder(1.0f, -1.0f, 16, 1, true), Error);
  EXPECT_THROW(make_plane(1.0f, 0), Error);
  EXPECT_THROW(make_cube(0.0f), Error);
  EXPECT_THROW(make_teapot(0), Error);
  EXPECT_THROW(make_cup(4), Error);
}

}  // namespace
}  // namespace limner
