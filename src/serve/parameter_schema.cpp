#include "serve/parameter_schema.h"

#include "core/parameter_recorder.h"
#include "look/look.h"
#include "look/parameter_tables.h"
#include "look/watercolor_parameters.h"
#include "scene/animation.h"
#include "scene/scene_loader.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <optional>
#include <set>

namespace limner {

namespace {

// Additions of {} tried before giving up: each round can only uncover objects
// nested one level deeper, and the looks nest three deep (texture.gain_before).
constexpr int kMaxExpansionRounds = 8;

// Key sets of kind-switching analyses kept (see keys_read_with): a handful per
// reader and choice, so this is only a bound against unusual documents.
constexpr size_t kMaxCachedKeySets = 1024;

// A key as read, merged over every read of it (a reader may look at a value
// raw first and then through a typed getter).
struct ReadKey {
  RecordedParameter parameter;
  int rank = 0;
};

// How much a read says about a key: accept() nothing, get_json() that it is
// raw JSON, a typed getter everything.
int rank_of(const std::string& type) {
  if (type == "key") return 0;
  if (type == "json") return 1;
  return 2;
}

struct Reading {
  std::vector<ReadKey> keys;                 // in the order first read
  std::map<std::string, std::string> looks;  // style name → look
  std::vector<std::string> style_names;      // in file order
};

// Loads a copy of `document` as `limner render` does, recording what is read.
Reading read_document(const JsonDocument& document) {
  const auto copy = std::make_shared<JsonDocument>(document);
  ParameterRecorder recorder;
  Reading reading;
  {
    ScopedParameterRecording recording(recorder);
    const SceneDesc scene = load_scene_document(copy);
    for (const StyleDesc& style : scene.styles) {
      create_look(style.look, style.params, LookContext{&scene}, style.params.location());
      reading.looks[style.name] = style.look;
      reading.style_names.push_back(style.name);
    }
  }
  std::map<std::string, size_t> index;
  for (const RecordedParameter& parameter : recorder.parameters()) {
    if (parameter.document != copy.get()) continue;  // a paint resolved through a document of its own
    const std::string pointer = parameter.pointer.to_string();
    const int rank = rank_of(parameter.type);
    const auto found = index.find(pointer);
    if (found == index.end()) {
      index.emplace(pointer, reading.keys.size());
      reading.keys.push_back(ReadKey{parameter, rank});
    } else if (rank > reading.keys[found->second].rank) {
      reading.keys[found->second] = ReadKey{parameter, rank};
    }
  }
  return reading;
}

std::vector<std::string> tokens_of(const JsonPointer& pointer) {
  std::vector<std::string> tokens;
  for (JsonPointer level = pointer; !level.empty(); level.pop_back()) tokens.push_back(level.back());
  std::reverse(tokens.begin(), tokens.end());
  return tokens;
}

bool is_index(const std::string& token) {
  return !token.empty() && std::all_of(token.begin(), token.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// The declaration's pattern for a key (look/parameter_tables.h).
std::string pattern_of(const JsonPointer& pointer, const std::map<std::string, std::string>& looks) {
  const std::vector<std::string> tokens = tokens_of(pointer);
  std::string pattern;
  size_t first = 0;
  if (tokens.size() >= 2 && tokens[0] == "styles") {
    const auto look = looks.find(tokens[1]);
    pattern = (look == looks.end() ? std::string("?") : look->second) + ":";
    first = 2;
  } else if (tokens.size() >= 2 && tokens[0] == "paints") {
    pattern = "paints.*";
    first = 2;
  }
  std::string body;
  for (size_t i = first; i < tokens.size(); ++i)
    body += is_index(tokens[i]) ? std::string("[]") : (body.empty() ? "" : ".") + tokens[i];
  if (!pattern.empty() && pattern.back() != ':' && !body.empty()) pattern += ".";
  pattern += body;
  return pattern;
}

const ParameterSpec* description_of(const ReadKey& key, const Reading& reading) {
  return find_parameter_spec(pattern_of(key.parameter.pointer, reading.looks));
}

// The type shown: the reader's, or the declaration's where the reader read raw JSON or only accepted the key.
std::string type_of(const ReadKey& key, const ParameterSpec* description) {
  if (description && key.rank < 2) {
    const std::string& declared = description->type;
    if (declared == "section" || declared == "array" || declared == "styles") return "array";  // not a value to edit
    if (declared == "paints") return "object";
    return declared;
  }
  return key.parameter.type;
}

// Absent optional objects, whose keys the readers skipped.
std::vector<JsonPointer> hidden_objects(const Reading& reading, const std::set<std::string>& tried) {
  std::vector<JsonPointer> hidden;
  for (const ReadKey& key : reading.keys) {
    if (key.parameter.present || tried.count(key.parameter.pointer.to_string())) continue;
    if (type_of(key, description_of(key, reading)) == "object") hidden.push_back(key.parameter.pointer);
  }
  return hidden;
}

// Reads `document` with every absent optional object added as {} (where the
// scene still loads), repeatedly, until no hidden object is left.
Reading read_expanded(const JsonDocument& document) {
  JsonDocument scratch(document);
  Reading reading = read_document(scratch);
  std::set<std::string> tried;
  for (int round = 0; round < kMaxExpansionRounds; ++round) {
    const std::vector<JsonPointer> hidden = hidden_objects(reading, tried);
    if (hidden.empty()) break;
    for (const JsonPointer& pointer : hidden) tried.insert(pointer.to_string());
    auto try_adding = [&](const std::vector<JsonPointer>& pointers) {
      JsonDocument candidate(scratch);
      for (const JsonPointer& pointer : pointers) candidate.root()[pointer] = Json::object();
      try {
        reading = read_document(candidate);
      } catch (const Error&) {
        return false;
      }
      scratch = std::move(candidate);
      return true;
    };
    // All at once, which is the common case; if that fails, one by one.
    if (!try_adding(hidden))
      for (const JsonPointer& pointer : hidden) try_adding({pointer});
  }
  return reading;
}

// A step of 1, 2 or 5 times a power of ten, about a hundredth of the range.
double nice_step(double range) {
  const double rough = range / 100.0;
  const double power = std::pow(10.0, std::floor(std::log10(rough)));
  for (double factor : {1.0, 2.0, 5.0})
    if (factor * power >= rough) return factor * power;
  return 10.0 * power;
}

void add_slider(Json& entry, const RecordedParameter& parameter, const ParameterSpec* description,
                bool integer) {
  const double hard_min = parameter.min.value_or(-INFINITY), hard_max = parameter.max.value_or(INFINITY);
  const Json& fallback = entry["default"];
  const Json& value = entry["value"];
  const double typical = fallback.is_number() ? fallback.get<double>() : 0.0;
  double low = 0.0, high = 0.0;
  if (description && description->slider_min && description->slider_max) {
    low = *description->slider_min;
    high = *description->slider_max;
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
  double step = description && description->step ? *description->step : nice_step(high - low > 0 ? high - low : 1.0);
  if (integer) step = std::max(1.0, std::round(step));
  if (!(high > low)) high = low + step;  // a range of one value (far_layers with no layers): still a slider
  entry["slider_min"] = low;
  entry["slider_max"] = high;
  entry["step"] = step;
}

// Each entry after the object holding it and its siblings in the order first
// read: a depth-first walk of the document in which a branch comes where its
// first key was read (the camera is read last but its `accept` first).
Json in_tree_order(std::vector<Json> entries) {
  std::map<std::string, size_t> first_read;  // a pointer and every pointer above it → the first entry below it
  for (size_t i = 0; i < entries.size(); ++i)
    for (JsonPointer level(entries[i]["path"].get<std::string>()); !level.empty(); level.pop_back())
      first_read.emplace(level.to_string(), i);
  std::vector<std::pair<std::vector<size_t>, size_t>> order;
  for (size_t i = 0; i < entries.size(); ++i) {
    std::vector<size_t> branch;
    for (JsonPointer level(entries[i]["path"].get<std::string>()); !level.empty(); level.pop_back())
      branch.push_back(first_read.at(level.to_string()));
    std::reverse(branch.begin(), branch.end());
    order.emplace_back(std::move(branch), i);
  }
  std::sort(order.begin(), order.end());
  Json sorted = Json::array();
  for (const auto& [branch, i] : order) sorted.push_back(std::move(entries[i]));
  return sorted;
}

Json value_at(const Json& root, const JsonPointer& pointer) {
  try {
    if (root.contains(pointer)) return root.at(pointer);
  } catch (const Json::exception&) {
    // A path through a value of another kind: absent.
  }
  return nullptr;
}

// The schema entry of a key read, or nothing for what is not a value to edit
// (an array of objects, a key only accepted).
std::optional<Json> entry_for(const ReadKey& key, const Reading& reading, const Json& root) {
  const RecordedParameter& parameter = key.parameter;
  const ParameterSpec* description = description_of(key, reading);
  std::string type = type_of(key, description);
  if (type == "key" || type == "array") return std::nullopt;
  const Json value = value_at(root, parameter.pointer);
  if (type == "object" && !value.is_null() && !value.is_object()) type = "json";  // a transform given as a matrix

  const std::vector<std::string> tokens = tokens_of(parameter.pointer);
  std::vector<std::string> choices = parameter.choices;
  if (tokens.size() == 3 && tokens[0] == "styles" && tokens[2] == "look") {
    type = "choice";
    choices = look_names();
  } else if (tokens.size() == 3 && tokens[0] == "objects" && tokens[2] == "style") {
    type = "choice";  // "" is the default look
    choices = {""};
    choices.insert(choices.end(), reading.style_names.begin(), reading.style_names.end());
  }
  if (type == "choice" && choices.empty() && description) choices = description->choices;

  Json fallback = parameter.fallback;
  if (fallback.is_null() && description) fallback = description->fallback;
  // A colour is declared linear, exactly; shown as the page's "#rrggbb".
  if (type == "color" && fallback.is_array() && fallback.size() == 3)
    fallback = format_hex_color(Rgb(fallback[0].get<float>(), fallback[1].get<float>(), fallback[2].get<float>()));
  // A required choice is read with a fallback that is none of the choices (a layer's kind): it has no default.
  if (type == "choice" &&
      (!fallback.is_string() || std::find(choices.begin(), choices.end(), fallback.get<std::string>()) == choices.end()))
    fallback = nullptr;

  Json entry = Json::object();
  entry["path"] = parameter.pointer.to_string();
  entry["group"] = parameter.pointer.parent_pointer().to_string();
  entry["key"] = tokens.empty() ? std::string() : tokens.back();
  entry["type"] = type;
  entry["default"] = fallback;
  entry["value"] = value;
  RecordedParameter limited = parameter;  // a key only accepted has the declaration's limits
  if (!limited.min && description) limited.min = description->min;
  if (!limited.max && description) limited.max = description->max;
  if (limited.min) entry["min"] = *limited.min;
  if (limited.max) entry["max"] = *limited.max;
  if (type == "number" || type == "integer") add_slider(entry, limited, description, type == "integer");
  if (type == "choice") entry["choices"] = choices;
  entry["description"] = description ? description->description : std::string();
  entry["geometry"] = description && description->prepares;
  if (description && !description->units.empty()) entry["units"] = description->units;
  return entry;
}

// ---------------------------------------------------------------- kind switches
// A choice such as a style's look, a light's type or a layer's kind decides
// which other keys its object may hold: after look=watercolor a phong style's
// diffuse_color is an unknown key. For each choice in a present object the
// object is read alone with each choice (and its required keys), and when the
// keys read differ, the entry says which keys every choice accepts, so that
// the page replaces the object by those and the new choice.

// The keys read directly in the object at `block` (got or only accepted).
std::set<std::string> keys_read_in(const Reading& reading, const JsonPointer& block) {
  std::set<std::string> keys;
  for (const ReadKey& key : reading.keys)
    if (!key.parameter.pointer.empty() && key.parameter.pointer.parent_pointer() == block)
      keys.insert(key.parameter.pointer.back());
  return keys;
}

// The keys read in `block` when it holds only `minimal`, or nothing when that
// does not load. The rest of the document is kept (the readers need its
// objects) but not its animation, whose tracks may name keys of `block` that
// `minimal` leaves out. What a reader reads in an object depends on that
// object and where it is (`pattern`), not on the rest, so results are kept
// for every later schema (a schema is built after every edit).
std::optional<std::set<std::string>> keys_read_with(const JsonDocument& document, const JsonPointer& block,
                                                    const Json& minimal, const std::string& pattern) {
  static std::mutex mutex;
  static std::map<std::string, std::set<std::string>> cache;
  const std::string cache_key = pattern + " " + minimal.dump();
  {
    const std::lock_guard<std::mutex> lock(mutex);
    if (const auto found = cache.find(cache_key); found != cache.end()) return found->second;
  }
  JsonDocument alone(document);
  alone.root().erase("animation");
  alone.root()[block] = minimal;
  std::set<std::string> keys;
  try {
    keys = keys_read_in(read_document(alone), block);
  } catch (const Error&) {
    return std::nullopt;  // not cached: a failure may come from elsewhere (a mesh file that went away)
  } catch (const Json::exception&) {
    return std::nullopt;
  }
  const std::lock_guard<std::mutex> lock(mutex);
  if (cache.size() >= kMaxCachedKeySets) cache.clear();
  cache.emplace(cache_key, keys);
  return keys;
}

// Adds "switches_kind" and "common_keys" to the choice entries that switch their object's kind.
void mark_kind_switches(std::vector<Json>& entries, const Reading& reading, const JsonDocument& document) {
  std::map<std::string, std::vector<const Json*>> by_group;
  for (const Json& entry : entries) by_group[entry["group"].get<std::string>()].push_back(&entry);
  for (Json& entry : entries) {
    if (entry["type"] != "choice" || entry["choices"].size() < 2) continue;
    const std::string group = entry["group"];
    const JsonPointer block(group);
    const Json object = value_at(document.root(), block);
    if (!object.is_object()) continue;  // an absent object: setting the choice adds it with nothing stale
    // The object alone keeps its required keys (a style's look, a layer's kind, an object's mesh).
    Json minimal = Json::object();
    for (const Json* sibling : by_group[group]) {
      const std::string key = (*sibling)["key"];
      if (sibling != &entry && object.contains(key) && (*sibling)["default"].is_null() &&
          ((*sibling)["type"] == "choice" || (*sibling)["type"] == "string"))
        minimal[key] = object[key];
    }
    const std::string pattern = pattern_of(block, reading.looks) + "|" + entry["key"].get<std::string>();
    std::optional<std::set<std::string>> common;
    bool differ = false, known = true;
    for (const Json& choice : entry["choices"]) {
      minimal[entry["key"].get<std::string>()] = choice;
      const std::optional<std::set<std::string>> keys = keys_read_with(document, block, minimal, pattern);
      if (!keys) {
        known = false;
        break;
      }
      if (!common) {
        common = keys;
        continue;
      }
      differ = differ || *keys != *common;
      std::set<std::string> both;
      std::set_intersection(common->begin(), common->end(), keys->begin(), keys->end(), std::inserter(both, both.end()));
      *common = std::move(both);
    }
    if (!known || !differ) continue;
    entry["switches_kind"] = true;
    entry["common_keys"] = *common;
  }
}

// ---------------------------------------------------------------- animated keys
// A track writes its value into the document at the frame the preview shows,
// over whatever the key holds, so an edit of an animated key shows nothing.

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

}  // namespace

Json build_parameter_schema(const std::shared_ptr<JsonDocument>& document) {
  const Reading reading = read_expanded(*document);
  std::vector<Json> entries;
  std::vector<std::string> opaque;  // pointers of paint and raw-JSON entries: their insides are not listed
  for (const ReadKey& key : reading.keys) {
    const std::string path = key.parameter.pointer.to_string();
    if (std::any_of(opaque.begin(), opaque.end(),
                    [&](const std::string& outer) { return path.rfind(outer + "/", 0) == 0; }))
      continue;
    std::optional<Json> entry = entry_for(key, reading, document->root());
    if (!entry) continue;
    if ((*entry)["type"] == "paint" || (*entry)["type"] == "json") opaque.push_back(path);
    entries.push_back(std::move(*entry));
  }
  // An absent object with nothing listed inside (the scene's `paints`) would be an empty panel.
  std::set<std::string> holding;
  for (const Json& entry : entries) holding.insert(entry["group"].get<std::string>());
  std::erase_if(entries, [&](const Json& entry) {
    return entry["type"] == "object" && entry["value"].is_null() && !holding.count(entry["path"].get<std::string>());
  });
  mark_kind_switches(entries, reading, *document);
  mark_animated(entries, *document);
  return in_tree_order(std::move(entries));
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
