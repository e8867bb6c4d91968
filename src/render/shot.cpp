#include "render/shot.h"

#include "scene/scene_loader.h"

namespace limner {

Shot::Shot(std::shared_ptr<const JsonDocument> base, std::vector<std::string> overrides, PreparationCache* cache)
    : base_(std::move(base)),
      overrides_(std::move(overrides)),
      cache_(cache),
      animation_(read_scene_animation(*base_, overrides_, cache_)) {}

std::vector<int> Shot::animation_frames() const {
  std::vector<int> frames;
  for (int frame = animation_.first_frame; frame <= animation_.last_frame; ++frame) frames.push_back(frame);
  return frames;
}

void Shot::fit_camera_over(const std::vector<int>& frames) { camera_ = fit_shot_camera(*base_, overrides_, frames, cache_); }

SceneDesc Shot::load_frame(int frame) const {
  SceneLoadOptions options;
  options.frame = double(frame);
  options.shot_camera = camera_;
  options.cache = cache_;
  return load_scene_document(std::make_shared<JsonDocument>(*base_), overrides_, options);
}

std::pair<std::unique_ptr<ShotFrame>, std::unique_ptr<ShotFrame>> Shot::neighbour_frames(
    int frame, const RenderSceneOptions& scene_options, RenderOptions& options) const {
  auto previous = std::make_unique<ShotFrame>(*this, frame - 1, scene_options);
  auto next = std::make_unique<ShotFrame>(*this, frame + 1, scene_options);
  options.previous_frame = &previous->render_scene;
  options.next_frame = &next->render_scene;
  return {std::move(previous), std::move(next)};
}

WriteOptions frame_write_options(const SceneDesc& scene, int frame) {
  WriteOptions options;
  options.background = scene.render.background;
  options.metadata["limner:scene"] = scene.source;
  options.metadata["limner:spp"] = std::to_string(scene.render.spp);
  options.metadata["limner:seed"] = std::to_string(scene.render.seed);
  options.metadata["limner:frame"] = std::to_string(frame);
  return options;
}

}  // namespace limner
