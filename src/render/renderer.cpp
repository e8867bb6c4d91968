#include "render/renderer.h"

#include "core/json_document.h"
#include "render/adaptive_sampling.h"
#include "render/cryptomatte.h"
#include "render/film_storage.h"
#include "render/frame_passes.h"
#include "render/light_sampling.h"
#include "render/pixel_sampler.h"
#include "render/ray_batch.h"
#include "render/scene_lines.h"
#include "lines/stroke_raster.h"

#include <tbb/blocked_range2d.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <chrono>
#include <limits>
#include <map>
#include <optional>

namespace limner {

namespace {

enum class BuiltinAov { N, P, Z, uv, objectid };

struct BuiltinAovInfo {
  const char* name;
  AovChannel::Kind kind;
  BuiltinAov which;
};

constexpr BuiltinAovInfo kBuiltinAovs[] = {
    {"N", AovChannel::Kind::Vector, BuiltinAov::N},   {"P", AovChannel::Kind::Vector, BuiltinAov::P},
    {"Z", AovChannel::Kind::Scalar, BuiltinAov::Z},   {"uv", AovChannel::Kind::UV, BuiltinAov::uv},
    {"objectid", AovChannel::Kind::Scalar, BuiltinAov::objectid},
};

// Where one requested AOV's values come from and which film channels they fill.
struct AovRoute {
  bool builtin = false;
  BuiltinAov which = BuiltinAov::N;
  const Look* look = nullptr;  // for a look's AOV
  int source_offset = 0;       // into ShadeResult::aov_values
  int components = 1;
  int first_channel = 0;       // film channel of the first component
};

// A Cryptomatte layer's film channels and the ID of each object in it.
struct CryptomatteRoute {
  std::string layer;
  int first_channel = 0;
  std::vector<float> object_ids;
};

// The `motion` AOV (Blender's Vector pass layout, in pixels with y up):
// X, Y = where the point was in the previous frame minus where it is;
// Z, W = where it is minus where it will be in the next frame.
constexpr const char* kMotionAov = "motion";

struct FilmLayout {
  std::vector<std::string> channel_names;
  std::vector<AovRoute> routes;
  std::vector<CryptomatteRoute> cryptomatte;
  int motion_channel = -1;
  // What the film asks of each look: only its AOVs asked for are stored (look/aov_slots.h).
  std::map<const Look*, AovRequest> look_requests;
  int line_alpha_channel = -1, line_type_channel = -1;  // filled by the line layer after the tiles
};

// What names an object in a Cryptomatte layer: the object's name; for
// materials the file's material, else the style that paints it.
std::string cryptomatte_name(const std::string& layer, const RenderObject& object) {
  const ObjectDesc& desc = *object.prepared.desc;
  if (layer == "CryptoObject") return desc.name;
  if (desc.material && !desc.material->name.empty()) return desc.material->name;
  return desc.style.empty() ? std::string("default") : desc.style;
}

FilmLayout make_film_layout(const RenderScene& scene, const std::vector<std::string>& aovs) {
  FilmLayout layout;
  layout.channel_names = {"R", "G", "B", "A"};
  std::map<const Look*, AovLayout> look_layouts;
  for (const Look* look : scene.looks()) {
    const AovLayout& aovs = look_layouts.emplace(look, AovLayout(look->aov_channels())).first->second;
    layout.look_requests.emplace(look, AovRequest(aovs));
  }
  for (const std::string& name : aovs) {
    bool found = false;
    for (const BuiltinAovInfo& info : kBuiltinAovs) {
      if (name != info.name) continue;
      AovChannel channel{info.name, info.kind};
      AovRoute route;
      route.builtin = true;
      route.which = info.which;
      route.components = channel.components();
      route.first_channel = int(layout.channel_names.size());
      for (const std::string& channel_name : channel.channel_names()) layout.channel_names.push_back(channel_name);
      layout.routes.push_back(route);
      found = true;
    }
    if (found) continue;
    if (name == kMotionAov) {
      layout.motion_channel = int(layout.channel_names.size());
      for (const char* axis : {".X", ".Y", ".Z", ".W"}) layout.channel_names.push_back(name + axis);
      continue;
    }
    if (is_cryptomatte_layer(name)) {
      CryptomatteRoute route{name, int(layout.channel_names.size()), {}};
      for (const RenderObject& object : scene.objects()) route.object_ids.push_back(cryptomatte_id(cryptomatte_name(name, object)));
      for (const std::string& channel_name : cryptomatte_channel_names(name)) layout.channel_names.push_back(channel_name);
      layout.cryptomatte.push_back(std::move(route));
      continue;
    }
    if (name == "lines.alpha" || name == "lines.type") {
      (name == "lines.alpha" ? layout.line_alpha_channel : layout.line_type_channel) = int(layout.channel_names.size());
      layout.channel_names.push_back(name);
      continue;
    }
    // A look's AOV: one film channel set shared by every look that provides it.
    const int first_channel = int(layout.channel_names.size());
    int components = 0;
    for (const Look* look : scene.looks()) {
      const AovLayout& aovs = look_layouts.at(look);
      if (!aovs.has(name)) continue;
      const AovSlot slot = aovs.slot(name);
      AovRoute route;
      route.look = look;
      route.source_offset = layout.look_requests.at(look).ask(slot);
      route.components = slot.components;
      route.first_channel = first_channel;
      layout.routes.push_back(route);
      if (components == 0) {
        components = slot.components;
        for (const std::string& channel_name : aovs.channels()[size_t(slot.index)].channel_names())
          layout.channel_names.push_back(channel_name);
      }
    }
  }
  return layout;
}

struct PixelAccumulator {
  std::vector<float> sums;
  int hits = 0;
  float first_object = 0.0f;
};

}  // namespace

std::vector<AovChannel> builtin_aov_channels() {
  std::vector<AovChannel> channels;
  for (const BuiltinAovInfo& info : kBuiltinAovs) channels.push_back({info.name, info.kind});
  return channels;
}

std::vector<std::string> available_aov_names(const RenderScene& scene) {
  std::vector<std::string> names;
  for (const BuiltinAovInfo& info : kBuiltinAovs) names.push_back(info.name);
  names.push_back(kMotionAov);
  for (const std::string& layer : cryptomatte_layer_names()) names.push_back(layer);
  for (const Look* look : scene.looks())
    for (const AovChannel& channel : look->aov_channels())
      if (std::find(names.begin(), names.end(), channel.name) == names.end()) names.push_back(channel.name);
  for (const std::string& name : frame_pass_aov_names(scene)) names.push_back(name);
  if (scene_has_lines(scene))
    for (const AovChannel& channel : line_aov_channels()) names.push_back(channel.name);
  return names;
}

void check_aov_names(const RenderScene& scene, const std::vector<std::string>& names, const SourceLocation& where) {
  const std::vector<std::string> available = available_aov_names(scene);
  for (const std::string& name : names) {
    if (std::find(available.begin(), available.end(), name) != available.end()) continue;
    std::string message = "unknown AOV '" + name + "'";
    const std::string suggestion = closest_match(name, available);
    if (!suggestion.empty()) message += " — did you mean '" + suggestion + "'?";
    message += " (available:";
    for (const std::string& candidate : available) message += " " + candidate;
    throw_input_error(where, message + ")");
  }
}

namespace {

// The layer breakdown: `layer` alone, as if painted on bare paper.
void keep_only_layer(LayerStack& stack, size_t layer) {
  if (layer >= stack.layers.size()) {
    stack.layers.clear();
    return;
  }
  if (layer > 0) stack.layers.front() = stack.layers[layer];
  stack.layers.resize(1);
}

// Fills `point` from a ray hit, its material's base colour and alpha included;
// returns the geometric normal turned toward the viewer.
Vec3f make_shading_point(const RenderScene& scene, const Camera& camera, const Ray& ray, const RayHit& hit,
                         uint32_t frame, ShadingPoint& point) {
  const RenderObject& object = scene.objects()[hit.instance];
  const TriangleMesh& mesh = *object.prepared.render_mesh;
  const Vec3i& triangle = mesh.triangles[hit.triangle];
  const float u = hit.barycentric.x(), v = hit.barycentric.y(), w = 1.0f - u - v;
  const Vec3f& p0 = mesh.positions[triangle[0]];
  const Vec3f& p1 = mesh.positions[triangle[1]];
  const Vec3f& p2 = mesh.positions[triangle[2]];
  point.P_object = w * p0 + u * p1 + v * p2;
  const Vec3f Ng_object = (p1 - p0).cross(p2 - p0);
  Vec3f N_object = mesh.has_normals()
                       ? Vec3f(w * mesh.normals[triangle[0]] + u * mesh.normals[triangle[1]] + v * mesh.normals[triangle[2]])
                       : Ng_object;
  if (!(N_object.squaredNorm() > 0.0f)) N_object = Ng_object;
  point.N_object = N_object.normalized();
  if (object.prepared.rest_render_mesh) {
    const TriangleMesh& rest = *object.prepared.rest_render_mesh;
    point.P_rest = w * rest.positions[triangle[0]] + u * rest.positions[triangle[1]] + v * rest.positions[triangle[2]];
    const Vec3f N_rest = rest.has_normals() ? Vec3f(w * rest.normals[triangle[0]] + u * rest.normals[triangle[1]] +
                                                    v * rest.normals[triangle[2]])
                                            : Vec3f((rest.positions[triangle[1]] - rest.positions[triangle[0]])
                                                        .cross(rest.positions[triangle[2]] - rest.positions[triangle[0]]));
    point.N_rest = N_rest.squaredNorm() > 0.0f ? Vec3f(N_rest.normalized()) : point.N_object;
    point.deformed = true;
  } else {
    point.deformed = false;
  }
  point.uv = mesh.has_uvs() ? Vec2f(w * mesh.uvs[triangle[0]] + u * mesh.uvs[triangle[1]] + v * mesh.uvs[triangle[2]])
                            : Vec2f::Zero();
  point.P = ray.origin + hit.t * ray.direction;
  point.Ng = (object.normal_to_world * Ng_object).normalized();
  point.N = (object.normal_to_world * point.N_object).normalized();
  point.V = -ray.direction;
  point.front_facing = point.Ng.dot(point.V) > 0.0f;
  point.distance = (point.P - scene.camera().eye()).norm();
  point.object_index = int(hit.instance);
  point.triangle = hit.triangle;
  point.barycentric = hit.barycentric;
  point.mesh = &mesh;
  point.object_to_world = &object.object_to_world;
  point.frame = frame;
  const Material* material = object.prepared.desc ? object.prepared.desc->material.get() : nullptr;
  point.has_material = material != nullptr;
  if (material) {
    // Pixel footprint: one pixel's width at P, stretched by the slant of the
    // surface (the geometric mean of the footprint ellipse's two axes).
    const float slant = std::max(std::abs(point.V.dot(point.Ng)), 0.05f);
    const MaterialLookup lookup{&mesh, hit.triangle, hit.barycentric, &object.object_to_world,
                                camera.pixel_width_at((point.P - camera.eye()).norm()) / std::sqrt(slant)};
    const Vec4f base = material_base_color(*material, lookup);
    point.base_color = base.head<3>().array().max(0.0f);
    point.alpha = base.w();
  } else {
    point.base_color = Rgb::Ones();
    point.alpha = 1.0f;
  }
  return point.front_facing ? point.Ng : Vec3f(-point.Ng);
}

// At most this many surfaces are shaded along one camera ray (see-through layers).
constexpr int kMaxSurfacesPerRay = 32;
// Below this the rest of a ray no longer changes a pixel's 8-bit value.
constexpr float kNegligibleTransmittance = 1e-3f;

// The colour (premultiplied) and coverage one camera ray gathers.
struct RaySample {
  Rgb color = Rgb::Zero();
  float coverage = 0.0f;
};

// Shades the surfaces along a camera ray front to back. Each covers
// `coverage` of what reaches it: its look's LayerStack::coverage times its
// material's alpha. Where it does not cover, the ray goes on behind it when
// the point is see-through (LayerStack::see_through, or alpha < 1: glTF
// MASK/BLEND), else that part is the bare canvas and the ray stops. A point
// of alpha 0 is not shaded at all. `on_surface(point, result, look)` is called
// for the first surface shaded (the renderer takes its AOVs from it);
// `on_coverage(object_index, weight)` for every surface shaded, with the part
// of the sample it covers (Cryptomatte's weights). Returns false when no
// surface was shaded. With `batch`, the ray is its ray `batch_index`, whose
// first hit (and, if the batch traced them, the lights there) it already has.
template <typename FirstSurface, typename EverySurface>
bool shade_along_ray(const RenderScene& scene, const Camera& camera, const Ray& ray, const RayBatch* batch,
                     size_t batch_index, bool batch_lights, const RenderOptions& options,
                     const Rgb& paper, ShadingPoint& point, ShadeResult& result, std::vector<LightSample>& lights,
                     const std::vector<const AovRequest*>& aovs_of_object, bool see_through_shadows, uint64_t& shadow_rays,
                     const std::vector<SilhouetteDistanceField>& silhouettes, RaySample& sample,
                     FirstSurface&& on_surface, EverySurface&& on_coverage) {
  sample = RaySample{};
  float transmittance = 1.0f;
  float t_near = 0.0f;
  bool shaded_any = false;
  const float offset = 1e-6f * scene.scene_scale();
  // A look that leaves part of a front face unpainted (painterly's broken
  // edge) shows what lies behind the object, not the object's own inside:
  // the ray skips that object's next back face, where it leaves it.
  int inside_object = -1;
  for (int surface = 0; surface < kMaxSurfacesPerRay; ++surface) {
    const bool first = surface == 0 && batch;
    const RayHit hit = first ? batch->hit(batch_index)
                             : scene.embree().intersect(ray.origin, ray.direction, t_near, std::numeric_limits<float>::infinity());
    if (!hit.hit) break;
    t_near = hit.t * (1.0f + 1e-6f) + offset;
    const Vec3f Ng_facing = make_shading_point(scene, camera, ray, hit, options.frame, point);
    if (int(hit.instance) == inside_object) {
      inside_object = -1;
      if (!point.front_facing) continue;
    }
    if (!(point.alpha > 0.0f)) continue;  // a cut-out (MASK) or fully clear texel: nothing there
    point.silhouette_pixels = std::numeric_limits<float>::infinity();
    if (!silhouettes.empty() && !silhouettes[hit.instance].empty())
      if (const std::optional<Vec2f> film = camera.project(point.P)) point.silhouette_pixels = silhouettes[hit.instance].at(*film);
    if (first && batch_lights) {
      const LightSample* traced = batch->lights(batch_index);
      lights.assign(traced, traced + scene.desc().lights.size());
      shadow_rays += uint64_t(batch->shadow_rays(batch_index));
    } else {
      shadow_rays += sample_lights(scene, point.P, Ng_facing, lights, see_through_shadows);
    }
    const Look& look = *scene.objects()[hit.instance].look;
    result.begin_aovs(aovs_of_object[hit.instance]);
    look.shade(point, lights, result);
    if (options.solo_layer >= 0) keep_only_layer(result.stack, size_t(options.solo_layer));
    const float coverage = clamp01(result.stack.coverage) * clamp01(point.alpha);
    const Rgb color = composite(result.stack, paper);
    sample.color += transmittance * coverage * color;
    sample.coverage += transmittance * coverage;
    on_coverage(int(hit.instance), transmittance * coverage);
    if (!shaded_any) on_surface(point, result, look, hit);
    shaded_any = true;
    const bool see_through = result.stack.see_through || point.alpha < 1.0f;
    if (!see_through) break;
    if (result.stack.see_through && point.front_facing) inside_object = int(hit.instance);
    transmittance *= 1.0f - coverage;
    if (transmittance < kNegligibleTransmittance) break;
  }
  return shaded_any;
}

// Where the surface point is in `other` (the same scene at another frame), on
// that frame's film; none when the object or triangle is not there.
std::optional<Vec2f> film_position_in(const RenderScene& other, const Camera& other_camera, const ShadingPoint& point) {
  if (point.object_index < 0 || size_t(point.object_index) >= other.objects().size()) return std::nullopt;
  const RenderObject& object = other.objects()[size_t(point.object_index)];
  const TriangleMesh& mesh = *object.prepared.render_mesh;
  if (mesh.triangles.size() != point.mesh->triangles.size() || point.triangle >= mesh.triangles.size()) return std::nullopt;
  const Vec3i& triangle = mesh.triangles[point.triangle];
  const float u = point.barycentric.x(), v = point.barycentric.y(), w = 1.0f - u - v;
  const Vec3f P_object = w * mesh.positions[triangle[0]] + u * mesh.positions[triangle[1]] + v * mesh.positions[triangle[2]];
  return other_camera.project(transform_point(object.object_to_world, P_object));
}

// The image a render makes: the scene's settings with the options' size and samples.
struct ImageSettings {
  RenderSettings settings;
  std::optional<Camera> resized_camera;  // set when the size differs from the scene's

  const Camera& camera(const RenderScene& scene) const { return resized_camera ? *resized_camera : scene.camera(); }
};

ImageSettings image_settings(const RenderScene& scene, const RenderOptions& options) {
  ImageSettings image{scene.desc().render, std::nullopt};
  RenderSettings& settings = image.settings;
  if (options.spp > 0) settings.spp = options.spp;
  const bool resized = (options.width > 0 && options.width != settings.width) ||
                       (options.height > 0 && options.height != settings.height);
  if (options.width > 0) settings.width = options.width;
  if (options.height > 0) settings.height = options.height;
  if (resized) image.resized_camera.emplace(scene.desc().camera, settings.width, settings.height);
  return image;
}

// `pass` of `passes` (adaptive sampling renders twice): each pass reports its
// share of every tile's pixels, so progress reaches the image's pixel count once.
template <typename TileFunction>
void for_each_tile(const RenderSettings& settings, const RenderOptions& options, TileFunction&& tile_function,
                   int pass = 0, int passes = 1) {
  const int width = settings.width, height = settings.height;
  const int tile = std::max(1, options.tile_size);
  const int tiles_x = (width + tile - 1) / tile, tiles_y = (height + tile - 1) / tile;
  std::atomic<bool> cancelled{false};
  // Polled before each tile and, by the tile function, before each pixel: a
  // tile at many samples per pixel takes minutes (a preview's full level, a
  // final frame at 4096 spp), and a stale preview or Ctrl-C must not wait for it.
  auto stopped = [&] {
    if (cancelled.load(std::memory_order_relaxed)) return true;
    if (!options.cancelled || !options.cancelled()) return false;
    cancelled = true;
    return true;
  };
  auto run = [&] {
    tbb::parallel_for(tbb::blocked_range2d<int>(0, tiles_y, 1, 0, tiles_x, 1), [&](const tbb::blocked_range2d<int>& r) {
      for (int ty = r.rows().begin(); ty < r.rows().end(); ++ty)
        for (int tx = r.cols().begin(); tx < r.cols().end(); ++tx) {
          if (stopped()) return;
          const int x0 = tx * tile, y0 = ty * tile;
          const int x1 = std::min(width, x0 + tile), y1 = std::min(height, y0 + tile);
          tile_function(x0, y0, x1, y1, stopped);
          if (cancelled.load(std::memory_order_relaxed)) return;  // the tile was left unfinished
          if (options.on_progress) {
            const int64_t pixels = int64_t(x1 - x0) * (y1 - y0);
            options.on_progress(pixels * (pass + 1) / passes - pixels * pass / passes);
          }
        }
    });
  };
  if (options.threads > 0) {
    tbb::task_arena arena(options.threads);
    arena.execute(run);
  } else {
    run();
  }
  if (cancelled) throw RenderCancelled();
}

// Camera rays per batch: a few packets' worth, so a batch stays within a tile's
// neighbouring pixels and its data in the cache.
constexpr size_t kRaysPerBatch = 64;

int ray_packet_width(const RenderScene& scene, const RenderOptions& options) {
  if (options.ray_packet_width == 0) return scene.embree().native_packet_width();
  for (int width : kRayPacketWidths)
    if (options.ray_packet_width == width) return width;
  throw_input_error(SourceLocation{"ray_packet_width"},
                    "ray packets are 0 (the widest this CPU traces), 1, 4, 8 or 16 rays wide, got " +
                        std::to_string(options.ray_packet_width));
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

ImageBuffer render_image(const RenderScene& scene, const RenderOptions& options, RenderStats* stats) {
  if (options.threads < 0 || options.threads > kMaxRenderThreads)
    throw_input_error(SourceLocation{"threads"}, "the thread count must be from 0 (all cores) to " +
                                                     std::to_string(kMaxRenderThreads) + ", got " +
                                                     std::to_string(options.threads));
  const auto start = std::chrono::steady_clock::now();
  const ImageSettings image = image_settings(scene, options);
  const RenderSettings& settings = image.settings;
  const Camera& camera = image.camera(scene);
  // The film carries what the image-space passes after the tile loop need (frame_passes.h).
  FramePlan plan = plan_frame(scene, options, settings);
  if (stats) {
    stats->pass_seconds.clear();
    plan.media.pass_seconds = &stats->pass_seconds;
  }
  FilmLayout layout = make_film_layout(scene, plan.film_aovs);
  std::vector<std::string> asked_channels =
      plan.extra_inputs ? make_film_layout(scene, options.aovs).channel_names : layout.channel_names;
  for (const std::string& name : plan.media_aovs) {
    layout.channel_names.push_back(name);
    asked_channels.push_back(name);
  }
  ImageBuffer film(settings.width, settings.height, layout.channel_names, take_film_storage());
  const PixelSampler sampler(settings.spp, settings.seed, options.frame, settings.filter, settings.filter_radius);
  std::atomic<uint64_t> camera_rays{0}, shadow_rays{0};
  const int channel_count = film.channel_count();
  // The cameras of the frames before and after, at this image's size (for `motion`).
  std::optional<ImageSettings> previous_image, next_image;
  if (layout.motion_channel >= 0 && options.previous_frame) previous_image = image_settings(*options.previous_frame, options);
  if (layout.motion_channel >= 0 && options.next_frame) next_image = image_settings(*options.next_frame, options);
  const bool see_through_shadows = has_see_through_materials(scene);
  std::vector<const AovRequest*> aovs_of_object;  // what the film asks of each object's look (no map lookup per sample)
  for (const RenderObject& object : scene.objects()) aovs_of_object.push_back(&layout.look_requests.at(object.look));
  // Painterly's broken edge measured from the silhouette lines needs them before shading.
  const std::vector<SilhouetteDistanceField> silhouettes = silhouette_distance_fields(scene, camera, options.threads);

  // Camera rays one at a time, or in Embree packets (ray_batch.h: the same hits).
  const int packet_width = ray_packet_width(scene, options);
  // A batch's shadow rays are traced with it where shadows are opaque.
  const bool batch_lights = !see_through_shadows;
  auto camera_ray = [&](const PixelSampler& pixel_sampler, int x, int y, int s) {
    const Vec2f offset = pixel_sampler.offset(x, y, s);
    return camera.generate_ray(float(x) + 0.5f + offset.x(), float(y) + 0.5f + offset.y());
  };

  // One pixel from `samples` samples of `pixel_sampler`, written to the film
  // (and what it saw to `probe`, for adaptive sampling's first pass).
  struct TileState {
    ShadingPoint point;
    ShadeResult result;
    std::vector<LightSample> lights;
    PixelAccumulator pixel;
    std::vector<CryptomatteRanking> rankings;
    uint64_t shadow_rays = 0, camera_rays = 0;
  };
  // With `batch`, the pixel's samples are its rays from `first_ray` on, already traced to their first hits.
  auto render_pixel = [&](int x, int y, const PixelSampler& pixel_sampler, int samples, TileState& state,
                          PixelProbe* probe, const RayBatch* batch, size_t first_ray) {
    PixelAccumulator& pixel = state.pixel;
    std::vector<CryptomatteRanking>& rankings = state.rankings;
    pixel.sums.assign(channel_count, 0.0f);
    pixel.hits = 0;
    pixel.first_object = 0.0f;
    for (CryptomatteRanking& ranking : rankings) ranking.clear();
    int hitting_samples = 0;
    for (int s = 0; s < samples; ++s) {
      const Ray ray = batch ? batch->ray(first_ray + size_t(s)) : camera_ray(pixel_sampler, x, y, s);
      RaySample sample;
      bool sample_hit = false;
      const bool shaded = shade_along_ray(
          scene, camera, ray, batch, first_ray + size_t(s), batch_lights, options, settings.paper, state.point, state.result, state.lights, aovs_of_object,
          see_through_shadows, state.shadow_rays, silhouettes, sample,
          [&](const ShadingPoint& first, const ShadeResult& shaded_result, const Look& look, const RayHit& hit) {
            if (!sample_hit && probe) {
              if (probe->object < 0 && hitting_samples == 0) {
                probe->object = int(hit.instance);
                probe->N = first.N;
                probe->distance = first.distance;
              } else if (probe->object != int(hit.instance)) {
                probe->mixed = true;
              }
            }
            sample_hit = true;
            if (pixel.hits == 0) pixel.first_object = float(hit.instance + 1);
            ++pixel.hits;
            for (const AovRoute& route : layout.routes) {
              float* target = &pixel.sums[route.first_channel];
              if (!route.builtin) {
                if (route.look != &look) continue;
                for (int k = 0; k < route.components; ++k) target[k] += shaded_result.aov_values[route.source_offset + k];
                continue;
              }
              switch (route.which) {
                case BuiltinAov::N: for (int k = 0; k < 3; ++k) target[k] += first.N[k]; break;
                case BuiltinAov::P: for (int k = 0; k < 3; ++k) target[k] += first.P[k]; break;
                case BuiltinAov::Z: target[0] += first.distance; break;
                case BuiltinAov::uv: target[0] += first.uv.x(); target[1] += first.uv.y(); break;
                case BuiltinAov::objectid: break;
              }
            }
            if (layout.motion_channel >= 0) {
              // Film y grows downward; Blender's and Nuke's vectors point up.
              float* target = &pixel.sums[layout.motion_channel];
              const std::optional<Vec2f> now = camera.project(first.P);
              const std::optional<Vec2f> before =
                  previous_image ? film_position_in(*options.previous_frame, previous_image->camera(*options.previous_frame), first)
                                 : std::nullopt;
              const std::optional<Vec2f> after =
                  next_image ? film_position_in(*options.next_frame, next_image->camera(*options.next_frame), first)
                             : std::nullopt;
              if (now && before) target[0] += before->x() - now->x(), target[1] += now->y() - before->y();
              if (now && after) target[2] += now->x() - after->x(), target[3] += after->y() - now->y();
            }
          },
          [&](int object_index, float weight) {
            for (size_t k = 0; k < rankings.size(); ++k)
              rankings[k].add(layout.cryptomatte[k].object_ids[size_t(object_index)], weight);
          });
      if (sample_hit) ++hitting_samples;
      if (!shaded) continue;
      for (int c = 0; c < 3; ++c) pixel.sums[c] += sample.color[c];
      pixel.sums[3] += sample.coverage;
    }
    if (probe && hitting_samples > 0 && hitting_samples < samples) probe->mixed = true;
    state.camera_rays += uint64_t(samples);
    // Colour and coverage average over all samples (filter weights are 1);
    // AOVs average over the samples that hit, so edges keep real values.
    float* out = film.pixel(x, y);
    for (int c = 0; c < 4; ++c) out[c] = pixel.sums[c] / float(samples);
    const float hit_weight = pixel.hits > 0 ? 1.0f / float(pixel.hits) : 0.0f;
    for (int c = 4; c < channel_count; ++c) out[c] = pixel.sums[c] * hit_weight;
    for (const AovRoute& route : layout.routes)
      if (route.builtin && route.which == BuiltinAov::objectid) out[route.first_channel] = pixel.first_object;
    for (size_t k = 0; k < rankings.size(); ++k)
      rankings[k].write(out + layout.cryptomatte[k].first_channel, samples);
  };
  // Every pixel `wanted` says (all when it is empty), each from `samples` samples.
  auto render_pass = [&](const PixelSampler& pixel_sampler, int samples, std::vector<PixelProbe>* probes,
                         const std::vector<uint8_t>& wanted, int pass, int passes) {
    for_each_tile(
        settings, options,
        [&](int x0, int y0, int x1, int y1, const auto& stopped) {
          TileState state;
          state.rankings.resize(layout.cryptomatte.size());
          auto is_wanted = [&](int x, int y) { return wanted.empty() || wanted[size_t(y) * settings.width + x]; };
          auto pixel_probe = [&](int x, int y) { return probes ? &(*probes)[size_t(y) * settings.width + x] : nullptr; };
          if (packet_width == 1) {
            for (int y = y0; y < y1; ++y)
              for (int x = x0; x < x1; ++x) {
                if (stopped()) return;  // the film is dropped: render_image throws RenderCancelled
                if (is_wanted(x, y)) render_pixel(x, y, pixel_sampler, samples, state, pixel_probe(x, y), nullptr, 0);
              }
          } else {
            // Pixels in strips two rows high, column by column (2×N blocks), a
            // batch's rays traced together; each pixel is the same whatever the order.
            RayBatch batch;
            std::vector<Eigen::Vector2i> batch_pixels;
            auto flush = [&] {
              batch.trace(scene, packet_width, batch_lights);
              for (size_t k = 0; k < batch_pixels.size(); ++k) {
                if (stopped()) return;
                const Eigen::Vector2i& p = batch_pixels[k];
                render_pixel(p.x(), p.y(), pixel_sampler, samples, state, pixel_probe(p.x(), p.y()), &batch,
                             k * size_t(samples));
              }
              batch.clear();
              batch_pixels.clear();
            };
            for (int y = y0; y < y1; y += 2)
              for (int x = x0; x < x1; ++x)
                for (int row = y; row < std::min(y + 2, y1); ++row) {
                  if (!is_wanted(x, row)) continue;
                  for (int s = 0; s < samples; ++s) batch.add(camera_ray(pixel_sampler, x, row, s));
                  batch_pixels.push_back(Eigen::Vector2i(x, row));
                  if (batch.size() >= kRaysPerBatch) {
                    flush();
                    if (stopped()) return;
                  }
                }
            flush();
            if (stopped()) return;
          }
          camera_rays += state.camera_rays;
          shadow_rays += state.shadow_rays;
        },
        pass, passes);
  };
  const int first_spp = first_pass_spp(settings);
  if (first_spp == settings.spp) {
    render_pass(sampler, settings.spp, nullptr, {}, 0, 1);
  } else {
    const PixelSampler first_sampler(first_spp, settings.seed, options.frame, settings.filter, settings.filter_radius);
    std::vector<PixelProbe> probes(size_t(settings.width) * settings.height);
    render_pass(first_sampler, first_spp, &probes, {}, 0, 2);
    render_pass(sampler, settings.spp, nullptr, pixels_to_refine(film, probes, settings.adaptive_threshold), 1, 2);
  }

  ImageBuffer finished = finish_frame(std::move(film), plan, asked_channels);
  for (const CryptomatteRoute& route : layout.cryptomatte) {
    std::vector<std::string> names;
    for (const RenderObject& object : scene.objects()) names.push_back(cryptomatte_name(route.layer, object));
    for (auto& [key, value] : cryptomatte_metadata(route.layer, names)) finished.metadata()[key] = value;
  }

  // The line layer, on top of everything, after the image-space passes (docs/lines.md);
  // not in a layer breakdown.
  if (options.solo_layer < 0 && scene_has_lines(scene)) {
    if (options.cancelled && options.cancelled()) throw RenderCancelled();
    const LineDrawing drawing = draw_scene_lines(scene, camera, options.threads);
    LineCompositeOptions composite_options;
    composite_options.paper = settings.paper;
    composite_options.alpha_channel = finished.channel_index("lines.alpha");
    composite_options.type_channel = finished.channel_index("lines.type");
    composite_options.threads = options.threads;
    composite_line_drawing(drawing, finished, composite_options);
  }

  if (stats) {
    stats->seconds = seconds_since(start);
    stats->camera_rays = camera_rays;
    stats->shadow_rays = shadow_rays;
  }
  return finished;
}

uint64_t trace_visibility_only(const RenderScene& scene, const RenderOptions& options, RenderStats* stats) {
  const auto start = std::chrono::steady_clock::now();
  const ImageSettings image = image_settings(scene, options);
  const RenderSettings& settings = image.settings;
  const Camera& camera = image.camera(scene);
  const PixelSampler sampler(settings.spp, settings.seed, options.frame, settings.filter, settings.filter_radius);
  std::atomic<uint64_t> hits{0}, shadow_rays{0};
  const bool see_through_shadows = has_see_through_materials(scene);
  const int packet_width = ray_packet_width(scene, options);
  for_each_tile(settings, options, [&](int x0, int y0, int x1, int y1, const auto& /*stopped: a tile is quick*/) {
    std::vector<LightSample> lights;
    uint64_t tile_hits = 0, tile_shadow_rays = 0;
    auto camera_ray = [&](int x, int y, int s) {
      const Vec2f offset = sampler.offset(x, y, s);
      return camera.generate_ray(float(x) + 0.5f + offset.x(), float(y) + 0.5f + offset.y());
    };
    if (packet_width == 1 || see_through_shadows) {
      for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x)
          for (int s = 0; s < settings.spp; ++s) {
            const Ray ray = camera_ray(x, y, s);
            const RayHit hit = scene.embree().intersect(ray.origin, ray.direction, 0.0f, std::numeric_limits<float>::infinity());
            if (!hit.hit) continue;
            ++tile_hits;
            // The same point and normal as the renderer, so the shadow rays are identical.
            const Vec3f P = ray.origin + hit.t * ray.direction;
            tile_shadow_rays += sample_lights(scene, P, geometric_normal_facing(scene, ray, hit), lights, see_through_shadows);
          }
    } else {
      // The renderer's batches: strips two rows high, column by column.
      RayBatch batch;
      auto flush = [&] {
        batch.trace(scene, packet_width, true);
        for (size_t i = 0; i < batch.size(); ++i)
          if (batch.hit(i).hit) ++tile_hits, tile_shadow_rays += uint64_t(batch.shadow_rays(i));
        batch.clear();
      };
      for (int y = y0; y < y1; y += 2)
        for (int x = x0; x < x1; ++x)
          for (int row = y; row < std::min(y + 2, y1); ++row) {
            for (int s = 0; s < settings.spp; ++s) batch.add(camera_ray(x, row, s));
            if (batch.size() >= kRaysPerBatch) flush();
          }
      flush();
    }
    hits += tile_hits;
    shadow_rays += tile_shadow_rays;
  });
  if (stats) {
    stats->seconds = seconds_since(start);
    stats->camera_rays = uint64_t(settings.width) * settings.height * settings.spp;
    stats->shadow_rays = shadow_rays;
  }
  return hits;
}

}  // namespace limner
