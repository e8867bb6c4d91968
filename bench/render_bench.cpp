// make bench: timings measured as ratios against a baseline run in the same
// process, on the same scene and rays (the rule of the repo: speed is
// measured here, never asserted in tests).
//
// phong vs visibility: the demo scene at 1920×1080, 1 spp, rendered with the
// phong look, beside a baseline that traces exactly the same camera and shadow
// rays with Embree and nothing else. Target: phong ≤ 1.5× the baseline.
#include "bench_timing.h"
#include "render/renderer.h"
#include "scene/scene_loader.h"

#include <tbb/info.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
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

}  // namespace

int main() {
  bench_phong_against_visibility();
  return 0;
}
