#include "app/preparation_stats.h"

#include "io/progress.h"

#include <cstdio>
#include <string>

namespace limner {

namespace {

std::string format_bytes(size_t bytes) {
  char text[32];
  if (bytes < 1024) std::snprintf(text, sizeof text, "%zu B", bytes);
  else if (bytes < size_t(1) << 20) std::snprintf(text, sizeof text, "%.1f KiB", double(bytes) / 1024.0);
  else if (bytes < size_t(1) << 30) std::snprintf(text, sizeof text, "%.1f MiB", double(bytes) / double(1 << 20));
  else std::snprintf(text, sizeof text, "%.2f GiB", double(bytes) / double(1 << 30));
  return text;
}

std::string counted(uint64_t n, const char* one, const char* many) { return std::to_string(n) + " " + (n == 1 ? one : many); }

}  // namespace

void print_preparation_stats(std::ostream& out, const PreparationCache& cache) {
  for (const PreparationKindStats& s : cache.stats())
    out << "  prepared " << s.kind << ": " << counted(s.entries, "entry", "entries") << " (" << format_bytes(s.bytes)
        << "), " << counted(s.hits, "hit", "hits") << ", " << counted(s.misses, "miss", "misses") << ", "
        << counted(s.builds, "build", "builds") << " (" << format_duration(s.build_seconds) << "), "
        << counted(s.evictions, "eviction", "evictions") << "\n";
  out << "  preparation cache: " << format_bytes(cache.bytes()) << " of a " << format_bytes(cache.budget_bytes())
      << " budget\n";
}

}  // namespace limner
