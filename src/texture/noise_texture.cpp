// Object-space fractal Perlin noise for the watercolor layers (Lum & Ma 2001 §4).
#include "texture/noise_texture.h"

#include "core/random.h"
#include "texture/perlin_noise.h"

#include <cmath>
#include <string>

namespace limner {

namespace {
constexpr double kNoisePeriod = 256.0;  // perlin_noise repeats every 256 units on each axis
}

NoiseTexture::NoiseTexture(NoiseTextureParams params, const SourceLocation& where) : params_(params) {
  if (!(params.noise_scale > 0.0f) || !std::isfinite(params.noise_scale))
    throw_input_error(where, "noise_scale must be a positive number, got " + std::to_string(params.noise_scale));
  if (params.octaves < 1 || params.octaves > kMaxOctaves)
    throw_input_error(where, "octaves must be between 1 and " + std::to_string(kMaxOctaves) + ", got " +
                                 std::to_string(params.octaves));
  for (int octave = 0; octave < kMaxOctaves; ++octave) {
    if (octave == 0 && params.seed == 0) {
      offsets_[octave] = Vec3d::Zero();  // seed 0 is the reference noise
      continue;
    }
    for (int axis = 0; axis < 3; ++axis)
      offsets_[octave][axis] =
          kNoisePeriod * unit_float(hash_values({uint64_t(params.seed), uint64_t(octave), uint64_t(axis)}));
  }
}

float NoiseTexture::evaluate(const Vec3f& p_object) const {
  // Double from here on: the offsets reach 256, where float steps are ~3e-5.
  const Vec3d q = p_object.cast<double>() / double(params_.noise_scale);
  double sum = 0.0, amplitude = 1.0, frequency = 1.0;
  for (int octave = 0; octave < params_.octaves; ++octave) {
    const Vec3d s = frequency * q + offsets_[octave];
    sum += amplitude * perlin_noise(s.x(), s.y(), s.z());
    amplitude *= 0.5;  // gain
    frequency *= 2.0;  // lacunarity
  }
  return static_cast<float>(clamp01(0.5 + 0.5 * sum));
}

}  // namespace limner
