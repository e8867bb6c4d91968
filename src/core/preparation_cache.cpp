#include "core/preparation_cache.h"

#include "core/check.h"

#include <oneapi/tbb/collaborative_call_once.h>
#include <tbb/task_arena.h>

#include <chrono>

namespace limner {

struct PreparationCache::Slot {
  std::type_index type;
  tbb::collaborative_once_flag once;
  std::shared_ptr<const void> value;  // set under mutex_ once built
  size_t bytes = 0;
  uint64_t last_use = 0, render = 0;

  explicit Slot(std::type_index t) : type(t) {}
};

PreparationCache::PreparationCache(size_t budget_bytes) : budget_bytes_(budget_bytes) {}

PreparationCache::~PreparationCache() = default;

PreparationKindStats& PreparationCache::stats_of(const std::string& kind) {
  for (PreparationKindStats& s : stats_)
    if (s.kind == kind) return s;
  stats_.push_back({});
  stats_.back().kind = kind;
  return stats_.back();
}

std::shared_ptr<const void> PreparationCache::get_erased(const std::string& kind, const ContentKey& key,
                                                         std::type_index type,
                                                         const std::function<Prepared<void>()>& build) {
  std::shared_ptr<Slot> slot;
  {
    std::lock_guard lock(mutex_);
    auto [found, added] = slots_.try_emplace({kind, key});
    if (added) found->second = std::make_shared<Slot>(type);
    LIMNER_CHECK(found->second->type == type, "preparation cache: kind '" + kind + "' asked for with two types");
    ++(added ? stats_of(kind).misses : stats_of(kind).hits);
    slot = found->second;
    slot->last_use = ++clock_;
    slot->render = render_;
    if (slot->value) return slot->value;
  }
  tbb::collaborative_call_once(slot->once, [&] {
    const auto start = std::chrono::steady_clock::now();
    Prepared<void> made;
    tbb::this_task_arena::isolate([&] { made = build(); });
    LIMNER_CHECK(made.value, "preparation cache: a build of kind '" + kind + "' made nothing");
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::lock_guard lock(mutex_);
    PreparationKindStats& s = stats_of(kind);
    ++s.builds;
    s.build_seconds += seconds;
    slot->value = std::move(made.value);
    slot->bytes = made.bytes;
    // Dropped meanwhile (by a render that began during the build): the value is returned, not kept.
    const auto found = slots_.find({kind, key});
    if (found == slots_.end() || found->second != slot) return;
    ++s.entries;
    s.bytes += made.bytes;
    bytes_ += made.bytes;
    evict_beyond_budget();
  });
  std::lock_guard lock(mutex_);
  return slot->value;
}

void PreparationCache::evict_beyond_budget() {
  while (bytes_ > budget_bytes_) {
    auto oldest = slots_.end();
    for (auto it = slots_.begin(); it != slots_.end(); ++it) {
      const Slot& slot = *it->second;
      if (!slot.value || slot.render == render_) continue;  // being built, or used by this render
      if (oldest == slots_.end() || slot.last_use < oldest->second->last_use) oldest = it;
    }
    if (oldest == slots_.end()) return;
    PreparationKindStats& s = stats_of(oldest->first.first);
    --s.entries;
    s.bytes -= oldest->second->bytes;
    ++s.evictions;
    bytes_ -= oldest->second->bytes;
    slots_.erase(oldest);
  }
}

void PreparationCache::forget(const std::string& kind) {
  std::lock_guard lock(mutex_);
  for (auto it = slots_.begin(); it != slots_.end();) {
    if (!it->second->value || (!kind.empty() && it->first.first != kind)) {
      ++it;
      continue;
    }
    PreparationKindStats& s = stats_of(it->first.first);
    --s.entries;
    s.bytes -= it->second->bytes;
    ++s.evictions;
    bytes_ -= it->second->bytes;
    it = slots_.erase(it);
  }
}

void PreparationCache::begin_render() {
  std::lock_guard lock(mutex_);
  ++render_;
  evict_beyond_budget();
}

std::vector<PreparationKindStats> PreparationCache::stats() const {
  std::lock_guard lock(mutex_);
  return stats_;
}

size_t PreparationCache::bytes() const {
  std::lock_guard lock(mutex_);
  return bytes_;
}

}  // namespace limner
