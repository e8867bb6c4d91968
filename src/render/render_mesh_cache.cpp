#include "render/render_mesh_cache.h"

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
  std::shared_ptr<const TriangleMesh> mesh;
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
      // Control meshes held only by this cache belong to scenes that are gone.
      for (auto it = c.entries.begin(); it != c.entries.end();)
        it = it->second->control.use_count() == 1 ? c.entries.erase(it) : std::next(it);
      auto made = std::make_shared<Subdivision>();
      made->control = control;
      made->level = level;
      found = c.entries.emplace(key, std::move(made)).first;
    }
    entry = found->second;
  }
  // Outside the lock, so different meshes subdivide in parallel; callers of
  // one key join the same work (collaborative_call_once runs it in isolation).
  tbb::collaborative_call_once(entry->once, [&] {
    entry->mesh = std::make_shared<const TriangleMesh>(loop_subdivide(*entry->control, entry->level, where));
    std::lock_guard lock(c.mutex);
    ++c.counts[key].subdivisions;
  });
  return entry->mesh;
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
