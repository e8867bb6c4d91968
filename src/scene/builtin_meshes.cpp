// Built-in primitives. Conventions shared by all of them:
//
// - Object space, Y up, right-handed; triangles counter-clockwise seen from
//   outside; per-vertex unit normals are the analytic ones of the smooth shape
//   (not averaged face normals).
// - UVs follow glTF: (0, 0) is an image's top-left corner, so v grows downward.
//   Around an axis, u grows to the right seen from outside with Y up, and the
//   seam (u = 0 = 1) is at the back (−Z) where the default camera (+Z) does not
//   look.
// - Closed smooth shapes (sphere, torus, cylinder side, cup) are welded: a
//   position occurs once, poles are single vertices, so one-ring neighbourhoods
//   (curvature, Loop subdivision, direction fields) see one connected manifold.
//   The teapot is welded within each of its four surfaces (pot, lid, handle,
//   spout), which only touch or pierce one another, as in the data.
//   The price: a seam vertex carries one side's UV (u = 0), so the strip of
//   triangles next to the seam interpolates u from (n−1)/n back to 0.
//   Where the surface has a crease the vertices are split instead, because a
//   vertex can have only one normal: the cylinder's caps and the cube's faces
//   are separate pieces (Loop subdivision then keeps those edges sharp, as
//   boundaries).
//
// Sizes of the named built-ins (builtin_mesh):
//   sphere    radius 1 at the origin (64 segments, 32 rings).
//   torus     R = 1, r = 0.35, centred at the origin in the XZ plane (64 × 32).
//   cylinder  radius 0.5, height 2 along Y from y = −1 to 1, with caps (64 × 16).
//   plane     2 × 2 in XZ at y = 0 facing +Y (16 × 16 cells).
//   cube      side 1.5 centred at the origin.
//   teapot    the Newell teapot at 1/3 of its original size: standing on y = 0,
//             the body's axis on the Y axis, 1.05 high (knob top), the spout
//             towards +X (tip near x = 1.14), the handle towards −X (x = −1),
//             the body 1.33 across; 10 × 10 quads per patch.
//   cup       standing on y = 0, outer radius 0.5, height 1.1, wall 0.06 thick,
//             base 0.08 thick, handle towards +X reaching x = 0.85 (64 segments).
#include "scene/builtin_meshes.h"

#include "core/json_document.h"
#include "scene/teapot_patches.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <mutex>
#include <unordered_map>

namespace limner {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// Collects vertices and triangles; triangles are wound to agree with the
// vertices' (analytic, outward) normals, so each shape only has to list its
// quads and fans in either order.
class MeshBuilder {
 public:
  explicit MeshBuilder(std::string name) { mesh_.name = std::move(name); }

  int add_vertex(const Vec3f& position, const Vec3f& normal, const Vec2f& uv) {
    mesh_.positions.push_back(position);
    mesh_.normals.push_back(normal.normalized());
    mesh_.uvs.push_back(uv);
    return int(mesh_.positions.size()) - 1;
  }

  void add_triangle(int a, int b, int c) {
    const Vec3f& pa = mesh_.positions[a];
    const Vec3f face = (mesh_.positions[b] - pa).cross(mesh_.positions[c] - pa);
    const Vec3f vertex_normals = mesh_.normals[a] + mesh_.normals[b] + mesh_.normals[c];
    if (face.dot(vertex_normals) < 0.0f) std::swap(b, c);
    mesh_.triangles.emplace_back(a, b, c);
  }

  // a, b, c, d in order around the quad.
  void add_quad(int a, int b, int c, int d) {
    add_triangle(a, b, c);
    add_triangle(a, c, d);
  }

  TriangleMesh take() { return std::move(mesh_); }

 private:
  TriangleMesh mesh_;
};

// The direction at angle `phi` around Y: the back (−Z) at 0, −X at π/2, the
// front (+Z) at π, +X at 3π/2, so u = phi / 2π grows to the right seen from the front.
Vec3d around_y(double phi) { return Vec3d(-std::sin(phi), 0.0, -std::cos(phi)); }

void require(bool condition, const std::string& message) {
  if (!condition) throw_input_error(SourceLocation{}, message);
}

Vec3f to_float(const Vec3d& v) { return v.cast<float>(); }

// --- the Newell teapot ----------------------------------------------------

// Bernstein basis of degree 3 and its derivative at t.
void cubic_bernstein(double t, double basis[4], double derivative[4]) {
  const double s = 1.0 - t;
  basis[0] = s * s * s;
  basis[1] = 3.0 * t * s * s;
  basis[2] = 3.0 * t * t * s;
  basis[3] = t * t * t;
  derivative[0] = -3.0 * s * s;
  derivative[1] = 3.0 * s * s - 6.0 * t * s;
  derivative[2] = 6.0 * t * s - 3.0 * t * t;
  derivative[3] = 3.0 * t * t;
}

// A point of a bicubic patch with its partial derivatives: s along i, t along j.
void evaluate_patch(const std::array<Vec3d, 16>& control, double s, double t, Vec3d& point, Vec3d& d_s,
                    Vec3d& d_t) {
  double bs[4], dbs[4], bt[4], dbt[4];
  cubic_bernstein(s, bs, dbs);
  cubic_bernstein(t, bt, dbt);
  point = d_s = d_t = Vec3d::Zero();
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      const Vec3d& p = control[4 * i + j];
      point += bs[i] * bt[j] * p;
      d_s += dbs[i] * bt[j] * p;
      d_t += bs[i] * dbt[j] * p;
    }
  }
}

// ∂/∂s × ∂/∂t, unit length. Where a patch edge collapses to a point (the knob's
// top, the bottom's centre) one derivative vanishes; the normal there is the
// limit of its neighbours', so evaluate a little way into the patch instead.
Vec3d patch_normal(const std::array<Vec3d, 16>& control, double s, double t) {
  Vec3d point, d_s, d_t;
  evaluate_patch(control, s, t, point, d_s, d_t);
  Vec3d normal = d_s.cross(d_t);
  constexpr double kStep = 1e-4;
  for (int attempt = 0; attempt < 4 && normal.norm() < 1e-9; ++attempt) {
    s += (s < 0.5 ? kStep : -kStep);
    t += (t < 0.5 ? kStep : -kStep);
    evaluate_patch(control, s, t, point, d_s, d_t);
    normal = d_s.cross(d_t);
  }
  return normal.normalized();
}

// Finds vertices within `tolerance` of each other by hashing positions to cells
// of that size and searching the neighbouring cells, so points that round to
// different cells still meet.
class PositionWelder {
 public:
  explicit PositionWelder(double tolerance) : tolerance_(tolerance) {}

  // The index of a vertex already within tolerance of `p` in `group`, or -1.
  int find(int group, const Vec3d& p) const {
    const std::array<int64_t, 3> c = cell(p);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          auto it = cells_.find(Key{group, c[0] + dx, c[1] + dy, c[2] + dz});
          if (it == cells_.end()) continue;
          for (const auto& [position, index] : it->second)
            if ((position - p).norm() <= tolerance_) return index;
        }
    return -1;
  }

  void insert(int group, const Vec3d& p, int index) {
    const std::array<int64_t, 3> c = cell(p);
    cells_[Key{group, c[0], c[1], c[2]}].emplace_back(p, index);
  }

 private:
  struct Key {
    int group;
    int64_t x, y, z;
    bool operator==(const Key&) const = default;
  };
  struct KeyHash {
    size_t operator()(const Key& k) const {
      uint64_t h = uint64_t(k.group) * 0x9E3779B97F4A7C15ull;
      for (int64_t v : {k.x, k.y, k.z}) h = (h ^ uint64_t(v)) * 0x100000001B3ull + (h >> 29);
      return size_t(h);
    }
  };
  std::array<int64_t, 3> cell(const Vec3d& p) const {
    return {int64_t(std::floor(p.x() / tolerance_)), int64_t(std::floor(p.y() / tolerance_)),
            int64_t(std::floor(p.z() / tolerance_))};
  }

  double tolerance_;
  std::unordered_map<Key, std::vector<std::pair<Vec3d, int>>, KeyHash> cells_;
};

// Orients the patches without trusting the data's parameter directions (in the
// classic data all 32 happen to be wound inward, ∂s × ∂t into the pot, so all
// get flipped). Makes the patches of each surface agree with their neighbours
// across shared edges (breadth first from the first patch), then turns each
// surface so that its signed volume, taken about the centre of its open
// boundary (the lid's and pot's openings are planar, so their missing caps
// add nothing), is positive: outward. Returns, per patch, whether to flip it.
std::vector<bool> outward_patch_flips(const std::vector<Vec3d>& positions, const std::vector<Vec3i>& triangles,
                                      const std::vector<int>& triangle_patch) {
  // Patches that share an edge, and whether they run it in opposite directions (agree).
  std::vector<std::vector<std::pair<int, bool>>> neighbours(kTeapotPatchCount);
  std::map<std::pair<int, int>, std::vector<std::pair<int, bool>>> undirected;  // (patch, forward)
  for (size_t k = 0; k < triangles.size(); ++k)
    for (int e = 0; e < 3; ++e) {
      const int a = triangles[k][e], b = triangles[k][(e + 1) % 3];
      undirected[{std::min(a, b), std::max(a, b)}].emplace_back(triangle_patch[k], a < b);
    }
  for (const auto& [edge, uses] : undirected) {
    if (uses.size() != 2 || uses[0].first == uses[1].first) continue;
    const bool agree = uses[0].second != uses[1].second;
    neighbours[uses[0].first].emplace_back(uses[1].first, agree);
    neighbours[uses[1].first].emplace_back(uses[0].first, agree);
  }

  std::vector<int> flip(kTeapotPatchCount, -1);
  for (int seed = 0; seed < kTeapotPatchCount; ++seed) {
    if (flip[seed] != -1) continue;
    flip[seed] = 0;
    std::vector<int> queue{seed};
    for (size_t q = 0; q < queue.size(); ++q) {
      const int patch = queue[q];
      for (const auto& [other, agree] : neighbours[patch]) {
        if (flip[other] != -1) continue;
        flip[other] = agree ? flip[patch] : 1 - flip[patch];
        queue.push_back(other);
      }
    }
  }

  // One orientation decision per surface.
  for (TeapotSurface surface : {TeapotSurface::Pot, TeapotSurface::Lid, TeapotSurface::Handle, TeapotSurface::Spout}) {
    auto in_surface = [&](int patch) { return kTeapotPatches[patch].surface == surface; };
    std::map<std::pair<int, int>, int> uses;
    for (size_t k = 0; k < triangles.size(); ++k) {
      if (!in_surface(triangle_patch[k])) continue;
      for (int e = 0; e < 3; ++e) {
        const int a = triangles[k][e], b = triangles[k][(e + 1) % 3];
        ++uses[{std::min(a, b), std::max(a, b)}];
      }
    }
    Vec3d centre = Vec3d::Zero();
    int boundary_vertices = 0;
    for (const auto& [edge, count] : uses)
      if (count == 1) {
        centre += positions[edge.first] + positions[edge.second];
        boundary_vertices += 2;
      }
    if (boundary_vertices > 0) centre /= boundary_vertices;
    double volume = 0.0;
    for (size_t k = 0; k < triangles.size(); ++k) {
      if (!in_surface(triangle_patch[k])) continue;
      const Vec3d a = positions[triangles[k][0]] - centre, b = positions[triangles[k][1]] - centre,
                  c = positions[triangles[k][2]] - centre;
      const double signed_volume = a.dot(b.cross(c)) / 6.0;
      volume += flip[triangle_patch[k]] ? -signed_volume : signed_volume;
    }
    if (volume < 0.0)
      for (int patch = 0; patch < kTeapotPatchCount; ++patch)
        if (in_surface(patch)) flip[patch] = 1 - flip[patch];
  }
  return std::vector<bool>(flip.begin(), flip.end());
}

}  // namespace

TriangleMesh make_uv_sphere(float radius, int segments, int rings) {
  require(radius > 0.0f && segments >= 3 && rings >= 2,
          "a sphere needs a positive radius, at least 3 segments and 2 rings");
  MeshBuilder mesh("sphere");
  // v = colatitude / π: 0 at the north pole (+Y), 1 at the south pole.
  const int north = mesh.add_vertex(Vec3f(0.0f, radius, 0.0f), Vec3f::UnitY(), Vec2f(0.5f, 0.0f));
  std::vector<int> previous_ring;
  for (int k = 1; k < rings; ++k) {
    const double colatitude = std::numbers::pi * k / rings;
    std::vector<int> ring;
    for (int j = 0; j < segments; ++j) {
      const Vec3d direction = std::sin(colatitude) * around_y(kTwoPi * j / segments) +
                              std::cos(colatitude) * Vec3d::UnitY();
      ring.push_back(mesh.add_vertex(to_float(radius * direction), to_float(direction),
                                     Vec2f(float(j) / segments, float(k) / rings)));
    }
    for (int j = 0; j < segments; ++j) {
      const int next = (j + 1) % segments;
      if (k == 1)
        mesh.add_triangle(north, ring[j], ring[next]);
      else
        mesh.add_quad(previous_ring[j], ring[j], ring[next], previous_ring[next]);
    }
    previous_ring = std::move(ring);
  }
  const int south = mesh.add_vertex(Vec3f(0.0f, -radius, 0.0f), -Vec3f::UnitY(), Vec2f(0.5f, 1.0f));
  for (int j = 0; j < segments; ++j) mesh.add_triangle(south, previous_ring[(j + 1) % segments], previous_ring[j]);
  return mesh.take();
}

TriangleMesh make_torus(float major_radius, float minor_radius, int major_segments, int minor_segments) {
  require(major_radius > 0.0f && minor_radius > 0.0f && minor_radius < major_radius,
          "a torus needs radii with 0 < minor < major");
  require(major_segments >= 3 && minor_segments >= 3, "a torus needs at least 3 segments each way");
  MeshBuilder mesh("torus");
  // u around Y (major), v around the tube (minor), v = 0 on the inner equator.
  std::vector<int> index(size_t(major_segments) * minor_segments);
  for (int i = 0; i < major_segments; ++i) {
    const Vec3d outward = around_y(kTwoPi * i / major_segments);
    for (int j = 0; j < minor_segments; ++j) {
      const double phi = std::numbers::pi + kTwoPi * j / minor_segments;
      const Vec3d normal = std::cos(phi) * outward + std::sin(phi) * Vec3d::UnitY();
      const Vec3d position = double(major_radius) * outward + double(minor_radius) * normal;
      index[size_t(i) * minor_segments + j] =
          mesh.add_vertex(to_float(position), to_float(normal),
                          Vec2f(float(i) / major_segments, float(j) / minor_segments));
    }
  }
  auto at = [&](int i, int j) { return index[size_t(i % major_segments) * minor_segments + j % minor_segments]; };
  for (int i = 0; i < major_segments; ++i)
    for (int j = 0; j < minor_segments; ++j) mesh.add_quad(at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
  return mesh.take();
}

TriangleMesh make_cylinder(float radius, float height, int segments, int rings, bool caps) {
  require(radius > 0.0f && height > 0.0f && segments >= 3 && rings >= 1,
          "a cylinder needs a positive radius and height, at least 3 segments and 1 ring");
  MeshBuilder mesh("cylinder");
  // Side: u around, v = 0 at the top (y = height/2) to 1 at the bottom.
  std::vector<std::vector<int>> side(rings + 1);
  for (int k = 0; k <= rings; ++k) {
    const double y = 0.5 * height - double(height) * k / rings;
    for (int j = 0; j < segments; ++j) {
      const Vec3d outward = around_y(kTwoPi * j / segments);
      side[k].push_back(mesh.add_vertex(to_float(double(radius) * outward + y * Vec3d::UnitY()), to_float(outward),
                                        Vec2f(float(j) / segments, float(k) / rings)));
    }
  }
  for (int k = 0; k < rings; ++k)
    for (int j = 0; j < segments; ++j) {
      const int next = (j + 1) % segments;
      mesh.add_quad(side[k][j], side[k + 1][j], side[k + 1][next], side[k][next]);
    }
  if (caps) {
    // Concentric rings rather than one fan, so the centre is not one vertex of very high valence.
    // Cap UVs: x and z mapped to [0, 1] across the disc, as on the plane.
    const int cap_rings = std::max(1, (segments + 7) / 8);
    for (const double side_sign : {1.0, -1.0}) {
      const double y = side_sign * 0.5 * height;
      const Vec3f normal = float(side_sign) * Vec3f::UnitY();
      auto uv_of = [&](const Vec3d& p) { return Vec2f(float(0.5 + 0.5 * p.x() / radius), float(0.5 + 0.5 * p.z() / radius)); };
      const Vec3d centre_position(0.0, y, 0.0);
      const int centre = mesh.add_vertex(to_float(centre_position), normal, uv_of(centre_position));
      std::vector<int> previous;
      for (int k = 1; k <= cap_rings; ++k) {
        std::vector<int> ring;
        for (int j = 0; j < segments; ++j) {
          const Vec3d p = double(radius) * k / cap_rings * around_y(kTwoPi * j / segments) + y * Vec3d::UnitY();
          ring.push_back(mesh.add_vertex(to_float(p), normal, uv_of(p)));
        }
        for (int j = 0; j < segments; ++j) {
          const int next = (j + 1) % segments;
          if (k == 1)
            mesh.add_triangle(centre, ring[j], ring[next]);
          else
            mesh.add_quad(previous[j], ring[j], ring[next], previous[next]);
        }
        previous = std::move(ring);
      }
    }
  }
  return mesh.take();
}

TriangleMesh make_plane(float size, int divisions) {
  require(size > 0.0f && divisions >= 1, "a plane needs a positive size and at least 1 division");
  MeshBuilder mesh("plane");
  // u = (x + size/2) / size, v = (z + size/2) / size: seen from above with −Z
  // at the top, an image lies the right way up.
  const int n = divisions + 1;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j) {
      const float u = float(j) / divisions, v = float(k) / divisions;
      mesh.add_vertex(Vec3f((u - 0.5f) * size, 0.0f, (v - 0.5f) * size), Vec3f::UnitY(), Vec2f(u, v));
    }
  for (int k = 0; k < divisions; ++k)
    for (int j = 0; j < divisions; ++j)
      mesh.add_quad(k * n + j, (k + 1) * n + j, (k + 1) * n + j + 1, k * n + j + 1);
  return mesh.take();
}

TriangleMesh make_cube(float size) {
  require(size > 0.0f, "a cube needs a positive size");
  MeshBuilder mesh("cube");
  // Each face: its outward normal, and the directions that are right and up
  // seen from outside (right × up = normal). UVs 0..1 per face, v down.
  struct Face {
    Vec3f normal, right, up;
  };
  const Face faces[6] = {
      {Vec3f::UnitZ(), Vec3f::UnitX(), Vec3f::UnitY()},    {-Vec3f::UnitZ(), -Vec3f::UnitX(), Vec3f::UnitY()},
      {Vec3f::UnitX(), -Vec3f::UnitZ(), Vec3f::UnitY()},   {-Vec3f::UnitX(), Vec3f::UnitZ(), Vec3f::UnitY()},
      {Vec3f::UnitY(), Vec3f::UnitX(), -Vec3f::UnitZ()},   {-Vec3f::UnitY(), Vec3f::UnitX(), Vec3f::UnitZ()},
  };
  const float half = 0.5f * size;
  for (const Face& face : faces) {
    int corner[4];
    const float along_right[4] = {-1.0f, 1.0f, 1.0f, -1.0f}, along_up[4] = {-1.0f, -1.0f, 1.0f, 1.0f};
    for (int c = 0; c < 4; ++c) {
      const Vec3f p = half * (face.normal + along_right[c] * face.right + along_up[c] * face.up);
      corner[c] = mesh.add_vertex(p, face.normal, Vec2f(0.5f + 0.5f * along_right[c], 0.5f - 0.5f * along_up[c]));
    }
    mesh.add_quad(corner[0], corner[1], corner[2], corner[3]);
  }
  return mesh.take();
}

TriangleMesh make_teapot(int divisions) {
  require(divisions >= 1, "the teapot needs at least 1 division per patch");
  // Tessellate every patch on a (divisions+1)² grid in the original Z-up
  // coordinates, welding equal positions within each surface.
  std::vector<Vec3d> positions, normals;  // normals: sums of the patches' normals at the vertex
  std::vector<Vec2f> uvs;
  std::vector<Vec3i> triangles;
  std::vector<int> triangle_patch;
  std::vector<std::vector<std::pair<int, Vec3d>>> patch_normals(kTeapotPatchCount);  // (vertex, normal)
  PositionWelder welder(1e-6);
  const int n = divisions + 1;
  for (int patch = 0; patch < kTeapotPatchCount; ++patch) {
    const TeapotPatch& layout = kTeapotPatches[patch];
    std::array<Vec3d, 16> control;
    for (int c = 0; c < 16; ++c) {
      const auto& p = kTeapotControlPoints[layout.control_points[c]];
      control[c] = Vec3d(p[0], p[1], p[2]);
    }
    std::vector<int> grid(size_t(n) * n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const double s = double(i) / divisions, t = double(j) / divisions;
        Vec3d point, d_s, d_t;
        evaluate_patch(control, s, t, point, d_s, d_t);
        const int group = int(layout.surface);
        int vertex = welder.find(group, point);
        if (vertex < 0) {
          vertex = int(positions.size());
          positions.push_back(point);
          normals.push_back(Vec3d::Zero());
          uvs.emplace_back(layout.u0 + layout.du * float(t), layout.v0 + layout.dv * float(s));
          welder.insert(group, point, vertex);
        }
        grid[size_t(i) * n + j] = vertex;
        patch_normals[patch].emplace_back(vertex, patch_normal(control, s, t));
      }
    // Wound as ∂/∂s × ∂/∂t; triangles that collapse where a patch edge does are dropped.
    auto add = [&](int a, int b, int c) {
      if (a == b || b == c || c == a) return;
      triangles.emplace_back(a, b, c);
      triangle_patch.push_back(patch);
    };
    for (int i = 0; i < divisions; ++i)
      for (int j = 0; j < divisions; ++j) {
        const int a = grid[size_t(i) * n + j], b = grid[size_t(i + 1) * n + j];
        const int c = grid[size_t(i + 1) * n + j + 1], d = grid[size_t(i) * n + j + 1];
        add(a, b, c);
        add(a, c, d);
      }
  }

  const std::vector<bool> flip = outward_patch_flips(positions, triangles, triangle_patch);
  for (size_t k = 0; k < triangles.size(); ++k)
    if (flip[triangle_patch[k]]) std::swap(triangles[k][1], triangles[k][2]);
  for (int patch = 0; patch < kTeapotPatchCount; ++patch)
    for (const auto& [vertex, normal] : patch_normals[patch]) normals[vertex] += flip[patch] ? -normal : normal;

  // Z up → Y up (a rotation, x stays), 1/3 scale; the bottom is at z = 0 already.
  auto y_up = [](const Vec3d& v) { return Vec3f(float(v.x()), float(v.z()), float(-v.y())); };
  TriangleMesh mesh;
  mesh.name = "teapot";
  mesh.triangles = std::move(triangles);
  mesh.uvs = std::move(uvs);
  for (size_t v = 0; v < positions.size(); ++v) {
    mesh.positions.push_back(y_up(positions[v]) / 3.0f);
    mesh.normals.push_back(y_up(normals[v]).normalized());
  }
  return mesh;
}

TriangleMesh make_cup(int segments) {
  require(segments >= 8, "the cup needs at least 8 segments");
  constexpr double kOuterRadius = 0.5, kHeight = 1.1, kWall = 0.06, kBase = 0.08;
  constexpr double kInnerFillet = 0.08, kOuterFillet = 0.06;
  constexpr double kInnerRadius = kOuterRadius - kWall;
  const double spacing = kTwoPi * kOuterRadius / segments;  // about square quads on the outer wall

  // The profile in the (r, y) half-plane as one tangent-continuous curve of
  // lines and arcs, from the inside bottom's centre over the rim to the
  // outside bottom's centre. The outward normal is the tangent turned a
  // quarter counter-clockwise.
  struct ProfilePoint {
    Vec2d position, normal;
    double length;  // arc length from the start
  };
  std::vector<ProfilePoint> profile{{Vec2d(0.0, kBase), Vec2d(0.0, 1.0), 0.0}};
  auto add_point = [&](const Vec2d& p, const Vec2d& tangent) {
    const double length = profile.back().length + (p - profile.back().position).norm();
    profile.push_back({p, Vec2d(-tangent.y(), tangent.x()), length});
  };
  auto line_to = [&](const Vec2d& end, int minimum) {
    const Vec2d start = profile.back().position;
    const int steps = std::max(minimum, int(std::ceil((end - start).norm() / spacing)));
    for (int k = 1; k <= steps; ++k) add_point(start + (end - start) * (double(k) / steps), (end - start).normalized());
  };
  auto arc_to = [&](const Vec2d& centre, double radius, double from, double to, int minimum) {
    const int steps = std::max(minimum, int(std::ceil(std::abs(to - from) * radius / spacing)));
    const double turn = to > from ? 1.0 : -1.0;
    for (int k = 1; k <= steps; ++k) {
      const double a = from + (to - from) * k / steps;
      add_point(centre + radius * Vec2d(std::cos(a), std::sin(a)), turn * Vec2d(-std::sin(a), std::cos(a)));
    }
  };
  const double half_pi = 0.5 * std::numbers::pi;
  const double rim_y = kHeight - 0.5 * kWall;
  line_to(Vec2d(kInnerRadius - kInnerFillet, kBase), 2);                                         // inside bottom
  arc_to(Vec2d(kInnerRadius - kInnerFillet, kBase + kInnerFillet), kInnerFillet, -half_pi, 0.0, 4);  // inner fillet
  line_to(Vec2d(kInnerRadius, rim_y), 2);                                                        // inner wall
  arc_to(Vec2d(kOuterRadius - 0.5 * kWall, rim_y), 0.5 * kWall, std::numbers::pi, 0.0, 8);       // rounded rim
  line_to(Vec2d(kOuterRadius, kOuterFillet), 2);                                                 // outer wall
  arc_to(Vec2d(kOuterRadius - kOuterFillet, kOuterFillet), kOuterFillet, 0.0, -half_pi, 4);      // outer fillet
  line_to(Vec2d(0.0, 0.0), 2);                                                                   // outside base
  const double total_length = profile.back().length;

  MeshBuilder mesh("cup");
  // Body: u around, v = arc length along the profile / its length (0 at the
  // inside bottom's centre, 1 at the outside's).
  std::vector<int> previous;
  int previous_pole = -1;
  for (size_t k = 0; k < profile.size(); ++k) {
    const ProfilePoint& point = profile[k];
    const float v = float(point.length / total_length);
    if (k == 0 || k + 1 == profile.size()) {
      const int pole = mesh.add_vertex(Vec3f(0.0f, float(point.position.y()), 0.0f),
                                       Vec3f(0.0f, float(point.normal.y()), 0.0f), Vec2f(0.5f, v));
      if (k == 0) {
        previous_pole = pole;
      } else {
        for (int j = 0; j < segments; ++j) mesh.add_triangle(pole, previous[(j + 1) % segments], previous[j]);
      }
      continue;
    }
    std::vector<int> ring;
    for (int j = 0; j < segments; ++j) {
      const Vec3d outward = around_y(kTwoPi * j / segments);
      const Vec3d p = point.position.x() * outward + point.position.y() * Vec3d::UnitY();
      const Vec3d normal = point.normal.x() * outward + point.normal.y() * Vec3d::UnitY();
      ring.push_back(mesh.add_vertex(to_float(p), to_float(normal), Vec2f(float(j) / segments, v)));
    }
    for (int j = 0; j < segments; ++j) {
      const int next = (j + 1) % segments;
      if (k == 1)
        mesh.add_triangle(previous_pole, ring[j], ring[next]);
      else
        mesh.add_quad(previous[j], ring[j], ring[next], previous[next]);
    }
    previous = std::move(ring);
  }

  // Handle: a tube of radius `tube` swept along a half circle of radius
  // `bend` in the XY plane, centred on the outer wall at height `centre_y`,
  // so both ends meet the wall square on. Each end continues into the wall
  // as a rounded cap, shallower than the wall is thick so it never shows
  // inside; the handle is a closed surface of its own that pierces the wall.
  constexpr double kBend = 0.3, kTube = 0.05, kCentreY = 0.6;
  constexpr double kCapDepth = 0.7 * kWall;
  const Vec3d centre(kOuterRadius, kCentreY, 0.0);
  const double cap_angle = kCapDepth / kBend;
  // Along the handle: the angle about `centre` (from +X toward +Y), the tube
  // radius, and their derivatives in the direction of travel (any positive scale).
  struct HandleSection {
    double angle, radius, d_angle, d_radius;
  };
  std::vector<HandleSection> sections;
  const int cap_steps = 4;
  for (int k = 0; k <= cap_steps; ++k) {  // lower cap, from its tip to the wall (ψ: π/2 → 0)
    const double psi = half_pi * (1.0 - double(k) / cap_steps);
    sections.push_back({-half_pi - cap_angle * std::sin(psi), kTube * std::cos(psi), cap_angle * std::cos(psi),
                        kTube * std::sin(psi)});
  }
  const int bend_steps = std::max(8, int(std::ceil(std::numbers::pi * kBend / spacing)));
  for (int k = 1; k < bend_steps; ++k)
    sections.push_back({-half_pi + std::numbers::pi * k / bend_steps, kTube, 1.0, 0.0});
  for (int k = 0; k <= cap_steps; ++k) {  // upper cap, from the wall to its tip (ψ: 0 → π/2)
    const double psi = half_pi * double(k) / cap_steps;
    sections.push_back({half_pi + cap_angle * std::sin(psi), kTube * std::cos(psi), cap_angle * std::cos(psi),
                        -kTube * std::sin(psi)});
  }
  // u along the handle (0 at the lower tip), v around the tube with its seam
  // on the inner side that faces the wall.
  const int tube_segments = std::max(8, segments / 4);
  std::vector<int> previous_ring;
  int first_tip = -1;
  for (size_t k = 0; k < sections.size(); ++k) {
    const HandleSection& section = sections[k];
    const Vec3d radial(std::cos(section.angle), std::sin(section.angle), 0.0);
    const Vec3d tangent(-std::sin(section.angle), std::cos(section.angle), 0.0);
    const Vec3d axis_point = centre + kBend * radial;
    const float u = float(k) / float(sections.size() - 1);
    if (k == 0 || k + 1 == sections.size()) {
      // The tip: the tube's radius is 0 and the normal points along the tube, out of its end.
      const Vec3d normal = -section.d_radius * tangent;
      const int tip = mesh.add_vertex(to_float(axis_point), to_float(normal), Vec2f(u, 0.5f));
      if (k == 0) {
        first_tip = tip;
      } else {
        for (int j = 0; j < tube_segments; ++j)
          mesh.add_triangle(tip, previous_ring[(j + 1) % tube_segments], previous_ring[j]);
      }
      continue;
    }
    std::vector<int> ring;
    for (int j = 0; j < tube_segments; ++j) {
      const double around = std::numbers::pi + kTwoPi * j / tube_segments;
      const Vec3d spoke = std::cos(around) * radial + std::sin(around) * Vec3d::UnitZ();
      const Vec3d p = axis_point + section.radius * spoke;
      // (∂/∂along × ∂/∂around) / radius for p = centre + (bend + radius cos) radial + radius sin Z.
      const Vec3d normal =
          section.d_angle * (kBend + section.radius * std::cos(around)) * spoke - section.d_radius * tangent;
      ring.push_back(mesh.add_vertex(to_float(p), to_float(normal), Vec2f(u, float(j) / tube_segments)));
    }
    for (int j = 0; j < tube_segments; ++j) {
      const int next = (j + 1) % tube_segments;
      if (k == 1)
        mesh.add_triangle(first_tip, ring[j], ring[next]);
      else
        mesh.add_quad(previous_ring[j], ring[j], ring[next], previous_ring[next]);
    }
    previous_ring = std::move(ring);
  }
  return mesh.take();
}

std::vector<std::string> builtin_mesh_names() {
  return {"teapot", "sphere", "torus", "cylinder", "plane", "cube", "cup"};
}

std::shared_ptr<const TriangleMesh> builtin_mesh(const std::string& name, const SourceLocation& where) {
  static std::mutex mutex;
  static std::map<std::string, std::shared_ptr<const TriangleMesh>> made;
  const std::vector<std::string> names = builtin_mesh_names();
  if (std::find(names.begin(), names.end(), name) == names.end()) {
    std::string list;
    for (const std::string& known : names) list += (list.empty() ? "" : ", ") + known;
    const std::string suggestion = closest_match(name, names);
    throw_input_error(where, "unknown built-in mesh '" + name + "'" +
                                 (suggestion.empty() ? "" : " — did you mean '" + suggestion + "'?") +
                                 " (built-ins: " + list + ")");
  }
  std::lock_guard<std::mutex> lock(mutex);
  auto found = made.find(name);
  if (found != made.end()) return found->second;
  TriangleMesh mesh;
  if (name == "teapot") mesh = make_teapot(10);
  else if (name == "sphere") mesh = make_uv_sphere(1.0f, 64, 32);
  else if (name == "torus") mesh = make_torus(1.0f, 0.35f, 64, 32);
  else if (name == "cylinder") mesh = make_cylinder(0.5f, 2.0f, 64, 16, true);
  else if (name == "plane") mesh = make_plane(2.0f, 16);
  else if (name == "cube") mesh = make_cube(1.5f);
  else mesh = make_cup(64);
  validate_mesh(mesh, where);
  auto shared = std::make_shared<const TriangleMesh>(std::move(mesh));
  made.emplace(name, shared);
  return shared;
}

}  // namespace limner
