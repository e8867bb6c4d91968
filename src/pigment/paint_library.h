// The paints a scene can name: Curtis' built-ins plus the scene's own `paints`.
//
// A paint value, wherever a paint is expected, is one of
//   "indian_red"                                   a scene paint or built-in paint, by name
//   {"K": [r, g, b], "S": [r, g, b]}               absorption and scattering per unit thickness,
//                                                  non-negative and finite (K = S = 0 in a channel
//                                                  is a clear medium there: R = 0, T = 1)
//   {"over_white": colour, "over_black": colour}   the colour of a unit-thickness layer over white
//                                                  and over black paper ("#rrggbb" sRGB or linear
//                                                  [r, g, b]), with 0 < over_black < over_white < 1
//                                                  per linear channel (Curtis et al. 1997 §5)
// Either object form may add "granulation": 0…1 (default 0), how much the
// pigment settles in the paper's grain (pigment/paint.h).
// Mixing the two object forms, leaving out half of one, or any other key is an error.
//
// Scene paints (the top-level `paints` object, a map from name to paint value)
// are read in file order; a name inside one refers to a built-in or to a scene
// paint defined before it. A scene paint may take a built-in's name: it then
// shadows the built-in everywhere in that scene.
#pragma once

#include "core/json_document.h"
#include "core/parameters.h"
#include "pigment/paint.h"

#include <string>
#include <vector>

namespace limner {

class PaintLibrary {
 public:
  // The built-in paints only.
  PaintLibrary();

  // Adds each key of a scene's `paints` object; errors name the offending value.
  void add_scene_paints(const Parameters& paints);

  // A paint value (see above). `where` locates it for errors; `name_hint`
  // names a paint given as an object (a named paint keeps its own name).
  Paint resolve(const Json& value, const SourceLocation& where, const std::string& name_hint) const;
  // The paint value at `owner[key]`, with that value's location; an object
  // paint is named by its JSON path (e.g. styles.wc.layers[1].paint).
  Paint resolve(const Parameters& owner, const std::string& key) const;

  // Built-in names in Curtis' order, then scene paints in file order (a name
  // shadowing a built-in is listed once, at the built-in's place).
  std::vector<std::string> names() const;

  // nullptr when no paint has that name; scene paints first.
  const Paint* find(const std::string& name) const;

 private:
  Paint resolve_named(const Parameters& owner, const std::string& key, const std::string& name) const;
  const Paint& lookup(const std::string& name, const SourceLocation& where) const;

  std::vector<Paint> scene_paints_;
};

}  // namespace limner
