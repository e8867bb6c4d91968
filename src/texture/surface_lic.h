// Line integral convolution on a triangle-mesh surface, the exact reference
// path: Lum & Ma 2001 §4, "Convolution is done by tracing a path along the
// surface in 3D space while accumulating the volumetric noise function",
// along an oriented principal-direction field (Cabral & Leedom 1993 for LIC).
//
// For a surface point x0 with streamline σ(s) through it (s = arc length,
// σ(0) = x0) and kernel k of half-length L = length / 2:
//   I(x0) = Σ_j k(s_j) f(σ(s_j)) / Σ_j k(s_j),   s_j = j·h, |s_j| ≤ L,
// over the samples the streamline actually reaches (it stops at boundaries and
// where the field vanishes, so the average is renormalised there).
// Box: k = 1. Hann: k(s) = ½(1 + cos(π s / L)).
//
// Streamlines: inside a triangle the field is the barycentric interpolation of
// the three vertex directions projected into the triangle's plane, traced at
// unit 3D speed with a midpoint (RK2) step of arc length h. A step that leaves
// the triangle is clipped at the exit edge and the rest of it continues in the
// neighbouring triangle, its direction unfolded across the edge (projected
// into the new plane), so the visited points are exactly h apart in arc
// length; the next step evaluates the field there. The field is a line field
// made into vectors; each evaluated direction is flipped to agree with the
// previous step's, so interpolation between badly oriented vertices cannot
// turn the path back on itself. Where the planes on either side of an edge
// disagree (the direction points back across the edge just crossed) the path
// slides along the edge, which also carries it through vertices.
// Tracing stops at a boundary edge, a non-manifold edge, a zero-area triangle,
// a vanishing field (|interpolated direction| < 1e-4: vertices given zero
// directions, e.g. umbilics, leave the noise unsmoothed where they cancel),
// a direction edge-on to the next triangle, and when a step would cross more
// than kMaxCrossingsPerStep edges (a field spinning around a vertex).
//
// Barycentric convention (Embree's): P = (1 − u − v)·p0 + u·p1 + v·p2.
#pragma once

#include "core/error.h"
#include "core/math.h"
#include "geometry/triangle_mesh.h"

#include <functional>
#include <memory>
#include <type_traits>
#include <vector>

namespace limner {

struct MeshAdjacency;

enum class LicKernel { Box, Hann };

struct LicParams {
  // Full kernel length in object units: half traced forwards, half backwards.
  float length = 0.5f;
  // Arc length between samples. 0 = automatic: min(length / 32, mean edge / 2),
  // the second so that Fast LIC's samples visit every vertex along a
  // streamline. Any step is raised to at least length / (2·kMaxSamplesPerSide).
  float step = 0.0f;
  LicKernel kernel = LicKernel::Hann;
};

// Samples per side of the kernel at most: bounds the cost of a tiny step.
inline constexpr int kMaxSamplesPerSide = 1024;

// Throws a BadInput Error at `where` for a non-positive or non-finite length
// or a negative or non-finite step.
void validate_lic_params(const LicParams& params, const SourceLocation& where = {});

// k(s) for |s| ≤ half_length (0 outside).
float lic_kernel_weight(LicKernel kernel, float s, float half_length);

// The scalar function convolved: object-space point → value (e.g. a
// NoiseTexture with its pre-LIC gain/bias). Called concurrently: must be pure.
using ScalarField3D = std::function<float(const Vec3f&)>;

// A point on the mesh: a triangle and Embree barycentrics (u, v).
struct SurfaceLocation {
  int triangle = -1;
  Vec2f barycentric = Vec2f::Zero();
};

// One visited point of a streamline.
struct StreamlineSample {
  int triangle;
  Vec2f barycentric;
  Vec3f position;    // object space
  float arc_length;  // from the start, > 0
};

// Where a trace is: the state carried from one step to the next.
struct StreamlineCursor {
  int triangle = -1;
  float u = 0.0f, v = 0.0f;
  Vec3f previous_direction = Vec3f::Zero();  // unit, in 3D: the orientation to keep
  int entry_side = -1;  // side entered through since the last motion, or −1
};

// The mesh, its per-vertex direction field and the triangle across each edge,
// prepared once; tracing is const and thread-safe.
class SurfaceStreamlines {
 public:
  static constexpr int kMaxCrossingsPerStep = 64;

  // vertex_directions: one oriented tangent direction per vertex (unit; zero
  // or non-finite = no reliable direction, treated as zero). Throws BadInput
  // when the sizes disagree or a triangle index is out of range.
  SurfaceStreamlines(const TriangleMesh& mesh, const std::vector<Vec3f>& vertex_directions);
  // The same with the mesh's adjacency already built (geometry/mesh_adjacency.h).
  SurfaceStreamlines(const TriangleMesh& mesh, const MeshAdjacency& adjacency,
                     const std::vector<Vec3f>& vertex_directions);

  size_t vertex_count() const { return positions_.size(); }
  size_t triangle_count() const { return triangles_->size(); }
  const std::vector<Vec3f>& positions() const { return positions_; }
  const std::vector<Vec3i>& triangles() const { return *triangles_; }
  std::shared_ptr<const std::vector<Vec3i>> shared_triangles() const { return triangles_; }
  float mean_edge_length() const { return mean_edge_length_; }
  // Triangle across side k (corner k → corner (k + 1) % 3) of t; −1 at a
  // boundary, a non-manifold edge or a zero-area neighbour.
  int neighbor(int triangle, int side) const { return neighbors_[triangle][side]; }

  // Vertex v as a corner of one of its (non-degenerate) triangles; triangle −1
  // for a vertex no such triangle uses.
  SurfaceLocation vertex_location(int vertex) const;
  // Object-space position of a location.
  Vec3f position(const SurfaceLocation& location) const;

  // The step actually used for `params` (see LicParams::step).
  float resolved_step(const LicParams& params) const;
  // Samples per side for `params`: floor(L / h), at least 1.
  int samples_per_side(const LicParams& params) const;

  // Starts a trace at `location` heading along sign·field (sign +1 forwards,
  // −1 backwards). False where the field vanishes or the triangle is degenerate.
  bool begin(const SurfaceLocation& location, float sign, StreamlineCursor& cursor) const;
  // Moves the cursor `step` along the streamline. False when the streamline
  // ends first (the cursor is then where it stopped).
  bool advance(StreamlineCursor& cursor, float step) const;
  Vec3f position(const StreamlineCursor& cursor) const;

  // Traces from `location` forwards (sign +1) or backwards (−1), calling
  // visit(const StreamlineSample&) at arc lengths step, 2·step, … ≤ length
  // (with a relative slack of 1e-4). visit may return bool: false stops the trace.
  // Returns the number of samples visited.
  template <class Visit>
  int trace(const SurfaceLocation& location, float sign, float step, float length, Visit&& visit) const {
    StreamlineCursor cursor;
    if (!(step > 0.0f) || !begin(location, sign, cursor)) return 0;
    const int count = int(length / step * (1.0f + 1e-4f));
    for (int j = 1; j <= count; ++j) {
      if (!advance(cursor, step)) return j - 1;
      const StreamlineSample sample{cursor.triangle, Vec2f(cursor.u, cursor.v), position(cursor), float(j) * step};
      if constexpr (std::is_same_v<std::invoke_result_t<Visit&, const StreamlineSample&>, bool>) {
        if (!visit(sample)) return j;
      } else {
        visit(sample);
      }
    }
    return count;
  }

 private:
  struct TriangleFrame {
    Vec3f p0, e1, e2;  // P = p0 + u·e1 + v·e2
    Vec3f g1, g2;      // dual basis: (u, v) rate of a tangent vector d is (g1·d, g2·d)
    bool degenerate;
  };
  void build(const TriangleMesh& mesh, const MeshAdjacency& adjacency, const std::vector<Vec3f>& vertex_directions);
  // Unit tangent at barycentrics (u, v) of triangle t, flipped to agree with
  // `reference`, and its (u, v) rate; false where the projected field vanishes.
  bool direction_at(int t, float u, float v, const Vec3f& reference, Vec3f& direction, Vec2f& rate) const;
  // d projected into triangle t's plane, as a unit direction and its (u, v) rate.
  bool project(int t, const Vec3f& d, Vec3f& direction, Vec2f& rate) const;

  std::vector<Vec3f> positions_;
  std::shared_ptr<const std::vector<Vec3i>> triangles_;
  std::vector<Vec3f> directions_;
  std::vector<TriangleFrame> frames_;
  std::vector<Vec3i> neighbors_;
  std::vector<int> vertex_triangle_;  // one non-degenerate triangle per vertex, or −1
  float mean_edge_length_ = 0.0f;
};

// Exact LIC at one surface point: the kernel-weighted average of field over
// the streamline through it (see the formula at the top).
float lic_at_point(const SurfaceStreamlines& streamlines, const SurfaceLocation& location,
                   const ScalarField3D& field, const LicParams& params);
inline float lic_at_point(const SurfaceStreamlines& streamlines, int triangle, const Vec2f& barycentric,
                          const ScalarField3D& field, const LicParams& params) {
  return lic_at_point(streamlines, SurfaceLocation{triangle, barycentric}, field, params);
}

}  // namespace limner
