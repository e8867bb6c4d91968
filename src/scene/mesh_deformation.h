// Meshes that change shape from frame to frame: glTF morph targets (glTF 2.0
// §3.7.2.2) and skins (§3.7.3), applied to the mesh as the file stores it.
//
//   morphed p = p_rest + Σ_i w_i·Δp_i,   n likewise (then normalised);
//   skinned p = Σ_k w_k·J_(j_k)·p,       J_j = (world matrix of joint j)·(inverse bind matrix j),
//   skinned n = Σ_k w_k·J_(j_k)^(−T)·n, normalised (linear blend skinning).
//
// The triangles, texture coordinates and vertex order never change, so a
// deformed mesh corresponds vertex for vertex to its rest mesh: the looks
// prepare the rest mesh once (Lum & Ma 2001's textures live in object space,
// on the surface, and must not swim) and shade the deformed one with it.
#pragma once

#include "core/math.h"
#include "geometry/triangle_mesh.h"

#include <memory>
#include <vector>

namespace limner {

// What one mesh primitive needs to deform: its morph targets and skin weights.
struct MeshDeformation {
  std::vector<std::vector<Vec3f>> target_positions;  // per target: Δp per vertex (empty: the target moves none)
  std::vector<std::vector<Vec3f>> target_normals;    // per target: Δn per vertex (may be empty)
  std::vector<double> default_weights;               // the mesh's `weights` (zeros when absent), one per target
  // Skin influences per vertex, `influences` consecutive (joint, weight) pairs;
  // joints index the skin's joint list. Empty for a mesh without a skin.
  int influences = 0;
  std::vector<int> joints;
  std::vector<float> weights;

  size_t target_count() const { return target_positions.size(); }
  bool skinned() const { return influences > 0; }
};

// `rest` with morph weights `morph` (one per target; may be empty) and, when
// `joint_matrices` is not empty, skinned by them (one per joint of the skin).
// Normals are deformed with the positions; a vertex whose weights sum to
// zero keeps its morphed rest position.
TriangleMesh deform_mesh(const TriangleMesh& rest, const MeshDeformation& deformation, const std::vector<double>& morph,
                         const std::vector<Mat4d>& joint_matrices);

}  // namespace limner
