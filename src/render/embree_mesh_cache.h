// Each traced mesh's Embree BVH, built once per process on the shared device:
// re-rendering a scene whose meshes did not change (every edit in the preview
// server, every frame of a rigid animation) instances the BVHs already built
// instead of building them again (about half a second for the demo teapot).
//
// Keyed by the mesh's address. An entry holds the mesh weakly, so the cache
// never keeps a mesh alive (the subdivision cache decides how long those
// live); entries whose mesh is gone are dropped whenever a new one is built.
#pragma once

#include "geometry/triangle_mesh.h"
#include "render/embree_scene.h"

#include <cstddef>
#include <memory>

namespace limner {

// The BVH of `mesh` (object space) on shared_embree_device(). Thread-safe.
std::shared_ptr<const EmbreeMeshScene> cached_embree_mesh(const std::shared_ptr<const TriangleMesh>& mesh);

struct EmbreeMeshCacheStats {
  size_t meshes = 0;      // BVHs held now
  uint64_t builds = 0;    // BVHs built since the process started (or the last clear)
  uint64_t reuses = 0;    // calls answered from the cache
};
EmbreeMeshCacheStats embree_mesh_cache_stats();
// Drops every BVH (scenes still holding one keep it) and the statistics.
void clear_embree_mesh_cache();

}  // namespace limner
