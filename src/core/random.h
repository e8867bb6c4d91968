// Counter-based randomness: every value is a pure function of its inputs, so
// results never depend on thread count or evaluation order (DESIGN.md §5).
#pragma once

#include <cstdint>
#include <initializer_list>

namespace limner {

// A 64-bit mix (splitmix64 finalizer): good avalanche, cheap.
inline uint64_t mix64(uint64_t x) {
  x ^= x >> 30;
  x *= 0xbf58476d1ce4e5b9ull;
  x ^= x >> 27;
  x *= 0x94d049bb133111ebull;
  x ^= x >> 31;
  return x;
}

// Hashes a list of integers into one 64-bit value.
inline uint64_t hash_values(std::initializer_list<uint64_t> values) {
  uint64_t h = 0x9e3779b97f4a7c15ull;
  for (uint64_t v : values) h = mix64(h ^ (v + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2)));
  return h;
}

// A uniform float in [0, 1) from the top 24 bits of a hash.
inline float unit_float(uint64_t bits) { return float(bits >> 40) * 0x1.0p-24f; }

// A small stream generator for the few places that need a sequence (e.g. a
// brush tile's jitters): seeded by a hash, advanced by a counter.
class HashRng {
 public:
  explicit HashRng(uint64_t seed) : state_(seed) {}
  uint64_t next_bits() { return mix64(state_ += 0x9e3779b97f4a7c15ull); }
  float next_float() { return unit_float(next_bits()); }  // [0, 1)
  float next_range(float lo, float hi) { return lo + (hi - lo) * next_float(); }

 private:
  uint64_t state_;
};

}  // namespace limner
