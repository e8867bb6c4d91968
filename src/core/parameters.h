// A component's view of its JSON object, in the manner of pbrt-v4's
// ParameterDictionary and Mitsuba's Properties: every key a component reads is
// recorded, and `finish()` reports the keys nobody read (typos) with a
// "did you mean" suggestion. Values are checked for type and range with the
// value's file location. What each key's default and range are is declared
// once in its component's table (core/parameter_table.h).
#pragma once

#include "core/color.h"
#include "core/json_document.h"
#include "core/math.h"

#include <limits>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace limner {

class Parameters {
 public:
  Parameters() = default;
  // A view of the object at `pointer` in `document`; throws if it is not an object.
  Parameters(std::shared_ptr<JsonDocument> document, JsonPointer pointer);

  bool has(const std::string& key) const;
  // Marks a key as known without reading it (for keys handled elsewhere).
  void accept(const std::string& key) const;

  // Typed getters. The default is returned when the key is absent; a present
  // value of the wrong type or out of [min, max] is an error at its location.
  double get_number(const std::string& key, double fallback,
                    double min = -std::numeric_limits<double>::infinity(),
                    double max = std::numeric_limits<double>::infinity()) const;
  float get_float(const std::string& key, float fallback,
                  float min = -std::numeric_limits<float>::infinity(),
                  float max = std::numeric_limits<float>::infinity()) const;
  int get_int(const std::string& key, int fallback, int min = std::numeric_limits<int>::min(),
              int max = std::numeric_limits<int>::max()) const;
  bool get_bool(const std::string& key, bool fallback) const;
  std::string get_string(const std::string& key, const std::string& fallback) const;
  // A string that must be one of `choices` (the error lists them, with a suggestion).
  std::string get_choice(const std::string& key, const std::string& fallback,
                         const std::vector<std::string>& choices) const;
  Vec3f get_vec3(const std::string& key, const Vec3f& fallback) const;
  Vec2f get_vec2(const std::string& key, const Vec2f& fallback) const;
  // "#rrggbb" (sRGB) or [r, g, b] linear; returned linear.
  Rgb get_color(const std::string& key, const Rgb& fallback) const;

  // Required variants: absence is an error naming the key.
  std::string require_string(const std::string& key) const;

  // The raw JSON value (for polymorphic values such as a paint given by name or K/S); marks it read.
  const Json& get_json(const std::string& key) const;

  // A nested object / an array of objects as Parameters of their own.
  Parameters child(const std::string& key) const;
  std::optional<Parameters> optional_child(const std::string& key) const;
  std::vector<Parameters> child_array(const std::string& key) const;
  // Keys of this object in file order (for maps such as `styles`, `paints`).
  std::vector<std::string> keys() const;

  // Throws for the first key present but never read, suggesting the closest read key.
  void finish() const;

  // Locations, for a component's own errors.
  SourceLocation location() const;
  SourceLocation location(const std::string& key) const;
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;

  const std::shared_ptr<JsonDocument>& document() const { return document_; }
  const JsonPointer& pointer() const { return pointer_; }
  const Json& object() const;

 private:
  const Json* find(const std::string& key) const;  // nullptr when absent; records the key as known
  std::shared_ptr<JsonDocument> document_;
  JsonPointer pointer_;
  mutable std::set<std::string> known_keys_;
};

}  // namespace limner
