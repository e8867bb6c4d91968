// The tile renderer (renderer.h). One frame: its film's channels by name
// (film_layout.h), then the tile loop after Mitsuba 3's render_block →
// render_sample → ImageBlock::put — render_pass (every tile, in parallel) →
// render_tile (its pixels, in ray packets or one ray at a time) →
// render_pixel → render_sample (one camera ray through the surfaces it
// meets, shade_along_ray) → put_pixel (the film) — then the image-space
// passes and the line layer.
#include "render/renderer.h"

#include "render/adaptive_sampling.h"
#include "render/cryptomatte.h"
#include "render/film_layout.h"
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

struct PixelAccumulator {
  std::vector<float> sums;
  int hits = 0;
  float first_object = 0.0f;
};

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

// What every tile of a frame reads and nobody writes: the scene, the image,
// the film's channels and how the rays are traced.
struct FrameContext {
  FrameContext(const RenderScene& scene, const RenderOptions& options, const RenderSettings& settings,
               const Camera& camera, const FilmLayout& layout)
      : scene(scene), options(options), settings(settings), camera(camera), layout(layout) {}

  const RenderScene& scene;
  const RenderOptions& options;
  const RenderSettings& settings;
  const Camera& camera;
  const FilmLayout& layout;
  int channel_count = 0;
  std::vector<const AovRequest*> aovs_of_object;  // what the film asks of each object's look (no map lookup per sample)
  bool see_through_shadows = false;
  int packet_width = 1;       // camera rays one at a time, or in Embree packets (ray_batch.h: the same hits)
  bool batch_lights = false;  // a batch's shadow rays are traced with it (where shadows are opaque)
  // Painterly's broken edge measured from the silhouette lines needs them before shading.
  std::vector<SilhouetteDistanceField> silhouettes;
  // For `motion`: the frames before and after and their cameras at this image's size (null: none).
  const Camera* previous_camera = nullptr;
  const Camera* next_camera = nullptr;
};

// What one tile's worker reuses from sample to sample, and the rays it traced.
struct TileState {
  ShadingPoint point;
  ShadeResult result;
  std::vector<LightSample> lights;
  PixelAccumulator pixel;
  std::vector<CryptomatteRanking> rankings;  // one per Cryptomatte layer
  uint64_t shadow_rays = 0, camera_rays = 0;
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
bool shade_along_ray(const FrameContext& frame, const Ray& ray, const RayBatch* batch, size_t batch_index,
                     TileState& state, RaySample& sample, FirstSurface&& on_surface, EverySurface&& on_coverage) {
  const RenderScene& scene = frame.scene;
  const Camera& camera = frame.camera;
  const RenderOptions& options = frame.options;
  const std::vector<SilhouetteDistanceField>& silhouettes = frame.silhouettes;
  ShadingPoint& point = state.point;
  ShadeResult& result = state.result;
  std::vector<LightSample>& lights = state.lights;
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
    if (first && frame.batch_lights) {
      const LightSample* traced = batch->lights(batch_index);
      lights.assign(traced, traced + scene.desc().lights.size());
      state.shadow_rays += uint64_t(batch->shadow_rays(batch_index));
    } else {
      state.shadow_rays += sample_lights(scene, point.P, Ng_facing, lights, frame.see_through_shadows);
    }
    const Look& look = *scene.objects()[hit.instance].look;
    result.begin_aovs(frame.aovs_of_object[hit.instance]);
    look.shade(point, lights, result);
    if (options.solo_layer >= 0) keep_only_layer(result.stack, size_t(options.solo_layer));
    const float coverage = clamp01(result.stack.coverage) * clamp01(point.alpha);
    const Rgb color = composite(result.stack, frame.settings.paper);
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

// The tile loop, after Mitsuba 3's render_block → render_sample → ImageBlock::put:
// render_tile walks a tile's pixels (in ray packets or one ray at a time),
// render_sample follows one camera ray through the surfaces it meets and adds
// what it gathers to its pixel, and put_pixel writes the finished pixel to the film.

// One pass of the tile loop: each wanted pixel (all when `wanted` is empty)
// from `samples` samples of `sampler`, and, in adaptive sampling's first
// pass, what each pixel saw (`probes`).
struct TilePass {
  const PixelSampler& sampler;
  int samples = 1;
  std::vector<PixelProbe>* probes = nullptr;
  const std::vector<uint8_t>& wanted;
};

// Sample `s` of pixel (x, y): the camera ray through its offset from the pixel's centre.
Ray camera_ray(const FrameContext& frame, const PixelSampler& sampler, int x, int y, int s) {
  const Vec2f offset = sampler.offset(x, y, s);
  return frame.camera.generate_ray(float(x) + 0.5f + offset.x(), float(y) + 0.5f + offset.y());
}

// The AOVs of a sample's first shaded surface, added to its pixel: the
// look's (those the film asked of it), the renderer's own and `motion`.
void add_sample_aovs(const FrameContext& frame, const ShadingPoint& first, const ShadeResult& result, const Look& look,
                     PixelAccumulator& pixel) {
  const FilmLayout& layout = frame.layout;
  for (const AovRoute& route : layout.routes) {
    float* target = &pixel.sums[route.first_channel];
    if (!route.builtin) {
      if (route.look != &look) continue;
      for (int k = 0; k < route.components; ++k) target[k] += result.aov_values[route.source_offset + k];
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
    const std::optional<Vec2f> now = frame.camera.project(first.P);
    const std::optional<Vec2f> before =
        frame.previous_camera ? film_position_in(*frame.options.previous_frame, *frame.previous_camera, first) : std::nullopt;
    const std::optional<Vec2f> after =
        frame.next_camera ? film_position_in(*frame.options.next_frame, *frame.next_camera, first) : std::nullopt;
    if (now && before) target[0] += before->x() - now->x(), target[1] += now->y() - before->y();
    if (now && after) target[2] += now->x() - after->x(), target[3] += after->y() - now->y();
  }
}

// One camera sample of a pixel: the surfaces along `ray` shaded (its first
// hit from `batch` when given), their colour and coverage and the first
// one's AOVs added to the tile's pixel, their Cryptomatte weights to its
// rankings, and, for adaptive sampling, what it saw to `probe`
// (`hitting_samples`: the pixel's samples before it that hit). Returns
// whether it hit anything.
bool render_sample(const FrameContext& frame, const Ray& ray, const RayBatch* batch, size_t batch_index,
                   TileState& state, PixelProbe* probe, int hitting_samples) {
  PixelAccumulator& pixel = state.pixel;
  RaySample sample;
  bool sample_hit = false;
  const bool shaded = shade_along_ray(
      frame, ray, batch, batch_index, state, sample,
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
        add_sample_aovs(frame, first, shaded_result, look, pixel);
      },
      [&](int object_index, float weight) {
        for (size_t k = 0; k < state.rankings.size(); ++k)
          state.rankings[k].add(frame.layout.cryptomatte[k].object_ids[size_t(object_index)], weight);
      });
  if (shaded) {
    for (int c = 0; c < 3; ++c) pixel.sums[c] += sample.color[c];
    pixel.sums[3] += sample.coverage;
  }
  return sample_hit;
}

// The film's part (ImageBlock::put): pixel (x, y) from the tile's
// accumulated `samples` samples. Colour and coverage average over all
// samples (filter weights are 1); AOVs over the samples that hit, so edges
// keep real values.
void put_pixel(const FrameContext& frame, TileState& state, int samples, int x, int y, ImageBuffer& film) {
  const PixelAccumulator& pixel = state.pixel;
  float* out = film.pixel(x, y);
  for (int c = 0; c < 4; ++c) out[c] = pixel.sums[c] / float(samples);
  const float hit_weight = pixel.hits > 0 ? 1.0f / float(pixel.hits) : 0.0f;
  for (int c = 4; c < frame.channel_count; ++c) out[c] = pixel.sums[c] * hit_weight;
  for (const AovRoute& route : frame.layout.routes)
    if (route.builtin && route.which == BuiltinAov::objectid) out[route.first_channel] = pixel.first_object;
  for (size_t k = 0; k < state.rankings.size(); ++k)
    state.rankings[k].write(out + frame.layout.cryptomatte[k].first_channel, samples);
}

// One pixel: its samples, then the film. With `batch`, its samples are the
// batch's rays from `first_ray` on, already traced to their first hits.
void render_pixel(const FrameContext& frame, const TilePass& pass, int x, int y, TileState& state,
                  const RayBatch* batch, size_t first_ray, ImageBuffer& film) {
  PixelAccumulator& pixel = state.pixel;
  pixel.sums.assign(frame.channel_count, 0.0f);
  pixel.hits = 0;
  pixel.first_object = 0.0f;
  for (CryptomatteRanking& ranking : state.rankings) ranking.clear();
  PixelProbe* probe = pass.probes ? &(*pass.probes)[size_t(y) * frame.settings.width + x] : nullptr;
  int hitting_samples = 0;
  for (int s = 0; s < pass.samples; ++s) {
    const Ray ray = batch ? batch->ray(first_ray + size_t(s)) : camera_ray(frame, pass.sampler, x, y, s);
    if (render_sample(frame, ray, batch, first_ray + size_t(s), state, probe, hitting_samples)) ++hitting_samples;
  }
  if (probe && hitting_samples > 0 && hitting_samples < pass.samples) probe->mixed = true;
  state.camera_rays += uint64_t(pass.samples);
  put_pixel(frame, state, pass.samples, x, y, film);
}

// One tile [x0, x1) × [y0, y1) of `pass`; returns false, leaving it
// unfinished, once `stopped()` says so (the film is then dropped).
template <typename Stopped>
bool render_tile(const FrameContext& frame, const TilePass& pass, int x0, int y0, int x1, int y1, const Stopped& stopped,
                 TileState& state, ImageBuffer& film) {
  auto is_wanted = [&](int x, int y) { return pass.wanted.empty() || pass.wanted[size_t(y) * frame.settings.width + x]; };
  if (frame.packet_width == 1) {
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) {
        if (stopped()) return false;
        if (is_wanted(x, y)) render_pixel(frame, pass, x, y, state, nullptr, 0, film);
      }
    return true;
  }
  // Pixels in strips two rows high, column by column (2×N blocks), a
  // batch's rays traced together; each pixel is the same whatever the order.
  RayBatch batch;
  std::vector<Eigen::Vector2i> batch_pixels;
  auto flush = [&] {
    batch.trace(frame.scene, frame.packet_width, frame.batch_lights);
    for (size_t k = 0; k < batch_pixels.size(); ++k) {
      if (stopped()) return;
      const Eigen::Vector2i& p = batch_pixels[k];
      render_pixel(frame, pass, p.x(), p.y(), state, &batch, k * size_t(pass.samples), film);
    }
    batch.clear();
    batch_pixels.clear();
  };
  for (int y = y0; y < y1; y += 2)
    for (int x = x0; x < x1; ++x)
      for (int row = y; row < std::min(y + 2, y1); ++row) {
        if (!is_wanted(x, row)) continue;
        for (int s = 0; s < pass.samples; ++s) batch.add(camera_ray(frame, pass.sampler, x, row, s));
        batch_pixels.push_back(Eigen::Vector2i(x, row));
        if (batch.size() >= kRaysPerBatch) {
          flush();
          if (stopped()) return false;
        }
      }
  flush();
  return !stopped();
}

// Every tile of `pass`, in parallel; adds the rays traced to the counts.
void render_pass(const FrameContext& frame, const TilePass& pass, int pass_index, int passes, ImageBuffer& film,
                 std::atomic<uint64_t>& camera_rays, std::atomic<uint64_t>& shadow_rays) {
  for_each_tile(
      frame.settings, frame.options,
      [&](int x0, int y0, int x1, int y1, const auto& stopped) {
        TileState state;
        state.rankings.resize(frame.layout.cryptomatte.size());
        if (!render_tile(frame, pass, x0, y0, x1, y1, stopped, state, film)) return;
        camera_rays += state.camera_rays;
        shadow_rays += state.shadow_rays;
      },
      pass_index, passes);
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
  // The cameras of the frames before and after, at this image's size (for `motion`).
  std::optional<ImageSettings> previous_image, next_image;
  if (layout.motion_channel >= 0 && options.previous_frame) previous_image = image_settings(*options.previous_frame, options);
  if (layout.motion_channel >= 0 && options.next_frame) next_image = image_settings(*options.next_frame, options);
  FrameContext frame(scene, options, settings, camera, layout);
  frame.channel_count = film.channel_count();
  for (const RenderObject& object : scene.objects()) frame.aovs_of_object.push_back(&layout.look_requests.at(object.look));
  frame.see_through_shadows = has_see_through_materials(scene);
  frame.packet_width = ray_packet_width(scene, options);
  frame.batch_lights = !frame.see_through_shadows;
  frame.silhouettes = silhouette_distance_fields(scene, camera, options.threads);
  if (previous_image) frame.previous_camera = &previous_image->camera(*options.previous_frame);
  if (next_image) frame.next_camera = &next_image->camera(*options.next_frame);

  std::atomic<uint64_t> camera_rays{0}, shadow_rays{0};
  const int first_spp = first_pass_spp(settings);
  if (first_spp == settings.spp) {
    render_pass(frame, TilePass{sampler, settings.spp, nullptr, {}}, 0, 1, film, camera_rays, shadow_rays);
  } else {
    // Adaptive sampling: a first pass of a few samples everywhere, then every sample where it disagrees.
    const PixelSampler first_sampler(first_spp, settings.seed, options.frame, settings.filter, settings.filter_radius);
    std::vector<PixelProbe> probes(size_t(settings.width) * settings.height);
    render_pass(frame, TilePass{first_sampler, first_spp, &probes, {}}, 0, 2, film, camera_rays, shadow_rays);
    const std::vector<uint8_t> refine = pixels_to_refine(film, probes, settings.adaptive_threshold);
    render_pass(frame, TilePass{sampler, settings.spp, nullptr, refine}, 1, 2, film, camera_rays, shadow_rays);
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
