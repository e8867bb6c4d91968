// Ridges and valleys: the curves where a principal curvature is extremal
// along its own line of curvature (Ohtake, Belyaev and Seidel, "Ridge-valley
// lines on meshes via implicit surface fitting", SIGGRAPH 2004, §2): with
// outward normals and k1 ≥ k2, a ridge is where k1 > |k2| and
// e1 = ∇k1 · d1 = 0 with e1 decreasing along d1 (a maximum of k1, a convex
// crest); a valley where k2 < −|k1| and e2 = ∇k2 · d2 = 0 with e2 increasing
// along d2 (a minimum of k2, a concave trough). Here as the simple scheme of
// that paper's mesh version: ∇k per vertex from the linear interpolant on
// the faces around it, e at each vertex, its zeros interpolated along the
// edges of each triangle whose three principal directions are aligned to
// one sign, kept where the curvature is strong. View-independent: found
// once per mesh, drawn where visible like any line.
#pragma once

#include "geometry/curvature.h"
#include "lines/feature_edges.h"
#include "lines/feature_lines.h"

#include <vector>

namespace limner {

// Ridges (LineType::Ridge) where k1 ≥ `min_ridge`, valleys (LineType::Valley)
// where −k2 ≥ `min_valley` (1/length, object units), each at the zero
// crossing's interpolated curvature; a negative bound turns that type off.
// `curvature` is per welded vertex (welded_curvature).
std::vector<LineChain> extract_ridges_and_valleys(const TriangleMesh& mesh, const FeatureEdges& edges,
                                                  const CurvatureField& curvature, float min_ridge,
                                                  float min_valley);

}  // namespace limner
