#include "pigment/paint_library.h"

#include "pigment/builtin_paints.h"

#include <cmath>
#include <sstream>

namespace limner {

namespace {

const char* const kChannelNames[3] = {"R", "G", "B"};

// K or S: three non-negative finite numbers.
Rgb read_coefficients(const Parameters& object, const std::string& key) {
  const Vec3f value = object.get_vec3(key, Vec3f::Zero());
  for (int channel = 0; channel < 3; ++channel) {
    if (!std::isfinite(value[channel]) || value[channel] < 0.0f) {
      std::ostringstream text;
      text << key << " must be three non-negative finite numbers; channel " << kChannelNames[channel] << " is "
           << value[channel];
      object.fail(key, text.str());
    }
  }
  return value.array();
}

Paint paint_from_object(const Parameters& object, const std::string& name) {
  // Unknown keys first, so that a typo ("k", "over_whte") gets its suggestion
  // rather than a complaint that a form is incomplete.
  for (const char* key : {"K", "S", "over_white", "over_black"}) object.accept(key);
  const float granulation = object.get_float("granulation", 0.0f, 0.0f, 1.0f);
  object.finish();

  const bool coefficients = object.has("K") || object.has("S");
  const bool appearance = object.has("over_white") || object.has("over_black");
  const std::string label = "paint '" + name + "'";
  if (coefficients && appearance) {
    throw_input_error(object.location(), label + " mixes the two forms of a paint: give either K and S, or "
                                                 "over_white and over_black");
  }
  if (!coefficients && !appearance) {
    throw_input_error(object.location(), label + " needs K and S, or over_white and over_black");
  }
  if (coefficients) {
    if (!object.has("K") || !object.has("S")) {
      throw_input_error(object.location(), label + " gives " + (object.has("K") ? "K but not S" : "S but not K"));
    }
    return Paint{name, read_coefficients(object, "K"), read_coefficients(object, "S"), granulation};
  }
  if (!object.has("over_white") || !object.has("over_black")) {
    throw_input_error(object.location(), label + " gives " +
                                             (object.has("over_white") ? "over_white but not over_black"
                                                                       : "over_black but not over_white"));
  }
  const Rgb over_white = object.get_color("over_white", Rgb::Zero());
  const Rgb over_black = object.get_color("over_black", Rgb::Zero());
  Paint paint = paint_from_appearance(name, over_white, over_black, object.location());
  paint.granulation = granulation;
  return paint;
}

const char* const kPaintForms =
    "a paint is a name, an object {\"K\": [r, g, b], \"S\": [r, g, b]}, or an object "
    "{\"over_white\": colour, \"over_black\": colour}";

}  // namespace

PaintLibrary::PaintLibrary() = default;

void PaintLibrary::add_scene_paints(const Parameters& paints) {
  for (const std::string& key : paints.keys()) {
    Paint paint = resolve_named(paints, key, key);
    paint.name = key;  // an alias ("warm": "indian_red") is known by its own name
    bool replaced = false;
    for (Paint& existing : scene_paints_) {
      if (existing.name == key) {
        existing = paint;
        replaced = true;
      }
    }
    if (!replaced) scene_paints_.push_back(std::move(paint));
  }
  paints.finish();
}

Paint PaintLibrary::resolve(const Json& value, const SourceLocation& where, const std::string& name_hint) const {
  if (value.is_string()) return lookup(value.get<std::string>(), where);
  if (!value.is_object()) throw_input_error(where, kPaintForms);
  // A free-standing value has no document of its own: read it through a
  // temporary one and report errors at `where`, extended by the inner path.
  const auto document = JsonDocument::from_json(value, where.file);
  try {
    return paint_from_object(Parameters(document, JsonPointer()), name_hint);
  } catch (const Error& error) {
    SourceLocation inner = where;
    const std::string& suffix = error.where().path;
    if (!suffix.empty()) inner.path = inner.path.empty() ? suffix : inner.path + "." + suffix;
    throw Error(error.kind(), inner, error.message());
  }
}

Paint PaintLibrary::resolve(const Parameters& owner, const std::string& key) const {
  const std::string path = owner.location(key).path;
  return resolve_named(owner, key, path.empty() ? key : path);
}

Paint PaintLibrary::resolve_named(const Parameters& owner, const std::string& key, const std::string& name) const {
  const Json& value = owner.get_json(key);
  if (value.is_string()) return lookup(value.get<std::string>(), owner.location(key));
  if (value.is_object()) return paint_from_object(owner.child(key), name);
  owner.fail(key, kPaintForms);
}

std::vector<std::string> PaintLibrary::names() const {
  std::vector<std::string> result;
  for (const Paint& paint : builtin_paints()) result.push_back(paint.name);
  for (const Paint& paint : scene_paints_) {
    if (!find_builtin_paint(paint.name)) result.push_back(paint.name);
  }
  return result;
}

const Paint* PaintLibrary::find(const std::string& name) const {
  for (const Paint& paint : scene_paints_) {
    if (paint.name == name) return &paint;
  }
  return find_builtin_paint(name);
}

const Paint& PaintLibrary::lookup(const std::string& name, const SourceLocation& where) const {
  if (const Paint* paint = find(name)) return *paint;
  const std::vector<std::string> known = names();
  std::string message = "unknown paint '" + name + "'";
  const std::string suggestion = closest_match(name, known);
  if (!suggestion.empty()) message += "; did you mean '" + suggestion + "'?";
  message += " Known paints:";
  for (size_t i = 0; i < known.size(); ++i) message += (i == 0 ? " " : ", ") + known[i];
  throw_input_error(where, message);
}

}  // namespace limner
