#include "render/render_scene.h"

#include "core/check.h"

#include "render/prepared_meshes.h"
#include "render/scene_extent.h"
#include "render/screen_dicing.h"

#include <tbb/parallel_for.h>

#include <algorithm>

namespace limner {

const Look* RenderScene::look_for(const ObjectDesc& object, const RenderSceneOptions& options) {
  const StyleDesc* style = object.style.empty() ? nullptr : scene_.find_style(object.style);
  if (!object.style.empty() && !style) throw_input_error(object.where, "unknown style '" + object.style + "'");
  std::string key;
  std::string look_name;
  const Parameters* params = nullptr;
  if (!options.look_override.empty() && (!style || style->look != options.look_override)) {
    key = "--look " + options.look_override;
    look_name = options.look_override;
  } else if (style) {
    key = "style " + style->name;
    look_name = style->look;
    params = &style->params;
  } else {
    key = "default phong";
    look_name = "phong";
  }
  auto found = looks_by_style_.find(key);
  if (found == looks_by_style_.end()) {
    LookContext context{&scene_, cache_};
    std::unique_ptr<Look> look;
    if (params) {
      look = create_look(look_name, *params, context, params->location());
    } else {
      // Default parameters: an empty object that reports nothing.
      auto empty = JsonDocument::from_json(Json::object(), key);
      look = create_look(look_name, Parameters(empty, JsonPointer()), context, SourceLocation{key});
    }
    found = looks_by_style_.emplace(key, std::move(look)).first;
    look_order_.push_back(found->second.get());
  }
  return found->second.get();
}

std::vector<int> RenderScene::subdivision_levels(const SceneDesc& scene, const RenderSceneOptions& options) {
  const int width = options.dicing_width > 0 ? options.dicing_width : scene.render.width;
  const int height = options.dicing_height > 0 ? options.dicing_height : scene.render.height;
  const Camera camera(scene.camera, width, height);
  std::vector<int> levels;
  for (const ObjectDesc& object : scene.objects) {
    // A deforming object is diced by its rest mesh, as it is painted (the same level every frame it keeps its size).
    const TriangleMesh* control = object.rest_mesh ? object.rest_mesh.get() : object.mesh.get();
    levels.push_back(control ? screen_subdivision_level(*control, object.transform, object.subdivision, camera,
                                                        scene.render.dicing_rate)
                             : object.subdivision);
  }
  return levels;
}

RenderScene::RenderScene(const SceneDesc& scene, const RenderSceneOptions& options)
    : scene_(scene),
      own_cache_(options.cache ? nullptr : std::make_unique<PreparationCache>()),
      cache_(options.cache ? options.cache : own_cache_.get()),
      camera_(scene.camera, scene.render.width, scene.render.height),
      levels_(subdivision_levels(scene, options)) {
  check_scene_extent(scene, camera_);  // before anything reaches Embree
  // Every style is turned into a look even if unused, so its typos are reported.
  for (const StyleDesc& style : scene.styles) {
    if (looks_by_style_.count("style " + style.name)) continue;
    LookContext context{&scene_, cache_};
    looks_by_style_.emplace("style " + style.name, create_look(style.look, style.params, context, style.params.location()));
  }

  objects_.resize(scene.objects.size());
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const ObjectDesc& object = scene.objects[i];
    RenderObject& target = objects_[i];
    target.prepared.index = int(i);
    target.prepared.desc = &object;
    target.object_to_world = object.transform;
    target.normal_to_world = object.transform.topLeftCorner<3, 3>().inverse().transpose();
    const Look* look = look_for(object, options);
    target.look = look;
    if (std::find(look_order_.begin(), look_order_.end(), look) == look_order_.end()) look_order_.push_back(look);
  }

  // One refined surface per distinct (mesh, level), subdivided once, in
  // parallel, from the cache: the next frame of an animation, or an edit,
  // reuses an unchanged mesh's. A deforming object's pose is new every frame
  // and never comes again: it is subdivided for this scene alone.
  struct Surface {
    std::shared_ptr<const TriangleMesh> control;
    int level = 0;
    SourceLocation where;
    bool pose = false;
    ContentKey key;
    std::shared_ptr<const RefinedSurface> refined;
  };
  std::map<std::pair<const TriangleMesh*, int>, Surface> surfaces;
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const ObjectDesc& object = scene.objects[i];
    for (const auto& mesh : {object.mesh, object.rest_mesh})
      if (mesh && !surfaces.count({mesh.get(), levels_[i]}))
        surfaces[{mesh.get(), levels_[i]}] = Surface{mesh, levels_[i], object.where, object.rest_mesh && object.rest_mesh != object.mesh && mesh == object.mesh};
  }
  std::vector<Surface*> to_refine;
  for (auto& entry : surfaces) to_refine.push_back(&entry.second);
  tbb::parallel_for(size_t(0), to_refine.size(), [&](size_t k) {
    Surface& s = *to_refine[k];
    if (s.pose) {
      s.refined = std::make_shared<const RefinedSurface>(s.control, s.level, s.where);
      s.refined->mesh();
      return;
    }
    s.key = refined_surface_key(*s.control, s.level);
    s.refined = prepared_refined_surface(*cache_, s.key, s.control, s.level, s.where);
  });

  device_ = shared_embree_device();
  embree_ = std::make_unique<EmbreeScene>(device_);
  std::map<const TriangleMesh*, unsigned> mesh_ids;
  Vec3f lower = Vec3f::Constant(std::numeric_limits<float>::infinity()), upper = -lower;
  for (RenderObject& target : objects_) {
    const ObjectDesc& object = *target.prepared.desc;
    const int level = levels_[size_t(target.prepared.index)];
    const Surface& traced = surfaces[{object.mesh.get(), level}];
    target.prepared.render_mesh = traced.refined->mesh();
    target.prepared.paint_surface = traced.refined;
    const Surface* rest = object.rest_mesh ? &surfaces[{object.rest_mesh.get(), level}] : nullptr;
    target.prepared.cache = cache_;
    target.prepared.paint_key = rest ? rest->key : traced.key;
    if (rest) {
      target.prepared.paint_surface = rest->refined;
      target.prepared.rest_render_mesh = target.prepared.paint_surface->mesh();
      LIMNER_CHECK(target.prepared.rest_render_mesh->triangles == target.prepared.render_mesh->triangles,
                   "object '" + object.name + "': its deformed mesh does not match its rest mesh");
    }
    const TriangleMesh* mesh = target.prepared.render_mesh.get();
    auto id = mesh_ids.find(mesh);
    // From the cache: an unchanged mesh is not built again for the next frame
    // or edit, and a deforming one refits the BVH of its previous pose.
    if (id == mesh_ids.end())
      id = mesh_ids.emplace(mesh, embree_->add_mesh(rest ? deforming_bvhs(*cache_, rest->key, *rest->refined->mesh())->take(*mesh)
                                                         : prepared_bvh(*cache_, traced.key, *mesh)))
               .first;
    embree_->add_instance(id->second, target.object_to_world);
    Vec3f object_lower, object_upper;
    world_bounds(*mesh, target.object_to_world, object_lower, object_upper);
    lower = lower.cwiseMin(object_lower);
    upper = upper.cwiseMax(object_upper);
  }
  embree_->commit();
  if (!objects_.empty()) scene_scale_ = std::max(1e-6f, 0.5f * (upper - lower).norm());

  // View-independent preparation per object (the watercolor look's curvature and textures).
  std::vector<Look*> mutable_looks;
  for (auto& entry : looks_by_style_) mutable_looks.push_back(entry.second.get());
  tbb::parallel_for(size_t(0), objects_.size(), [&](size_t i) {
    const Look* look = objects_[i].look;
    for (Look* candidate : mutable_looks)
      if (candidate == look) candidate->prepare(objects_[i].prepared);
  });
  // What the looks took from the surfaces is made; the refiners kept for them go.
  for (const Surface* surface : to_refine) surface->refined->release_refinement();
}

}  // namespace limner
