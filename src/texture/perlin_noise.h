// Improved gradient noise: Ken Perlin, "Improving Noise", SIGGRAPH 2002
// (ACM TOG 21(3), 681–682). Fade 6t^5 − 15t^4 + 10t^3, the twelve cube-edge
// gradients (plus four repeats) chosen by the low four hash bits, and the
// reference permutation table, so values equal the reference ImprovedNoise.
#pragma once

#include "core/math.h"

#include <array>
#include <cstdint>

namespace limner {

// Noise at (x, y, z): 0 at every integer lattice point, C2 continuous,
// period 256 along each axis, range about [−1, 1]. Exactly the reference
// ImprovedNoise, in double precision.
double perlin_noise(double x, double y, double z);

// The same noise for float points (evaluated in double, rounded once).
float perlin_noise(const Vec3f& p);

// The 256-entry permutation of the reference code (exposed so tests can check it).
const std::array<uint8_t, 256>& perlin_permutation();

}  // namespace limner
