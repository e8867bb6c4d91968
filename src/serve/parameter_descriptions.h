// What the preview's panels say about each parameter the renderer reads: a
// one-line description, a slider range where the reader's hard range is open
// or too wide, a type where the reader reads raw JSON, and whether changing
// it re-runs view-independent preparation ("geometry"). The keys, types,
// defaults and hard limits themselves come from the reader (core/
// parameter_recorder.h); the words come from docs/scene-format.md,
// docs/watercolor.md, docs/painterly.md and docs/animation.md.
//
// A parameter is looked up by its pattern: its JSON path with dots, array
// indices as "[]" and a scene paint's name as "*" — "render.spp",
// "lights[].intensity", "objects[].transform.rotate", "paints.*",
// "animation.tracks[].path" — and, inside a style, the style's look and a
// colon first: "watercolor:layers[].texture.noise_scale", "painterly:strokes.size".
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace limner {

struct ParameterDescription {
  std::string description;
  // The slider's range and step; absent: derived from the hard limits.
  std::optional<double> slider_min, slider_max, step;
  // For a key the reader reads as raw JSON or only accepts ("paint", a
  // brush list, a number-or-vector): the type to show and, as JSON text, its
  // default when the reader has none to record. Empty: as the reader says.
  std::string type;
  std::string fallback;
  std::vector<std::string> choices;  // for a type "choice" given here
  bool geometry = false;             // keys a cache of view-independent preparation
};

// nullptr for a pattern the table does not know.
const ParameterDescription* find_parameter_description(std::string_view pattern);

// Every pattern in the table, sorted.
std::vector<std::string> parameter_description_patterns();

}  // namespace limner
