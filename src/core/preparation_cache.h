// The view-independent preparation of a render (imported files, subdivided
// meshes, Embree BVHs, watercolor surfaces and their LIC textures, paper and
// wobble noise, brush images), kept between renders by whoever renders: the
// render command (one for a whole sequence, so frame 2 reuses frame 1's),
// the preview session, the Python Scene. It is passed down explicitly
// (RenderSceneOptions, LookContext, SceneLoadOptions, MediaFrame); there is
// no process-wide cache, so two owners never share entries and nothing
// leaks from one test to the next.
//
// An entry is found by its kind ("subdivision", "bvh", …) and a ContentKey
// of everything it depends on: the content of the mesh or file, and the
// parameters whose table declaration says prepared() (core/prepared_parameters.h).
//
// Eviction, the one rule: after a build, and when a render begins, while
// the entries' bytes exceed the budget the least recently used entry that
// the current render has not used goes. An entry the current render uses is
// never dropped (so a render bigger than the budget keeps all it needs, and
// the next render drops what it does not use); and an entry dropped while a
// scene still holds it stays alive in that scene (shared ownership), the
// cache only forgets it. Bytes are approximate (the arrays an entry holds).
//
// Thread-safe: concurrent get()s for one key build it once (the others wait
// and help: oneTBB's collaborative_call_once, in task isolation, so builds
// that run parallel loops cannot deadlock). A build that throws stores
// nothing; the next get() builds again.
#pragma once

#include "core/content_key.h"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <typeindex>
#include <utility>
#include <vector>

namespace limner {

// What a build makes: the value and about how many bytes it holds.
template <typename T>
struct Prepared {
  std::shared_ptr<const T> value;
  size_t bytes = 0;
};

struct PreparationKindStats {
  std::string kind;
  size_t entries = 0;  // held now
  size_t bytes = 0;    // held now, approximate
  uint64_t hits = 0, misses = 0;  // get()s that found the entry, and that did not
  uint64_t builds = 0;            // builds that finished
  double build_seconds = 0.0;     // wall time spent in them
  uint64_t evictions = 0;
};

class PreparationCache {
 public:
  static constexpr size_t kDefaultBudgetBytes = size_t(4) << 30;

  explicit PreparationCache(size_t budget_bytes = kDefaultBudgetBytes);
  ~PreparationCache();
  PreparationCache(const PreparationCache&) = delete;
  PreparationCache& operator=(const PreparationCache&) = delete;

  // The entry of `kind` for `key`, built by `build` (returning Prepared<T>)
  // if the cache does not hold it. One kind holds one type T.
  template <typename T, typename Build>
  std::shared_ptr<const T> get(const std::string& kind, const ContentKey& key, Build&& build) {
    return std::static_pointer_cast<const T>(get_erased(kind, key, typeid(T), [&]() -> Prepared<void> {
      Prepared<T> made = build();
      return {std::move(made.value), made.bytes};
    }));
  }

  // Marks a new render: entries used from now on are the ones it uses; the
  // others may go, least recently used first, beyond the budget.
  void begin_render();

  // Drops every entry of `kind` (empty: of every kind), as evictions, for
  // benchmarks that time a cold preparation; holders keep theirs.
  void forget(const std::string& kind = {});

  size_t budget_bytes() const { return budget_bytes_; }
  // Per kind, in the order kinds were first asked for.
  std::vector<PreparationKindStats> stats() const;
  size_t bytes() const;

 private:
  struct Slot;
  std::shared_ptr<const void> get_erased(const std::string& kind, const ContentKey& key, std::type_index type,
                                         const std::function<Prepared<void>()>& build);
  PreparationKindStats& stats_of(const std::string& kind);  // under mutex_
  void evict_beyond_budget();                               // under mutex_

  const size_t budget_bytes_;
  mutable std::mutex mutex_;
  std::map<std::pair<std::string, ContentKey>, std::shared_ptr<Slot>> slots_;
  std::vector<PreparationKindStats> stats_;
  size_t bytes_ = 0;
  uint64_t clock_ = 0;   // last use, for least recently used
  uint64_t render_ = 0;  // the current render
};

}  // namespace limner
