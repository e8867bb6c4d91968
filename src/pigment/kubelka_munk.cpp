// Kubelka–Munk layer equations, Curtis et al. 1997 §5 (see kubelka_munk.h).
//
// The layer is evaluated in a form that stays finite at every limit: dividing
// Curtis' R and T by b·cosh(bSx) and writing y = bSx = x·√(K(K + 2S)) (since
// bS = √((S + K)² − S²)) and t = tanh(y)/y gives
//   R = S·x·t / (1 + (S + K)·x·t),  T = sech(y) / (1 + (S + K)·x·t),
// which is exactly Curtis' formula wherever S > 0 and K > 0, and its limit at
// S = 0, K = 0 and x = 0.
#include "pigment/kubelka_munk.h"

#include <algorithm>
#include <cmath>

namespace limner {

namespace {

struct ChannelRT {
  double R;
  double T;
};

// tanh(y)/y, with its series near 0 where the quotient loses precision.
double tanh_over_y(double y) {
  if (y < 1e-4) return 1.0 - y * y / 3.0;
  return std::tanh(y) / y;
}

// 1/cosh(y) without overflowing for large y.
double sech(double y) {
  const double e = std::exp(-y);
  return 2.0 * e / (1.0 + e * e);
}

ChannelRT layer_channel(double K, double S, double x) {
  const double y = x * std::sqrt(K * (K + 2.0 * S));
  const double t = tanh_over_y(y);
  const double denominator = 1.0 + (S + K) * x * t;
  return {S * x * t / denominator, sech(y) / denominator};
}

// 1 − R1·R2 reaches 0 only for two perfect reflectors, where T1 = 0 and the
// multiple-reflection term vanishes; the floor keeps 0/0 out of it.
double interreflection(double R1, double R2) { return std::max(1.0 - R1 * R2, 1e-300); }

}  // namespace

KmLayer km_layer(const Rgb& K, const Rgb& S, float thickness) {
  const double x = std::max(double(thickness), 0.0);
  KmLayer layer;
  for (int channel = 0; channel < 3; ++channel) {
    const ChannelRT rt = layer_channel(K[channel], S[channel], x);
    layer.R[channel] = float(rt.R);
    layer.T[channel] = float(rt.T);
  }
  return layer;
}

KmLayer km_stack(const KmLayer& top, const KmLayer& bottom) {
  KmLayer result;
  for (int channel = 0; channel < 3; ++channel) {
    const double R1 = top.R[channel], T1 = top.T[channel];
    const double R2 = bottom.R[channel], T2 = bottom.T[channel];
    const double denominator = interreflection(R1, R2);
    result.R[channel] = float(R1 + T1 * T1 * R2 / denominator);
    result.T[channel] = float(T1 * T2 / denominator);
  }
  return result;
}

Rgb km_over_paper(const KmLayer& layer, const Rgb& paper) {
  Rgb result;
  for (int channel = 0; channel < 3; ++channel) {
    const double R = layer.R[channel], T = layer.T[channel], Rp = paper[channel];
    result[channel] = float(R + T * T * Rp / interreflection(R, Rp));
  }
  return result;
}

Rgb km_reflectance_infinite(const Rgb& K, const Rgb& S) {
  Rgb result;
  for (int channel = 0; channel < 3; ++channel) {
    const double k = K[channel], s = S[channel];
    // a − b = 1/(a + b) = S/(S + K + bS), free of the cancellation in a − b.
    const double denominator = s + k + std::sqrt(k * (k + 2.0 * s));
    result[channel] = denominator > 0.0 ? float(s / denominator) : 0.0f;
  }
  return result;
}

}  // namespace limner
