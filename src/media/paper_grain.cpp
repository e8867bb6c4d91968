// Paper grain and relief (see paper_grain.h).
#include "media/paper_grain.h"
#include "core/stop_request.h"

#include "texture/brush_image.h"
#include "texture/perlin_noise.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <tuple>

namespace limner {

namespace {

// Height at (X, Y) in pixels of the scene's image size.
class GrainHeight {
 public:
  explicit GrainHeight(const PaperDesc& sheet) : sheet_(sheet) {
    if (!sheet.grain_image.empty()) image_ = find_brush(sheet.grain_image, {}, sheet.where);
    // A plane of the 3D noise per seed, away from the lattice planes where it is 0.
    z_ = 0.37 + 7.13 * double(sheet.grain_seed % 32u);
    double amplitude = 1.0, sum = 0.0;
    for (int k = 0; k < sheet.grain_octaves; ++k, amplitude *= 0.5) sum += amplitude;
    normalise_ = 1.0 / sum;
  }

  float operator()(double X, double Y) const {
    if (image_) return image_texel(X, Y);
    double value = 0.0, amplitude = 1.0, frequency = 1.0 / sheet_.grain_size;
    for (int k = 0; k < sheet_.grain_octaves; ++k) {
      value += amplitude * perlin_noise(X * frequency, Y * frequency, z_ + 1.7 * k);
      amplitude *= 0.5;
      frequency *= 2.0;
    }
    // Perlin noise stays within about ±0.7 in a plane; spread that over [0, 1].
    return std::clamp(float(0.5 + 0.7 * value * normalise_), 0.0f, 1.0f);
  }

 private:
  // Bilinear, the image repeating over the sheet.
  float image_texel(double X, double Y) const {
    const int w = image_->width(), h = image_->height();
    const double x = X - 0.5, y = Y - 0.5;
    const double fx = std::floor(x), fy = std::floor(y);
    const float wx = float(x - fx), wy = float(y - fy);
    auto at = [&](double ix, double iy) {
      const int px = int(std::fmod(std::fmod(ix, w) + w, w)), py = int(std::fmod(std::fmod(iy, h) + h, h));
      return image_->at(px, py);
    };
    return (at(fx, fy) * (1 - wx) + at(fx + 1, fy) * wx) * (1 - wy) + (at(fx, fy + 1) * (1 - wx) + at(fx + 1, fy + 1) * wx) * wy;
  }

  const PaperDesc& sheet_;
  std::shared_ptr<const BrushImage> image_;
  double z_ = 0.0;
  double normalise_ = 1.0;
};

std::shared_ptr<const PaperField> make_paper_field(const PaperDesc& sheet, int width, int height, float pixel_scale) {
  auto field = std::make_shared<PaperField>();
  field->width = width;
  field->height = height;
  field->height_field.resize(size_t(width) * height);
  field->shade.resize(size_t(width) * height);
  const GrainHeight grain(sheet);
  const double azimuth = sheet.light_azimuth_degrees * std::numbers::pi / 180.0;
  const double elevation = sheet.light_elevation_degrees * std::numbers::pi / 180.0;
  // Image coordinates: x right, y down, z toward the viewer; the azimuth turns from +x toward up.
  const double lx = std::cos(elevation) * std::cos(azimuth), ly = -std::cos(elevation) * std::sin(azimuth);
  const double lz = std::sin(elevation);
  // Slopes in grain units, so the relief reads the same at any grain size.
  const double slope_scale = sheet.grain_image.empty() ? sheet.grain_size : 1.0;
  tbb::parallel_for(0, height, [&](int y) {
    throw_if_stop_requested();
    for (int x = 0; x < width; ++x)
      field->height_field[size_t(y) * width + x] = grain((x + 0.5) * pixel_scale, (y + 0.5) * pixel_scale);
  });
  // The relief from the heights of the neighbouring pixels (central differences, one-sided at the border).
  tbb::parallel_for(0, height, [&](int y) {
    throw_if_stop_requested();
    for (int x = 0; x < width; ++x) {
      const size_t i = size_t(y) * width + x;
      if (sheet.relief <= 0.0f) {
        field->shade[i] = 1.0f;
        continue;
      }
      const int x0 = std::max(0, x - 1), x1 = std::min(width - 1, x + 1);
      const int y0 = std::max(0, y - 1), y1 = std::min(height - 1, y + 1);
      const double dx = (field->height_at(x1, y) - field->height_at(x0, y)) / (std::max(1, x1 - x0) * pixel_scale) * slope_scale;
      const double dy = (field->height_at(x, y1) - field->height_at(x, y0)) / (std::max(1, y1 - y0) * pixel_scale) * slope_scale;
      const double lambert = (-dx * lx - dy * ly + lz) / std::sqrt(dx * dx + dy * dy + 1.0);
      field->shade[i] = std::max(0.0f, float(1.0 + sheet.relief * (lambert / lz - 1.0)));
    }
  });
  return field;
}

}  // namespace

std::shared_ptr<const PaperField> paper_field(const PaperDesc& sheet, int width, int height, float pixel_scale,
                                              PreparationCache* cache) {
  if (!cache) return make_paper_field(sheet, width, height, pixel_scale);
  ContentHasher key;
  key.add(double(sheet.grain_size)).add(uint64_t(sheet.grain_seed)).add(uint64_t(sheet.grain_octaves));
  key.add(std::string_view(sheet.grain_image)).add(double(sheet.relief));
  key.add(double(sheet.light_azimuth_degrees)).add(double(sheet.light_elevation_degrees));
  key.add(uint64_t(width)).add(uint64_t(height)).add(double(pixel_scale));
  return cache->get<PaperField>("paper", key.key(), [&] {
    return Prepared<PaperField>{make_paper_field(sheet, width, height, pixel_scale),
                                2 * size_t(width) * size_t(height) * sizeof(float)};
  });
}

}  // namespace limner
