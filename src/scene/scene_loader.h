// Reads a scene: a limner JSON file, a glTF file, or a bare mesh file (framed
// automatically with default lights), applying `--set` overrides first so
// that every value, overridden or not, goes through the same checks.
// The format is documented in docs/scene-format.md.
#pragma once

#include "core/preparation_cache.h"
#include "scene/animation.h"
#include "scene/scene_desc.h"

#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace limner {

SceneDesc load_scene_file(const std::filesystem::path& file, const std::vector<std::string>& overrides = {});
// The built-in demo scene (what `limner render` with no scene renders).
SceneDesc load_demo_scene(const std::vector<std::string>& overrides = {});

struct SceneLoadOptions {
  // The frame of the animation to evaluate (tracks; glTF animation at frame/fps
  // seconds); absent, the first frame of the animation's range.
  std::optional<double> frame;
  // The automatic camera of the whole shot (fit_shot_camera), used instead of
  // one fitted to this frame alone when the scene uses the automatic camera.
  std::optional<CameraDesc> shot_camera;
  // Where imported glTF and mesh files are kept (kind "import", by the
  // file's path, size and modification time, so a changed file is imported
  // again): the renderer's cache, so each frame and each edit reuses them.
  // Null: imported for this load alone.
  PreparationCache* cache = nullptr;
};

// A document already parsed (tests, the preview server, each frame of a
// sequence). It is changed: overrides and the animation are written into it.
// Overrides of camera.KEY edit the camera in use, whichever it is (the
// scene's, a file's or the automatic one).
SceneDesc load_scene_document(std::shared_ptr<JsonDocument> document, const std::vector<std::string>& overrides,
                              const SceneLoadOptions& options);
SceneDesc load_scene_document(std::shared_ptr<JsonDocument> document, const std::vector<std::string>& overrides = {},
                              std::optional<double> frame = std::nullopt);

// The document a scene file stands for, before overrides: a JSON file as
// parsed; a glTF or mesh file wrapped in a scene that imports it. A sequence
// reads it once and loads each frame from a copy.
std::shared_ptr<JsonDocument> read_scene_document(const std::filesystem::path& file);
std::shared_ptr<JsonDocument> demo_scene_document();

// The animation of `document` with `overrides` applied (the document itself
// is not changed). A scene that gives no `frames` but imports animated glTF
// gets the frames its playing clips' keys span: round(t_min·fps) … round(t_max·fps).
Animation read_scene_animation(const JsonDocument& document, const std::vector<std::string>& overrides = {},
                               PreparationCache* cache = nullptr);

// The JSON text of the built-in demo scene.
const char* demo_scene_json();

// Points that decide the automatic framing, per object, gathered over every frame of a shot.
struct FramingPoints {
  std::vector<Vec3f> points;  // world space
  Vec3f lower = Vec3f::Constant(std::numeric_limits<float>::infinity());
  Vec3f upper = Vec3f::Constant(-std::numeric_limits<float>::infinity());
};
// Adds the objects' world-space vertices (a subsample of large meshes) to `into`, by object index.
void add_framing_points(const std::vector<ObjectDesc>& objects, std::vector<FramingPoints>& into);
// The automatic camera (docs/scene-format.md#the-automatic-camera): a
// perspective camera looking from 30° right of the front (+Z) and 20° above
// (50° for a subject less than a quarter as high as it is wide), placed so
// the objects fill 90% of the frame in the limiting direction, centred. A
// flat object (thinner than 2% of its size) more than 1.5× as large as the
// rest (a ground plane, a backdrop) does not count.
CameraDesc fit_camera(const std::vector<FramingPoints>& objects, float fov_degrees, float aspect);
// fit_camera over the objects of one frame.
CameraDesc frame_objects(const std::vector<ObjectDesc>& objects, float fov_degrees, float aspect);
// The automatic camera fitted once over every frame of `frames`, so a shot
// does not zoom as its objects move; absent when the scene's camera is not
// the automatic one.
std::optional<CameraDesc> fit_shot_camera(const JsonDocument& base, const std::vector<std::string>& overrides,
                                          const std::vector<int>& frames, PreparationCache* cache = nullptr);

// The lights used when a scene has none, relative to `camera`: a warm key
// light from the upper left of the view, a cool fill from the right and a
// soft ambient term, so any camera sees a lit subject.
std::vector<LightDesc> default_lights(const CameraDesc& camera);
std::vector<LightDesc> default_lights();  // for the default camera (at +Z looking down −Z)
// The same lights as a scene's "lights" array.
Json default_lights_json(const CameraDesc& camera);
Json default_lights_json();

}  // namespace limner
