// What a render prepares per mesh, kept in the caller's PreparationCache
// (core/preparation_cache.h), so every frame of an animation and every
// re-render of an unchanged mesh reuses it:
// - "subdivision": the refined surface (geometry/refined_surface.h) of a
//   control mesh at a level, subdivided; the renderer traces its mesh and the
//   looks paint on it. Keyed by the control mesh's content and the level.
// - "bvh": the Embree BVH of a traced mesh, keyed by that mesh's key.
// - "deforming bvhs": the BVHs of a deforming (skinned, morphing) mesh's
//   poses, keyed by its rest mesh: one no scene traces any more (the previous
//   frame's) gets the new vertices and is refitted in place
//   (MeshMotion::Deforming); a new one is built only when every kept one is
//   in use (several poses of one mesh in a frame) or the first time.
#pragma once

#include "core/error.h"
#include "core/preparation_cache.h"
#include "geometry/refined_surface.h"
#include "geometry/triangle_mesh.h"
#include "render/embree_scene.h"

#include <atomic>
#include <memory>
#include <mutex>
#include <vector>

namespace limner {

// The key of `control` subdivided `level` times.
ContentKey refined_surface_key(const TriangleMesh& control, int level);

// `control` subdivided `level` times (level 0: `control` as given), its
// mesh made, from `cache` or now; `key` is refined_surface_key(*control,
// level). A hit may hold an equal control mesh of an earlier scene. Errors
// are those of loop_subdivide, at `where`.
std::shared_ptr<const RefinedSurface> prepared_refined_surface(PreparationCache& cache, const ContentKey& key,
                                                               const std::shared_ptr<const TriangleMesh>& control,
                                                               int level, const SourceLocation& where = {});

// The BVH of `mesh` (object space) on shared_embree_device(); `key` is the
// mesh's (refined_surface_key of what it was made from).
std::shared_ptr<const EmbreeMeshScene> prepared_bvh(PreparationCache& cache, const ContentKey& key,
                                                    const TriangleMesh& mesh);

// About how many bytes a BVH of `mesh` holds (its copies of the vertices and
// triangles, and its nodes).
size_t bvh_bytes(const TriangleMesh& mesh);

// The BVHs of one rest mesh's poses.
class DeformingBvhs {
 public:
  // A BVH of `pose` (same triangles, same vertex order as the rest mesh):
  // an idle one refitted, or a new one. Thread-safe.
  std::shared_ptr<const EmbreeMeshScene> take(const TriangleMesh& pose) const;

  uint64_t builds() const { return builds_; }
  uint64_t refits() const { return refits_; }
  size_t size() const;

 private:
  mutable std::mutex mutex_;
  // Idle: only this pool holds it (use_count 1), so no scene traces it.
  mutable std::vector<std::shared_ptr<EmbreeMeshScene>> bvhs_;
  mutable std::atomic<uint64_t> builds_{0}, refits_{0};
};

// The pool of the rest mesh whose key is `rest_key` (`rest` sizes it).
std::shared_ptr<const DeformingBvhs> deforming_bvhs(PreparationCache& cache, const ContentKey& rest_key,
                                                    const TriangleMesh& rest);

}  // namespace limner
