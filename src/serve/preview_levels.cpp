#include "serve/preview_levels.h"

#include <algorithm>
#include <cmath>

namespace limner {

std::vector<PreviewLevel> preview_levels(int width, int height, int spp, int max_size) {
  width = std::max(1, width);
  height = std::max(1, height);
  spp = std::max(1, spp);
  const double scale = std::min(1.0, double(std::max(1, max_size)) / double(std::max(width, height)));
  const PreviewLevel full{std::max(1, int(std::lround(width * scale))), std::max(1, int(std::lround(height * scale))),
                          spp};
  std::vector<PreviewLevel> levels;
  const struct {
    int divisor;
    int spp;
  } steps[] = {{8, 1}, {4, 1}, {2, std::min(4, spp)}};
  for (const auto& step : steps) {
    const PreviewLevel level{std::max(1, full.width / step.divisor), std::max(1, full.height / step.divisor), step.spp};
    if (std::max(level.width, level.height) < 16) continue;
    levels.push_back(level);
  }
  levels.push_back(full);
  return levels;
}

}  // namespace limner
