// Bounding a process-wide cache by what nobody uses: entries whose product is
// still held outside the cache (a scene traces it, a look shades with it) are
// never dropped, since they would only be made again on the next render; of
// the idle others, the most recently used are kept.
#pragma once

#include <cstddef>
#include <iterator>

namespace limner {

// `entries` maps keys to shared pointers of entries with a `last_use` clock;
// `product(entry)` is the entry's shared_ptr result, empty while being made.
// Drops the least recently used idle entries until at most `capacity` are
// idle; `keep` is never dropped.
template <typename Map, typename Product>
void drop_least_recent_idle(Map& entries, size_t capacity, const void* keep, Product product) {
  for (;;) {
    size_t idle = 0;
    auto oldest = entries.end();
    for (auto it = entries.begin(); it != entries.end(); ++it) {
      const auto& entry = *it->second;
      const auto& made = product(entry);
      if (!made || made.use_count() > 1) continue;  // being made, or in use
      ++idle;
      if (&entry != keep && (oldest == entries.end() || entry.last_use < oldest->second->last_use)) oldest = it;
    }
    if (idle <= capacity || oldest == entries.end()) return;
    entries.erase(oldest);
  }
}

}  // namespace limner
