#include "app/scene_arguments.h"

#include "scene/scene_loader.h"

#include <iostream>

namespace limner::app {

void add_scene_arguments(CLI::App& command, SceneArguments& arguments) {
  command.add_option("scene", arguments.scene,
                     "Scene to load: limner JSON (.json), glTF 2.0 (.gltf/.glb), or a mesh file (.obj, .ply, .stl, .fbx…,\n"
                     "framed automatically with default lights). Omitted: the built-in demo scene.");
  command.add_option("--set", arguments.sets,
                     "Override a scene value by its dotted path, e.g. render.width=640,\n"
                     "objects.0.transform.rotate=[0,45,0], styles.wc.layers.0.paint=indian_red. Repeatable.")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
  command.add_option("--camera", arguments.camera,
                     "The camera: the name or index (0, 1, …) of one of the imported files' cameras, or auto for\n"
                     "the automatic framing (sets camera). Default: the scene's camera, else the first file camera,\n"
                     "else auto. `limner info` lists them; --set camera.KEY=… edits one key of the camera in use.")
      ->type_name("NAME|INDEX|auto");
  command.add_option("--animation", arguments.animation,
                     "Which animation of an imported glTF file plays: its name or index, or all (sets\n"
                     "animation.clip). Default: all of them when they move different nodes, else the first.")
      ->type_name("NAME|INDEX|all");
}

namespace {

// A choice as an override value: an index stays a number, anything else is a JSON string.
std::string choice_value(const std::string& text) {
  const bool index = !text.empty() && text.size() < 7 && text.find_first_not_of("0123456789") == std::string::npos;
  return index ? text : Json(text).dump();
}

}  // namespace

std::vector<std::string> scene_overrides(const SceneArguments& arguments) {
  std::vector<std::string> overrides;
  if (!arguments.camera.empty()) overrides.push_back("camera=" + choice_value(arguments.camera));
  if (!arguments.animation.empty()) overrides.push_back("animation.clip=" + choice_value(arguments.animation));
  overrides.insert(overrides.end(), arguments.sets.begin(), arguments.sets.end());
  return overrides;
}

void print_scene_warnings(const SceneDesc& scene, std::set<std::string>& printed) {
  for (const SceneWarning& warning : scene.warnings)
    if (printed.insert(warning.kind).second) std::cerr << "limner: warning: " << warning.message << "\n";
}

SceneDesc load_scene(const SceneArguments& arguments, const std::vector<std::string>& extra) {
  std::vector<std::string> overrides = scene_overrides(arguments);
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  if (arguments.scene.empty()) return load_demo_scene(overrides);
  return load_scene_file(arguments.scene, overrides);
}

}  // namespace limner::app
