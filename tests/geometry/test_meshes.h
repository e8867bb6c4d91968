// Analytic test surfaces for the geometry tests: every vertex lies exactly on
// the surface (up to float rounding), triangles are counter-clockwise seen
// from outside. Irregular variants jitter the surface parameters (so points
// stay on the surface) and choose each grid quad's diagonal at random (so
// vertex valences range over 4..8).
#pragma once

#include "core/math.h"
#include "core/random.h"
#include "geometry/triangle_mesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <utility>

namespace limner::test {

struct Irregularity {
  float jitter = 0.0f;           // parameter jitter, as a fraction of the grid spacing (< 0.5)
  bool random_diagonals = false;
  uint64_t seed = 1;
};

// A (nu × nv)-quad grid over [0, 1]² mapped by `surface`, two triangles per
// quad. A wrapped direction joins its last column/row to its first.
inline TriangleMesh parametric_grid(int nu, int nv, bool wrap_u, bool wrap_v,
                                    const std::function<Vec3d(double, double)>& surface,
                                    const Irregularity& irregularity = {}) {
  const int columns = wrap_u ? nu : nu + 1;
  const int rows = wrap_v ? nv : nv + 1;
  TriangleMesh mesh;
  mesh.positions.resize(size_t(columns) * rows);
  for (int j = 0; j < rows; ++j) {
    for (int i = 0; i < columns; ++i) {
      double u = double(i) / nu, v = double(j) / nv;
      HashRng rng(hash_values({irregularity.seed, uint64_t(i), uint64_t(j)}));
      const double du = (rng.next_float() * 2.0 - 1.0) * irregularity.jitter / nu;
      const double dv = (rng.next_float() * 2.0 - 1.0) * irregularity.jitter / nv;
      // Boundary rows and columns only slide along the boundary.
      if (wrap_u || (i > 0 && i < columns - 1)) u += du;
      if (wrap_v || (j > 0 && j < rows - 1)) v += dv;
      mesh.positions[size_t(j) * columns + i] = surface(u, v).cast<float>();
    }
  }
  auto index = [&](int i, int j) { return (j % rows) * columns + (i % columns); };
  for (int j = 0; j < nv; ++j) {
    for (int i = 0; i < nu; ++i) {
      const int a = index(i, j), b = index(i + 1, j), c = index(i + 1, j + 1), d = index(i, j + 1);
      const bool flip = irregularity.random_diagonals &&
                        (hash_values({irregularity.seed, 7u, uint64_t(i), uint64_t(j)}) & 1u);
      if (!flip) {
        mesh.triangles.push_back(Vec3i(a, b, c));
        mesh.triangles.push_back(Vec3i(a, c, d));
      } else {
        mesh.triangles.push_back(Vec3i(a, b, d));
        mesh.triangles.push_back(Vec3i(b, c, d));
      }
    }
  }
  return mesh;
}

// Torus around the z axis: tube centre radius R, tube radius r;
// u = angle around z, v = angle around the tube (v = 0 outermost).
inline Vec3d torus_point(double R, double r, double u, double v) {
  return Vec3d((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v));
}
inline TriangleMesh torus(double R, double r, int nu, int nv, const Irregularity& irregularity = {}) {
  const double two_pi = 2.0 * std::numbers::pi;
  return parametric_grid(nu, nv, true, true,
                         [=](double u, double v) { return torus_point(R, r, two_pi * u, two_pi * v); },
                         irregularity);
}

// Open cylinder around the z axis, z in [-height/2, height/2].
inline TriangleMesh cylinder(double r, double height, int nu, int nv, const Irregularity& irregularity = {}) {
  const double two_pi = 2.0 * std::numbers::pi;
  return parametric_grid(nu, nv, true, false,
                         [=](double u, double v) {
                           return Vec3d(r * std::cos(two_pi * u), r * std::sin(two_pi * u), height * (v - 0.5));
                         },
                         irregularity);
}

// Height field z = f(x, y) over [-half, half]² (normals up = outside).
inline TriangleMesh height_field(double half, int n, const std::function<double(double, double)>& f) {
  return parametric_grid(n, n, false, false, [=](double u, double v) {
    const double x = half * (2.0 * u - 1.0), y = half * (2.0 * v - 1.0);
    return Vec3d(x, y, f(x, y));
  });
}

// UV sphere around the z axis: nu columns, nv bands from pole to pole, with
// a single vertex at each pole (valence nu there).
inline TriangleMesh uv_sphere(double R, int nu, int nv, const Irregularity& irregularity = {}) {
  const double pi = std::numbers::pi;
  // Bands 1..nv-1 of the grid, then the poles.
  TriangleMesh mesh = parametric_grid(nu, nv - 2, true, false, [=](double u, double v) {
    const double latitude = -pi / 2 + pi * (1.0 + v * (nv - 2)) / nv;
    return Vec3d(R * std::cos(latitude) * std::cos(2 * pi * u), R * std::cos(latitude) * std::sin(2 * pi * u),
                 R * std::sin(latitude));
  }, irregularity);
  const int south = int(mesh.positions.size()), north = south + 1;
  mesh.positions.push_back(Vec3f(0.0f, 0.0f, float(-R)));
  mesh.positions.push_back(Vec3f(0.0f, 0.0f, float(R)));
  const int top_row = (nv - 2) * nu;
  for (int i = 0; i < nu; ++i) {
    const int i1 = (i + 1) % nu;
    mesh.triangles.push_back(Vec3i(south, i1, i));
    mesh.triangles.push_back(Vec3i(north, top_row + i, top_row + i1));
  }
  return mesh;
}

// Icosahedron inscribed in the unit sphere.
inline TriangleMesh icosahedron() {
  const float t = (1.0f + std::sqrt(5.0f)) / 2.0f;
  TriangleMesh mesh;
  mesh.positions = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                    {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (Vec3f& p : mesh.positions) p.normalize();
  mesh.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                    {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                    {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  return mesh;
}

// Icosphere of radius R: the icosahedron split `levels` times (midpoints
// pushed onto the sphere). Valence 5 at the 12 original vertices, 6 elsewhere.
// With jitter > 0 every vertex is moved tangentially by up to `jitter` times
// the edge length and put back on the sphere.
inline TriangleMesh icosphere(double R, int levels, float jitter = 0.0f, uint64_t seed = 1) {
  TriangleMesh mesh = icosahedron();
  for (int level = 0; level < levels; ++level) {
    std::map<std::pair<int, int>, int> midpoints;
    auto midpoint = [&](int a, int b) {
      const std::pair<int, int> key(std::min(a, b), std::max(a, b));
      auto found = midpoints.find(key);
      if (found != midpoints.end()) return found->second;
      mesh.positions.push_back((mesh.positions[a] + mesh.positions[b]).normalized());
      return midpoints[key] = int(mesh.positions.size()) - 1;
    };
    std::vector<Vec3i> split;
    for (const Vec3i& tri : mesh.triangles) {
      const int ab = midpoint(tri[0], tri[1]), bc = midpoint(tri[1], tri[2]), ca = midpoint(tri[2], tri[0]);
      split.insert(split.end(), {Vec3i(tri[0], ab, ca), Vec3i(ab, tri[1], bc), Vec3i(ca, bc, tri[2]), Vec3i(ab, bc, ca)});
    }
    mesh.triangles = std::move(split);
  }
  if (jitter > 0.0f) {
    const double edge = 1.1 / double(1 << levels);  // roughly the unit icosphere's edge length
    for (size_t v = 0; v < mesh.positions.size(); ++v) {
      HashRng rng(hash_values({seed, uint64_t(v)}));
      Vec3d p = mesh.positions[v].cast<double>();
      const Vec3d offset(rng.next_range(-1, 1), rng.next_range(-1, 1), rng.next_range(-1, 1));
      p += jitter * edge * (offset - offset.dot(p) * p);
      mesh.positions[v] = p.normalized().cast<float>();
    }
  }
  for (Vec3f& p : mesh.positions) p *= float(R);
  return mesh;
}

// Ellipsoid x²/a² + y²/b² + z²/c² = 1: a (jittered) icosphere scaled per axis.
inline TriangleMesh ellipsoid(double a, double b, double c, int levels, float jitter = 0.0f, uint64_t seed = 1) {
  TriangleMesh mesh = icosphere(1.0, levels, jitter, seed);
  for (Vec3f& p : mesh.positions) p = Vec3f(float(a * p.x()), float(b * p.y()), float(c * p.z()));
  return mesh;
}

// The same surface with every triangle wound the other way (inward normals).
inline TriangleMesh flipped(TriangleMesh mesh) {
  for (Vec3i& tri : mesh.triangles) std::swap(tri[1], tri[2]);
  mesh.normals.clear();
  return mesh;
}

// Analytic curvature of the ellipsoid at a point on it (outward normals,
// convex positive): Gaussian K and mean H.
inline double ellipsoid_gaussian_curvature(double a, double b, double c, const Vec3d& p) {
  const double s = p.x() * p.x() / std::pow(a, 4) + p.y() * p.y() / std::pow(b, 4) + p.z() * p.z() / std::pow(c, 4);
  return 1.0 / (a * a * b * b * c * c * s * s);
}
inline double ellipsoid_mean_curvature(double a, double b, double c, const Vec3d& p) {
  const double s = p.x() * p.x() / std::pow(a, 4) + p.y() * p.y() / std::pow(b, 4) + p.z() * p.z() / std::pow(c, 4);
  return (a * a + b * b + c * c - p.squaredNorm()) / (2.0 * a * a * b * b * c * c * std::pow(s, 1.5));
}

// The torus parameters (u around z, v around the tube) of a point on it.
inline std::array<double, 2> torus_parameters(double R, const Vec3d& p) {
  return {std::atan2(p.y(), p.x()), std::atan2(p.z(), std::hypot(p.x(), p.y()) - R)};
}

}  // namespace limner::test
