// A shot: a scene document, the overrides it is rendered with and the frames
// it spans, loaded frame by frame as `limner render` and the Python module
// load it. Each frame is read from a copy of the document with the animation
// evaluated at that frame; the automatic camera is fitted once over every
// frame of the shot, so it does not zoom as the objects move.
#pragma once

#include "io/image_writer.h"
#include "render/render_scene.h"
#include "render/renderer.h"
#include "scene/animation.h"
#include "scene/scene_desc.h"

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace limner {

struct ShotFrame;

class Shot {
 public:
  // Reads the animation with `overrides` applied (BadInput at its location).
  // Imported files are kept in `cache` (the renderer's) when it is not null.
  Shot(std::shared_ptr<const JsonDocument> base, std::vector<std::string> overrides, PreparationCache* cache = nullptr);

  const JsonDocument& base() const { return *base_; }
  const std::vector<std::string>& overrides() const { return overrides_; }
  const Animation& animation() const { return animation_; }
  // The animation's frames, first to last.
  std::vector<int> animation_frames() const;

  // Fits the automatic camera over every frame of `frames` (fit_shot_camera);
  // a farm task calls it with the whole --frames list before taking its chunk.
  void fit_camera_over(const std::vector<int>& frames);
  // The scene at `frame` (BadInput at the value's location for a bad one).
  SceneDesc load_frame(int frame) const;
  // For the `motion` AOV: the scene at the frames before and after `frame`,
  // built, and named in `options` (previous_frame, next_frame).
  std::pair<std::unique_ptr<ShotFrame>, std::unique_ptr<ShotFrame>> neighbour_frames(
      int frame, const RenderSceneOptions& scene_options, RenderOptions& options) const;

 private:
  std::shared_ptr<const JsonDocument> base_;
  std::vector<std::string> overrides_;
  PreparationCache* cache_ = nullptr;
  Animation animation_;
  std::optional<CameraDesc> camera_;
};

// A frame of a shot loaded and built: its description and the render scene
// on it (which keeps a reference to the description).
struct ShotFrame {
  SceneDesc desc;
  RenderScene render_scene;
  ShotFrame(const Shot& shot, int frame, const RenderSceneOptions& options)
      : desc(shot.load_frame(frame)), render_scene(desc, options) {}
};

// What every image file of a frame carries: the scene's background under
// transparency, and its scene, samples, seed and frame as metadata.
WriteOptions frame_write_options(const SceneDesc& scene, int frame);

}  // namespace limner
