// Loop subdivision (Loop 1987) through OpenSubdiv Far: uniform refinement of
// a triangle mesh, its vertices pushed to the limit surface.
#pragma once

#include "core/error.h"
#include "geometry/triangle_mesh.h"

namespace limner {

// Subdivides `mesh` `level` times (each level splits every triangle in four)
// and places every vertex of the result on the Loop limit surface
// (Far::PrimvarRefiner::Limit), with normals = the limit surface normals
// (cross product of the limit tangents, oriented like the triangles:
// counter-clockwise seen from the side the normals point to).
//
// - level 0 returns a copy of `mesh`; its normals are computed from the faces
//   (compute_vertex_normals) if it has none. Every result has normals.
// - Boundaries: VTX_BOUNDARY_EDGE_ONLY — boundary edges are sharp (the
//   boundary limit is the cubic B-spline of the boundary polygon), corners
//   are not sharpened. Meshes split at UV or normal seams (duplicate
//   vertices) therefore get a crease along the seam: weld them first if the
//   surface should be smooth there.
// - UVs, when present, are a vertex primvar: refined and taken to the limit
//   like positions. Face-varying seams are not preserved (the mesh has one
//   UV per vertex anyway).
// - Input normals are ignored (the limit normals replace them).
// - Triangles that repeat a vertex index are dropped; vertex order: the
//   first vertex_count() vertices of the result are the limits of the input
//   vertices, in order (OpenSubdiv orders vertex children first).
//
// Throws a BadInput error at `where` for an invalid mesh (validate_mesh), a
// negative level, or a level whose result would exceed 2^26 triangles.
TriangleMesh loop_subdivide(const TriangleMesh& mesh, int level, const SourceLocation& where = {});

}  // namespace limner
