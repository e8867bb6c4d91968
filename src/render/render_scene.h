// A scene made ready to trace: render meshes (subdivided as asked), one
// Embree instance per object, a look per style, the camera for the image size.
#pragma once

#include "core/preparation_cache.h"
#include "look/look.h"
#include "render/camera.h"
#include "render/embree_scene.h"
#include "scene/scene_desc.h"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace limner {

struct RenderObject {
  PreparedObject prepared;
  Mat4f object_to_world = Mat4f::Identity();
  Mat3f normal_to_world = Mat3f::Identity();  // inverse transpose of the linear part
  const Look* look = nullptr;
};

struct RenderSceneOptions {
  // Non-empty: every object is rendered with this look (default parameters,
  // or those of a style of that look when the object's style has it).
  std::string look_override;
  // The picture size each object's subdivision is chosen for, by
  // render.dicing_rate (render/screen_dicing.h); 0: the scene's render size.
  // A preview renders smaller pictures than the scene's and dices for them.
  int dicing_width = 0, dicing_height = 0;
  // Where the preparation (subdivisions, BVHs, the looks' surfaces, media
  // noise, brushes) is found and kept: the caller's, so its next render
  // reuses it (core/preparation_cache.h). Null: the scene makes its own,
  // which goes with it.
  PreparationCache* cache = nullptr;
};

class RenderScene {
 public:
  // The subdivision level each object of `scene` is traced and painted at:
  // its own level, lowered by screen size (render.dicing_rate) for the
  // picture size `options` dices for.
  static std::vector<int> subdivision_levels(const SceneDesc& scene, const RenderSceneOptions& options = {});

  // Builds everything; throws BadInput for scene errors (unknown style, bad
  // look parameters) and RenderFailure for Embree failures.
  RenderScene(const SceneDesc& scene, const RenderSceneOptions& options = {});

  const SceneDesc& desc() const { return scene_; }
  const Camera& camera() const { return camera_; }
  const std::vector<RenderObject>& objects() const { return objects_; }
  // Per object: the level it is subdivided at (subdivision_levels).
  const std::vector<int>& levels() const { return levels_; }
  const EmbreeScene& embree() const { return *embree_; }
  // Distinct looks in use, in a fixed order (the order objects first use them).
  const std::vector<const Look*>& looks() const { return look_order_; }
  // A length scale of the scene (bounding-sphere radius), for ray offsets.
  float scene_scale() const { return scene_scale_; }
  // The preparation cache it was built with (its own if none was given).
  PreparationCache& cache() const { return *cache_; }

 private:
  const Look* look_for(const ObjectDesc& object, const RenderSceneOptions& options);

  const SceneDesc& scene_;
  std::unique_ptr<PreparationCache> own_cache_;
  PreparationCache* cache_ = nullptr;
  Camera camera_;
  std::vector<RenderObject> objects_;
  std::vector<int> levels_;
  std::shared_ptr<EmbreeDevice> device_;
  std::unique_ptr<EmbreeScene> embree_;
  std::map<std::string, std::unique_ptr<Look>> looks_by_style_;
  std::vector<const Look*> look_order_;
  float scene_scale_ = 1.0f;
};

}  // namespace limner
