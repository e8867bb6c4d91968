// The look interface: a look turns a shading point and the light reaching it
// into a stack of paint layers (DESIGN.md §1). `phong`, `watercolor` and
// `painterly` implement it; the renderer composites the stack over the paper.
#pragma once

#include "core/check.h"
#include "core/parameters.h"
#include "core/preparation_cache.h"
#include "geometry/refined_surface.h"
#include "look/aov_slots.h"
#include "look/layer_effects.h"
#include "look/layer_stack.h"
#include "look/shading_point.h"
#include "scene/scene_desc.h"

#include <memory>
#include <span>
#include <string>
#include <vector>

namespace limner {

struct ShadeResult {
  LayerStack stack;

  // The look's AOVs (look/aov_slots.h): where this render wants each slot
  // (null: none) and their values, zero until shade() writes them. The
  // renderer sets both before every shade (begin_aovs).
  const AovRequest* aovs = nullptr;
  std::vector<float> aov_values;

  void begin_aovs(const AovRequest* request) {
    aovs = request;
    aov_values.assign(request ? size_t(request->size()) : 0, 0.0f);
  }
  // Whether this render wants `slot` (a look may skip computing what nobody asked for).
  bool wants(AovSlot slot) const { return aovs && aovs->offset(slot) >= 0; }
  void write(AovSlot slot, float value) {
    if (float* target = target_of(slot, 1)) target[0] = value;
  }
  void write(AovSlot slot, const Vec2f& value) { write_components(slot, value.data(), 2); }
  void write(AovSlot slot, const Vec3f& value) { write_components(slot, value.data(), 3); }
  void write(AovSlot slot, const Rgb& value) { write_components(slot, value.data(), 3); }
  // What was written to component `k` of `slot` (0 when it was not wanted).
  float value(AovSlot slot, int k = 0) const {
    const int offset = aovs ? aovs->offset(slot) : -1;
    return offset >= 0 ? aov_values[size_t(offset + k)] : 0.0f;
  }

 private:
  float* target_of(AovSlot slot, int components) {
    LIMNER_DCHECK(slot.components == components, "an AOV written with the wrong number of components");
    (void)components;
    const int offset = aovs ? aovs->offset(slot) : -1;
    return offset >= 0 ? &aov_values[size_t(offset)] : nullptr;
  }
  void write_components(AovSlot slot, const float* value, int components) {
    if (float* target = target_of(slot, components))
      for (int k = 0; k < components; ++k) target[k] = value[k];
  }
};

// One object as the renderer prepared it: its description and the mesh that
// is actually traced (after subdivision), in object space.
struct PreparedObject {
  int index = 0;
  const ObjectDesc* desc = nullptr;
  std::shared_ptr<const TriangleMesh> render_mesh;
  // For a deforming object (ObjectDesc::rest_mesh), its rest mesh subdivided
  // alike: the same triangles and vertex order as render_mesh, where the
  // looks' object-space paint is laid. Null for a rigid object.
  std::shared_ptr<const TriangleMesh> rest_render_mesh;
  // The refined surface whose mesh is rest_render_mesh if set, else
  // render_mesh (the one the paint is laid on), shared with the renderer;
  // null for an object made without one (then a look refines render_mesh as given).
  std::shared_ptr<const RefinedSurface> paint_surface;
  // Where the looks find and keep what they prepare for it (the render's
  // cache, core/preparation_cache.h), and the content key of paint_surface
  // there; null: prepared for this object alone.
  PreparationCache* cache = nullptr;
  ContentKey paint_key;
  // The mesh the paint is laid on: the rest mesh of a deforming object, else the traced one.
  const TriangleMesh& paint_mesh() const { return rest_render_mesh ? *rest_render_mesh : *render_mesh; }
};

class Look {
 public:
  virtual ~Look() = default;
  virtual std::string name() const = 0;

  // The AOVs shade() can write, each through its slot (look/aov_slots.h).
  virtual std::vector<AovChannel> aov_channels() const { return {}; }

  // What each layer of the stacks shade() makes is, bottom first (for the
  // preview's layer breakdown: RenderOptions::solo_layer indexes this list).
  virtual std::vector<std::string> layer_names() const = 0;

  // The stages shade() runs, in order, each a named step with its own input
  // (the shading point and what the stages before it left) and output (its
  // part of the layer stack and the AOVs): the steps of the look's paper.
  // Its docs page lists them (LookStages.*; docs/architecture.md, "Where a
  // new shading stage goes").
  virtual std::vector<std::string> stage_names() const = 0;

  // The layers whose pigment thickness the image-space media passes work on
  // (media/), in the order of the look's layerN.thickness AOVs; empty for a
  // look that has none or whose effects are off.
  virtual std::vector<MediaLayer> media_layers() const { return {}; }

  // View-independent work for one object (curvature, textures…); called once
  // per object before any shade() and may run concurrently for different objects.
  virtual void prepare(const PreparedObject& object) { (void)object; }

  // How far from its objects' visible silhouette lines, in pixels, shade()
  // needs to know the distance to them (ShadingPoint::silhouette_pixels);
  // 0: never (the renderer then finds no silhouettes for it).
  virtual float silhouette_reach_pixels() const { return 0.0f; }

  // Must be thread-safe and deterministic.
  virtual void shade(const ShadingPoint& point, std::span<const LightSample> lights,
                     ShadeResult& result) const = 0;
};

// Everything a look factory may need besides its own parameters.
struct LookContext {
  const SceneDesc* scene = nullptr;
  PreparationCache* cache = nullptr;  // where brush images are kept; null: read for this look alone
};

// Creates the look named `look` from its style parameters; calls
// params.finish() so unknown keys are reported. An unknown look name is an
// error at `where` listing the known ones.
std::unique_ptr<Look> create_look(const std::string& look, const Parameters& params,
                                  const LookContext& context, const SourceLocation& where);

// The names create_look accepts.
std::vector<std::string> look_names();

}  // namespace limner
