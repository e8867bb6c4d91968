#include "render/scene_lines.h"

#include "core/stop_request.h"
#include "lines/feature_edges.h"
#include "lines/feature_lines.h"
#include "lines/intersection_lines.h"
#include "lines/line_visibility.h"
#include "lines/mesh_orientation.h"
#include "lines/ridges_valleys.h"
#include "lines/shared_borders.h"
#include "lines/stroke_builder.h"
#include "lines/suggestive_contours.h"
#include "look/lined_look.h"
#include "material/material.h"
#include "render/light_sampling.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <map>
#include <optional>
#include <memory>

namespace limner {

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The camera as the line layer needs it, read off two of its rays (the centre
// pixel's and its right neighbour's): orthographic rays share a direction.
FilmProjection film_projection(const Camera& camera) {
  const float cx = 0.5f * float(camera.width()), cy = 0.5f * float(camera.height());
  const Ray center = camera.generate_ray(cx, cy), right = camera.generate_ray(cx + 1.0f, cy);
  FilmProjection film;
  film.project = [&camera](const Vec3f& p) { return camera.project(p); };
  film.eye = center.origin;
  film.direction = center.direction;
  film.orthographic = (right.direction - center.direction).squaredNorm() < 1e-14f;
  film.pixel_size = (right.origin - center.origin).norm();
  film.footprint_per_distance = (right.direction / right.direction.dot(center.direction) - center.direction).norm();
  return film;
}

// The material's base colour as one colour: its factor × the texture's mean
// (the top of its mip pyramid); white without a material.
Rgb mean_base_color(const RenderObject& object) {
  const Material* material = object.prepared.desc ? object.prepared.desc->material.get() : nullptr;
  if (!material) return Rgb::Ones();
  Rgb color = material->base_color_factor.head<3>().array();
  if (material->base_color_texture && material->base_color_texture->image) {
    const TextureImage& image = *material->base_color_texture->image;
    color *= image.texel(image.level_count() - 1, 0, 0, TextureWrap::Repeat, TextureWrap::Repeat).head<3>().array();
  }
  return color.max(0.0f);
}

// The object's size and distance, for widths as a fraction of the object and by depth.
StrokeContext stroke_context(const RenderObject& object, int index, const FilmProjection& camera) {
  Vec3f lower, upper;
  object.prepared.render_mesh->bounds(lower, upper);
  const Vec3f center = transform_point(object.object_to_world, 0.5f * (lower + upper));
  const float radius =
      0.5f * (transform_point(object.object_to_world, upper) - transform_point(object.object_to_world, lower)).norm();
  StrokeContext context;
  context.object = index;
  context.object_distance = camera.orthographic ? std::max(1e-6f, (center - camera.eye).dot(camera.direction))
                                                : std::max(1e-6f, (center - camera.eye).norm());
  context.object_radius_pixels = radius / camera.footprint(context.object_distance);
  context.object_size = std::max(0.5f * (upper - lower).norm(), 1e-20f);
  context.material_color = mean_base_color(object);
  return context;
}

// A surface hides a line where its material is at least half opaque there:
// alpha 0 or 1 for MASK (glTF's cutoff already applied), the product for
// BLEND, 1 without a material. The renderer sees through the same surfaces
// (shade_along_ray); a line behind glass of alpha < 1/2 stays visible.
constexpr float kOccludingAlpha = 0.5f;

bool occludes(const RenderObject& object, const RayHit& hit) {
  const Material* material = object.prepared.desc ? object.prepared.desc->material.get() : nullptr;
  if (!material || material->alpha_mode == AlphaMode::Opaque) return true;
  const MaterialLookup lookup{object.prepared.render_mesh.get(), hit.triangle, hit.barycentric, &object.object_to_world,
                              0.0f};
  return material_base_color(*material, lookup).w() >= kOccludingAlpha;
}

// Quantitative invisibility against the scene's BVH: every surface crossed,
// see-through ones (which do not count) included, up to a bound; `rays`
// counts the rays cast.
SurfaceCounter surface_counter(const RenderScene& scene, std::atomic<uint64_t>& rays) {
  return [&scene, &rays](const Vec3f& origin, const Vec3f& target, int max) {
    Vec3f direction = target - origin;
    const float length = direction.norm();
    if (!(length > 0.0f)) return 0;
    direction /= length;
    const float scale = scene.scene_scale();
    int count = 0;
    float t_near = 0.0f;
    for (int surfaces = 0; count < max && surfaces < 4 * max; ++surfaces) {
      rays.fetch_add(1, std::memory_order_relaxed);
      const RayHit hit = scene.embree().intersect(origin, direction, t_near, length);
      if (!hit.hit) break;
      count += occludes(scene.objects()[hit.instance], hit);
      t_near = hit.t + 1e-6f * scale + 1e-6f * hit.t;  // past this surface, toward the next
    }
    return count;
  };
}

// The camera in `object`'s own space, where its lines are extracted.
LineView object_view(const RenderObject& object, const FilmProjection& film) {
  const Mat4f world_to_object = object.object_to_world.inverse();
  LineView view;
  view.eye = transform_point(world_to_object, film.eye);
  view.orthographic = film.orthographic;
  view.direction = transform_vector(world_to_object, film.direction);
  view.mirrored = object.object_to_world.topLeftCorner<3, 3>().determinant() < 0.0f;
  return view;
}

// The light reaching a line's point as a fraction of what would reach it
// from every light facing it unshadowed: Σ lum·max(0, N·L)·visibility / Σ lum
// over the non-ambient lights (the luminance of each one's radiance there);
// 1 where no light has a direction.
float light_fraction(const RenderScene& scene, const ChainSample& sample, std::vector<LightSample>& lights) {
  sample_lights(scene, sample.world_point, sample.world_normal, lights);
  float reaching = 0.0f, total = 0.0f;
  for (const LightSample& light : lights) {
    if (light.ambient) continue;
    const float lum = luminance(light.radiance);
    total += lum;
    reaching += lum * std::max(0.0f, light.L.dot(sample.world_normal)) * light.visibility;
  }
  return total > 0.0f ? clamp01(reaching / total) : 1.0f;
}

// Width by light (LineStyle::shadow): thicker where less light reaches.
void scale_widths_by_light(const RenderScene& scene, float amount, std::vector<SampledChain>& chains) {
  if (!(amount > 0.0f)) return;
  std::vector<LightSample> lights;
  for (SampledChain& chain : chains)
    for (ChainSample& sample : chain.samples)
      sample.width_scale *= 1.0f + amount * (1.0f - light_fraction(scene, sample, lights));
}

bool draws_intersections(const RenderObject& object) {
  const LineStyle* style = line_style_of(object.look);
  return style && style->of(LineType::Intersection).enabled;
}

}  // namespace

std::vector<AovChannel> line_aov_channels() {
  return {{"lines.alpha", AovChannel::Kind::Scalar}, {"lines.type", AovChannel::Kind::Scalar}};
}

bool scene_has_lines(const RenderScene& scene) {
  for (const RenderObject& object : scene.objects())
    if (line_style_of(object.look)) return true;
  return false;
}

LineDrawing draw_scene_lines(const RenderScene& scene, const Camera& camera, int threads, LineDrawingStats* stats) {
  LineDrawing drawing;
  drawing.width = camera.width();
  drawing.height = camera.height();
  const FilmProjection film = film_projection(camera);
  for (size_t index = 0; index < scene.objects().size(); ++index) {
    const RenderObject& object = scene.objects()[index];
    drawing.object_names.push_back(object.prepared.desc->name);
    drawing.object_distances.push_back(stroke_context(object, int(index), film).object_distance);
    drawing.object_colors.push_back(mean_base_color(object));
  }
  const EmbreeScene& embree = scene.embree();
  const float scale = scene.scene_scale();
  std::atomic<uint64_t> rays{0};
  const SurfaceCounter count_surfaces = surface_counter(scene, rays);

  double extraction = 0.0, visibility = 0.0;
  std::map<std::pair<const TriangleMesh*, float>, FeatureEdges> edges_of;
  auto edges_for = [&](const TriangleMesh& mesh, float crease_angle) -> const FeatureEdges& {
    const auto key = std::pair(&mesh, crease_angle);
    auto found = edges_of.find(key);
    if (found == edges_of.end()) found = edges_of.emplace(key, build_feature_edges(mesh, crease_angle)).first;
    return found->second;
  };
  std::map<const TriangleMesh*, CurvatureField> curvature_of;
  auto curvature_for = [&](const TriangleMesh& mesh, const FeatureEdges& edges) -> const CurvatureField& {
    auto found = curvature_of.find(&mesh);
    if (found == curvature_of.end()) found = curvature_of.emplace(&mesh, welded_curvature(mesh, edges)).first;
    return found->second;
  };
  // Inside-out closed meshes, turned outward for their own lines (mesh_orientation.h).
  std::map<const TriangleMesh*, std::unique_ptr<TriangleMesh>> turned;
  auto outward = [&](const TriangleMesh& mesh) -> const TriangleMesh& {
    auto found = turned.find(&mesh);
    if (found == turned.end()) {
      std::unique_ptr<TriangleMesh> copy;
      if (is_inside_out(mesh, edges_for(mesh, 40.0f))) copy = std::make_unique<TriangleMesh>(turned_outward(mesh));
      found = turned.emplace(&mesh, std::move(copy)).first;
    }
    return found->second ? *found->second : mesh;
  };
  std::vector<std::vector<int>> partners;  // per object and edge: the object sharing that border, −1 none
  // Intersection curves between objects, drawn in the style of the first of the two that asks for them.
  auto draw_intersections = [&] {
    const auto start = std::chrono::steady_clock::now();
    std::vector<bool> draws;
    std::vector<PlacedEdges> objects;
    for (const RenderObject& object : scene.objects()) draws.push_back(draws_intersections(object));
    if (scene.objects().size() < 2 || std::find(draws.begin(), draws.end(), true) == draws.end()) return;
    for (const RenderObject& object : scene.objects()) {
      const LineStyle* style = line_style_of(object.look);
      const TriangleMesh& mesh = *object.prepared.render_mesh;
      objects.push_back({&mesh, &edges_for(mesh, style ? style->crease_angle_degrees : 40.0f), object.object_to_world,
                         partners.empty() ? nullptr : &partners[objects.size()]});
    }
    const SegmentHits hits = [&](int object, const Vec3f& a, const Vec3f& b, std::vector<SegmentHit>& out) {
      Vec3f direction = b - a;
      const float length = direction.norm();
      if (!(length > 0.0f)) return;
      direction /= length;
      float t_near = 0.0f;
      for (int k = 0; k < 16; ++k) {
        rays.fetch_add(1, std::memory_order_relaxed);
        const RayHit hit = embree.intersect(a, direction, t_near, length);
        if (!hit.hit) break;
        if (int(hit.instance) != object &&
            segment_crosses_surface(objects[hit.instance], int(hit.triangle), hit.barycentric, a, b, 1e-5f * scale))
          out.push_back({int(hit.instance), int(hit.triangle), a + hit.t * direction});
        t_near = hit.t + 1e-6f * scale + 1e-6f * hit.t;
      }
    };
    const auto toward_eye = [&](const Vec3f& p) -> Vec3f {
      return film.orthographic ? Vec3f(-film.direction) : Vec3f((film.eye - p).normalized());
    };
    const std::vector<IntersectionChain> chains = extract_intersection_lines(objects, draws, hits, toward_eye);
    extraction += seconds_since(start);
    for (const IntersectionChain& found : chains) {
      const int owner = draws[size_t(found.first)] ? found.first : found.second;
      const RenderObject& object = scene.objects()[size_t(owner)];
      std::vector<SampledChain> pieces =
          sample_chain_visibility(found.chain, Mat4f::Identity(), film, count_surfaces, scale);
      scale_widths_by_light(scene, line_style_of(object.look)->shadow, pieces);
      const StrokeContext context = stroke_context(object, owner, film);
      for (const SampledChain& piece : pieces) build_strokes(piece, *line_style_of(object.look), context, drawing.strokes);
    }
  };
  // Borders two objects share: material boundaries (drawn once, by the first
  // of the two whose style draws them) or, in one material, no line at all.
  auto shared_borders = [&] {
    std::vector<std::vector<SharedBorder>> shared(scene.objects().size());
    if (scene.objects().size() < 2) return shared;
    std::vector<PlacedEdges> objects;
    for (const RenderObject& object : scene.objects()) {
      const LineStyle* style = line_style_of(object.look);
      const TriangleMesh& mesh = *object.prepared.render_mesh;
      objects.push_back({&mesh, &edges_for(mesh, style ? style->crease_angle_degrees : 40.0f), object.object_to_world});
    }
    partners = shared_border_partners(objects, 1e-5f * scale);
    auto material_of = [&](size_t o) { return scene.objects()[o].prepared.desc->material.get(); };
    auto draws_material = [&](size_t o) {
      const LineStyle* style = line_style_of(scene.objects()[o].look);
      return style && style->of(LineType::Material).enabled;
    };
    for (size_t o = 0; o < partners.size(); ++o) {
      if (!line_style_of(scene.objects()[o].look)) continue;
      shared[o].assign(partners[o].size(), SharedBorder::Open);
      for (size_t e = 0; e < partners[o].size(); ++e) {
        const int p = partners[o][e];
        if (p < 0) continue;
        const size_t other = size_t(p);
        const bool owner = draws_material(o) && (o < other || !draws_material(other));
        shared[o][e] = material_of(o) != material_of(other) && owner ? SharedBorder::Material : SharedBorder::None;
      }
    }
    return shared;
  };
  auto work = [&] {
    const auto start_shared = std::chrono::steady_clock::now();
    const std::vector<std::vector<SharedBorder>> shared = shared_borders();
    extraction += seconds_since(start_shared);
    for (size_t index = 0; index < scene.objects().size(); ++index) {
      const RenderObject& object = scene.objects()[index];
      const LineStyle* style = line_style_of(object.look);
      if (!style) continue;
      auto start = std::chrono::steady_clock::now();
      const TriangleMesh& mesh = outward(*object.prepared.render_mesh);
      const FeatureEdges& edges = edges_for(mesh, style->crease_angle_degrees);
      const LineView view = object_view(object, film);
      EnabledLineTypes enabled;
      enabled.silhouette = style->of(LineType::Silhouette).enabled;
      enabled.crease = style->of(LineType::Crease).enabled;
      enabled.border = style->of(LineType::Border).enabled;
      enabled.material = style->of(LineType::Material).enabled;
      std::vector<LineChain> chains = extract_feature_lines(mesh, edges, view, enabled, shared[index]);
      if (style->of(LineType::Suggestive).enabled) {
        // The threshold is relative to the object's size: D_ŵ κ_r scales as 1/length².
        Vec3f lower, upper;
        mesh.bounds(lower, upper);
        const float radius = std::max(0.5f * (upper - lower).norm(), 1e-20f);
        std::vector<LineChain> suggestive = extract_suggestive_contours(
            mesh, edges, curvature_for(mesh, edges), view, style->suggestive_threshold / (radius * radius));
        chains.insert(chains.end(), std::make_move_iterator(suggestive.begin()),
                      std::make_move_iterator(suggestive.end()));
      }
      const bool ridges = style->of(LineType::Ridge).enabled, valleys = style->of(LineType::Valley).enabled;
      if (ridges || valleys) {
        // The thresholds are relative to the object's size: curvature scales as 1/length.
        Vec3f lower, upper;
        mesh.bounds(lower, upper);
        const float radius = std::max(0.5f * (upper - lower).norm(), 1e-20f);
        std::vector<LineChain> found = extract_ridges_and_valleys(
            mesh, edges, curvature_for(mesh, edges), ridges ? style->ridge_threshold / radius : -1.0f,
            valleys ? style->valley_threshold / radius : -1.0f);
        chains.insert(chains.end(), std::make_move_iterator(found.begin()), std::make_move_iterator(found.end()));
      }
      extraction += seconds_since(start);

      start = std::chrono::steady_clock::now();
      std::vector<std::vector<SampledChain>> sampled(chains.size());
      tbb::parallel_for(size_t(0), chains.size(), [&](size_t c) {
        throw_if_stop_requested();
        sampled[c] = sample_chain_visibility(chains[c], object.object_to_world, film, count_surfaces, scale);
        scale_widths_by_light(scene, style->shadow, sampled[c]);
      });
      visibility += seconds_since(start);

      const StrokeContext context = stroke_context(object, int(index), film);
      for (const std::vector<SampledChain>& pieces : sampled)
        for (const SampledChain& piece : pieces) build_strokes(piece, *style, context, drawing.strokes);
    }
    draw_intersections();
  };
  if (threads > 0) tbb::task_arena(threads).execute(work);
  else work();
  if (stats) {
    stats->extraction_seconds = extraction;
    stats->visibility_seconds = visibility;
    stats->visibility_rays = rays;
  }
  return drawing;
}

std::vector<SilhouetteDistanceField> silhouette_distance_fields(const RenderScene& scene, const Camera& camera,
                                                                int threads) {
  std::vector<float> reach;
  for (const RenderObject& object : scene.objects()) reach.push_back(object.look ? object.look->silhouette_reach_pixels() : 0.0f);
  if (std::none_of(reach.begin(), reach.end(), [](float r) { return r > 0.0f; })) return {};
  std::vector<SilhouetteDistanceField> fields(scene.objects().size());
  const FilmProjection film = film_projection(camera);
  std::atomic<uint64_t> rays{0};
  const SurfaceCounter count_surfaces = surface_counter(scene, rays);
  std::map<const TriangleMesh*, FeatureEdges> edges_of;
  auto work = [&] {
    for (size_t index = 0; index < scene.objects().size(); ++index) {
      if (!(reach[index] > 0.0f)) continue;
      const RenderObject& object = scene.objects()[index];
      const TriangleMesh& rendered = *object.prepared.render_mesh;
      // The crease angle does not change silhouettes.
      auto edges_of_mesh = [&](const TriangleMesh& mesh) -> const FeatureEdges& {
        auto found = edges_of.find(&mesh);
        if (found == edges_of.end()) found = edges_of.emplace(&mesh, build_feature_edges(mesh, 40.0f)).first;
        return found->second;
      };
      std::unique_ptr<TriangleMesh> turned;
      if (is_inside_out(rendered, edges_of_mesh(rendered))) turned = std::make_unique<TriangleMesh>(turned_outward(rendered));
      const TriangleMesh& mesh = turned ? *turned : rendered;
      std::optional<FeatureEdges> turned_edges;  // not cached: the copy's address may come again
      if (turned) turned_edges = build_feature_edges(mesh, 40.0f);
      const FeatureEdges& silhouette_edges = turned ? *turned_edges : edges_of_mesh(mesh);
      EnabledLineTypes only_silhouettes;
      only_silhouettes.crease = only_silhouettes.border = only_silhouettes.material = false;
      const std::vector<LineChain> chains =
          extract_feature_lines(mesh, silhouette_edges, object_view(object, film), only_silhouettes);
      std::vector<std::vector<SampledChain>> sampled(chains.size());
      tbb::parallel_for(size_t(0), chains.size(), [&](size_t c) {
        throw_if_stop_requested();
        sampled[c] = sample_chain_visibility(chains[c], object.object_to_world, film, count_surfaces,
                                             scene.scene_scale());
      });
      // Segments between visible samples, in chain order (the least distance does not depend on it).
      SilhouetteDistanceField field(camera.width(), camera.height(), reach[index]);
      for (const std::vector<SampledChain>& pieces : sampled)
        for (const SampledChain& piece : pieces) {
          const std::vector<ChainSample>& samples = piece.samples;
          const size_t n = samples.size();
          for (size_t i = 0; i + 1 < n + (piece.closed ? 1 : 0); ++i) {
            const ChainSample& a = samples[i];
            const ChainSample& b = samples[(i + 1) % n];
            if (a.invisibility == 0 && b.invisibility == 0) field.add_segment(a.film, b.film);
          }
        }
      fields[index] = std::move(field);
    }
  };
  if (threads > 0) tbb::task_arena(threads).execute(work);
  else work();
  return fields;
}

}  // namespace limner
