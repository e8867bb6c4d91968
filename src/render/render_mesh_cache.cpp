#include "render/render_mesh_cache.h"

#include "core/idle_eviction.h"
#include "geometry/loop_subdivision.h"

#include <oneapi/tbb/collaborative_call_once.h>

#include <algorithm>
#include <map>
#include <mutex>

namespace limner {

namespace {

struct Subdivision {
  std::shared_ptr<const TriangleMesh> control;
  int level = 0;
  tbb::collaborative_once_flag once;
  std::shared_ptr<const TriangleMesh> mesh;  // set once, under the cache's mutex
  uint64_t last_use = 0;
};

struct Counts {
  std::string name;
  uint64_t subdivisions = 0;
  uint64_t uses = 0;
  size_t order = 0;
};

using Key = std::pair<const TriangleMesh*, int>;

struct Cache {
  std::mutex mutex;
  std::map<Key, std::shared_ptr<Subdivision>> entries;
  std::map<Key, Counts> counts;
  uint64_t clock = 0;

  // Control meshes held only by this cache belong to scenes that are gone.
  // Of the subdivisions no scene traces now, the most recently used are kept
  // for the next render; the mesh, and with it its BVH, goes with the others.
  void evict(const Subdivision* keep) {
    for (auto it = entries.begin(); it != entries.end();)
      it = it->second->control.use_count() == 1 ? entries.erase(it) : std::next(it);
    drop_least_recent_idle(entries, kRenderMeshCacheCapacity, keep,
                           [](const Subdivision& entry) -> const auto& { return entry.mesh; });
  }
};

Cache& cache() {
  static Cache instance;
  return instance;
}

}  // namespace

std::shared_ptr<const TriangleMesh> subdivided_render_mesh(const std::shared_ptr<const TriangleMesh>& control, int level,
                                                           const SourceLocation& where) {
  Cache& c = cache();
  const Key key{control.get(), level};
  std::shared_ptr<Subdivision> entry;
  {
    std::lock_guard lock(c.mutex);
    auto [counts, added] = c.counts.try_emplace(key);
    if (added) {
      counts->second.name = control->name;
      counts->second.order = c.counts.size();
    }
    ++counts->second.uses;
    if (level == 0) return control;
    auto found = c.entries.find(key);
    if (found == c.entries.end()) {
      auto made = std::make_shared<Subdivision>();
      made->control = control;
      made->level = level;
      found = c.entries.emplace(key, std::move(made)).first;
    }
    entry = found->second;
    entry->last_use = ++c.clock;
  }
  // Outside the lock, so different meshes subdivide in parallel; callers of
  // one key join the same work (collaborative_call_once runs it in isolation).
  tbb::collaborative_call_once(entry->once, [&] {
    auto mesh = std::make_shared<const TriangleMesh>(loop_subdivide(*entry->control, entry->level, where));
    std::lock_guard lock(c.mutex);
    entry->mesh = std::move(mesh);
    ++c.counts[key].subdivisions;
  });
  std::shared_ptr<const TriangleMesh> mesh = entry->mesh;  // held before evicting, so never the one evicted
  std::lock_guard lock(c.mutex);
  c.evict(entry.get());
  return mesh;
}

std::vector<RenderMeshCacheEntry> render_mesh_cache_stats() {
  Cache& c = cache();
  std::lock_guard lock(c.mutex);
  std::vector<std::pair<size_t, RenderMeshCacheEntry>> ordered;
  for (const auto& [key, counts] : c.counts)
    ordered.push_back({counts.order, RenderMeshCacheEntry{key.first, counts.name, key.second, counts.subdivisions, counts.uses}});
  std::sort(ordered.begin(), ordered.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<RenderMeshCacheEntry> out;
  for (auto& entry : ordered) out.push_back(std::move(entry.second));
  return out;
}

void clear_render_mesh_cache() {
  Cache& c = cache();
  std::lock_guard lock(c.mutex);
  c.entries.clear();
  c.counts.clear();
}

}  // namespace limner
