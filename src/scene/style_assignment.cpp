// Style assignment by object name, material name and glob; see style_assignment.h.
#include "scene/style_assignment.h"

#include "scene/scene_parameters.h"

#include <fnmatch.h>

#include <algorithm>
#include <set>

namespace limner {

bool glob_matches(const std::string& pattern, const std::string& name) {
  return fnmatch(pattern.c_str(), name.c_str(), 0) == 0;
}

namespace {

// A selector's globs: one string or an array of strings.
std::vector<std::string> read_globs(const Parameters& entry, const std::string& key) {
  const Json& value = entry.get_json(key);
  std::vector<std::string> globs;
  if (value.is_string()) globs.push_back(value.get<std::string>());
  else if (value.is_array() && !value.empty() && std::all_of(value.begin(), value.end(), [](const Json& v) { return v.is_string(); }))
    for (const Json& v : value) globs.push_back(v.get<std::string>());
  else
    entry.fail(key, key + " must be a name or glob (\"Helmet*\"), or an array of them");
  return globs;
}

bool any_matches(const std::vector<std::string>& globs, const std::string& name) {
  return std::any_of(globs.begin(), globs.end(), [&](const std::string& glob) { return glob_matches(glob, name); });
}

std::string listed(const std::vector<std::string>& names) {
  std::string text;
  const size_t shown = std::min<size_t>(names.size(), 12);
  for (size_t i = 0; i < shown; ++i) text += (i ? ", '" : "'") + names[i] + "'";
  if (names.size() > shown) text += ", … (" + std::to_string(names.size()) + " in all)";
  return text;
}

// A name, or for a glob such as "Helmt*" a glob ("Helmet*"), close to `glob`.
std::string suggestion_for(const std::string& glob, const std::vector<std::string>& names) {
  const std::string exact = closest_match(glob, names);
  if (!exact.empty() || glob.find_first_of("*?[") == std::string::npos) return exact;
  // The glob's literal start against the names' starts of that length.
  const std::string start = glob.substr(0, glob.find_first_of("*?["));
  if (start.empty()) return "";
  std::vector<std::string> starts;
  for (const std::string& name : names)
    for (size_t length : {start.size() + 1, start.size()})  // longer first: "Helmt" → "Helmet", not "Helme"
      if (name.size() >= length) starts.push_back(name.substr(0, length));
  const std::string close = closest_match(start, starts);
  return close.empty() ? "" : close + glob.substr(start.size());
}

[[noreturn]] void fail_unmatched(const Parameters& entry, const std::string& key, const std::vector<std::string>& globs,
                                 const std::vector<std::string>& names, const char* what) {
  std::string message = std::string("assign: no ") + what + " matches " + listed(globs);
  const std::string suggestion = suggestion_for(globs.front(), names);
  if (!suggestion.empty()) message += " — did you mean '" + suggestion + "'?";
  message += names.empty() ? std::string(" (the scene has no ") + what + " names)"
                           : std::string(" (") + what + "s: " + listed(names) + ")";
  entry.fail(key, message);
}

}  // namespace

void assign_styles(const Parameters& root, SceneDesc& scene, Mat4f (*read_transform)(const Parameters&)) {
  std::vector<std::string> object_names, material_names;
  for (const ObjectDesc& object : scene.objects) {
    object_names.push_back(object.name);
    if (object.material && std::find(material_names.begin(), material_names.end(), object.material->name) == material_names.end())
      material_names.push_back(object.material->name);
  }
  std::set<std::string> named_by_assign;
  root.accept("assign");
  if (root.has("assign")) {
    for (const Parameters& entry : root.child_array("assign")) {
      entry.accept("objects");
      entry.accept("material");
      if (!entry.has("objects") && !entry.has("material"))
        throw_input_error(entry.location(), "an assign entry needs \"objects\" (object names or globs) or \"material\" "
                                            "(material names or globs) to say which objects it is for");
      const std::vector<std::string> object_globs = entry.has("objects") ? read_globs(entry, "objects") : std::vector<std::string>{};
      const std::vector<std::string> material_globs = entry.has("material") ? read_globs(entry, "material") : std::vector<std::string>{};
      const std::string style = read_string(entry, assign_parameter_table()["style"]);
      const bool has_subdivision = entry.has("subdivision");
      const int subdivision = read_int(entry, assign_parameter_table()["subdivision"]);
      const bool has_transform = entry.has("transform");
      const Mat4f transform = read_transform(entry);
      entry.finish();
      if (!entry.has("style") && !has_subdivision && !has_transform)
        throw_input_error(entry.location(), "this assign entry sets nothing: give it \"style\", \"subdivision\" or \"transform\"");
      if (!style.empty()) {
        if (!scene.find_style(style)) {
          std::vector<std::string> names;
          for (const StyleDesc& s : scene.styles) names.push_back(s.name);
          std::string message = "unknown style '" + style + "'";
          const std::string suggestion = closest_match(style, names);
          if (!suggestion.empty()) message += " — did you mean '" + suggestion + "'?";
          entry.fail("style", message);
        }
        named_by_assign.insert(style);
      }
      bool object_matched = object_globs.empty(), material_matched = material_globs.empty();
      size_t matched = 0;
      for (ObjectDesc& object : scene.objects) {
        const bool by_name = object_globs.empty() || any_matches(object_globs, object.name);
        const bool by_material = material_globs.empty() || (object.material && any_matches(material_globs, object.material->name));
        object_matched = object_matched || (!object_globs.empty() && by_name);
        material_matched = material_matched || (!material_globs.empty() && by_material);
        if (!by_name || !by_material) continue;
        ++matched;
        if (!style.empty()) object.style = style;
        if (has_subdivision) object.subdivision = subdivision;
        if (has_transform) object.transform = transform * object.transform;
      }
      if (!object_matched) fail_unmatched(entry, "objects", object_globs, object_names, "object");
      if (!material_matched) fail_unmatched(entry, "material", material_globs, material_names, "material");
      if (matched == 0)
        throw_input_error(entry.location(), "assign: no object has both a name matching " + listed(object_globs) +
                                                " and a material matching " + listed(material_globs));
    }
  }

  const StyleDesc* fallback = scene.find_style(kDefaultStyleName);
  std::vector<std::string> style_names;
  for (const StyleDesc& style : scene.styles) style_names.push_back(style.name);
  std::set<std::string> used;
  for (ObjectDesc& object : scene.objects) {
    if (object.style.empty() && fallback) object.style = fallback->name;
    if (object.style.empty()) continue;
    if (!scene.find_style(object.style)) {
      std::string message = "unknown style '" + object.style + "'";
      const std::string suggestion = closest_match(object.style, style_names);
      if (!suggestion.empty()) message += " — did you mean '" + suggestion + "'?";
      throw_input_error(object.where, message);
    }
    used.insert(object.style);
  }
  for (const StyleDesc& style : scene.styles) {
    if (used.count(style.name)) continue;
    std::string message = "style '" + style.name + "' paints no object";
    if (named_by_assign.count(style.name))
      message += ": every object its assign entries select is given another style by a later entry";
    else
      message += ": name it in an object's \"style\", in an \"assign\" entry ({\"objects\": \"*\", \"style\": \"" +
                 style.name + "\"}), or call it \"default\" to paint every object without a style";
    throw_input_error(style.params.location(), message);
  }
}

}  // namespace limner
