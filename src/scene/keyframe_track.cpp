#include "scene/keyframe_track.h"

#include "core/color.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace limner {

namespace {

std::string describe_frame(double frame) {
  const double whole = std::round(frame);
  // Whole frames as integers; the cast is defined only well inside long long's range.
  if (whole == frame && std::abs(whole) < 1e15) return std::to_string(static_cast<long long>(whole));
  std::ostringstream text;
  text << frame;
  return text.str();
}

bool is_number_array(const Json& value) {
  return value.is_array() && !value.empty() &&
         std::all_of(value.begin(), value.end(), [](const Json& v) { return v.is_number(); });
}

bool is_hex_colour(const Json& value) {
  Rgb ignored;
  return value.is_string() && parse_hex_color(value.get<std::string>(), ignored);
}

bool is_integral(const Json& value) {
  if (value.is_number_integer()) return true;
  if (value.is_array()) return std::all_of(value.begin(), value.end(), [](const Json& v) { return v.is_number_integer(); });
  return false;
}

}  // namespace

Interpolation parse_interpolation(const std::string& text, const SourceLocation& where) {
  if (text == "linear") return Interpolation::Linear;
  if (text == "step") return Interpolation::Step;
  if (text == "smooth") return Interpolation::Smooth;
  std::string message = "unknown interpolation '" + text + "' (linear, step, smooth)";
  const std::string suggestion = closest_match(text, {"linear", "step", "smooth"});
  if (!suggestion.empty()) message += " — did you mean '" + suggestion + "'?";
  throw_input_error(where, message);
}

KeyframeTrack::KeyframeTrack(std::vector<Keyframe> keys, Interpolation interpolation) : interpolation_(interpolation) {
  if (keys.empty()) throw_input_error(SourceLocation{}, "a track needs at least one key");
  for (size_t k = 1; k < keys.size(); ++k)
    if (!(keys[k].frame > keys[k - 1].frame))
      throw_input_error(keys[k].where, "key frames must increase: frame " + describe_frame(keys[k].frame) +
                                           " follows frame " + describe_frame(keys[k - 1].frame));

  // The kind is decided by the first key; every other key must agree with it.
  const Json& first = keys.front().value;
  if (first.is_number()) kind_ = Kind::Scalar;
  else if (is_hex_colour(first) || (is_number_array(first) && first.size() == 3 &&
                                    std::any_of(keys.begin(), keys.end(), [](const Keyframe& key) { return is_hex_colour(key.value); })))
    kind_ = Kind::Colour;
  else if (is_number_array(first)) kind_ = Kind::Vector;
  else kind_ = Kind::Discrete;

  if (kind_ == Kind::Discrete && interpolation_ != Interpolation::Step)
    throw_input_error(keys.front().where, "only numbers, arrays of numbers and colours (\"#rrggbb\") can be interpolated; "
                                          "give this track \"interpolation\": \"step\" to switch between other values");

  integral_ = kind_ != Kind::Colour && kind_ != Kind::Discrete;
  for (const Keyframe& key : keys) {
    frames_.push_back(key.frame);
    integral_ = integral_ && is_integral(key.value);
    switch (kind_) {
      case Kind::Scalar:
        if (!key.value.is_number())
          throw_input_error(key.where, "every key of this track must be a number, like its first key");
        values_.push_back({key.value.get<double>()});
        break;
      case Kind::Vector:
        if (!is_number_array(key.value) || key.value.size() != first.size())
          throw_input_error(key.where, "every key of this track must be an array of " + std::to_string(first.size()) +
                                           " numbers, like its first key");
        values_.push_back(key.value.get<std::vector<double>>());
        break;
      case Kind::Colour: {
        Rgb linear;
        if (key.value.is_string() && parse_hex_color(key.value.get<std::string>(), linear))
          values_.push_back({linear[0], linear[1], linear[2]});
        else if (is_number_array(key.value) && key.value.size() == 3)
          values_.push_back(key.value.get<std::vector<double>>());
        else
          throw_input_error(key.where, "every key of this track must be a colour, \"#rrggbb\" or linear [r, g, b]");
        break;
      }
      case Kind::Discrete:
        discrete_.push_back(key.value);
        break;
    }
  }
}

double KeyframeTrack::smooth_tangent(size_t key, size_t component) const {
  if (key == 0 || key + 1 == frames_.size()) return 0.0;
  const double before = values_[key][component] - values_[key - 1][component];
  const double after = values_[key + 1][component] - values_[key][component];
  if (before * after <= 0.0) return 0.0;  // a peak, a valley or a plateau: flat
  return (values_[key + 1][component] - values_[key - 1][component]) / (frames_[key + 1] - frames_[key - 1]);
}

std::vector<double> KeyframeTrack::components_at(double frame) const {
  if (frame <= frames_.front()) return values_.front();
  if (frame >= frames_.back()) return values_.back();
  // The segment [frames_[k], frames_[k + 1]) holding `frame`.
  const size_t k = size_t(std::upper_bound(frames_.begin(), frames_.end(), frame) - frames_.begin()) - 1;
  if (interpolation_ == Interpolation::Step) return values_[k];
  const double span = frames_[k + 1] - frames_[k];
  const double s = (frame - frames_[k]) / span;
  std::vector<double> out(values_[k].size());
  for (size_t c = 0; c < out.size(); ++c) {
    const double a = values_[k][c], b = values_[k + 1][c];
    if (interpolation_ == Interpolation::Linear) {
      out[c] = a + s * (b - a);
    } else {
      // Cubic Hermite basis.
      const double s2 = s * s, s3 = s2 * s;
      const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
      out[c] = h00 * a + h10 * span * smooth_tangent(k, c) + h01 * b + h11 * span * smooth_tangent(k + 1, c);
    }
  }
  return out;
}

Json KeyframeTrack::evaluate(double frame) const {
  if (kind_ == Kind::Discrete) {
    const size_t k = frame < frames_.front()
                         ? 0
                         : size_t(std::upper_bound(frames_.begin(), frames_.end(), frame) - frames_.begin()) - 1;
    return discrete_[k];
  }
  const std::vector<double> components = components_at(frame);
  auto number = [this](double value) -> Json {
    if (integral_ && value == std::round(value) && std::abs(value) < 9e15) return Json(static_cast<long long>(value));
    return Json(value);
  };
  if (kind_ == Kind::Scalar) return number(components.front());
  Json array = Json::array();
  for (double value : components) array.push_back(number(value));
  return array;
}

}  // namespace limner
