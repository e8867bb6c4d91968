#include "core/parameter_table.h"

#include "core/check.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace limner {

Json json_number(float value) {
  if (!std::isfinite(value)) return nullptr;
  std::array<char, 32> buffer{};
  const auto written = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  double shortest = 0.0;
  std::from_chars(buffer.data(), written.ptr, shortest);
  return shortest;
}

namespace {

bool holds(const ParameterConditions& conditions, const ParameterContext& context) {
  return std::all_of(conditions.begin(), conditions.end(), [&](const ParameterCondition& condition) {
    const auto found = context.find(condition.key);
    return found != context.end() &&
           std::find(condition.values.begin(), condition.values.end(), found->second) != condition.values.end();
  });
}

ParameterSpec make(std::string key, std::string type, Json fallback) {
  ParameterSpec spec;
  spec.key = std::move(key);
  spec.type = std::move(type);
  spec.fallback = std::move(fallback);
  return spec;
}

Json vector_json(std::initializer_list<float> values) {
  Json array = Json::array();
  for (float value : values) array.push_back(json_number(value));
  return array;
}

[[noreturn]] void undeclared(const ParameterSpec& spec, const char* what) {
  throw std::logic_error("internal error: parameter '" + spec.key + "' is read " + what +
                         " but declared without one (a bug in its table)");
}

const Json& declared_fallback(const ParameterSpec& spec, const ParameterContext& context) {
  const Json& fallback = spec.fallback_in(context);
  if (fallback.is_null()) undeclared(spec, "with its declared default");
  return fallback;
}

float float_limit(const std::optional<double>& limit, float otherwise) {
  return limit ? static_cast<float>(*limit) : otherwise;
}

int int_limit(const std::optional<double>& limit, int otherwise) {
  return limit ? static_cast<int>(*limit) : otherwise;
}

double double_limit(const std::optional<double>& limit, double otherwise) { return limit ? *limit : otherwise; }

constexpr float kInfinity = std::numeric_limits<float>::infinity();

}  // namespace

const Json& ParameterSpec::fallback_in(const ParameterContext& context) const {
  for (const auto& [conditions, value] : fallback_when)
    if (holds(conditions, context)) return value;
  return fallback;
}

bool ParameterSpec::depends_on(std::string_view name) const {
  for (const ParameterConditions& alternative : applies_when)
    for (const ParameterCondition& condition : alternative)
      if (condition.key == name) return true;
  return false;
}

ParameterSpec&& ParameterSpec::range(double low, double high) && {
  min = low;
  max = high;
  return std::move(*this);
}
ParameterSpec&& ParameterSpec::at_least(double low) && {
  min = low;
  return std::move(*this);
}
ParameterSpec&& ParameterSpec::at_most(double high) && {
  max = high;
  return std::move(*this);
}
ParameterSpec&& ParameterSpec::slider(double low, double high, double step_) && {
  slider_min = low;
  slider_max = high;
  step = step_;
  return std::move(*this);
}
ParameterSpec&& ParameterSpec::in(std::string units_) && {
  units = std::move(units_);
  return std::move(*this);
}
ParameterSpec&& ParameterSpec::describe(std::string text) && {
  description = std::move(text);
  return std::move(*this);
}
ParameterSpec&& ParameterSpec::prepared() && {
  prepares = true;
  return std::move(*this);
}
ParameterSpec&& ParameterSpec::options(std::vector<std::string> names) && {
  choices = std::move(names);
  return std::move(*this);
}
ParameterSpec&& ParameterSpec::when(std::string name, std::vector<std::string> values) && {
  applies_when.push_back({ParameterCondition{std::move(name), std::move(values)}});
  return std::move(*this);
}
ParameterSpec&& ParameterSpec::and_when(std::string name, std::vector<std::string> values) && {
  if (applies_when.empty()) applies_when.emplace_back();
  applies_when.back().push_back(ParameterCondition{std::move(name), std::move(values)});
  return std::move(*this);
}
ParameterSpec&& ParameterSpec::default_when(std::string name, std::vector<std::string> values, Json value) && {
  fallback_when.emplace_back(ParameterConditions{ParameterCondition{std::move(name), std::move(values)}},
                             std::move(value));
  return std::move(*this);
}
ParameterSpec&& ParameterSpec::as(std::string type_) && {
  type = std::move(type_);
  return std::move(*this);
}

namespace parameter {
ParameterSpec number(std::string key, double fallback) { return make(std::move(key), "number", fallback); }
ParameterSpec real(std::string key, float fallback) { return make(std::move(key), "number", json_number(fallback)); }
ParameterSpec integer(std::string key, int fallback) { return make(std::move(key), "integer", fallback); }
ParameterSpec boolean(std::string key, bool fallback) { return make(std::move(key), "boolean", fallback); }
ParameterSpec text(std::string key, std::string fallback) { return make(std::move(key), "string", std::move(fallback)); }
ParameterSpec choice(std::string key, std::string fallback, std::vector<std::string> choices) {
  ParameterSpec spec = make(std::move(key), "choice", fallback.empty() ? Json() : Json(std::move(fallback)));
  spec.choices = std::move(choices);
  return spec;
}
ParameterSpec color(std::string key, const Rgb& fallback) {
  // Linear and exact, for the reader; the schema shows it as "#rrggbb".
  return make(std::move(key), "color", vector_json({fallback[0], fallback[1], fallback[2]}));
}
ParameterSpec vec3(std::string key, const Vec3f& fallback) {
  return make(std::move(key), "vec3", vector_json({fallback.x(), fallback.y(), fallback.z()}));
}
ParameterSpec vec2(std::string key, const Vec2f& fallback) {
  return make(std::move(key), "vec2", vector_json({fallback.x(), fallback.y()}));
}
ParameterSpec paint(std::string key, Json fallback) { return make(std::move(key), "paint", std::move(fallback)); }
ParameterSpec raw(std::string key, Json fallback) { return make(std::move(key), "json", std::move(fallback)); }
ParameterSpec object(std::string key) { return make(std::move(key), "object", nullptr); }
ParameterSpec section(std::string key) { return make(std::move(key), "section", nullptr); }
ParameterSpec array(std::string key) { return make(std::move(key), "array", nullptr); }
ParameterSpec derived(ParameterSpec spec) {
  spec.fallback = nullptr;
  return spec;
}
}  // namespace parameter

ParameterTable::ParameterTable(std::string scope, ParameterDocs docs, std::vector<ParameterSpec> specs)
    : scope_(std::move(scope)), docs_(std::move(docs)), specs_(std::move(specs)) {}

const ParameterSpec* ParameterTable::find(std::string_view key) const {
  for (const ParameterSpec& spec : specs_)
    if (spec.key == key) return &spec;
  return nullptr;
}

const ParameterSpec& ParameterTable::operator[](std::string_view key) const {
  if (const ParameterSpec* spec = find(key)) return *spec;
  throw std::logic_error("internal error: parameter '" + std::string(key) + "' is not declared in the table of " +
                         (scope_.empty() ? std::string("the scene") : scope_));
}

ParameterTable ParameterTable::at(std::string scope) const {
  ParameterTable moved = *this;
  moved.scope_ = std::move(scope);
  return moved;
}

std::string parameter_pattern(const std::string& scope, const std::string& key) {
  if (scope.empty() || scope.back() == ':') return scope + key;
  return scope + "." + key;
}

double read_number(const Parameters& params, const ParameterSpec& spec, const ParameterContext& context) {
  return params.get_number(spec.key, declared_fallback(spec, context).get<double>(), double_limit(spec.min, -INFINITY),
                           double_limit(spec.max, INFINITY));
}

float read_float(const Parameters& params, const ParameterSpec& spec, const ParameterContext& context) {
  return read_float(params, spec, declared_fallback(spec, context).get<float>());
}

float read_float(const Parameters& params, const ParameterSpec& spec, float fallback, std::optional<float> max) {
  return params.get_float(spec.key, fallback, float_limit(spec.min, -kInfinity),
                          max ? *max : float_limit(spec.max, kInfinity));
}

int read_int(const Parameters& params, const ParameterSpec& spec, const ParameterContext& context) {
  return read_int(params, spec, declared_fallback(spec, context).get<int>());
}

int read_int(const Parameters& params, const ParameterSpec& spec, int fallback, std::optional<int> max) {
  return params.get_int(spec.key, fallback, int_limit(spec.min, std::numeric_limits<int>::min()),
                        max ? *max : int_limit(spec.max, std::numeric_limits<int>::max()));
}

bool read_bool(const Parameters& params, const ParameterSpec& spec) {
  return params.get_bool(spec.key, declared_fallback(spec, {}).get<bool>());
}

std::string read_string(const Parameters& params, const ParameterSpec& spec) {
  return params.get_string(spec.key, declared_fallback(spec, {}).get<std::string>());
}

std::string read_required_string(const Parameters& params, const ParameterSpec& spec) {
  LIMNER_CHECK(spec.fallback.is_null() && spec.type == "string", "read_required_string reads a string declared without a default");
  return params.require_string(spec.key);
}

std::string read_choice(const Parameters& params, const ParameterSpec& spec, const ParameterContext& context) {
  const Json& fallback = spec.fallback_in(context);
  // A required choice (a layer's kind) reads as "" when absent; its reader says what is missing.
  return params.get_choice(spec.key, fallback.is_string() ? fallback.get<std::string>() : std::string(), spec.choices);
}

Rgb read_color(const Parameters& params, const ParameterSpec& spec) {
  const Json& fallback = declared_fallback(spec, {});
  return read_color(params, spec, Rgb(fallback[0].get<float>(), fallback[1].get<float>(), fallback[2].get<float>()));
}

Rgb read_color(const Parameters& params, const ParameterSpec& spec, const Rgb& fallback) {
  return params.get_color(spec.key, fallback);
}

Vec3f read_vec3(const Parameters& params, const ParameterSpec& spec) {
  const Json& fallback = declared_fallback(spec, {});
  return params.get_vec3(spec.key, Vec3f(fallback[0].get<float>(), fallback[1].get<float>(), fallback[2].get<float>()));
}

Vec2f read_vec2(const Parameters& params, const ParameterSpec& spec) {
  const Json& fallback = declared_fallback(spec, {});
  return params.get_vec2(spec.key, Vec2f(fallback[0].get<float>(), fallback[1].get<float>()));
}

}  // namespace limner
