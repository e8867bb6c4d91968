// Brush-stroke images: grayscale alpha masks, white = opaque, black =
// transparent (Pal 2004, ch. III "Brush Texture specifications", Fig. 21:
// "the stroke image file is read just to define the shape of the stroke and
// all color information is multiplied later"). The project's own brushes are
// generated (texture/builtin_brushes.h); users' PNG, JPEG, TIFF or EXR files
// are read with io/image_reader.h.
#pragma once

#include "core/error.h"
#include "core/preparation_cache.h"

#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace limner {

class BrushImage {
 public:
  // `alpha` is row-major, top row first, width·height values in [0, 1].
  BrushImage(std::string name, int width, int height, std::vector<float> alpha);

  const std::string& name() const { return name_; }
  int width() const { return width_; }
  int height() const { return height_; }
  float at(int x, int y) const { return alpha_[size_t(y) * width_ + x]; }

  // Bilinear alpha at (s, t): s to the right, t down, the image spanning
  // [0, 1]²; 0 outside it (a stroke never repeats beyond its own image).
  float sample(float s, float t) const {
    if (!(s > 0.0f && s < 1.0f && t > 0.0f && t < 1.0f)) return 0.0f;
    const float x = s * float(width_) - 0.5f, y = t * float(height_) - 0.5f;
    const float fx = std::floor(x), fy = std::floor(y);
    const int x0 = int(fx), y0 = int(fy);
    const float wx = x - fx, wy = y - fy;
    const float a00 = texel(x0, y0), a10 = texel(x0 + 1, y0);
    const float a01 = texel(x0, y0 + 1), a11 = texel(x0 + 1, y0 + 1);
    return (a00 * (1.0f - wx) + a10 * wx) * (1.0f - wy) + (a01 * (1.0f - wx) + a11 * wx) * wy;
  }

  // Distance from the image centre (½, ½) to the farthest point of any
  // non-zero texel, in image widths (≤ √2/2): a stroke rotated any way stays
  // within this radius, so a painter can skip strokes farther away.
  float reach() const { return reach_; }
  // Mean alpha over the image (how much paint one stroke lays down).
  float coverage() const { return coverage_; }

 private:
  // Texels beyond the border are transparent, so a stroke fades out at its image's edge.
  float texel(int x, int y) const {
    if (x < 0 || y < 0 || x >= width_ || y >= height_) return 0.0f;
    return alpha_[size_t(y) * width_ + x];
  }

  std::string name_;
  int width_ = 0;
  int height_ = 0;
  std::vector<float> alpha_;
  float reach_ = 0.0f;
  float coverage_ = 0.0f;
};

// Reads a brush from a PNG, JPEG, TIFF or OpenEXR file. One channel
// is the alpha; gray + alpha multiplies them; RGB uses its Rec. 709 luminance;
// RGBA multiplies the luminance by alpha. Stored values are taken as they are
// (no sRGB decoding): a mid-gray 128 is alpha 0.5, as a painter expects.
// A missing, unreadable or empty file is a BadInput error at `where` naming it.
BrushImage load_brush_image(const std::filesystem::path& file, const SourceLocation& where);

// A brush by reference: "builtin:NAME" (texture/builtin_brushes.h) or a file
// path, relative ones resolved against `directory` (the scene file's folder).
// Kept in `cache` (kind "brush": a built-in by name, a file by its path,
// size and modification time, so a changed file is read again) when it is
// not null; made or read now otherwise. Thread-safe.
// Errors (unknown built-in, missing or unreadable file) are BadInput at `where`.
std::shared_ptr<const BrushImage> find_brush(const std::string& reference, const std::filesystem::path& directory,
                                             const SourceLocation& where, PreparationCache* cache = nullptr);

}  // namespace limner
