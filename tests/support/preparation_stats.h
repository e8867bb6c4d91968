// A kind's statistics in a PreparationCache (zeros for a kind never asked for).
#pragma once

#include "core/preparation_cache.h"

#include <string>

namespace limner::testing {

inline PreparationKindStats kind_stats(const PreparationCache& cache, const std::string& kind) {
  for (const PreparationKindStats& s : cache.stats())
    if (s.kind == kind) return s;
  return {};
}

}  // namespace limner::testing
