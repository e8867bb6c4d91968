// One animated value: keys (frame, value) and the way between them.
//
// Values are numbers, arrays of numbers of one length (vectors such as a
// rotation), or colours ("#rrggbb" sRGB or linear [r, g, b]; interpolated in
// linear RGB, the space a colour mixes in). Any other JSON value (a paint's
// name, a boolean) may be keyed too, with step interpolation only.
//
// Interpolation between keys a (frame t0) and b (frame t1), s = (t − t0)/(t1 − t0):
// - step: a's value until b's frame;
// - linear: a + s·(b − a), per component;
// - smooth: a cubic Hermite curve per component whose tangents are central
//   differences over the neighbouring keys (Catmull–Rom for uneven spacing),
//   flat (zero) at the first and last key and at a key that is a peak or a
//   valley of its neighbours, so the value eases in and out and never
//   swings past a key that turns. With two keys it is smoothstep:
//   a + (b − a)(3s² − 2s³).
// Before the first key the first value holds; after the last, the last.
#pragma once

#include "core/error.h"
#include "core/json_document.h"

#include <string>
#include <vector>

namespace limner {

enum class Interpolation { Linear, Step, Smooth };

// "linear", "step", "smooth"; anything else is a BadInput error at `where` naming the choices.
Interpolation parse_interpolation(const std::string& text, const SourceLocation& where);

struct Keyframe {
  double frame = 0.0;
  Json value;
  SourceLocation where;  // of this key, for errors
};

class KeyframeTrack {
 public:
  // Checks the keys: at least one, frames strictly increasing, values of one
  // kind (and length) that `interpolation` can go between. Errors are BadInput
  // at the offending key.
  KeyframeTrack(std::vector<Keyframe> keys, Interpolation interpolation);

  // The value at `frame`: a number (an integer when every key is an integer
  // and so is the result), an array of numbers, a linear [r, g, b] colour, or
  // for step tracks of other values the key's value as written.
  Json evaluate(double frame) const;

  Interpolation interpolation() const { return interpolation_; }
  size_t key_count() const { return frames_.size(); }

 private:
  enum class Kind { Scalar, Vector, Colour, Discrete };

  std::vector<double> components_at(double frame) const;
  double smooth_tangent(size_t key, size_t component) const;

  Interpolation interpolation_;
  Kind kind_ = Kind::Scalar;
  bool integral_ = false;
  std::vector<double> frames_;
  std::vector<std::vector<double>> values_;  // per key, its components (Scalar/Vector/Colour)
  std::vector<Json> discrete_;               // per key, the value as written (Discrete)
};

}  // namespace limner
