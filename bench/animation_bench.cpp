// make bench: an animation's frames after the first reuse the view-independent
// preparation (subdivision, curvature, direction field, LIC textures), so they
// should cost only loading, the ray-tracing structure and the render.
//
// 48 frames of examples/animation/turntable-watercolor.json (the teapot turns,
// the light moves) at 480×360, 1 spp, each loaded from a copy of the scene
// document, built into a RenderScene and rendered exactly as `limner render
// --frames` does (files are not written). Reports the first frame's time, the
// mean and the slowest of the other 47, their ratio, the preparation cache's
// counts and the peak resident memory (getrusage ru_maxrss).
#include "bench_timing.h"
#include "look/surface_preparation.h"
#include "render/renderer.h"
#include "scene/scene_loader.h"

#include <sys/resource.h>
#include <tbb/info.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <numeric>
#include <vector>

namespace {

using namespace limner;

using bench::seconds_since;

struct FrameTime {
  double load = 0.0, prepare = 0.0, render = 0.0;
  double total() const { return load + prepare + render; }
};

void bench_turntable() {
  const std::string file = std::string(LIMNER_SOURCE_DIR) + "/examples/animation/turntable-watercolor.json";
  const std::vector<std::string> overrides = {"render.width=480", "render.height=360", "render.spp=1"};
  const std::shared_ptr<JsonDocument> base = read_scene_document(file);
  const Animation animation = read_scene_animation(*base, overrides);
  PreparationCache cache;  // one for the sequence, as `limner render` has
  RenderSceneOptions scene_options;
  scene_options.cache = &cache;

  std::vector<FrameTime> times;
  for (int frame = animation.first_frame; frame < animation.first_frame + 48; ++frame) {
    FrameTime time;
    auto start = std::chrono::steady_clock::now();
    const SceneDesc scene = load_scene_document(std::make_shared<JsonDocument>(*base), overrides, double(frame));
    time.load = seconds_since(start);
    start = std::chrono::steady_clock::now();
    cache.begin_render();
    const RenderScene render_scene(scene, scene_options);
    time.prepare = seconds_since(start);
    RenderOptions options;
    options.frame = animation.sample_frame(frame);
    start = std::chrono::steady_clock::now();
    const ImageBuffer image = render_image(render_scene, options);
    time.render = seconds_since(start);
    times.push_back(time);
  }

  const FrameTime& first = times.front();
  FrameTime mean;
  double slowest = 0.0;
  for (size_t i = 1; i < times.size(); ++i) {
    mean.load += times[i].load / double(times.size() - 1);
    mean.prepare += times[i].prepare / double(times.size() - 1);
    mean.render += times[i].render / double(times.size() - 1);
    slowest = std::max(slowest, times[i].total());
  }
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  uint64_t subdivisions = 0, surfaces = 0, surface_hits = 0, textures = 0;
  for (const PreparationKindStats& kind : cache.stats()) {
    if (kind.kind == "subdivision") subdivisions = kind.builds;
    if (kind.kind == "surface") surfaces = kind.builds, surface_hits = kind.hits;
    if (kind.kind == "lic textures") textures = kind.builds;
  }

  std::printf("animation: turntable-watercolor, 48 frames, 480x360, 1 spp, %d threads\n", tbb::info::default_concurrency());
  std::printf("  first frame:          %8.1f ms  (load %.1f, prepare %.1f, render %.1f)\n", first.total() * 1e3,
              first.load * 1e3, first.prepare * 1e3, first.render * 1e3);
  std::printf("  frames 2-48, mean:    %8.1f ms  (load %.1f, prepare %.1f, render %.1f); slowest %.1f ms\n",
              mean.total() * 1e3, mean.load * 1e3, mean.prepare * 1e3, mean.render * 1e3, slowest * 1e3);
  std::printf("  first / mean of rest: %8.2f\n", first.total() / mean.total());
  std::printf("  preparation: %llu subdivision(s), %llu surface(s) prepared, %llu reused, %llu LIC texture set(s) built\n",
              (unsigned long long)subdivisions, (unsigned long long)surfaces, (unsigned long long)surface_hits,
              (unsigned long long)textures);
  std::printf("  peak memory (ru_maxrss): %.1f MiB\n", double(usage.ru_maxrss) / 1024.0);
}

}  // namespace

int main() {
  bench_turntable();
  return 0;
}
