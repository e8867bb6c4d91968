// Wash boundaries displaced by image-space noise (see wobble.h).
#include "media/wobble.h"
#include "core/stop_request.h"

#include "texture/perlin_noise.h"

#include <tbb/parallel_for.h>

#include <cmath>
#include <memory>
#include <tuple>

namespace limner {

namespace {

// The two noises of one (wobble_scale, seed) over a frame, per pixel. They lie
// in the image plane like the paper, so they are the same in every frame:
// made once and kept, as the paper is.
struct WobbleNoise {
  std::vector<float> nx, ny;
};

std::shared_ptr<const WobbleNoise> make_wobble_noise(int width, int height, float pixel_scale, float wobble_scale,
                                                     uint32_t seed) {
  auto noise = std::make_shared<WobbleNoise>();
  noise->nx.resize(size_t(width) * height);
  noise->ny.resize(noise->nx.size());
  const double plane = 0.61 + 3.17 * double(seed % 64u);
  tbb::parallel_for(0, height, [&](int y) {
    throw_if_stop_requested();
    for (int x = 0; x < width; ++x) {
      // In pixels of the scene's image size, then of this image.
      const double X = (x + 0.5) * pixel_scale / wobble_scale, Y = (y + 0.5) * pixel_scale / wobble_scale;
      const size_t i = size_t(y) * width + x;
      noise->nx[i] = float(perlin_noise(X, Y, plane));
      noise->ny[i] = float(perlin_noise(X + 31.4, Y + 17.7, plane + 1.5));
    }
  });
  return noise;
}

// It depends only on the pixel: every frame of a render (and the preview's levels) reuses it.
std::shared_ptr<const WobbleNoise> wobble_noise(int width, int height, float pixel_scale, float wobble_scale,
                                                uint32_t seed, PreparationCache* cache) {
  if (!cache) return make_wobble_noise(width, height, pixel_scale, wobble_scale, seed);
  const ContentKey key = ContentHasher()
                             .add(uint64_t(width))
                             .add(uint64_t(height))
                             .add(double(pixel_scale))
                             .add(double(wobble_scale))
                             .add(uint64_t(seed % 64u))
                             .key();
  return cache->get<WobbleNoise>("wobble", key, [&] {
    return Prepared<WobbleNoise>{make_wobble_noise(width, height, pixel_scale, wobble_scale, seed),
                                 2 * size_t(width) * size_t(height) * sizeof(float)};
  });
}

}  // namespace

void wobble_layer(LayerBuffer& layer, const FrameGeometry& g, float pixel_scale, PreparationCache* cache) {
  // The noise of each object's paint (objects differ in seed and scale).
  std::vector<std::shared_ptr<const WobbleNoise>> noise_of_object(layer.paint_of_object.size());
  for (size_t o = 0; o < noise_of_object.size(); ++o) {
    const MediaLayer* paint = layer.paint_of_object[o];
    if (!paint || paint->effects.wobble <= 0.0f) continue;
    for (size_t p = 0; p < o && !noise_of_object[o]; ++p) {
      const MediaLayer* other = layer.paint_of_object[p];
      if (noise_of_object[p] && other->effects.wobble_scale == paint->effects.wobble_scale &&
          other->seed % 64u == paint->seed % 64u)
        noise_of_object[o] = noise_of_object[p];
    }
    if (!noise_of_object[o])
      noise_of_object[o] =
        wobble_noise(g.frame_width, g.frame_height, pixel_scale, paint->effects.wobble_scale, paint->seed, cache);
  }
  const std::vector<float> source = layer.thickness;
  tbb::parallel_for(0, g.height, [&](int y) {
    throw_if_stop_requested();
    for (int x = 0; x < g.width; ++x) {
      const size_t i = g.index(x, y);
      const MediaLayer* paint = layer.paint(i);
      if (!paint || paint->effects.wobble <= 0.0f) continue;
      const LayerEffects& e = paint->effects;
      const WobbleNoise& noise = *noise_of_object[g.object[i]];
      const float amplitude = layer.strength(i, ControlledEffect::Wobble, e.wobble);
      const size_t f = g.frame_index(x, y);
      const float dx = noise.nx[f] * amplitude / pixel_scale / 0.7f;
      const float dy = noise.ny[f] * amplitude / pixel_scale / 0.7f;
      // In frame pixels, so the weights do not depend on where the passes' window lies.
      const float sx = float(x + g.left) + dx, sy = float(y + g.top) + dy;
      const float fx = std::floor(sx), fy = std::floor(sy);
      const float wx = sx - fx, wy = sy - fy;
      float value = 0.0f;
      for (int k = 0; k < 4; ++k) {
        const int qx = int(fx) - g.left + (k & 1), qy = int(fy) - g.top + (k >> 1);
        if (qx < 0 || qy < 0 || qx >= g.width || qy >= g.height) continue;
        const size_t q = g.index(qx, qy);
        if (g.object[q] != g.object[i]) continue;  // off the object: bare paper (on it, q has i's paint)
        value += ((k & 1) ? wx : 1.0f - wx) * ((k >> 1) ? wy : 1.0f - wy) * source[q];
      }
      layer.thickness[i] = value;
    }
  });
}

}  // namespace limner
