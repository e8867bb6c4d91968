#include "pigment/swatch_chart.h"

#include "core/error.h"
#include "pigment/kubelka_munk.h"

#include <algorithm>

namespace limner {

namespace {

void fill(ImageBuffer& image, int x0, int y0, int width, int height, const Rgb& color) {
  for (int y = y0; y < y0 + height; ++y) {
    for (int x = x0; x < x0 + width; ++x) {
      float* pixel = image.pixel(x, y);
      pixel[0] = color[0];
      pixel[1] = color[1];
      pixel[2] = color[2];
      pixel[3] = 1.0f;
    }
  }
}

}  // namespace

ImageBuffer render_swatch_chart(const std::vector<Paint>& paints, int swatch_pixels) {
  if (swatch_pixels < 1) throw_input_error({}, "swatch size must be at least 1 pixel");
  const int n = int(paints.size());
  const int s = swatch_pixels;
  const int g = std::max(1, s / 8);
  const int p = s + g;
  const int ramp_count = int(kSwatchThicknesses.size());
  const int ramp_height = g + n * p;
  const int stripe_x = g + ramp_count * p;
  const int stripe_width = ramp_count * p + g;
  const int width = std::max(stripe_x + stripe_width + g, g + n * p);
  const int height = ramp_height + g + n * p;

  ImageBuffer image(width, height, {"R", "G", "B", "A"});
  const Rgb white = Rgb::Ones();
  const Rgb black = Rgb::Zero();
  fill(image, 0, 0, width, height, white);
  fill(image, stripe_x, 0, stripe_width, ramp_height, black);

  for (int i = 0; i < n; ++i) {
    const int y = g + i * p;
    for (int k = 0; k < ramp_count; ++k) {
      const KmLayer layer = km_layer(paints[i].K, paints[i].S, kSwatchThicknesses[k]);
      fill(image, g + k * p, y, s, s, km_over_paper(layer, white));
      fill(image, stripe_x + g + k * p, y, s, s, km_over_paper(layer, black));
    }
  }

  const int glaze_y = ramp_height + g;
  for (int i = 0; i < n; ++i) {
    const KmLayer top = km_layer(paints[i].K, paints[i].S, 1.0f);
    for (int j = 0; j < n; ++j) {
      const KmLayer bottom = km_layer(paints[j].K, paints[j].S, 1.0f);
      // From the paper upward: the bottom paint on the paper, the top one over that.
      fill(image, g + j * p, glaze_y + i * p, s, s, km_over_paper(top, km_over_paper(bottom, white)));
    }
  }
  return image;
}

}  // namespace limner
