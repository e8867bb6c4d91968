// A consistently oriented, smoothed direction field on a mesh from a
// principal direction line field (Lum & Ma 2001, §4): what LIC follows.
//
// Steps, in order:
// 1. Reliability. A principal direction means something only where the
//    surface is anisotropic. Per vertex
//      ρ = |k1 − k2| / (|k1| + |k2| + κ0),   κ0 = 1 / (bounding-box diagonal)
//    (κ0 keeps nearly flat regions, where both curvatures are noise, at
//    ρ ≈ 0), and reliability = clamp((ρ − umbilic_anisotropy) /
//    (reliable_anisotropy − umbilic_anisotropy), 0, 1). Vertices with
//    reliability 0 (umbilic or flat: spheres, planes, the flat parts of a
//    model) and vertices with a degenerate input direction are "unreliable".
//    (ρ = 0.1 is k1/k2 ≈ 1.22: the Loop limit of an icosahedron, which looks
//    like a sphere, stays below it.)
// 2. Fill. Unreliable vertices take the line average of their reliable (or
//    already filled) neighbours, breadth-first outwards from the reliable
//    region, so every vertex has a direction before orientation.
//    A component that is umbilic or flat as a whole — its mean reliability
//    below `umbilic_component` (a sphere, a plane, a blob with a few
//    stray anisotropic vertices) — instead gets a fixed global direction
//    projected onto its tangent planes: the coordinate axis most tangent to
//    it (least Σ|N·axis|; ties prefer Y, then X, then Z), i.e. lines of
//    longitude on a sphere around that axis; its vertices where the axis is
//    within ~18° of the normal (the poles) are filled from their neighbours
//    as above. Its reliabilities are reported as 0.
// 3. Orientation (the paper's greedy search). Per connected component, from
//    `seeds` seed vertices (chosen by hashing (seed, component, i): the first
//    i seeds are the same whatever the count), a breadth-first search flips
//    each newly reached vertex so that it agrees (Σ d_new·d_oriented ≥ 0)
//    with its already oriented neighbours. Kept: the orientation with the
//    largest signed smoothness Σ_edges d_i·d_j (ties: the earlier seed).
// 4. Relaxation: `fill_passes` passes replace each unreliable vertex by the
//    mean of its neighbours (reliable ones stay fixed), smoothing the seams
//    where fill fronts met.
// 5. Smoothing: `smoothing_passes` passes replace every vertex by the mean of
//    itself and its one-ring, projected onto its tangent plane and
//    normalised (Jacobi: each pass reads the previous one).
// Every step is deterministic and independent of the thread count.
#pragma once

#include "core/error.h"
#include "core/math.h"
#include "geometry/mesh_adjacency.h"
#include "geometry/triangle_mesh.h"

#include <cstdint>
#include <vector>

namespace limner {

struct OrientationOptions {
  int seeds = 8;              // breadth-first searches per component (>= 1)
  int smoothing_passes = 2;   // >= 0
  uint64_t seed = 1;
  float umbilic_anisotropy = 0.1f;    // ρ at or below: reliability 0
  float reliable_anisotropy = 0.3f;   // ρ at or above: reliability 1
  float umbilic_component = 0.05f;    // mean reliability below which a component takes the global axis
  int fill_passes = 16;               // relaxation passes over unreliable vertices (>= 0)
};

struct OrientedField {
  std::vector<Vec3f> direction;   // unit, tangent, per vertex
  std::vector<float> reliability; // step 1's value, per vertex (0 where filled)
  double smoothness = 0.0;        // Σ over edges of d_i·d_j of `direction` as returned
};

// `directions` (a line field, e.g. CurvatureField::d1 or d2), `normals`,
// `k1`, `k2`: one per vertex of `mesh`; `adjacency` = build_adjacency(mesh).
// Throws a BadInput error at `where` when the sizes disagree or an option is
// out of range.
OrientedField orient_direction_field(const TriangleMesh& mesh, const MeshAdjacency& adjacency,
                                     const std::vector<Vec3f>& directions, const std::vector<Vec3f>& normals,
                                     const std::vector<float>& k1, const std::vector<float>& k2,
                                     const OrientationOptions& options, const SourceLocation& where = {});

}  // namespace limner
