// make bench: the watercolor look (Lum & Ma 2001) — its per-mesh
// preparation and its rendering cost against phong in the same process.
//
// 1. Preparation of the demo teapot at its subdivision level (2), from a cold
//    cache: the whole RenderScene (Loop subdivision for tracing, then the
//    look's preparation: limit curvature, orientation, streamlines, Fast LIC
//    of every layer), and its steps one by one. Target: ≤ 1 s on 2 cores.
// 2. The same for a mesh of about a million triangles (the built-in torus,
//    4096 triangles, subdivided 4 times: 1,048,576 triangles). Each against
//    the Embree BVH build of its traced mesh in the same run (issue 16's
//    target: the whole preparation <= 10x the BVH build).
//    The adaptive LIC's share (issue 11: within 1.5× of the preparation
//    without it) is printed for each.
// 2b. The same for a torus of 1,048,576 triangles made in the bench and
//    traced as it is (subdivision 0), as a scan would be.
// 3. The demo at 1920×1080, 1 spp, once prepared: watercolor against phong
//    (the same scene with --look phong), medians of 5 runs after a warm-up.
//    Target: watercolor ≤ 3× phong.
// 4. A 128×128 preview of the demo once prepared (1 spp, and the demo's own
//    16 spp). Target: ≤ 20 ms.
#include "bench_timing.h"
#include "geometry/curvature.h"
#include "geometry/direction_field.h"
#include "look/object_size.h"
#include "look/surface_preparation.h"
#include "look/watercolor_look.h"
#include "render/renderer.h"
#include "scene/builtin_meshes.h"
#include "scene/scene_loader.h"

#include <tbb/info.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace {

using namespace limner;
using bench::median_seconds;
using bench::seconds;

// The demo style's texture keys on `control` (what its preparation builds).
std::vector<LicTextureKey> texture_keys(const WatercolorLook& look, const TriangleMesh& control) {
  std::vector<LicTextureKey> keys;
  for (const WatercolorLayer& layer : look.parameters().layers)
    if (layer.texture.enabled()) keys.push_back(layer.texture.resolved(mesh_size(control)));
  return keys;
}

// Times each step of preparing `control` at `level` with the demo's layers;
// `whole`: the cold RenderScene's time, for issue 11's ratio of the adaptive LIC.
void print_preparation_steps(const TriangleMesh& control, int level, const WatercolorLook& look, double whole) {
  SubdividedSurface subdivided;
  const double subdivision = seconds([&] { subdivided = subdivide_with_curvature(control, level); });
  MeshAdjacency adjacency;
  const double adjacency_time = seconds([&] { adjacency = build_adjacency(subdivided.mesh); });
  const CurvatureField& c = subdivided.curvature;
  const double orientation = seconds([&] {
    orient_direction_field(subdivided.mesh, adjacency, c.d1, c.normals, c.k1, c.k2, look.parameters().orientation);
  });
  const auto surface = prepare_surface(control, level, look.parameters().orientation);
  const std::vector<LicTextureKey> keys = texture_keys(look, control);
  const double streamlines = seconds([&] {
    for (const LicTextureKey& key : keys) surface->streamlines(key.follow);
  });
  std::vector<std::shared_ptr<const LicTexture>> built;
  const double textures = seconds([&] { built = surface->lic_textures(keys); });
  // What the coarse triangles' patches add to preparation: their layout (they
  // are filled as the render meets them), which lic_textures made above.
  const double coarse = seconds([&] {
    for (size_t k = 0; k < keys.size(); ++k)
      LicPatches(surface->streamlines(keys[k].follow), lic_source_field(keys[k]), keys[k].lic,
                 kLicPatchSpacing * keys[k].noise.noise_scale, built[k]->vertex_values());
  });
  std::printf("    subdivision + limit curvature: %8.1f ms\n", subdivision * 1e3);
  std::printf("    adjacency:                     %8.1f ms\n", adjacency_time * 1e3);
  std::printf("    orientation + smoothing:       %8.1f ms\n", orientation * 1e3);
  std::printf("    streamlines:                   %8.1f ms\n", streamlines * 1e3);
  std::printf("    Fast LIC, %zu layer textures:   %8.1f ms\n", keys.size(), textures * 1e3);
  std::printf("    coarse-triangle patches:       %8.1f ms   (their layout, of the Fast LIC step)\n", coarse * 1e3);
  // Issue 11: the adaptive LIC (patches on coarse triangles) adds only that
  // per-triangle pass to the preparation (no switch turns it off), so today's
  // preparation against the same without it, in this run:
  const double lic_steps = streamlines + textures - coarse;
  std::printf("  adaptive LIC: the look's LIC steps with the pass / without it %.3f, the whole RenderScene %.3f"
              " (target <= 1.5)\n",
              (lic_steps + coarse) / lic_steps, whole / (whole - coarse));
}

void bench_preparation(const char* label, const SceneDesc& scene, int runs) {
  const size_t control_triangles = scene.objects[0].mesh->triangle_count();
  const int level = scene.objects[0].subdivision;
  size_t triangles = 0;
  const double whole = median_seconds(
      runs,
      [&] {
        const RenderScene render_scene(scene);
        triangles = render_scene.objects()[0].prepared.render_mesh->triangle_count();
      },
      0);
  std::printf("%s: %zu control triangles, subdivision %d -> %zu triangles (%d threads, cold cache, median of %d)\n",
              label, control_triangles, level, triangles, tbb::info::default_concurrency(), runs);
  std::printf("  RenderScene (tracing mesh + watercolor preparation): %8.1f ms\n", whole * 1e3);
  const RenderScene render_scene(scene);
  // Issue 16's yardstick, in the same run: the Embree BVH of the traced mesh alone.
  const TriangleMesh& traced = *render_scene.objects()[0].prepared.render_mesh;
  const double bvh = median_seconds(runs, [&] { const EmbreeMeshScene built(shared_embree_device(), traced); }, 0);
  std::printf("  its Embree BVH build alone:                          %8.1f ms; RenderScene / BVH %.1f (target <= 10)\n",
              bvh * 1e3, whole / bvh);
  const double warm = median_seconds(3, [&] { const RenderScene again(scene); }, 0);
  std::printf("  the same with the caches warm (a re-render):         %8.1f ms\n", warm * 1e3);
  std::printf("  steps:\n");
  print_preparation_steps(*scene.objects[0].mesh, level,
                          dynamic_cast<const WatercolorLook&>(*render_scene.objects()[0].look), whole);
}

// A mesh of 1,048,576 triangles made here, traced as it is (subdivision 0), like a scan.
SceneDesc million_triangle_scan() {
  SceneDesc scene = load_demo_scene({"objects.0.subdivision=0"});
  auto mesh = std::make_shared<TriangleMesh>(make_torus(1.0f, 0.35f, 1024, 512));
  scene.objects[0].mesh = mesh;
  scene.objects[0].mesh_source = "bench:torus-1M";
  return scene;
}

void bench_watercolor_against_phong() {
  const SceneDesc scene = load_demo_scene({"render.width=1920", "render.height=1080", "render.spp=1"});
  const RenderScene watercolor(scene);
  const RenderScene phong(scene, RenderSceneOptions{"phong"});
  RenderOptions options;
  RenderStats stats;
  const double phong_time = median_seconds(5, [&] { render_image(phong, options, &stats); });
  const double watercolor_time = median_seconds(5, [&] { render_image(watercolor, options); });
  const double visibility = median_seconds(5, [&] { trace_visibility_only(watercolor, options); });
  std::printf("demo at 1920x1080, 1 spp, prepared (%d threads, median of 5 after a warm-up)\n",
              tbb::info::default_concurrency());
  std::printf("  visibility only (rays): %8.1f ms\n", visibility * 1e3);
  std::printf("  phong:                  %8.1f ms\n", phong_time * 1e3);
  std::printf("  watercolor:             %8.1f ms\n", watercolor_time * 1e3);
  std::printf("  ratio watercolor/phong: %8.2f   (target <= 3)\n", watercolor_time / phong_time);
}

void bench_preview() {
  for (int spp : {1, 16}) {
    const SceneDesc scene =
        load_demo_scene({"render.width=128", "render.height=128", "render.spp=" + std::to_string(spp)});
    const RenderScene render_scene(scene);
    const double time = median_seconds(21, [&] { render_image(render_scene, RenderOptions{}); }, 3);
    std::printf("128x128 preview of the demo, %2d spp, prepared: %6.2f ms   (target <= 20 ms)\n", spp, time * 1e3);
  }
}

}  // namespace

// Arguments name the parts to run (default: all): teapot, teapot4 (the demo
// at level 4, the serve edit's mesh), torus, scan, render, preview.
int main(int argc, char** argv) {
  const std::vector<std::string> parts(argv + 1, argv + argc);
  auto wanted = [&](const char* part) {
    return parts.empty() || std::find(parts.begin(), parts.end(), part) != parts.end();
  };
  if (wanted("teapot")) bench_preparation("teapot (the demo)", load_demo_scene({}), 5);
  if (wanted("teapot4"))
    bench_preparation("teapot at level 4 (the serve edit's mesh)",
                      load_demo_scene({"objects.0.subdivision=4", "render.dicing_rate=0"}), 1);
  if (wanted("torus"))
    bench_preparation("torus, about a million triangles",
                      load_demo_scene({"objects.0.mesh=builtin:torus", "objects.0.subdivision=4", "render.dicing_rate=0"}), 1);
  if (wanted("scan"))
    bench_preparation("a torus of 1,048,576 triangles made in the bench, not subdivided", million_triangle_scan(), 3);
  if (wanted("render")) bench_watercolor_against_phong();
  if (wanted("preview")) bench_preview();
  return 0;
}
