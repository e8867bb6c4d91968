#include "serve/aov_display.h"

#include "core/check.h"
#include "core/color.h"
#include "core/error.h"
#include "core/random.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace limner {

namespace {

constexpr float kUncovered = 0.12f;  // display value of pixels without an object

struct Range {
  float low = std::numeric_limits<float>::infinity();
  float high = -std::numeric_limits<float>::infinity();

  void add(float value) {
    if (!std::isfinite(value)) return;
    low = std::min(low, value);
    high = std::max(high, value);
  }
  float map(float value) const {
    if (!(high > low)) return std::isfinite(low) ? 0.5f : 0.0f;
    return std::clamp((value - low) / (high - low), 0.0f, 1.0f);
  }
};

Rgb object_color(float id) {
  const uint64_t hash = hash_values({uint64_t(std::max(0.0f, id)), 0x6f626a656374ull});
  // Bright, distinct hues: each channel in [0.25, 1].
  return Rgb(0.25f + 0.75f * float(hash & 0xff) / 255.0f, 0.25f + 0.75f * float((hash >> 8) & 0xff) / 255.0f,
             0.25f + 0.75f * float((hash >> 16) & 0xff) / 255.0f);
}

}  // namespace

ImageBuffer aov_display_image(const ImageBuffer& film, const AovChannel& channel) {
  const std::vector<std::string> names = channel.channel_names();
  std::vector<int> indices;
  for (const std::string& name : names) {
    const int index = film.channel_index(name);
    LIMNER_CHECK(index >= 0, "the film has no channel " + name + " for AOV " + channel.name);
    indices.push_back(index);
  }
  const int alpha = film.channel_index("A");
  const int width = film.width(), height = film.height();
  auto covered = [&](int x, int y) { return alpha < 0 || film.at(x, y, alpha) > 0.0f; };

  // Ranges over covered pixels, per component (scalars use the first).
  std::vector<Range> ranges(indices.size());
  Range all;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      if (!covered(x, y)) continue;
      for (size_t k = 0; k < indices.size(); ++k) {
        ranges[k].add(film.at(x, y, indices[k]));
        all.add(film.at(x, y, indices[k]));
      }
    }
  const bool unit_vector = all.low >= -1.001f && all.high <= 1.001f;
  const bool unit_color = all.low >= 0.0f && all.high <= 1.0f;

  ImageBuffer picture(width, height, {"R", "G", "B", "A"});
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      Rgb shown = Rgb::Constant(kUncovered);
      if (covered(x, y)) {
        auto value = [&](size_t k) { return film.at(x, y, indices[k]); };
        switch (channel.kind) {
          case AovChannel::Kind::Vector:
            for (int c = 0; c < 3; ++c)
              shown[c] = unit_vector ? std::clamp(0.5f + 0.5f * value(size_t(c)), 0.0f, 1.0f) : ranges[size_t(c)].map(value(size_t(c)));
            break;
          case AovChannel::Kind::UV:
            shown = Rgb(value(0) - std::floor(value(0)), value(1) - std::floor(value(1)), 0.0f);
            break;
          case AovChannel::Kind::Color:
            // Linear colours: encoded here, so that the sRGB round trip below leaves them as they are.
            for (int c = 0; c < 3; ++c)
              shown[c] = unit_color ? linear_to_srgb(value(size_t(c))) : all.map(value(size_t(c)));
            break;
          case AovChannel::Kind::Scalar:
            shown = channel.name == "objectid" ? object_color(value(0)) : Rgb::Constant(ranges[0].map(value(0)));
            break;
        }
      }
      float* out = picture.pixel(x, y);
      const Rgb linear = srgb_to_linear(shown);
      for (int c = 0; c < 3; ++c) out[c] = linear[c];
      out[3] = 1.0f;
    }
  return picture;
}

}  // namespace limner
