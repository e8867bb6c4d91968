// The look interface: a look turns a shading point and the light reaching it
// into a stack of paint layers (DESIGN.md §1). `phong`, `watercolor` and
// `painterly` implement it; the renderer composites the stack over the paper.
#pragma once

#include "core/parameters.h"
#include "geometry/refined_surface.h"
#include "look/layer_effects.h"
#include "look/layer_stack.h"
#include "look/shading_point.h"
#include "scene/scene_desc.h"

#include <memory>
#include <span>
#include <string>
#include <vector>

namespace limner {

// An AOV a look can write. A scalar is channel `name`; a vector has
// components name.X/.Y/.Z; a colour name.R/.G/.B; a 2-vector name.U/.V.
struct AovChannel {
  enum class Kind { Scalar, Vector, Color, UV };
  std::string name;
  Kind kind = Kind::Scalar;

  int components() const;
  std::vector<std::string> channel_names() const;
};

struct ShadeResult {
  LayerStack stack;
  // The look's AOV values, laid out in the order of aov_channels(), each
  // channel's components consecutive. Sized by the renderer.
  std::vector<float> aov;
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
  // The mesh the paint is laid on: the rest mesh of a deforming object, else the traced one.
  const TriangleMesh& paint_mesh() const { return rest_render_mesh ? *rest_render_mesh : *render_mesh; }
};

class Look {
 public:
  virtual ~Look() = default;
  virtual std::string name() const = 0;

  virtual std::vector<AovChannel> aov_channels() const { return {}; }

  // What each layer of the stacks shade() makes is, bottom first (for the
  // preview's layer breakdown: RenderOptions::solo_layer indexes this list).
  virtual std::vector<std::string> layer_names() const = 0;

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
};

// Creates the look named `look` from its style parameters; calls
// params.finish() so unknown keys are reported. An unknown look name is an
// error at `where` listing the known ones.
std::unique_ptr<Look> create_look(const std::string& look, const Parameters& params,
                                  const LookContext& context, const SourceLocation& where);

// The names create_look accepts.
std::vector<std::string> look_names();

}  // namespace limner
