// The `painterly` look: Kaushik Pal, "A Shader Based Approach to Painterly
// Rendering", M.S. thesis, Texas A&M University, 2004. A surface shader of
// layers composited back to front with blend(a, b, x) = a(1 − x) + b·x
// (ch. IV "Layers and Compositing", Figs. 27–28):
//   layer 0        the base colour Cs;
//   underpainting  painted only where the angle between V and N is below a
//                  threshold plus noise; beyond it nothing is painted and the
//                  canvas shows (coverage 0, A = 0): the broken silhouette
//                  (Figs. 22–23);
//   outline        where V·N is below a threshold plus noise;
// the bare rim and the outline only within `silhouette_band` of a silhouette,
// as Pal's pictures show them (a flat face or a ground plane seen at a grazing
// angle is painted): the distance to the silhouette along the surface is
// estimated at the point as (V·N) / |∇(V·N)|, the gradient taken of the
// interpolated shading normal over the hit triangle; where the normal does
// not vary (a flat face) the distance is infinite. Or, by option, measured
// from the silhouette lines (src/lines): the rim within a width in pixels of
// them, and the outline drawn as their strokes;
//   strokes 1..N   brush-stroke layers tiled k×k (stroke_layer.h), coloured
//                  from base/diffuse/shadow colours by the light at the point
//                  (the illuminance loop, Fig. 30), with colour jitter; each
//                  stroke's opacity is the stroke opacity × the underpainting
//                  opacity (the thesis' "final opacity");
// plus depth cue (Fig. 20, and fewer stroke layers in the distance), bump
// from the overpainting (Fig. 31), single/double sides (Fig. 15), transmitted
// light (Fig. 16), UV projections (Fig. 17) and, beyond the thesis, stroke
// layers of Kubelka–Munk paints (`compositing: "km"`).
#pragma once

#include "lines/line_style.h"
#include "look/look.h"
#include "look/shading_stages.h"
#include "look/painterly_parameters.h"
#include "look/stroke_layer.h"
#include "texture/noise_texture.h"

#include <map>
#include <memory>
#include <mutex>

namespace limner {

struct PainterlyShading;  // painterly_stages.h

class PainterlyLook final : public Look {
 public:
  explicit PainterlyLook(PainterlyParameters parameters);

  std::string name() const override { return "painterly"; }
  // painterly_uv, painterly_N, underpainting.alpha/.color, outline.alpha/.color,
  // then layerK.alpha and layerK.color for each stroke layer K = 1..N.
  std::vector<AovChannel> aov_channels() const override;
  std::vector<std::string> layer_names() const override;
  // underpainting, outline, strokes, bump, compositing (painterly_stages.h).
  std::vector<std::string> stage_names() const override;
  // Fits the UV projection to the object (auto: the mesh's UVs, else box);
  // `projection: "mesh"` on a mesh without texture coordinates is a BadInput
  // error at the style naming the object.
  void prepare(const PreparedObject& object) override;
  void shade(const ShadingPoint& point, std::span<const LightSample> lights, ShadeResult& result) const override;
  // With `underpainting.edge: "lines"`: the edge band's widest reach.
  float silhouette_reach_pixels() const override;

  const PainterlyParameters& parameters() const { return parameters_; }

 private:
  // What prepare() fits to each object: its UV projection and its size (half
  // its bounding box's diagonal, object space), the unit of the noise scales.
  struct PreparedSurface {
    UvProjection projection;
    float size = 1.0f;
  };
  const PreparedSurface& surface_for(int object_index) const;

  // The stages of shade(), in Pal's order (painterly_stages.h), each in its
  // file painterly_<stage>.cpp; false: the point is finished.
  static const ShadingStage<PainterlyLook, PainterlyShading> kStages[5];
  // Whether the point is within silhouette_band of a silhouette (estimated once per point).
  bool near_silhouette(const ShadingPoint& point, PainterlyShading& shading) const;
  bool underpainting(const ShadingPoint& point, std::span<const LightSample> lights, PainterlyShading& shading,
                     ShadeResult& result) const;
  bool outline(const ShadingPoint& point, std::span<const LightSample> lights, PainterlyShading& shading,
               ShadeResult& result) const;
  bool strokes(const ShadingPoint& point, std::span<const LightSample> lights, PainterlyShading& shading,
               ShadeResult& result) const;
  bool bump(const ShadingPoint& point, std::span<const LightSample> lights, PainterlyShading& shading,
            ShadeResult& result) const;
  bool compositing(const ShadingPoint& point, std::span<const LightSample> lights, PainterlyShading& shading,
                   ShadeResult& result) const;

  PainterlyParameters parameters_;
  StrokeLayers strokes_;
  NoiseTexture underpainting_noise_;
  NoiseTexture outline_noise_;
  NoiseTexture stroke_noise_s_;
  NoiseTexture stroke_noise_t_;
  NoiseTexture box_seam_noise_;  // ragged seams between the box projection's sides
  Paint depth_cue_paint_;
  PreparedSurface unprepared_;  // for points of objects prepare() never saw
  mutable std::mutex prepare_mutex_;
  std::map<int, PreparedSurface> surfaces_;  // by object index; written only by prepare()
  // The AOVs' slots (look/aov_slots.h), taken by name once.
  struct Slots {
    AovSlot uv, N, underpainting_alpha, underpainting_color, outline_alpha, outline_color;
    std::vector<AovSlot> layer_alpha, layer_color;  // stroke layer k at k − 1
  } slots_;
};

// Pal's outline as strokes (`outline.source: "lines"`): the silhouette lines
// alone, outline.width pixels wide in the outline's colour and opacity, the
// width varying with noise fixed to the surface as the V·N band's threshold
// does.
LineStyle painterly_outline_style(const PainterlyParameters& parameters);

// The factory entry point: reads the parameters (context.scene supplies the
// scene's paints and folder) and makes the look.
std::unique_ptr<Look> create_painterly_look(const Parameters& params, const LookContext& context);

}  // namespace limner
