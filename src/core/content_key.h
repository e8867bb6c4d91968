// What a prepared thing was made from, as a 128-bit fingerprint of its
// inputs' content (two independent 64-bit hashes): the preparation cache
// (core/preparation_cache.h) finds an entry by it, so an equal mesh loaded
// again, or the next frame's, finds its preparation, and a freed object's
// address being reused can never return a stale one.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <tuple>

namespace limner {

struct ContentKey {
  uint64_t a = 0, b = 0;

  bool operator<(const ContentKey& other) const { return std::tie(a, b) < std::tie(other.a, other.b); }
  bool operator==(const ContentKey& other) const { return a == other.a && b == other.b; }
  bool operator!=(const ContentKey& other) const { return !(*this == other); }
};

// Adds inputs in order; key() is their fingerprint. Each add also hashes
// its length, so ("ab", "c") and ("a", "bc") differ.
class ContentHasher {
 public:
  ContentHasher& add_bytes(const void* data, size_t bytes);
  ContentHasher& add(uint64_t value);
  ContentHasher& add(double value);  // -0 and 0 alike, every NaN alike
  ContentHasher& add(std::string_view text);
  ContentHasher& add(const ContentKey& key);
  template <typename T>
  ContentHasher& add_array(const T* values, size_t count) {
    return add_bytes(values, count * sizeof(T));
  }

  ContentKey key() const { return {a_, b_}; }

 private:
  void add_count(uint64_t n);
  uint64_t a_ = 0x243f6a8885a308d3ull, b_ = 0x13198a2e03707344ull;
};

}  // namespace limner
