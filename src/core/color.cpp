#include "core/color.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace limner {

float srgb_to_linear(float encoded) {
  if (encoded <= 0.04045f) return encoded / 12.92f;
  return std::pow((encoded + 0.055f) / 1.055f, 2.4f);
}

float linear_to_srgb(float linear) {
  if (linear <= 0.0031308f) return 12.92f * linear;
  return 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
}

Rgb srgb_to_linear(const Rgb& encoded) {
  return Rgb(srgb_to_linear(encoded[0]), srgb_to_linear(encoded[1]), srgb_to_linear(encoded[2]));
}

Rgb linear_to_srgb(const Rgb& linear) {
  return Rgb(linear_to_srgb(linear[0]), linear_to_srgb(linear[1]), linear_to_srgb(linear[2]));
}

static int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

bool parse_hex_color(std::string_view text, Rgb& linear_out) {
  if (text.size() != 7 || text[0] != '#') return false;
  Rgb encoded;
  for (int channel = 0; channel < 3; ++channel) {
    const int high = hex_digit(text[1 + 2 * channel]);
    const int low = hex_digit(text[2 + 2 * channel]);
    if (high < 0 || low < 0) return false;
    encoded[channel] = float(high * 16 + low) / 255.0f;
  }
  linear_out = srgb_to_linear(encoded);
  return true;
}

std::string format_hex_color(const Rgb& linear) {
  const Rgb encoded = linear_to_srgb(linear.max(0.0f).min(1.0f));
  char buffer[8];
  std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", int(std::lround(encoded[0] * 255.0f)),
                int(std::lround(encoded[1] * 255.0f)), int(std::lround(encoded[2] * 255.0f)));
  return buffer;
}

}  // namespace limner
