#include "render/adaptive_sampling.h"

#include "core/check.h"
#include "core/error.h"

#include <algorithm>
#include <cmath>

namespace limner {

int first_pass_spp(const RenderSettings& settings) {
  if (!settings.adaptive || settings.spp < 4) return settings.spp;
  return std::max(1, settings.spp / 16);
}

namespace {

constexpr float kNormalCosine = 0.9063f;  // cos 25°
constexpr float kDepthJump = 0.05f;

bool differ(const ImageBuffer& film, const PixelProbe& a, const PixelProbe& b, int ax, int ay, int bx, int by,
            float threshold) {
  if (a.object != b.object) return true;
  const float* ca = film.pixel(ax, ay);
  const float* cb = film.pixel(bx, by);
  for (int c = 0; c < 4; ++c)
    if (std::fabs(ca[c] - cb[c]) > threshold) return true;
  if (a.object < 0) return false;
  if (a.N.dot(b.N) < kNormalCosine) return true;
  return std::fabs(a.distance - b.distance) > kDepthJump * std::max(a.distance, b.distance);
}

}  // namespace

std::vector<uint8_t> pixels_to_refine(const ImageBuffer& film, const std::vector<PixelProbe>& probes, float threshold) {
  const int width = film.width(), height = film.height();
  LIMNER_CHECK(probes.size() == size_t(width) * size_t(height) && film.channel_count() >= 4,
               "adaptive sampling: the first pass does not match the film");
  std::vector<uint8_t> refine(probes.size(), 0);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const PixelProbe& probe = probes[size_t(y) * width + x];
      bool needed = probe.mixed;
      for (int dy = -1; dy <= 1 && !needed; ++dy)
        for (int dx = -1; dx <= 1 && !needed; ++dx) {
          const int nx = x + dx, ny = y + dy;
          if ((dx == 0 && dy == 0) || nx < 0 || ny < 0 || nx >= width || ny >= height) continue;
          needed = differ(film, probe, probes[size_t(ny) * width + nx], x, y, nx, ny, threshold);
        }
      refine[size_t(y) * width + x] = needed;
    }
  return refine;
}

}  // namespace limner
