// Edge lengths of a mesh's triangles: how coarse a mesh is where (Fast LIC
// takes the exact path on triangles too big for the noise).
#pragma once

#include "geometry/triangle_mesh.h"

#include <vector>

namespace limner {

// The longest edge of each triangle, in parallel.
std::vector<float> longest_edges(const TriangleMesh& mesh);

}  // namespace limner
