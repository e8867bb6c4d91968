// make bench: the watercolor's media effects (issue 13; docs/watercolor.md
// § Paper and media) against the same renders with them off, in one run.
//
// 1. The demo at 1920×1080, 1 spp, prepared: effects off (render.effects =
//    false), the defaults (paper, granulation, edge darkening, turbulence),
//    and every effect on (also dry brush, bleeding, wobble). Medians of 5
//    after a warm-up (which also makes the paper, kept for later frames).
//    Target: every effect on ≤ 1.3× off.
// 2. The paper alone, made cold (the first frame pays it once).
// 3. Flicker on a turntable: the demo teapot turning 2° a frame at 320×240,
//    the mean absolute change of each pixel from one frame to the next, with
//    every effect on against off. Object-space turbulence and image-space
//    paper should keep it near 1.
#include "bench_timing.h"
#include "media/paper_grain.h"
#include "render/renderer.h"
#include "scene/scene_loader.h"

#include <tbb/info.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace {

using namespace limner;
using bench::median_seconds;
using bench::seconds;

const std::vector<std::string> kEverything = {
    R"(styles.watercolor.effects={"dry_brush": 0.6, "bleeding": 0.5, "wobble": 1.5})"};

std::vector<std::string> with(std::vector<std::string> base, const std::vector<std::string>& more) {
  base.insert(base.end(), more.begin(), more.end());
  return base;
}

void bench_full_hd() {
  const std::vector<std::string> size = {"render.width=1920", "render.height=1080", "render.spp=1"};
  const SceneDesc off_scene = load_demo_scene(with(size, {"render.effects=false"}));
  const SceneDesc default_scene = load_demo_scene(size);
  const SceneDesc all_scene = load_demo_scene(with(size, kEverything));
  const RenderScene off(off_scene), defaults(default_scene), all(all_scene);
  const double off_time = median_seconds(5, [&] { render_image(off, RenderOptions{}); });
  const double default_time = median_seconds(5, [&] { render_image(defaults, RenderOptions{}); });
  const double all_time = median_seconds(5, [&] { render_image(all, RenderOptions{}); });
  std::printf("demo at 1920x1080, 1 spp, prepared (%d threads, median of 5 after a warm-up)\n",
              tbb::info::default_concurrency());
  std::printf("  effects off (Lum & Ma):        %8.1f ms\n", off_time * 1e3);
  std::printf("  default effects:               %8.1f ms   ratio %.2f\n", default_time * 1e3, default_time / off_time);
  std::printf("  every effect on:               %8.1f ms   ratio %.2f   (target <= 1.3)\n", all_time * 1e3,
              all_time / off_time);
  PaperDesc fresh = default_scene.render.paper_sheet;
  fresh.grain_seed = 7;  // not made yet
  const double paper = seconds([&] { paper_field(fresh, 1920, 1080, 1.0f); });
  std::printf("  the paper made cold, once:     %8.1f ms\n", paper * 1e3);
}

double mean_frame_change(const std::vector<std::string>& effects) {
  std::vector<float> previous;
  double change = 0.0;
  int pairs = 0;
  for (int frame = 0; frame < 12; ++frame) {
    const SceneDesc scene = load_demo_scene(with(
        {"render.width=320", "render.height=240", "render.spp=4",
         "objects.0.transform={\"rotate\": [0, " + std::to_string(2 * frame) + ", 0]}"},
        effects));
    const RenderScene render_scene(scene);
    const ImageBuffer image = render_image(render_scene, RenderOptions{});
    std::vector<float> rgb;
    for (int y = 0; y < image.height(); ++y)
      for (int x = 0; x < image.width(); ++x)
        for (int c = 0; c < 3; ++c) rgb.push_back(image.at(x, y, c));
    if (!previous.empty()) {
      double sum = 0.0;
      for (size_t i = 0; i < rgb.size(); ++i) sum += std::abs(rgb[i] - previous[i]);
      change += sum / double(rgb.size());
      ++pairs;
    }
    previous = std::move(rgb);
  }
  return change / pairs;
}

void bench_flicker() {
  const double off = mean_frame_change({"render.effects=false"});
  const double on = mean_frame_change(kEverything);
  std::printf("turntable, 2 degrees a frame, 12 frames at 320x240: mean |change| per pixel and channel\n");
  std::printf("  effects off: %.5f   every effect on: %.5f   ratio %.2f\n", off, on, on / off);
}

}  // namespace

int main() {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // each line as it is measured
  bench_full_hd();
  bench_flicker();
  return 0;
}
