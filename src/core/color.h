// Linear RGB colour and sRGB transfer functions (IEC 61966-2-1).
#pragma once

#include <Eigen/Core>

#include <string>
#include <string_view>

namespace limner {

// Linear-light RGB, one float per channel; Array so that * is per channel.
using Rgb = Eigen::Array3f;

float srgb_to_linear(float encoded);
float linear_to_srgb(float linear);
Rgb srgb_to_linear(const Rgb& encoded);
Rgb linear_to_srgb(const Rgb& linear);

// Parses "#rrggbb" (sRGB, converted to linear). Returns false on a malformed string.
bool parse_hex_color(std::string_view text, Rgb& linear_out);
// Formats a linear colour as "#rrggbb" (sRGB, rounded).
std::string format_hex_color(const Rgb& linear);

inline float luminance(const Rgb& c) { return 0.2126f * c[0] + 0.7152f * c[1] + 0.0722f * c[2]; }

}  // namespace limner
