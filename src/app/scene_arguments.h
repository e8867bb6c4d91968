// The scene argument and --set overrides shared by the commands that load a scene.
#pragma once

#include "scene/scene_desc.h"

#include <CLI/CLI.hpp>

#include <set>
#include <string>
#include <vector>

namespace limner::app {

struct SceneArguments {
  std::string scene;              // empty = the built-in demo
  std::vector<std::string> sets;  // --set KEY=VALUE, in order
  std::string camera;             // --camera NAME|INDEX|auto (empty: the scene's choice)
  std::string animation;          // --animation NAME|INDEX|all (empty: the scene's choice)
};

void add_scene_arguments(CLI::App& command, SceneArguments& arguments);
// --camera and --animation as the overrides they stand for (camera=…, animation.clip=…), then --set.
std::vector<std::string> scene_overrides(const SceneArguments& arguments);
// Loads the scene with `extra` overrides (from --size, --spp…) applied after --set.
SceneDesc load_scene(const SceneArguments& arguments, const std::vector<std::string>& extra = {});

// Prints each of the scene's warnings whose kind is not in `printed` yet to
// stderr ("limner: warning: …") and adds its kind, so a sequence says each once.
void print_scene_warnings(const SceneDesc& scene, std::set<std::string>& printed);

}  // namespace limner::app
