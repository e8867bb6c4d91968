// make bench: the painterly look against phong on the same scene and rays.
//
// The painterly demo (examples/painterly/still-life.json: a still life of
// built-in meshes, five stroke layers, noise, outlines and bump) at
// 1920×1080, 1 spp, rendered with its painterly styles and with every object
// switched to phong (`--look phong`), both in this process, each the median
// of several runs after a warm-up, with ray packets and with single rays.
// Target: painterly ≤ 2× phong (issue 16).
// Speed is measured here, never asserted in tests.
#include "bench_timing.h"
#include "render/renderer.h"
#include "scene/scene_loader.h"

#include <tbb/info.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace {

using namespace limner;
using bench::median_seconds;

int bench_painterly_against_phong(int runs) {
  const std::string file = std::string(LIMNER_SOURCE_DIR) + "/examples/painterly/still-life.json";
  const SceneDesc scene = load_scene_file(file, {"render.width=1920", "render.height=1080", "render.spp=1"});
  const RenderScene painterly_scene(scene);
  const RenderScene phong_scene(scene, RenderSceneOptions{"phong"});
  RenderOptions options;
  RenderStats stats;
  const double phong = median_seconds(runs, [&] { render_image(phong_scene, options, &stats); });
  const uint64_t rays = stats.camera_rays + stats.shadow_rays;
  const double painterly = median_seconds(runs, [&] { render_image(painterly_scene, options); });
  std::printf("painterly vs phong (examples/painterly/still-life.json, 1920x1080, 1 spp, %d threads, %llu rays)\n",
              tbb::info::default_concurrency(), (unsigned long long)rays);
  std::printf("  phong:                     %8.1f ms\n", phong * 1e3);
  std::printf("  painterly:                 %8.1f ms\n", painterly * 1e3);
  std::printf("  ratio painterly / phong:   %8.2f   (target <= 2, issue 16)\n", painterly / phong);
  // The same two renders with camera and shadow rays traced one at a time (before issue 16's packets).
  options.ray_packet_width = 1;
  const double phong_single = median_seconds(runs, [&] { render_image(phong_scene, options); });
  const double painterly_single = median_seconds(runs, [&] { render_image(painterly_scene, options); });
  std::printf("  single rays: phong %.1f ms, painterly %.1f ms, ratio %.2f (packets: %.2fx, %.2fx faster)\n",
              phong_single * 1e3, painterly_single * 1e3, painterly_single / phong_single, phong_single / phong,
              painterly_single / painterly);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // An optional argument sets the number of timed runs (default 5).
  const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  return bench_painterly_against_phong(runs);
}
