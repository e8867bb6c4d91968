// A component's parameters, each declared once (issue 10): key, type,
// default, hard range, units, description, slider range, whether a change
// needs view-independent preparation again, and which kinds it belongs to.
// The readers read through the declarations (read_float(params, table["key"])
// takes its default and range from there), the preview's schema and the
// Python and Blender panels are built from them (serve/parameter_schema.h),
// and a test checks the docs' reference tables against them. The models are
// pbrt-v4's ParameterDictionary (typed lookups, ReportUnused: here
// Parameters::finish()) and Mitsuba 3's traverse(), which lists a plugin's
// parameters with their flags for editing.
#pragma once

#include "core/color.h"
#include "core/json_document.h"
#include "core/math.h"
#include "core/parameters.h"

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace limner {

// `key` (a key of the object the table describes; "../key" one of the object
// holding it, "../../key" two up) holds one of `values`. An absent key counts
// as its declared default.
struct ParameterCondition {
  std::string key;
  std::vector<std::string> values;
};
using ParameterConditions = std::vector<ParameterCondition>;  // every one holds

// The values a reader knows of the conditions' keys, by key as the conditions write it.
using ParameterContext = std::map<std::string, std::string, std::less<>>;

struct ParameterSpec {
  std::string key;
  // number, integer, boolean, string, choice, color, vec3, vec2, paint,
  // json (a raw value: several forms), object (an optional nested object),
  // section (a nested object always there: render, animation), array (of
  // objects, each described by the table at `scope[]`), styles, paints
  // (maps: a style per name, a paint per name).
  std::string type;
  // What is used when the key is absent; null: none (required) or derived
  // from other values, which `description` then says.
  Json fallback;
  // Defaults that depend on other keys: the first whose conditions hold wins over `fallback`.
  std::vector<std::pair<ParameterConditions, Json>> fallback_when;
  std::optional<double> min, max;  // hard limits: outside them a value is an error
  std::string units;               // "pixels", "degrees", "fractions of the object's size", …
  std::string description;         // one line
  std::optional<double> slider_min, slider_max, step;  // absent: derived from the hard limits
  std::vector<std::string> choices;
  bool prepares = false;  // a change re-runs view-independent preparation (keys a preparation cache)
  // The kinds the key belongs to: any one holding (empty: every kind). A key
  // of another kind is an error (a diffuse layer has no k_ambient).
  std::vector<ParameterConditions> applies_when;

  // The default under `context` (fallback_when, else fallback).
  const Json& fallback_in(const ParameterContext& context) const;
  bool depends_on(std::string_view key) const;  // whether applies_when names `key`

  // Declaration, chained: parameter::real("opacity", 0.75f).range(0, 1).describe("…").
  ParameterSpec&& range(double low, double high) &&;
  ParameterSpec&& at_least(double low) &&;
  ParameterSpec&& at_most(double high) &&;
  ParameterSpec&& slider(double low, double high, double step_) &&;
  ParameterSpec&& in(std::string units_) &&;
  ParameterSpec&& describe(std::string text) &&;
  ParameterSpec&& prepared() &&;
  ParameterSpec&& options(std::vector<std::string> names) &&;
  // Belongs to the kinds where `key` is one of `values` (each call adds an alternative) …
  ParameterSpec&& when(std::string key, std::vector<std::string> values) &&;
  // … and, within the last alternative, where `key` is also one of `values`.
  ParameterSpec&& and_when(std::string key, std::vector<std::string> values) &&;
  ParameterSpec&& default_when(std::string key, std::vector<std::string> values, Json value) &&;
  ParameterSpec&& as(std::string type_) &&;  // the type shown, where a reader takes several forms
};

namespace parameter {
ParameterSpec number(std::string key, double fallback);
ParameterSpec real(std::string key, float fallback);  // a float, its default as written (0.08f → 0.08)
ParameterSpec integer(std::string key, int fallback);
ParameterSpec boolean(std::string key, bool fallback);
ParameterSpec text(std::string key, std::string fallback);
ParameterSpec choice(std::string key, std::string fallback, std::vector<std::string> choices);
ParameterSpec color(std::string key, const Rgb& fallback);  // kept linear [r, g, b]; shown as "#rrggbb"
ParameterSpec vec3(std::string key, const Vec3f& fallback);
ParameterSpec vec2(std::string key, const Vec2f& fallback);
ParameterSpec paint(std::string key, Json fallback);
ParameterSpec raw(std::string key, Json fallback);  // type json
ParameterSpec object(std::string key);
ParameterSpec section(std::string key);
ParameterSpec array(std::string key);
ParameterSpec derived(ParameterSpec spec);  // the same without a declared default
}  // namespace parameter

// Where a table's keys are documented: the page, the heading of the section
// whose table lists them, and what the rows write before each key
// ("orientation." where a style's table lists its orientation's keys).
struct ParameterDocs {
  std::string file;  // relative to the repository: "docs/watercolor.md"
  std::string heading;
  std::string prefix;
};

class ParameterTable {
 public:
  // `scope` is where the object lies, as a pattern: "render", "lights[]",
  // "objects[].transform", a style's keys after its look and a colon
  // ("watercolor:", "watercolor:layers[].texture"), a scene paint "paints.*".
  ParameterTable(std::string scope, ParameterDocs docs, std::vector<ParameterSpec> specs);

  const std::string& scope() const { return scope_; }
  const ParameterDocs& docs() const { return docs_; }
  const std::vector<ParameterSpec>& specs() const { return specs_; }
  const ParameterSpec* find(std::string_view key) const;
  // A reader asking for a key its table does not declare is a bug: throws std::logic_error.
  const ParameterSpec& operator[](std::string_view key) const;
  // The same keys at another place (the line layer of each look, the transform of objects and imports).
  ParameterTable at(std::string scope) const;

 private:
  std::string scope_;
  ParameterDocs docs_;
  std::vector<ParameterSpec> specs_;
};

// A float as the JSON number it was written as (0.08f → 0.08, not
// 0.0799999982…): the shortest decimal that reads back to the same float.
Json json_number(float value);

// The pattern of key `key` inside an object at pattern `scope`.
std::string parameter_pattern(const std::string& scope, const std::string& key);

// Reading through a declaration: the default and hard range are the
// declaration's, under `context` (ParameterSpec::fallback_in); a declaration
// without a default takes the reader's `fallback` (derived from other values).
double read_number(const Parameters& params, const ParameterSpec& spec, const ParameterContext& context = {});
float read_float(const Parameters& params, const ParameterSpec& spec, const ParameterContext& context = {});
// `max` narrows the declared upper limit where it depends on another value (a spot's inner cone ends at its outer one).
float read_float(const Parameters& params, const ParameterSpec& spec, float fallback, std::optional<float> max = std::nullopt);
int read_int(const Parameters& params, const ParameterSpec& spec, const ParameterContext& context = {});
int read_int(const Parameters& params, const ParameterSpec& spec, int fallback, std::optional<int> max = std::nullopt);
bool read_bool(const Parameters& params, const ParameterSpec& spec);
std::string read_string(const Parameters& params, const ParameterSpec& spec);
// A string declared without a default (an object's mesh): its absence is an error at the object.
std::string read_required_string(const Parameters& params, const ParameterSpec& spec);
std::string read_choice(const Parameters& params, const ParameterSpec& spec, const ParameterContext& context = {});
Rgb read_color(const Parameters& params, const ParameterSpec& spec);
Rgb read_color(const Parameters& params, const ParameterSpec& spec, const Rgb& fallback);
Vec3f read_vec3(const Parameters& params, const ParameterSpec& spec);
Vec2f read_vec2(const Parameters& params, const ParameterSpec& spec);

}  // namespace limner
