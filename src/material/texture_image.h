// A decoded colour texture with its mip-map pyramid: linear RGBA floats
// (sRGB-encoded colour channels converted to linear when decoded, alpha kept
// linear), each level a 2×2 box-filtered half of the one above (Williams 1983,
// "Pyramidal Parametrics"). Lookups are trilinear: bilinear in the two levels
// around the level of detail, blended between them, so a minified texture is
// averaged instead of aliasing.
#pragma once

#include "core/error.h"
#include "core/math.h"

#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace limner {

// glTF 2.0 sampler wrap modes (§5.26): 10497 REPEAT, 33071 CLAMP_TO_EDGE, 33648 MIRRORED_REPEAT.
enum class TextureWrap { Repeat, Clamp, Mirror };

class TextureImage {
 public:
  // `rgba` holds width × height linear RGBA pixels, rows top first (as image files store them).
  TextureImage(std::string source, int width, int height, std::vector<Vec4f> rgba);

  const std::string& source() const { return source_; }
  int width() const { return levels_.front().width; }
  int height() const { return levels_.front().height; }
  int level_count() const { return int(levels_.size()); }
  // True when some pixel's alpha is below 1.
  bool has_alpha() const { return has_alpha_; }

  // The filtered colour at texture coordinate `uv` (glTF convention: (0, 0)
  // the top-left corner of the image, v down) for a footprint `width_uv` wide
  // in texture coordinates (0: the finest level).
  Vec4f sample(const Vec2f& uv, float width_uv, TextureWrap wrap_s, TextureWrap wrap_t) const;
  // The colour of texel (x, y) of `level`, wrapped.
  Vec4f texel(int level, int x, int y, TextureWrap wrap_s, TextureWrap wrap_t) const;

 private:
  struct Level {
    int width = 0, height = 0;
    std::vector<Vec4f> pixels;
  };
  Vec4f bilinear(const Level& level, int level_index, const Vec2f& uv, TextureWrap wrap_s, TextureWrap wrap_t) const;

  std::string source_;
  std::vector<Level> levels_;
  bool has_alpha_ = false;
};

// Decodes an encoded image (PNG, JPEG, TIFF, OpenEXR, through io/image_reader.h)
// held in memory, e.g. a glTF image from a buffer view, a data URI or a file
// tinygltf read. `source` names it in errors and in `limner info`. Colour
// channels of integer images are taken as sRGB (glTF 2.0 §3.9.2:
// baseColorTexture is sRGB); float images (EXR, float TIFF) as linear. Grey images give grey RGB, two
// channels grey and alpha. Throws a BadInput Error at `where` when it cannot be decoded.
std::shared_ptr<const TextureImage> decode_texture_image(std::span<const unsigned char> bytes, const std::string& source,
                                                         const SourceLocation& where);
// The same for an image file.
std::shared_ptr<const TextureImage> read_texture_image(const std::filesystem::path& file, const SourceLocation& where);

}  // namespace limner
