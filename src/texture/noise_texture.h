// Object-space noise as the watercolor layers sample it (Lum & Ma 2001 §4:
// Perlin noise in object space, so the texture sticks to the surface).
//   n(p) = Σ_{i<octaves} 0.5^i · noise(2^i · p / noise_scale + o_i)
//   value = clamp(0.5 + 0.5 · n, 0, 1)
// noise is Perlin's improved noise (texture/perlin_noise.h). The sum is not
// renormalised: with one octave value = 0.5 + 0.5·noise exactly; more
// octaves add detail and a little contrast, and the clamp catches the rare
// excursions past [0, 1].
// o_i are lattice offsets in [0, 256)^3 (the noise's period) hashed from
// (seed, octave) so layers with different seeds get independent noise and
// octaves do not share lattice zeros; o_0 of seed 0 is zero, so seed 0 with
// one octave is the reference noise exactly.
#pragma once

#include "core/error.h"
#include "core/math.h"

#include <cstdint>

namespace limner {

struct NoiseTextureParams {
  float noise_scale = 0.25f;  // feature size in object units: noise is sampled at p / noise_scale; > 0
  int octaves = 1;            // 1 .. kMaxOctaves
  uint32_t seed = 0;
};

class NoiseTexture {
 public:
  static constexpr int kMaxOctaves = 16;

  // Throws a BadInput Error at `where` for a non-positive or non-finite
  // noise_scale or octaves outside [1, kMaxOctaves].
  explicit NoiseTexture(NoiseTextureParams params, const SourceLocation& where = {});

  // In [0, 1].
  float evaluate(const Vec3f& p_object) const;

  const NoiseTextureParams& params() const { return params_; }

 private:
  NoiseTextureParams params_;
  Vec3d offsets_[kMaxOctaves];
};

}  // namespace limner
