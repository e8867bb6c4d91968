// Brush-stroke alpha masks (Pal 2004, ch. III "Brush Texture specifications").
#include "texture/brush_image.h"

#include "core/math.h"
#include "io/image_reader.h"
#include "texture/builtin_brushes.h"


#include <map>
#include <mutex>
#include <system_error>

namespace limner {

namespace {

constexpr float kVisibleAlpha = 1.0f / 512.0f;  // below half an 8-bit step a texel counts as empty
constexpr const char* kBuiltinPrefix = "builtin:";

// A non-square image centred on a transparent square, so strokes keep their proportions.
std::vector<float> pad_to_square(const std::vector<float>& alpha, int width, int height, int& size) {
  size = std::max(width, height);
  if (width == height) return alpha;
  std::vector<float> square(size_t(size) * size, 0.0f);
  const int x0 = (size - width) / 2, y0 = (size - height) / 2;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) square[size_t(y + y0) * size + x + x0] = alpha[size_t(y) * width + x];
  return square;
}

}  // namespace

BrushImage::BrushImage(std::string name, int width, int height, std::vector<float> alpha)
    : name_(std::move(name)), width_(width), height_(height), alpha_(std::move(alpha)) {
  double sum = 0.0;
  float farthest = 0.0f;
  // A texel's bilinear footprint reaches one texel beyond its centre.
  const float margin = std::sqrt(2.0f) / float(std::min(width_, height_));
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x) {
      float& value = alpha_[size_t(y) * width_ + x];
      value = clamp01(std::isfinite(value) ? value : 0.0f);
      sum += value;
      if (value < kVisibleAlpha) continue;
      const float dx = (float(x) + 0.5f) / float(width_) - 0.5f, dy = (float(y) + 0.5f) / float(height_) - 0.5f;
      farthest = std::max(farthest, std::sqrt(dx * dx + dy * dy) + margin);
    }
  reach_ = std::min(farthest, std::sqrt(0.5f));
  coverage_ = alpha_.empty() ? 0.0f : float(sum / double(alpha_.size()));
}

BrushImage load_brush_image(const std::filesystem::path& file, const SourceLocation& where) {
  const std::string shown = file.string();
  std::error_code error;
  if (!std::filesystem::exists(file, error)) throw_input_error(where, "brush image '" + shown + "' does not exist");
  if (std::filesystem::is_directory(file, error))
    throw_input_error(where, "brush image '" + shown + "' is a folder, not an image");
  const DecodedImage decoded = read_image_file(file, where, "brush image");
  const int width = decoded.width, height = decoded.height, channels = decoded.channels;
  if (int64_t(width) * height > int64_t(8192) * 8192)
    throw_input_error(where, "brush image '" + shown + "' is larger than 8192×8192 texels");
  const std::vector<float>& pixels = decoded.pixels;
  std::vector<float> alpha(size_t(width) * height);
  for (size_t i = 0; i < alpha.size(); ++i) {
    const float* p = &pixels[i * channels];
    float value = p[0];
    if (channels == 2) value = p[0] * p[1];
    if (channels >= 3) value = 0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2];
    if (channels >= 4) value *= p[3];
    alpha[i] = value;
  }
  int size = 0;
  std::vector<float> square = pad_to_square(alpha, width, height, size);
  return BrushImage(shown, size, size, std::move(square));
}

std::shared_ptr<const BrushImage> find_brush(const std::string& reference, const std::filesystem::path& directory,
                                             const SourceLocation& where, PreparationCache* cache) {
  if (reference.empty()) throw_input_error(where, "a brush must be \"builtin:NAME\" or an image file path, got \"\"");
  const bool builtin = reference.rfind(kBuiltinPrefix, 0) == 0;
  std::filesystem::path file = reference;
  if (file.is_relative() && !directory.empty()) file = directory / file;
  auto make = [&] {
    return std::make_shared<const BrushImage>(
        builtin ? make_builtin_brush(reference.substr(std::char_traits<char>::length(kBuiltinPrefix)), where)
                : load_brush_image(file, where));
  };
  if (!cache) return make();
  ContentHasher key;
  if (builtin) {
    key.add(std::string_view(reference));
  } else {
    std::error_code error;
    const std::uintmax_t size = std::filesystem::file_size(file, error);
    const auto modified = error ? std::filesystem::file_time_type{} : std::filesystem::last_write_time(file, error);
    if (error) return make();  // reports what is wrong with it
    key.add(std::string_view(file.lexically_normal().string())).add(uint64_t(size));
    key.add(uint64_t(modified.time_since_epoch().count()));
  }
  return cache->get<BrushImage>("brush", key.key(), [&] {
    std::shared_ptr<const BrushImage> brush = make();
    const size_t bytes = size_t(brush->width()) * size_t(brush->height()) * sizeof(float);
    return Prepared<BrushImage>{std::move(brush), bytes};
  });
}

}  // namespace limner
