// `--stats`' lines about a PreparationCache (core/preparation_cache.h).
#pragma once

#include "core/preparation_cache.h"

#include <ostream>

namespace limner {

// One line per kind: "  prepared subdivision: 1 entry (1.2 MiB), 3 hits,
// 1 miss, 1 build (4.1 ms), 0 evictions", and the total against the budget.
void print_preparation_stats(std::ostream& out, const PreparationCache& cache);

}  // namespace limner
