// Decoding (OpenImageIO) and mip-mapped, trilinear lookups; see texture_image.h.
#include "material/texture_image.h"

#include "core/color.h"
#include "core/stop_request.h"
#include "io/image_reader.h"


#include <array>
#include <cmath>
#include <cstring>

namespace limner {

namespace {

constexpr int kMaxTextureSide = 32768;

int wrap_coordinate(int x, int size, TextureWrap wrap) {
  switch (wrap) {
    case TextureWrap::Clamp: return std::clamp(x, 0, size - 1);
    case TextureWrap::Mirror: {
      const int period = 2 * size;
      int m = x % period;
      if (m < 0) m += period;
      return m < size ? m : period - 1 - m;
    }
    case TextureWrap::Repeat:
    default: {
      int m = x % size;
      return m < 0 ? m + size : m;
    }
  }
}

// Linear RGBA texels of a decoded image: integer (sRGB-encoded) colour
// channels through srgb_to_linear (a table for 8-bit values), alpha kept.
std::shared_ptr<const TextureImage> texture_from(const DecodedImage& image, const std::string& source,
                                                 const SourceLocation& where) {
  const int width = image.width, height = image.height, channels = image.channels;
  if (width <= 0 || height <= 0 || channels <= 0 || width > kMaxTextureSide || height > kMaxTextureSide)
    throw_input_error(where, "texture '" + source + "' has an unusable size " + std::to_string(width) + "x" +
                                 std::to_string(height) + " (at most " + std::to_string(kMaxTextureSide) + " a side)");
  std::array<float, 256> table;
  for (int i = 0; i < 256; ++i) table[i] = srgb_to_linear(float(i) / 255.0f);
  auto to_linear = [&](float encoded) {
    if (!image.srgb_encoded) return encoded;
    const float scaled = encoded * 255.0f;
    const float rounded = std::round(scaled);
    if (std::abs(scaled - rounded) < 1e-3f && rounded >= 0.0f && rounded <= 255.0f) return table[int(rounded)];
    return srgb_to_linear(clamp01(encoded));
  };
  // OpenEXR may list more channels: R, G, B, A (or Y, A) come first when present.
  const int alpha = image.channel_index("A");
  const size_t count = size_t(width) * size_t(height);
  std::vector<Vec4f> rgba(count);
  for (size_t i = 0; i < count; ++i) {
    const float* p = &image.pixels[i * size_t(channels)];
    const float a = alpha >= 0 ? p[alpha] : 1.0f;
    if (channels >= 3 && alpha != 1) rgba[i] = Vec4f(to_linear(p[0]), to_linear(p[1]), to_linear(p[2]), a);
    else {
      const float grey = to_linear(p[0]);
      rgba[i] = Vec4f(grey, grey, grey, a);
    }
  }
  return std::make_shared<const TextureImage>(source, width, height, std::move(rgba));
}

}  // namespace

TextureImage::TextureImage(std::string source, int width, int height, std::vector<Vec4f> rgba)
    : source_(std::move(source)) {
  Level base{width, height, std::move(rgba)};
  for (const Vec4f& p : base.pixels) has_alpha_ = has_alpha_ || p.w() < 1.0f;
  levels_.push_back(std::move(base));
  while (levels_.back().width > 1 || levels_.back().height > 1) {
    const Level& above = levels_.back();
    Level level;
    level.width = std::max(1, above.width / 2);
    level.height = std::max(1, above.height / 2);
    level.pixels.resize(size_t(level.width) * level.height);
    for (int y = 0; y < level.height; ++y)
      for (int x = 0; x < level.width; ++x) {
        Vec4f sum = Vec4f::Zero();
        for (int dy = 0; dy < 2; ++dy)
          for (int dx = 0; dx < 2; ++dx) {
            const int sx = std::min(2 * x + dx, above.width - 1), sy = std::min(2 * y + dy, above.height - 1);
            sum += above.pixels[size_t(sy) * above.width + sx];
          }
        level.pixels[size_t(y) * level.width + x] = 0.25f * sum;
      }
    levels_.push_back(std::move(level));
  }
}

Vec4f TextureImage::texel(int level_index, int x, int y, TextureWrap wrap_s, TextureWrap wrap_t) const {
  const Level& level = levels_[std::clamp(level_index, 0, int(levels_.size()) - 1)];
  x = wrap_coordinate(x, level.width, wrap_s);
  y = wrap_coordinate(y, level.height, wrap_t);
  return level.pixels[size_t(y) * level.width + x];
}

Vec4f TextureImage::bilinear(const Level& level, int level_index, const Vec2f& uv, TextureWrap wrap_s,
                             TextureWrap wrap_t) const {
  const float x = uv.x() * float(level.width) - 0.5f, y = uv.y() * float(level.height) - 0.5f;
  const float fx = std::floor(x), fy = std::floor(y);
  const float tx = x - fx, ty = y - fy;
  const int x0 = int(fx), y0 = int(fy);
  const Vec4f a = texel(level_index, x0, y0, wrap_s, wrap_t), b = texel(level_index, x0 + 1, y0, wrap_s, wrap_t);
  const Vec4f c = texel(level_index, x0, y0 + 1, wrap_s, wrap_t), d = texel(level_index, x0 + 1, y0 + 1, wrap_s, wrap_t);
  return (1.0f - ty) * ((1.0f - tx) * a + tx * b) + ty * ((1.0f - tx) * c + tx * d);
}

Vec4f TextureImage::sample(const Vec2f& uv_in, float width_uv, TextureWrap wrap_s, TextureWrap wrap_t) const {
  Vec2f uv = uv_in;
  // Far outside [0, 1] floats lose texel precision; repeating modes may move back by whole periods.
  for (int axis = 0; axis < 2; ++axis) {
    const TextureWrap wrap = axis == 0 ? wrap_s : wrap_t;
    if (!std::isfinite(uv[axis])) uv[axis] = 0.0f;
    else if (wrap != TextureWrap::Clamp && std::abs(uv[axis]) > 4.0f)
      uv[axis] -= 2.0f * std::floor(uv[axis] * 0.5f);  // period 2 suits both repeat and mirror
  }
  const float size = float(std::max(width(), height()));
  const float lod = width_uv > 0.0f && std::isfinite(width_uv) ? std::log2(width_uv * size) : 0.0f;
  const float top = float(levels_.size() - 1);
  const float level = std::clamp(lod, 0.0f, top);
  const int fine = int(std::floor(level));
  const float t = level - float(fine);
  const Vec4f a = bilinear(levels_[fine], fine, uv, wrap_s, wrap_t);
  if (t <= 0.0f || fine + 1 >= int(levels_.size())) return a;
  const Vec4f b = bilinear(levels_[fine + 1], fine + 1, uv, wrap_s, wrap_t);
  return (1.0f - t) * a + t * b;
}

std::shared_ptr<const TextureImage> decode_texture_image(std::span<const unsigned char> bytes, const std::string& source,
                                                         const SourceLocation& where) {
  throw_if_stop_requested();  // a model's textures can take seconds to decode
  if (bytes.empty()) throw_input_error(where, "cannot decode texture '" + source + "': it is empty");
  return texture_from(decode_image(bytes, "texture '" + source + "'", where), source, where);
}

std::shared_ptr<const TextureImage> read_texture_image(const std::filesystem::path& file, const SourceLocation& where) {
  throw_if_stop_requested();
  return texture_from(read_image_file(file, where, "texture"), file.string(), where);
}

}  // namespace limner
