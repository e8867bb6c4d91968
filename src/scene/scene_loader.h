// Reads a scene: a limner JSON file, a glTF file, or a bare mesh file (framed
// automatically with default lights), applying `--set` overrides first so
// that every value, overridden or not, goes through the same checks.
// The format is documented in docs/scene-format.md.
#pragma once

#include "scene/animation.h"
#include "scene/scene_desc.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace limner {

SceneDesc load_scene_file(const std::filesystem::path& file, const std::vector<std::string>& overrides = {});
// The built-in demo scene (what `limner render` with no scene renders).
SceneDesc load_demo_scene(const std::vector<std::string>& overrides = {});
// A document already parsed (tests, the preview server, each frame of a
// sequence). It is changed: overrides and the animation are written into it.
// `frame`: the frame of the animation to evaluate (tracks, glTF animation at
// (frame − 1) / fps seconds); absent, the first frame of the animation's range.
SceneDesc load_scene_document(std::shared_ptr<JsonDocument> document, const std::vector<std::string>& overrides = {},
                              std::optional<double> frame = std::nullopt);

// The document a scene file stands for, before overrides: a JSON file as
// parsed; a glTF or mesh file wrapped in a scene that imports it. A sequence
// reads it once and loads each frame from a copy.
std::shared_ptr<JsonDocument> read_scene_document(const std::filesystem::path& file);
std::shared_ptr<JsonDocument> demo_scene_document();

// The animation of `document` with `overrides` applied (the document itself
// is not changed). A scene that gives no `frames` but imports animated glTF
// gets the range [first, first + round(duration × fps)].
Animation read_scene_animation(const JsonDocument& document, const std::vector<std::string>& overrides = {});

// The JSON text of the built-in demo scene.
const char* demo_scene_json();

// A camera that frames the bounds of every object, looking from the front-right and above.
CameraDesc frame_objects(const std::vector<ObjectDesc>& objects, float fov_degrees, float aspect);
// The lights used when a scene has none: a warm key light from the upper left and a soft ambient.
std::vector<LightDesc> default_lights();
// The same lights as a scene's "lights" array.
Json default_lights_json();

}  // namespace limner
