// Which style paints each object (docs/scene-format.md § Styles for imported objects):
//   1. an object's own "style" (objects[].style, import[].style), replaced by
//   2. the scene's "assign" entries that select it, in order, a later one winning:
//        {"objects": GLOB | [GLOB…], "material": GLOB | [GLOB…],
//         "style": NAME, "subdivision": N, "transform": TRANSFORM}
//      selects the objects whose name (and/or material name) matches a glob
//      (* any run, ? one character, [abc] a set, as in a shell) and gives them
//      the keys it has; "transform" is applied after the object's own;
//   3. the style named "default", for objects still without one;
//   4. otherwise the default look (phong).
// An entry that matches nothing, a style no object ends up with, and an
// object naming an unknown style are errors at their location with a suggestion.
#pragma once

#include "core/parameters.h"
#include "scene/scene_desc.h"

namespace limner {

// The style every object without one gets.
inline constexpr const char* kDefaultStyleName = "default";

// Applies `root`'s "assign" to scene.objects, then the default style, then
// checks every style reference and that every style is used. Needs
// scene.styles read. `read_transform` reads a "transform" key as the loader does.
void assign_styles(const Parameters& root, SceneDesc& scene, Mat4f (*read_transform)(const Parameters&));

// True when `name` matches the shell glob `pattern` (* ? [set]).
bool glob_matches(const std::string& pattern, const std::string& name);

}  // namespace limner
