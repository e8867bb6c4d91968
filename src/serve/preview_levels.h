// The progressive levels of a preview: small, quick images first, then the
// full preview size at the scene's own samples (the one `limner render` of
// the saved scene reproduces pixel for pixel when the sizes agree).
#pragma once

#include <vector>

namespace limner {

struct PreviewLevel {
  int width = 0;
  int height = 0;
  int spp = 1;
};

// For a scene of width × height at spp samples: the full level fits the
// image into max_size × max_size keeping its aspect (never enlarging), and
// the levels before it are 1/8, 1/4 and 1/2 of it (those at least 16 pixels
// across) at 1, 1 and min(4, spp) samples. Sizes and samples are at least 1.
std::vector<PreviewLevel> preview_levels(int width, int height, int spp, int max_size);

}  // namespace limner
