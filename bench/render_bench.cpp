// make bench: timings measured as ratios against a baseline run in the same
// process, on the same scene and rays (the rule of the repo: speed is
// measured here, never asserted in tests).
//
// phong vs visibility: the demo scene at 1920×1080, 1 spp, rendered with the
// phong look, beside a baseline that traces exactly the same camera and shadow
// rays with Embree and nothing else. Target: phong ≤ 1.5× the baseline.
//
// Coherent rays (issue 16): the same camera and shadow rays traced one at a
// time (rtcIntersect1/rtcOccluded1) and as Embree packets of 4, 8 and 16
// (the renderer's batches: strips of two rows, rays of neighbouring samples
// together), at 1 and 16 spp, in Mrays/s; then phong and watercolor renders
// of the demo with single rays and with the widest packets.
#include "bench_timing.h"
#include "render/renderer.h"
#include "scene/scene_loader.h"

#include <tbb/info.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace {

using namespace limner;
using bench::median_seconds;

void bench_phong_against_visibility() {
  const SceneDesc scene = load_demo_scene({"render.width=1920", "render.height=1080", "render.spp=1"});
  const RenderScene render_scene(scene, RenderSceneOptions{"phong"});
  RenderOptions options;
  RenderStats stats;
  const double baseline = median_seconds(5, [&] { trace_visibility_only(render_scene, options, &stats); });
  const uint64_t rays = stats.camera_rays + stats.shadow_rays;
  const double phong = median_seconds(5, [&] { render_image(render_scene, options); });
  std::printf("phong vs visibility-only (demo scene, 1920x1080, 1 spp, %d threads, %llu rays)\n",
              tbb::info::default_concurrency(), (unsigned long long)rays);
  std::printf("  visibility-only baseline: %8.1f ms  (%.1f Mrays/s)\n", baseline * 1e3, rays / baseline / 1e6);
  std::printf("  phong:                    %8.1f ms\n", phong * 1e3);
  std::printf("  ratio phong / baseline:   %8.2f   (target <= 1.5)\n", phong / baseline);
}

void bench_ray_packets() {
  for (const char* spp : {"render.spp=1", "render.spp=16"}) {
    const SceneDesc scene = load_demo_scene({"render.width=1920", "render.height=1080", spp});
    const RenderScene render_scene(scene, RenderSceneOptions{"phong"});
    RenderOptions options;
    options.ray_packet_width = 1;
    RenderStats stats;
    const double single = median_seconds(3, [&] { trace_visibility_only(render_scene, options, &stats); });
    const uint64_t rays = stats.camera_rays + stats.shadow_rays;
    std::printf("camera + shadow rays, demo scene, 1920x1080, %s, %d threads, %llu rays\n", spp,
                tbb::info::default_concurrency(), (unsigned long long)rays);
    std::printf("  single rays:        %8.1f ms  %6.2f Mrays/s\n", single * 1e3, rays / single / 1e6);
    for (int width : {4, 8, 16}) {
      options.ray_packet_width = width;
      const double packets = median_seconds(3, [&] { trace_visibility_only(render_scene, options, &stats); });
      std::printf("  packets of %2d:      %8.1f ms  %6.2f Mrays/s  (%.2fx single)\n", width, packets * 1e3,
                  rays / packets / 1e6, single / packets);
    }
  }
  for (const char* look : {"phong", "watercolor"}) {
    const SceneDesc scene = load_demo_scene({"render.width=960", "render.height=540", "render.spp=4"});
    const RenderScene render_scene(scene, RenderSceneOptions{look});
    RenderOptions options;
    options.ray_packet_width = 1;
    const double single = median_seconds(3, [&] { render_image(render_scene, options); });
    options.ray_packet_width = 0;
    const double packets = median_seconds(3, [&] { render_image(render_scene, options); });
    std::printf("%s render, demo scene, 960x540, 4 spp (adaptive): single rays %.1f ms, packets of %d %.1f ms (%.2fx)\n",
                look, single * 1e3, render_scene.embree().native_packet_width(), packets * 1e3, single / packets);
  }
}

}  // namespace

int main(int argc, char** argv) {
  // `render_bench packets`: only the ray packet figures.
  if (argc > 1 && std::string(argv[1]) == "packets") {
    bench_ray_packets();
    return 0;
  }
  bench_phong_against_visibility();
  bench_ray_packets();
  return 0;
}
