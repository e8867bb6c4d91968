#include "render/prepared_meshes.h"

#include "geometry/mesh_content.h"

namespace limner {

ContentKey refined_surface_key(const TriangleMesh& control, int level) {
  return ContentHasher().add(mesh_content_key(control)).add(uint64_t(level)).key();
}

std::shared_ptr<const RefinedSurface> prepared_refined_surface(PreparationCache& cache, const ContentKey& key,
                                                               const std::shared_ptr<const TriangleMesh>& control,
                                                               int level, const SourceLocation& where) {
  return cache.get<RefinedSurface>("subdivision", key, [&] {
    auto surface = std::make_shared<const RefinedSurface>(control, level, where);
    const size_t bytes = mesh_bytes(*control) + (level > 0 ? mesh_bytes(*surface->mesh()) : 0);
    return Prepared<RefinedSurface>{std::move(surface), bytes};
  });
}

size_t bvh_bytes(const TriangleMesh& mesh) {
  // The vertex and index buffers Embree copies, and about two nodes of 64 bytes a triangle.
  return mesh.positions.size() * 16 + mesh.triangles.size() * (12 + 128);
}

std::shared_ptr<const EmbreeMeshScene> prepared_bvh(PreparationCache& cache, const ContentKey& key,
                                                    const TriangleMesh& mesh) {
  return cache.get<EmbreeMeshScene>("bvh", key, [&] {
    return Prepared<EmbreeMeshScene>{std::make_shared<const EmbreeMeshScene>(shared_embree_device(), mesh), bvh_bytes(mesh)};
  });
}

std::shared_ptr<const EmbreeMeshScene> DeformingBvhs::take(const TriangleMesh& pose) const {
  std::shared_ptr<EmbreeMeshScene> idle;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& bvh : bvhs_)
      if (bvh.use_count() == 1) {
        idle = bvh;  // taken: its count is 2 now
        break;
      }
  }
  if (idle) {
    idle->refit(pose);  // outside the lock: no other caller can take it meanwhile
    ++refits_;
    return idle;
  }
  auto bvh = std::make_shared<EmbreeMeshScene>(shared_embree_device(), pose, MeshMotion::Deforming);
  ++builds_;
  const std::lock_guard<std::mutex> lock(mutex_);
  bvhs_.push_back(bvh);
  return bvh;
}

size_t DeformingBvhs::size() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return bvhs_.size();
}

std::shared_ptr<const DeformingBvhs> deforming_bvhs(PreparationCache& cache, const ContentKey& rest_key,
                                                    const TriangleMesh& rest) {
  return cache.get<DeformingBvhs>("deforming bvhs", rest_key,
                                  [&] { return Prepared<DeformingBvhs>{std::make_shared<const DeformingBvhs>(), bvh_bytes(rest)}; });
}

}  // namespace limner
