// The painterly look: Pal 2004, ch. III "Shader strategy" and ch. IV
// (underpainting Figs. 22–23, overpainting Figs. 24–29, illumination Fig. 30,
// bump mapping Fig. 31); the symbols V, N, L, Cs and blend() are the thesis'.
#include "look/painterly_look.h"

#include "core/random.h"
#include "look/object_size.h"
#include "look/painterly_stages.h"

#include <cmath>

namespace limner {

namespace {

constexpr int kEdgeNoiseOctaves = 2;  // ragged rims and outlines; the strokes' wobble has one
// The box projection's seams: the normal that picks a side is moved
// (painterly_underpainting.cpp) by noise of this size (in object sizes).
constexpr float kBoxSeamNoiseScale = 0.12f;

// Independent noise seeds for the look's textures.
uint32_t noise_seed(uint32_t seed, uint32_t purpose) { return uint32_t(hash_values({seed, purpose}) >> 32); }

NoiseTexture make_noise(float scale, uint32_t seed, uint32_t purpose, int octaves) {
  return NoiseTexture(NoiseTextureParams{scale, octaves, noise_seed(seed, purpose)});
}

}  // namespace

PainterlyLook::PainterlyLook(PainterlyParameters parameters)
    : parameters_(std::move(parameters)),
      strokes_(parameters_.strokes, parameters_.seed),
      underpainting_noise_(make_noise(parameters_.underpainting.noise_scale, parameters_.seed, 1, kEdgeNoiseOctaves)),
      outline_noise_(make_noise(parameters_.outline.noise_scale, parameters_.seed, 2, kEdgeNoiseOctaves)),
      stroke_noise_s_(make_noise(parameters_.strokes.noise_scale, parameters_.seed, 3, 1)),
      stroke_noise_t_(make_noise(parameters_.strokes.noise_scale, parameters_.seed, 4, 1)),
      box_seam_noise_(make_noise(kBoxSeamNoiseScale, parameters_.seed, 5, kEdgeNoiseOctaves)),
      depth_cue_paint_(paint_reflecting(parameters_.depth_cue.color, "depth_cue")) {
  // Objects never prepared (a look used directly) project as if fitted to the cube [−1, 1]³.
  TriangleMesh cube;
  cube.positions = {Vec3f(-1, -1, -1), Vec3f(1, 1, 1)};
  // Auto takes the points' own UVs there: an unprepared object's mesh is unknown.
  UvProjectionSpec unprepared_uv = parameters_.uv;
  if (unprepared_uv.kind == UvProjectionKind::Auto) unprepared_uv.kind = UvProjectionKind::Mesh;
  unprepared_.projection = UvProjection(unprepared_uv, cube);
  unprepared_.size = std::sqrt(3.0f);
  const AovLayout layout(aov_channels());
  slots_.uv = layout.slot("painterly_uv");
  slots_.N = layout.slot("painterly_N");
  slots_.underpainting_alpha = layout.slot("underpainting.alpha");
  slots_.underpainting_color = layout.slot("underpainting.color");
  slots_.outline_alpha = layout.slot("outline.alpha");
  slots_.outline_color = layout.slot("outline.color");
  for (int k = 1; k <= parameters_.strokes.layers; ++k) {
    slots_.layer_alpha.push_back(layout.slot("layer" + std::to_string(k) + ".alpha"));
    slots_.layer_color.push_back(layout.slot("layer" + std::to_string(k) + ".color"));
  }
}

std::vector<AovChannel> PainterlyLook::aov_channels() const {
  std::vector<AovChannel> channels = {
      {"painterly_uv", AovChannel::Kind::UV},       {"painterly_N", AovChannel::Kind::Vector},
      {"underpainting.alpha", AovChannel::Kind::Scalar}, {"underpainting.color", AovChannel::Kind::Color},
      {"outline.alpha", AovChannel::Kind::Scalar},  {"outline.color", AovChannel::Kind::Color},
  };
  for (int k = 1; k <= parameters_.strokes.layers; ++k) {
    channels.push_back({"layer" + std::to_string(k) + ".alpha", AovChannel::Kind::Scalar});
    channels.push_back({"layer" + std::to_string(k) + ".color", AovChannel::Kind::Color});
  }
  return channels;
}

std::vector<std::string> PainterlyLook::layer_names() const {
  const PainterlyParameters& p = parameters_;
  std::vector<std::string> names;
  const bool km = p.compositing == Compositing::KubelkaMunk;
  if (km) {
    names.push_back("ground: base colour, underpainting and outline as one paint");
  } else {
    names.push_back("base colour");
    names.push_back("underpainting");
    if (!p.outline.above_strokes) names.push_back("outline");
  }
  for (int k = 1; k <= p.strokes.layers; ++k)
    names.push_back("stroke layer " + std::to_string(k) + " (" + std::to_string(k) + "x" + std::to_string(k) + " tiles)");
  if (!km && p.outline.above_strokes) names.push_back("outline");
  return names;
}

void PainterlyLook::prepare(const PreparedObject& object) {
  if (!object.render_mesh) return;
  if (parameters_.uv.kind == UvProjectionKind::Mesh && !object.render_mesh->has_uvs()) {
    const std::string name = object.desc && !object.desc->name.empty() ? object.desc->name : "#" + std::to_string(object.index);
    throw_input_error(parameters_.where,
                      "object '" + name + "' has no texture coordinates, which uv.projection \"mesh\" needs; leave "
                      "projection out (auto: a box projection where there are no UVs) or give \"box\", \"planar\", "
                      "\"cylindrical\" or \"spherical\"");
  }
  PreparedSurface surface;
  // Fitted to the rest mesh of a deforming object, so the strokes stick to its surface.
  surface.projection = UvProjection(parameters_.uv, object.paint_mesh());
  surface.size = object_size(object);
  const std::lock_guard<std::mutex> lock(prepare_mutex_);
  surfaces_[object.index] = std::move(surface);
}

const PainterlyLook::PreparedSurface& PainterlyLook::surface_for(int object_index) const {
  const auto found = surfaces_.find(object_index);
  return found != surfaces_.end() ? found->second : unprepared_;
}

// Pal's order (painterly_stages.h), each stage in its file painterly_<stage>.cpp.
const ShadingStage<PainterlyLook, PainterlyShading> PainterlyLook::kStages[5] = {
    {"underpainting", &PainterlyLook::underpainting},
    {"outline", &PainterlyLook::outline},
    {"strokes", &PainterlyLook::strokes},
    {"bump", &PainterlyLook::bump},
    {"compositing", &PainterlyLook::compositing},
};

std::vector<std::string> PainterlyLook::stage_names() const { return stage_names_of(kStages); }

void PainterlyLook::shade(const ShadingPoint& point, std::span<const LightSample> lights, ShadeResult& result) const {
  result.stack.clear();
  result.stack.compositing = Compositing::Blend;
  // Unpainted points report zeros: the AOVs start at 0 (ShadeResult::begin_aovs), and only painting writes them.
  PainterlyShading shading;
  run_stages(*this, kStages, point, lights, shading, result);
}

float PainterlyLook::silhouette_reach_pixels() const {
  const UnderpaintingParameters& u = parameters_.underpainting;
  return u.edge == EdgeSource::Lines ? u.edge_width + u.edge_noise + 1.0f : 0.0f;
}

std::unique_ptr<Look> create_painterly_look(const Parameters& params, const LookContext& context) {
  return std::make_unique<PainterlyLook>(read_painterly_parameters(params, context.scene, context.cache));
}

}  // namespace limner
