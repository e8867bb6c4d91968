#include "core/parameters.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <initializer_list>

namespace limner {

namespace {

// How a value reads in "got …": scalars as written, containers by kind.
std::string describe(const Json& value) {
  if (value.is_object()) return "an object";
  if (value.is_array())
    return value.empty() ? std::string("an empty array")
                         : "an array of " + std::to_string(value.size()) + (value.size() == 1 ? " element" : " elements");
  std::string text = value.dump(-1, ' ', false, Json::error_handler_t::replace);
  constexpr std::size_t kLongest = 40;
  if (text.size() > kLongest) text = text.substr(0, kLongest - 4) + "…" + (value.is_string() ? "\"" : "");
  return text;
}

// The shortest text that reads back to the number in its own type, so a
// float limit reads as written in the code (0.01f as 0.01, not 0.009999999776482582).
template <typename Number>
std::string format_number(Number number) {
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), number);
  return std::string(buffer.data(), result.ptr);
}

bool is_index(const std::string& token) {
  return !token.empty() && std::all_of(token.begin(), token.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// What a message calls the value at `pointer`: its key with any indices after
// it ("layers[1]"); the whole path is in the error's location already.
std::string subject(const JsonPointer& pointer) {
  std::string indices;
  for (JsonPointer level = pointer; !level.empty(); level.pop_back()) {
    const std::string token = level.back();
    if (!is_index(token)) return token + indices;
    indices = "[" + token + "]" + indices;
  }
  return indices.empty() ? std::string("the document") : "the document" + indices;
}

std::string range_message(const std::string& name, const std::string& low, const std::string& high,
                          bool has_low, bool has_high, bool below, const Json& value) {
  std::string bound;
  if (has_low && has_high)
    bound = "between " + low + " and " + high;
  else
    bound = below ? "at least " + low : "at most " + high;
  return name + " must be " + bound + ", got " + describe(value);
}

// A file cannot hold NaN or infinity (JSON has no such numbers), but a value
// made by code can: an animation track interpolating between ±1e308 overflows.
void check_finite(const Parameters& self, const std::string& key, double number) {
  if (!std::isfinite(number)) self.fail(key, key + " must be a finite number, got " + std::to_string(number));
}

}  // namespace

Parameters::Parameters(std::shared_ptr<JsonDocument> document, JsonPointer pointer)
    : document_(std::move(document)), pointer_(std::move(pointer)) {
  if (!document_) return;
  const Json& root = document_->root();
  if (!root.contains(pointer_))
    throw_input_error(document_->locate(pointer_), "missing " + subject(pointer_));
  const Json& value = root.at(pointer_);
  if (!value.is_object())
    throw_input_error(document_->locate(pointer_), subject(pointer_) + " must be an object, got " + describe(value));
}

const Json& Parameters::object() const {
  static const Json empty = Json::object();
  if (!document_) return empty;
  return document_->root().at(pointer_);
}

const Json* Parameters::find(const std::string& key) const {
  known_keys_.insert(key);
  const Json& self = object();
  const auto member = self.find(key);
  return member == self.end() ? nullptr : &*member;
}

bool Parameters::has(const std::string& key) const { return object().contains(key); }

void Parameters::accept(const std::string& key) const {
  known_keys_.insert(key);
}

double Parameters::get_number(const std::string& key, double fallback, double min, double max) const {
  const Json* value = find(key);
  if (!value) return fallback;
  if (!value->is_number()) fail(key, key + " must be a number, got " + describe(*value));
  const double number = value->get<double>();
  check_finite(*this, key, number);
  if (number < min || number > max)
    fail(key, range_message(key, format_number(min), format_number(max), std::isfinite(min), std::isfinite(max),
                            number < min, *value));
  return number;
}

float Parameters::get_float(const std::string& key, float fallback, float min, float max) const {
  const Json* value = find(key);
  if (!value) return fallback;
  if (!value->is_number()) fail(key, key + " must be a number, got " + describe(*value));
  const double number = value->get<double>();
  check_finite(*this, key, number);
  if (std::abs(number) > std::numeric_limits<float>::max())
    fail(key, key + " is out of range for a 32-bit float, got " + describe(*value));
  // Compare in float: a documented bound such as 0.05 must accept the JSON 0.05,
  // whose double value lies below the float 0.05f.
  const float single = static_cast<float>(number);
  if (single < min || single > max)
    fail(key, range_message(key, format_number(min), format_number(max), std::isfinite(min), std::isfinite(max),
                            single < min, *value));
  return single;
}

int Parameters::get_int(const std::string& key, int fallback, int min, int max) const {
  const Json* value = find(key);
  if (!value) return fallback;
  if (!value->is_number()) fail(key, key + " must be an integer, got " + describe(*value));
  auto out_of_range = [&](bool below) {
    fail(key, range_message(key, std::to_string(min), std::to_string(max),
                            min != std::numeric_limits<int>::min(), max != std::numeric_limits<int>::max(), below,
                            *value));
  };
  std::int64_t integer = 0;
  if (value->is_number_unsigned()) {
    const std::uint64_t magnitude = value->get<std::uint64_t>();
    if (magnitude > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) out_of_range(false);
    integer = static_cast<std::int64_t>(magnitude);
  } else if (value->is_number_integer()) {
    integer = value->get<std::int64_t>();
  } else {
    const double number = value->get<double>();
    if (!std::isfinite(number) || number != std::floor(number))
      fail(key, key + " must be an integer, got " + describe(*value));
    // Compare as doubles first: the cast below is undefined outside int64.
    if (number < min) out_of_range(true);
    if (number > max) out_of_range(false);
    integer = static_cast<std::int64_t>(number);
  }
  if (integer < min) out_of_range(true);
  if (integer > max) out_of_range(false);
  return static_cast<int>(integer);
}

bool Parameters::get_bool(const std::string& key, bool fallback) const {
  const Json* value = find(key);
  if (!value) return fallback;
  if (!value->is_boolean()) fail(key, key + " must be true or false, got " + describe(*value));
  return value->get<bool>();
}

std::string Parameters::get_string(const std::string& key, const std::string& fallback) const {
  const Json* value = find(key);
  if (!value) return fallback;
  if (!value->is_string()) fail(key, key + " must be a string, got " + describe(*value));
  return value->get<std::string>();
}

std::string Parameters::get_choice(const std::string& key, const std::string& fallback,
                                   const std::vector<std::string>& choices) const {
  const Json* value = find(key);
  if (!value) return fallback;
  std::string listed;
  for (const std::string& choice : choices) listed += (listed.empty() ? "'" : ", '") + choice + "'";
  if (!value->is_string()) fail(key, key + " must be one of " + listed + ", got " + describe(*value));
  const std::string text = value->get<std::string>();
  if (std::find(choices.begin(), choices.end(), text) != choices.end()) return text;
  std::string message = key + " must be one of " + listed + ", got " + describe(*value);
  const std::string suggestion = closest_match(text, choices);
  if (!suggestion.empty()) message += " — did you mean '" + suggestion + "'?";
  fail(key, message);
}

namespace {

// The value of `key` as exactly N finite floats; errors name the element.
template <int N>
std::array<float, N> read_floats(const JsonDocument& document, const JsonPointer& pointer, const std::string& key,
                                 const Json& value, const std::string& expected) {
  if (!value.is_array() || value.size() != N)
    throw_input_error(document.locate(pointer), key + " must be " + expected + ", got " + describe(value));
  std::array<float, N> numbers{};
  for (int i = 0; i < N; ++i) {
    const Json& element = value[static_cast<std::size_t>(i)];
    const JsonPointer element_pointer = pointer / static_cast<std::size_t>(i);
    const std::string name = key + "[" + std::to_string(i) + "]";
    if (!element.is_number())
      throw_input_error(document.locate(element_pointer), name + " must be a number, got " + describe(element));
    const double number = element.get<double>();
    if (!std::isfinite(number) || std::abs(number) > std::numeric_limits<float>::max())
      throw_input_error(document.locate(element_pointer),
                        name + " is out of range for a 32-bit float, got " + describe(element));
    numbers[static_cast<std::size_t>(i)] = static_cast<float>(number);
  }
  return numbers;
}

}  // namespace

Vec3f Parameters::get_vec3(const std::string& key, const Vec3f& fallback) const {
  const Json* value = find(key);
  if (!value) return fallback;
  const auto numbers = read_floats<3>(*document_, pointer_ / key, key, *value, "an array of 3 numbers");
  return Vec3f(numbers[0], numbers[1], numbers[2]);
}

Vec2f Parameters::get_vec2(const std::string& key, const Vec2f& fallback) const {
  const Json* value = find(key);
  if (!value) return fallback;
  const auto numbers = read_floats<2>(*document_, pointer_ / key, key, *value, "an array of 2 numbers");
  return Vec2f(numbers[0], numbers[1]);
}

Rgb Parameters::get_color(const std::string& key, const Rgb& fallback) const {
  const Json* value = find(key);
  if (!value) return fallback;
  const std::string forms = "\"#rrggbb\" (sRGB) or [r, g, b] (linear)";
  if (value->is_string()) {
    Rgb linear;
    if (!parse_hex_color(value->get<std::string>(), linear))
      fail(key, key + " must be a colour, " + forms + ", got " + describe(*value));
    return linear;
  }
  if (!value->is_array()) fail(key, key + " must be a colour, " + forms + ", got " + describe(*value));
  const auto numbers = read_floats<3>(*document_, pointer_ / key, key, *value, "a colour, " + forms);
  for (std::size_t i = 0; i < 3; ++i)
    if (numbers[i] < 0.0f)
      throw_input_error(document_->locate(pointer_ / key / i),
                        key + "[" + std::to_string(i) + "] must not be negative, got " + describe((*value)[i]));
  return Rgb(numbers[0], numbers[1], numbers[2]);
}

std::string Parameters::require_string(const std::string& key) const {
  const Json* value = find(key);
  if (!value) throw_input_error(location(), "missing key '" + key + "' (a string)");
  if (!value->is_string()) fail(key, key + " must be a string, got " + describe(*value));
  return value->get<std::string>();
}

const Json& Parameters::get_json(const std::string& key) const {
  const Json* value = find(key);
  if (!value) throw_input_error(location(), "missing key '" + key + "'");
  return *value;
}

Parameters Parameters::child(const std::string& key) const {
  const Json* value = find(key);
  if (!value) throw_input_error(location(), "missing key '" + key + "' (an object)");
  if (!value->is_object()) fail(key, key + " must be an object, got " + describe(*value));
  return Parameters(document_, pointer_ / key);
}

std::optional<Parameters> Parameters::optional_child(const std::string& key) const {
  if (!find(key)) return std::nullopt;
  return child(key);
}

std::vector<Parameters> Parameters::child_array(const std::string& key) const {
  const Json* value = find(key);
  if (!value) return {};
  if (!value->is_array()) fail(key, key + " must be an array of objects, got " + describe(*value));
  std::vector<Parameters> children;
  children.reserve(value->size());
  for (std::size_t i = 0; i < value->size(); ++i) {
    const JsonPointer element = pointer_ / key / i;
    if (!(*value)[i].is_object())
      throw_input_error(document_->locate(element),
                        key + "[" + std::to_string(i) + "] must be an object, got " + describe((*value)[i]));
    children.emplace_back(document_, element);
  }
  return children;
}

std::vector<std::string> Parameters::keys() const {
  if (!document_) return {};
  // A component that walks the keys of a map handles every one of them.
  std::vector<std::string> ordered = document_->keys_in_file_order(pointer_);
  known_keys_.insert(ordered.begin(), ordered.end());
  return ordered;
}

void Parameters::finish() const {
  if (!document_) return;
  for (const std::string& key : document_->keys_in_file_order(pointer_)) {
    if (known_keys_.count(key)) continue;
    std::string message = "unknown key '" + key + "'";
    const std::vector<std::string> known(known_keys_.begin(), known_keys_.end());
    const std::string suggestion = closest_match(key, known);
    if (!suggestion.empty()) {
      message += " — did you mean '" + suggestion + "'?";
    } else if (!known.empty()) {
      std::string listed;
      for (const std::string& name : known) listed += (listed.empty() ? "" : ", ") + name;
      message += " (known keys: " + listed + ")";
    } else {
      message += " (" + subject(pointer_) + " takes no keys)";
    }
    fail(key, message);
  }
}

SourceLocation Parameters::location() const {
  if (!document_) return {};
  return document_->locate(pointer_);
}

SourceLocation Parameters::location(const std::string& key) const {
  if (!document_) return {};
  return document_->locate(pointer_ / key);
}

void Parameters::fail(const std::string& key, const std::string& message) const {
  throw_input_error(location(key), message);
}

}  // namespace limner
