#include "app/scene_arguments.h"

#include "scene/scene_loader.h"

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
}

SceneDesc load_scene(const SceneArguments& arguments, const std::vector<std::string>& extra) {
  std::vector<std::string> overrides = arguments.sets;
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  if (arguments.scene.empty()) return load_demo_scene(overrides);
  return load_scene_file(arguments.scene, overrides);
}

}  // namespace limner::app
