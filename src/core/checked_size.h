// Size arithmetic on counts that come from a file: a product or sum that
// does not fit in size_t is reported (nullopt), never wrapped, so a bounds
// check made with it cannot pass by overflowing (an accessor count of
// 6148914691236517206 times 3 wraps to 2).
#pragma once

#include <cstddef>
#include <initializer_list>
#include <optional>

namespace limner {

inline std::optional<std::size_t> checked_product(std::initializer_list<std::size_t> factors) {
  std::size_t result = 1;
  for (const std::size_t factor : factors)
    if (__builtin_mul_overflow(result, factor, &result)) return std::nullopt;
  return result;
}

inline std::optional<std::size_t> checked_sum(std::initializer_list<std::size_t> terms) {
  std::size_t result = 0;
  for (const std::size_t term : terms)
    if (__builtin_add_overflow(result, term, &result)) return std::nullopt;
  return result;
}

}  // namespace limner
