// The scene argument and --set overrides shared by the commands that load a scene.
#pragma once

#include "scene/scene_desc.h"

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace limner::app {

struct SceneArguments {
  std::string scene;              // empty = the built-in demo
  std::vector<std::string> sets;  // --set KEY=VALUE, in order
};

void add_scene_arguments(CLI::App& command, SceneArguments& arguments);
// Loads the scene with `extra` overrides (from --size, --spp…) applied after --set.
SceneDesc load_scene(const SceneArguments& arguments, const std::vector<std::string>& extra = {});

}  // namespace limner::app
