#include "serve/parameter_schema.h"

#include "look/look.h"
#include "look/parameter_tables.h"
#include "look/watercolor_parameters.h"
#include "scene/animation.h"
#include "scene/scene_loader.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>

namespace limner {

namespace {

// One object being walked: its declaration, where it is, and its value (null when absent).
struct Frame {
  const ParameterTable* table = nullptr;
  const Json* object = nullptr;
};

// The value a condition's key has, from the innermost frame ("kind") or one
// further out per "../" ("../kind"); an absent key has its declared default.
std::optional<std::string> condition_value(const std::vector<Frame>& frames, std::string key) {
  size_t up = 0;
  while (key.rfind("../", 0) == 0) {
    key.erase(0, 3);
    ++up;
  }
  if (up >= frames.size()) return std::nullopt;
  const Frame& frame = frames[frames.size() - 1 - up];
  if (frame.object && frame.object->is_object()) {
    const auto found = frame.object->find(key);
    if (found != frame.object->end()) {
      if (found->is_string()) return found->get<std::string>();
      return std::nullopt;
    }
  }
  const ParameterSpec* spec = frame.table->find(key);
  if (spec && spec->fallback.is_string()) return spec->fallback.get<std::string>();
  return std::nullopt;
}

void add_condition_keys(const std::vector<ParameterConditions>& alternatives, const std::vector<Frame>& frames,
                        ParameterContext& context) {
  for (const ParameterConditions& conditions : alternatives)
    for (const ParameterCondition& condition : conditions)
      if (const std::optional<std::string> value = condition_value(frames, condition.key))
        context[condition.key] = *value;
}

// The values every condition of `spec` looks at, as the walked objects have them.
ParameterContext context_of(const ParameterSpec& spec, const std::vector<Frame>& frames) {
  ParameterContext context;
  add_condition_keys(spec.applies_when, frames, context);
  for (const auto& [conditions, value] : spec.fallback_when) add_condition_keys({conditions}, frames, context);
  return context;
}

bool holds(const ParameterConditions& conditions, const ParameterContext& context) {
  return std::all_of(conditions.begin(), conditions.end(), [&](const ParameterCondition& condition) {
    const auto found = context.find(condition.key);
    return found != context.end() &&
           std::find(condition.values.begin(), condition.values.end(), found->second) != condition.values.end();
  });
}

// Whether `spec` belongs to the object's kind (ParameterSpec::applies_when).
bool applies(const ParameterSpec& spec, const ParameterContext& context) {
  if (spec.applies_when.empty()) return true;
  return std::any_of(spec.applies_when.begin(), spec.applies_when.end(),
                     [&](const ParameterConditions& alternative) { return holds(alternative, context); });
}

// A step of 1, 2 or 5 times a power of ten, about a hundredth of the range.
double nice_step(double range) {
  const double rough = range / 100.0;
  const double power = std::pow(10.0, std::floor(std::log10(rough)));
  for (double factor : {1.0, 2.0, 5.0})
    if (factor * power >= rough) return factor * power;
  return 10.0 * power;
}

void add_slider(Json& entry, const ParameterSpec& spec, bool integer) {
  const double hard_min = spec.min.value_or(-INFINITY), hard_max = spec.max.value_or(INFINITY);
  const Json& fallback = entry["default"];
  const Json& value = entry["value"];
  const double typical = fallback.is_number() ? fallback.get<double>() : 0.0;
  double low = 0.0, high = 0.0;
  if (spec.slider_min && spec.slider_max) {
    low = *spec.slider_min;
    high = *spec.slider_max;
  } else {
    const double span = std::max(1.0, 4.0 * std::abs(typical));
    low = std::isfinite(hard_min) ? hard_min : std::min(0.0, typical - span);
    high = std::isfinite(hard_max) && hard_max - low <= 100.0 * span ? hard_max : low + span;
  }
  // Wide enough for the default and the current value, inside the hard limits.
  for (const Json* shown : {&fallback, &value}) {
    if (!shown->is_number()) continue;
    low = std::min(low, shown->get<double>());
    high = std::max(high, shown->get<double>());
  }
  low = std::clamp(low, hard_min, hard_max);
  high = std::clamp(high, hard_min, hard_max);
  double step = spec.step ? *spec.step : nice_step(high - low > 0 ? high - low : 1.0);
  if (integer) step = std::max(1.0, std::round(step));
  if (!(high > low)) high = low + step;  // a range of one value: still a slider
  entry["slider_min"] = low;
  entry["slider_max"] = high;
  entry["step"] = step;
}

// Whether an object of `table` needs a key given (declared as a string or
// choice without a default, for every kind).
bool has_required_key(const ParameterTable& table) {
  return std::any_of(table.specs().begin(), table.specs().end(), [](const ParameterSpec& spec) {
    return (spec.type == "string" || spec.type == "choice") && spec.fallback.is_null() && spec.fallback_when.empty() &&
           spec.applies_when.empty();
  });
}

// The schema walks the document with the declarations: each table's keys in
// declaration order, absent optional objects opened up (their keys listed
// with null values), arrays and maps element by element.
class Walker {
 public:
  Walker(const JsonDocument& document, std::vector<std::string> style_names)
      : document_(document), style_names_(std::move(style_names)) {}

  void walk(const ParameterTable& table, const JsonPointer& at, const Json* object) {
    frames_.push_back(Frame{&table, object});
    for (const ParameterSpec& spec : table.specs()) {
      const ParameterContext context = context_of(spec, frames_);
      if (!applies(spec, context)) continue;
      const JsonPointer path = at / spec.key;
      const Json* value = nullptr;
      if (object && object->is_object()) {
        const auto found = object->find(spec.key);
        if (found != object->end()) value = &*found;
      }
      visit(table, spec, context, path, value);
    }
    frames_.pop_back();
  }

  std::vector<Json>& entries() { return entries_; }

 private:
  void visit(const ParameterTable& table, const ParameterSpec& spec, const ParameterContext& context,
             const JsonPointer& path, const Json* value) {
    const std::string pattern = parameter_pattern(table.scope(), spec.key);
    const ParameterTable* inner = find_parameter_table(pattern);
    if (spec.type == "section") {
      if (inner) walk(*inner, path, value);
    } else if (spec.type == "array") {
      const ParameterTable* element = find_parameter_table(pattern + "[]");
      if (!element || !value || !value->is_array()) return;
      for (size_t i = 0; i < value->size(); ++i)
        if ((*value)[i].is_object()) walk(*element, path / i, &(*value)[i]);
    } else if (spec.type == "styles") {
      if (!value || !value->is_object()) return;
      for (const std::string& name : document_.keys_in_file_order(path)) {
        const Json& style = (*value)[name];
        if (!style.is_object() || !style.contains("look") || !style["look"].is_string()) continue;
        if (const ParameterTable* look = find_parameter_table(style["look"].get<std::string>() + ":"))
          walk(*look, path / name, &style);
      }
    } else if (spec.type == "paints") {
      add(spec, context, path, value, "object");
      const ParameterSpec& paint = (*find_parameter_table(pattern))["*"];
      if (value && value->is_object())
        for (const std::string& name : document_.keys_in_file_order(path))
          add(paint, {}, path / name, &(*value)[name], "paint");
    } else if (spec.type == "object" && !value && inner && has_required_key(*inner)) {
      // Opening it up would not load (an effects control needs its `from`): left out until given.
    } else if (spec.type == "object" || (inner && value && value->is_object())) {
      // A value of another form (a transform as a matrix, a camera by name) is one raw value.
      const bool raw = value && !value->is_object();
      if (spec.type == "object") add(spec, context, path, value, raw ? "json" : "object");
      if (!raw && inner) walk(*inner, path, value);
    } else {
      add(spec, context, path, value, spec.type);
    }
  }

  void add(const ParameterSpec& spec, const ParameterContext& context, const JsonPointer& path, const Json* value,
           std::string type) {
    std::vector<std::string> choices = spec.choices;
    const std::string parent = path.parent_pointer().to_string();
    if (type == "choice" && spec.key == "style" && JsonPointer(parent).parent_pointer().to_string() == "/objects") {
      choices = {""};  // "" is the default look
      choices.insert(choices.end(), style_names_.begin(), style_names_.end());
    }
    Json fallback = spec.fallback_in(context);
    // Declared linear, exactly; shown as the page's "#rrggbb".
    if (type == "color" && fallback.is_array() && fallback.size() == 3)
      fallback = format_hex_color(Rgb(fallback[0].get<float>(), fallback[1].get<float>(), fallback[2].get<float>()));
    Json entry = Json::object();
    entry["path"] = path.to_string();
    entry["group"] = parent;
    entry["key"] = spec.key;
    entry["type"] = type;
    entry["default"] = fallback;
    entry["value"] = value ? *value : Json();
    if (spec.min) entry["min"] = *spec.min;
    if (spec.max) entry["max"] = *spec.max;
    if (type == "number" || type == "integer") add_slider(entry, spec, type == "integer");
    if (type == "choice") entry["choices"] = choices;
    entry["description"] = spec.description;
    entry["geometry"] = spec.prepares;
    if (!spec.units.empty()) entry["units"] = spec.units;
    entries_.push_back(std::move(entry));
    specs_.push_back(&spec);
    frames_of_.push_back(frames_);
  }

  const JsonDocument& document_;
  std::vector<std::string> style_names_;
  std::vector<Frame> frames_;
  std::vector<Json> entries_;

 public:
  // For each entry, its declaration and the objects around it (for kind switches).
  std::vector<const ParameterSpec*> specs_;
  std::vector<std::vector<Frame>> frames_of_;
};

// ---------------------------------------------------------------- kind switches
// A choice such as a style's look, a light's type or a layer's kind decides
// which other keys its object may hold: after look=watercolor a phong style's
// diffuse_color is an unknown key. The declarations say which keys belong to
// which kinds (ParameterSpec::applies_when), so an entry of such a choice
// says which keys every choice accepts, and the page replaces the object by
// those and the new choice.

void mark_kind_switches(std::vector<Json>& entries, const Walker& walker) {
  for (size_t e = 0; e < entries.size(); ++e) {
    Json& entry = entries[e];
    if (entry["type"] != "choice" || entry["choices"].size() < 2) continue;
    const std::string key = entry["key"];
    const std::vector<Frame>& frames = walker.frames_of_[e];
    const Frame& holder = frames.back();
    if (!holder.object || !holder.object->is_object()) continue;
    std::optional<std::set<std::string>> common;
    bool differ = false;
    for (const Json& choice : entry["choices"]) {
      std::set<std::string> keys;
      if (key == "look" && holder.table->scope().back() == ':') {
        // A style's look picks its table.
        const ParameterTable* look = find_parameter_table(choice.get<std::string>() + ":");
        if (!look) continue;
        for (const ParameterSpec& spec : look->specs()) keys.insert(spec.key);
      } else {
        Json switched = *holder.object;
        switched[key] = choice;
        std::vector<Frame> around = frames;
        around.back().object = &switched;
        for (const ParameterSpec& spec : holder.table->specs())
          if (applies(spec, context_of(spec, around))) keys.insert(spec.key);
      }
      if (!common) {
        common = keys;
        continue;
      }
      differ = differ || keys != *common;
      std::set<std::string> both;
      std::set_intersection(common->begin(), common->end(), keys.begin(), keys.end(), std::inserter(both, both.end()));
      *common = std::move(both);
    }
    if (!differ || !common) continue;
    entry["switches_kind"] = true;
    entry["common_keys"] = *common;
  }
}

// ---------------------------------------------------------------- animated keys
// A track writes its value into the document at the frame the preview shows,
// over whatever the key holds, so an edit of an animated key shows nothing.

std::vector<std::string> tokens_of(const JsonPointer& pointer) {
  std::vector<std::string> tokens;
  for (JsonPointer level = pointer; !level.empty(); level.pop_back()) tokens.push_back(level.back());
  std::reverse(tokens.begin(), tokens.end());
  return tokens;
}

bool starts_with(const std::vector<std::string>& tokens, const std::vector<std::string>& prefix) {
  return prefix.size() <= tokens.size() && std::equal(prefix.begin(), prefix.end(), tokens.begin());
}

// Adds "animated" to every entry, and "animation_tracks" (the tracks' indices) to
// those a track sets: the key itself, an object above it, or a part of its value
// (one coordinate of a vector). An optional object is not animated by a track of
// a key inside it: its other keys stay editable.
void mark_animated(std::vector<Json>& entries, const JsonDocument& document) {
  const Animation animation = read_animation(std::make_shared<JsonDocument>(document));
  std::vector<std::vector<std::string>> tracks;
  for (const AnimationTrack& track : animation.tracks) tracks.push_back(split_dotted_path(track.path));
  for (Json& entry : entries) {
    const std::vector<std::string> tokens = tokens_of(JsonPointer(entry["path"].get<std::string>()));
    Json indices = Json::array();
    for (size_t t = 0; t < tracks.size(); ++t)
      if (starts_with(tokens, tracks[t]) || (entry["type"] != "object" && starts_with(tracks[t], tokens)))
        indices.push_back(animation.tracks[t].index);
    entry["animated"] = !indices.empty();
    if (!indices.empty()) entry["animation_tracks"] = std::move(indices);
  }
}

// Loads `document` once as `limner render` does (the scene, then every
// style's look), so that a document that does not render is an error here
// too; returns the style names in file order.
std::vector<std::string> check_loads(const JsonDocument& document, PreparationCache* cache) {
  const auto copy = std::make_shared<JsonDocument>(document);
  SceneLoadOptions options;
  options.cache = cache;
  const SceneDesc scene = load_scene_document(copy, {}, options);
  std::vector<std::string> names;
  for (const StyleDesc& style : scene.styles) {
    create_look(style.look, style.params, LookContext{&scene, cache}, style.params.location());
    names.push_back(style.name);
  }
  return names;
}

}  // namespace

Json build_parameter_schema(const std::shared_ptr<JsonDocument>& document, PreparationCache* cache) {
  Walker walker(*document, check_loads(*document, cache));
  walker.walk(*find_parameter_table(""), JsonPointer(), &document->root());
  std::vector<Json>& entries = walker.entries();
  mark_kind_switches(entries, walker);
  // An absent object with nothing listed inside (the scene's `paints`) would be an empty panel.
  std::set<std::string> holding;
  for (const Json& entry : entries) holding.insert(entry["group"].get<std::string>());
  Json schema = Json::array();
  std::vector<Json> kept;
  for (Json& entry : entries)
    if (!(entry["type"] == "object" && entry["value"].is_null() && !holding.count(entry["path"].get<std::string>())))
      kept.push_back(std::move(entry));
  mark_animated(kept, *document);
  for (Json& entry : kept) schema.push_back(std::move(entry));
  return schema;
}

std::shared_ptr<JsonDocument> make_watercolor_layers_explicit(const JsonDocument& document) {
  auto explicit_document = std::make_shared<JsonDocument>(document);
  Json& root = explicit_document->root();
  if (!root.is_object() || !root.contains("styles") || !root["styles"].is_object()) return explicit_document;
  for (auto& [name, style] : root["styles"].items()) {
    (void)name;
    if (style.is_object() && style.value("look", Json()) == "watercolor" && !style.contains("layers"))
      style["layers"] = default_watercolor_layers_json();
  }
  return explicit_document;
}

}  // namespace limner
