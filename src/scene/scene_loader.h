// Reads a scene: a limner JSON file, a glTF file, or a bare mesh file (framed
// automatically with default lights), applying `--set` overrides first so
// that every value, overridden or not, goes through the same checks.
// The format is documented in docs/scene-format.md.
#pragma once

#include "scene/scene_desc.h"

#include <filesystem>
#include <string>
#include <vector>

namespace limner {

SceneDesc load_scene_file(const std::filesystem::path& file, const std::vector<std::string>& overrides = {});
// The built-in demo scene (what `limner render` with no scene renders).
SceneDesc load_demo_scene(const std::vector<std::string>& overrides = {});
// A document already parsed (tests, the preview server).
SceneDesc load_scene_document(std::shared_ptr<JsonDocument> document, const std::vector<std::string>& overrides = {});

// The JSON text of the built-in demo scene.
const char* demo_scene_json();

// A camera that frames the bounds of every object, looking from the front-right and above.
CameraDesc frame_objects(const std::vector<ObjectDesc>& objects, float fov_degrees, float aspect);
// The lights used when a scene has none: a warm key light from the upper left and a soft ambient.
std::vector<LightDesc> default_lights();

}  // namespace limner
