#include "scene/mesh_deformation.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cmath>

namespace limner {

TriangleMesh deform_mesh(const TriangleMesh& rest, const MeshDeformation& deformation, const std::vector<double>& morph,
                         const std::vector<Mat4d>& joint_matrices) {
  TriangleMesh mesh = rest;
  const size_t vertices = rest.vertex_count();
  const bool normals = rest.has_normals();
  // Per joint: the matrix and the inverse transpose of its linear part, for normals.
  std::vector<Mat4f> joint_points(joint_matrices.size());
  std::vector<Mat3f> joint_normals(joint_matrices.size());
  for (size_t j = 0; j < joint_matrices.size(); ++j) {
    joint_points[j] = joint_matrices[j].cast<float>();
    const Mat3d linear = joint_matrices[j].topLeftCorner<3, 3>();
    joint_normals[j] = std::abs(linear.determinant()) > 1e-300 ? Mat3f(linear.inverse().transpose().cast<float>())
                                                               : Mat3f(linear.cast<float>());
  }
  const bool skin = deformation.skinned() && !joint_matrices.empty();
  tbb::parallel_for(tbb::blocked_range<size_t>(0, vertices, 4096), [&](const tbb::blocked_range<size_t>& range) {
    for (size_t v = range.begin(); v != range.end(); ++v) {
      Vec3f p = rest.positions[v];
      Vec3f n = normals ? rest.normals[v] : Vec3f::Zero();
      for (size_t t = 0; t < deformation.target_count() && t < morph.size(); ++t) {
        const float w = float(morph[t]);
        if (w == 0.0f) continue;
        if (!deformation.target_positions[t].empty()) p += w * deformation.target_positions[t][v];
        if (normals && t < deformation.target_normals.size() && !deformation.target_normals[t].empty())
          n += w * deformation.target_normals[t][v];
      }
      if (skin) {
        Vec3f skinned_p = Vec3f::Zero(), skinned_n = Vec3f::Zero();
        float total = 0.0f;
        for (int k = 0; k < deformation.influences; ++k) {
          const size_t slot = v * size_t(deformation.influences) + size_t(k);
          const float w = deformation.weights[slot];
          const int joint = deformation.joints[slot];
          if (w == 0.0f || joint < 0 || size_t(joint) >= joint_points.size()) continue;
          skinned_p += w * transform_point(joint_points[joint], p);
          skinned_n += w * (joint_normals[joint] * n);
          total += w;
        }
        if (total > 0.0f) {
          p = skinned_p / total;  // exporters' weights sum to 1 up to rounding
          n = skinned_n;
        }
      }
      mesh.positions[v] = p;
      if (normals) mesh.normals[v] = n.squaredNorm() > 0.0f ? Vec3f(n.normalized()) : rest.normals[v];
    }
  });
  return mesh;
}

}  // namespace limner
