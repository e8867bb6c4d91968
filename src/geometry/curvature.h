// Principal curvatures and directions per vertex: estimated on a raw
// triangle mesh (Rusinkiewicz 2004) or exact on a Loop subdivision surface
// (from its limit surface's first and second derivatives, OpenSubdiv Bfr).
#pragma once

#include "core/error.h"
#include "geometry/mesh_adjacency.h"
#include "geometry/triangle_mesh.h"

#include <vector>

namespace limner {

// Per vertex of the mesh it was computed on.
//
// Sign: curvature is positive where the surface bends away from its normal
// (convex seen from the side the normals point to): a sphere of radius R
// with outward normals has k1 = k2 = +1/R, with inward normals -1/R.
// Frame: d1 (direction of k1, the "max" direction) and d2 (of k2, "min")
// are unit, tangent to `normals`, and d2 = N × d1, so (d1, d2, N) is a
// right-handed orthonormal frame. Directions are lines: -d1 is as valid as
// d1 (orient_direction_field picks consistent signs).
// At umbilic and flat points (k1 ≈ k2) the directions are arbitrary.
struct CurvatureField {
  std::vector<float> k1, k2;   // k1 >= k2
  std::vector<Vec3f> d1, d2;
  std::vector<Vec3f> normals;  // the unit normals the field was computed with

  // Gaussian K = k1·k2 and mean H = (k1 + k2) / 2 at vertex v.
  float gaussian(size_t v) const { return k1[v] * k2[v]; }
  float mean(size_t v) const { return 0.5f * (k1[v] + k2[v]); }
};

// Raw mesh: S. Rusinkiewicz, "Estimating Curvatures and Their Derivatives on
// Triangle Meshes", 3DPVT 2004. A second fundamental form per face by least
// squares from the differences of its vertex normals, rotated into each
// vertex's frame and averaged with Voronoi-area weights.
// Uses the mesh's normals if it has them, otherwise the normals of
// Max 1999 ("Weights for computing vertex normals from facet normals").
// Vertices on no triangle get k1 = k2 = 0. Boundary vertices are estimated
// from their one-sided neighbourhood (less accurate).
// Throws a BadInput error at `where` for an invalid mesh (validate_mesh).
CurvatureField estimate_curvature(const TriangleMesh& mesh, const SourceLocation& where = {});
// The same with the mesh's adjacency already built (build_adjacency(mesh)).
CurvatureField estimate_curvature(const TriangleMesh& mesh, const MeshAdjacency& adjacency,
                                  const SourceLocation& where = {});

// Subdivided surface and the curvature of its limit surface at its vertices.
struct SubdividedSurface {
  TriangleMesh mesh;           // exactly what loop_subdivide(control, level) returns
  CurvatureField curvature;    // per vertex of `mesh`; normals = mesh.normals
};

// Loop-subdivides `control` `level` times and computes the exact curvature
// of the limit surface at every refined vertex. Each vertex is a corner of a
// refined face whose limit surface (Bfr::Surface over the last level's
// control points, which has the same limit) is a regular box-spline patch;
// it gives P, Du, Dv, Duu, Duv, Dvv there, and with n = Du×Dv/|Du×Dv|
// (outward: triangles are counter-clockwise), E, F, G = Du·Du, Du·Dv, Dv·Dv
// and L, M, N = -Duu·n, -Duv·n, -Dvv·n (minus: convex positive),
//   K = (LN − M²)/(EG − F²),  H = (EN − 2FM + GL)/(2(EG − F²)),
//   k = H ± √(H² − K),  direction of k = (M − kF)·Du − (L − kE)·Dv.
// Where the limit surface has no curvature — the extraordinary vertices
// (valence ≠ 6 inside, ≠ 4 edges on a boundary), boundary corners and
// non-manifold vertices — the field is the average of the neighbours'
// curvature tensors. Note that the Loop limit of a coarse or irregular
// control mesh is not the surface it was sampled from: near vertices of
// valence 4 or ≥ 7 its curvature wobbles, as Loop surfaces do.
// Level 0 returns the control mesh (normals computed if absent) with
// estimate_curvature's field (there is no limit vertex to evaluate).
// Throws like loop_subdivide.
SubdividedSurface subdivide_with_curvature(const TriangleMesh& control, int level, const SourceLocation& where = {});

}  // namespace limner
