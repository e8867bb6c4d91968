// Meshes wound inside out (a closed mesh whose faces, and so the normals
// computed from them, point inward, as some exporters write them): the
// renderer shades them from either side, but the line layer offsets its
// visibility rays along the normal, tests which side faces the eye and
// signs curvature by it, so it works on the mesh turned outward.
#pragma once

#include "geometry/triangle_mesh.h"
#include "lines/feature_edges.h"

namespace limner {

// Closed (no border edge) and of negative signed volume.
bool is_inside_out(const TriangleMesh& mesh, const FeatureEdges& edges);

// The same mesh with every triangle's winding reversed and its normals negated.
TriangleMesh turned_outward(const TriangleMesh& mesh);

}  // namespace limner
