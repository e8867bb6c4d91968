// Curtis et al. 1997 §5: a paint chosen by its colour at unit thickness over
// white (R_w) and over black (R_b) has
//   a = ½(R_w + (R_b − R_w + 1)/R_b),  b = √(a² − 1),
//   S = (1/b)·arccoth((b² − (a − R_w)(a − 1)) / (b(1 − R_w))),  K = S(a − 1).
#include "pigment/paint.h"

#include <cmath>
#include <sstream>

namespace limner {

namespace {

const char* const kChannelNames[3] = {"R", "G", "B"};

double arccoth(double z) { return 0.5 * std::log((z + 1.0) / (z - 1.0)); }

std::string describe_channel(int channel, double R_w, double R_b) {
  std::ostringstream text;
  text << "channel " << kChannelNames[channel] << " has over_white " << R_w << " and over_black " << R_b;
  return text.str();
}

}  // namespace

bool km_from_appearance(double R_w, double R_b, double& K, double& S) {
  if (!(R_b > 0.0 && R_b < R_w && R_w < 1.0)) return false;  // written so that NaN fails too
  const double a = 0.5 * (R_w + (R_b - R_w + 1.0) / R_b);
  const double b = std::sqrt(a * a - 1.0);
  const double z = (b * b - (a - R_w) * (a - 1.0)) / (b * (1.0 - R_w));
  // z > 1 follows from the bounds above; rounding could only break it when
  // R_b and R_w are all but equal (an opaque layer with K, S → ∞).
  if (!(b > 0.0 && z > 1.0) || !std::isfinite(z)) return false;
  S = arccoth(z) / b;
  K = S * (a - 1.0);
  return true;
}

Paint paint_from_appearance(const std::string& name, const Rgb& over_white, const Rgb& over_black,
                            const SourceLocation& where) {
  Paint paint;
  paint.name = name;
  for (int channel = 0; channel < 3; ++channel) {
    const double R_w = over_white[channel];
    const double R_b = over_black[channel];
    if (!(R_b > 0.0 && R_b < R_w && R_w < 1.0)) {
      throw_input_error(where, "paint '" + name +
                                   "': a paint's colour over black must be darker than over white, with "
                                   "0 < over_black < over_white < 1 in every linear channel; " +
                                   describe_channel(channel, R_w, R_b));
    }
    double K = 0.0, S = 0.0;
    if (!km_from_appearance(R_w, R_b, K, S)) {
      throw_input_error(where, "paint '" + name + "': over_white and over_black are too close to tell how "
                                   "opaque the paint is; " + describe_channel(channel, R_w, R_b));
    }
    paint.S[channel] = float(S);
    paint.K[channel] = float(K);
  }
  return paint;
}

}  // namespace limner
