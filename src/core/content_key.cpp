#include "core/content_key.h"

#include "core/random.h"

#include <cmath>
#include <cstring>

namespace limner {

ContentHasher& ContentHasher::add_bytes(const void* data, size_t bytes) {
  const unsigned char* p = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i + 8 <= bytes; i += 8) {
    uint64_t w;
    std::memcpy(&w, p + i, 8);
    a_ = mix64(a_ ^ w) + 0x9e3779b97f4a7c15ull;
    b_ = (b_ ^ mix64(w + 0xd1b54a32d192ed03ull)) * 0xff51afd7ed558ccdull;
  }
  for (size_t i = bytes & ~size_t(7); i < bytes; ++i) {
    a_ = mix64(a_ ^ p[i]);
    b_ = mix64(b_ + p[i] + 0x94d049bb133111ebull);
  }
  add_count(bytes);
  return *this;
}

ContentHasher& ContentHasher::add(uint64_t value) { return add_bytes(&value, sizeof value); }

ContentHasher& ContentHasher::add(double value) {
  if (value == 0.0) value = 0.0;
  if (std::isnan(value)) value = std::nan("");
  return add_bytes(&value, sizeof value);
}

ContentHasher& ContentHasher::add(std::string_view text) { return add_bytes(text.data(), text.size()); }

ContentHasher& ContentHasher::add(const ContentKey& key) { return add(key.a).add(key.b); }

void ContentHasher::add_count(uint64_t n) {
  a_ = mix64(a_ ^ (n + 0x632be59bd9b4e019ull));
  b_ = mix64(b_ + n * 0x85ebca6bull);
}

}  // namespace limner
