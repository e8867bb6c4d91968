// make bench: the watercolor's media effects (issue 13; docs/watercolor.md
// § Paper and media) against the same renders with them off, in one run.
//
// 1. The demo at 1920×1080, 1 spp, prepared: effects off (render.effects =
//    false), the defaults (paper, granulation, edge darkening, turbulence),
//    and every effect on (also dry brush, bleeding, wobble). Medians of 7
//    after a warm-up (which also makes the paper, kept for later frames, and
//    the film's memory), with the median time of each image-space pass
//    (RenderStats::pass_seconds). Target: every effect on ≤ 1.3× off.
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

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace {

using namespace limner;
using bench::seconds;

const std::vector<std::string> kEverything = {
    R"(styles.watercolor.effects={"dry_brush": 0.6, "bleeding": 0.5, "wobble": 1.5})"};

std::vector<std::string> with(std::vector<std::string> base, const std::vector<std::string>& more) {
  base.insert(base.end(), more.begin(), more.end());
  return base;
}

// One configuration's timings over the runs: the whole render, and each image-space pass.
struct Timings {
  std::vector<double> total;
  std::vector<std::pair<std::string, std::vector<double>>> passes;  // in the order the passes ran

  void add(double seconds, const RenderStats& stats) {
    total.push_back(seconds);
    for (const PassTime& time : stats.pass_seconds) {
      auto found = std::find_if(passes.begin(), passes.end(), [&](const auto& p) { return p.first == time.pass; });
      if (found == passes.end()) found = passes.insert(passes.end(), {time.pass, {}});
      found->second.push_back(time.seconds);
    }
  }
};

void print_passes(const Timings& timings) {
  double sum = 0.0;
  for (const auto& [pass, seconds] : timings.passes) {
    std::printf("      %-24s %7.1f ms\n", pass.c_str(), bench::median(seconds) * 1e3);
    sum += bench::median(seconds);
  }
  std::printf("      %-24s %7.1f ms\n", "(sum of the medians)", sum * 1e3);
}

void bench_full_hd() {
  const std::vector<std::string> size = {"render.width=1920", "render.height=1080", "render.spp=1"};
  const SceneDesc off_scene = load_demo_scene(with(size, {"render.effects=false"}));
  const SceneDesc default_scene = load_demo_scene(size);
  const SceneDesc all_scene = load_demo_scene(with(size, kEverything));
  const RenderScene off(off_scene), defaults(default_scene), all(all_scene);
  const std::vector<const RenderScene*> scenes = {&off, &defaults, &all};
  // One scene after the other, each with its warm-up: interleaved, each frame
  // would pay for a film of another size (a frame keeps its film's memory for
  // the next, render/film_storage.h), which a sequence of frames does not.
  constexpr int kRuns = 7;
  std::vector<Timings> timings(scenes.size());
  for (size_t k = 0; k < scenes.size(); ++k)
    for (int run = -1; run < kRuns; ++run) {  // run −1: the warm-up
      RenderStats stats;
      const double time = seconds([&] { render_image(*scenes[k], RenderOptions{}, &stats); });
      if (run >= 0) timings[k].add(time, stats);
    }
  const double off_time = bench::median(timings[0].total), default_time = bench::median(timings[1].total);
  const double all_time = bench::median(timings[2].total);
  std::printf("demo at 1920x1080, 1 spp, prepared (%d threads, median of %d after a warm-up each)\n",
              tbb::info::default_concurrency(), kRuns);
  std::printf("  effects off (Lum & Ma):        %8.1f ms\n", off_time * 1e3);
  print_passes(timings[0]);
  std::printf("  default effects:               %8.1f ms   ratio %.2f\n", default_time * 1e3, default_time / off_time);
  print_passes(timings[1]);
  std::printf("  every effect on:               %8.1f ms   ratio %.2f   (target <= 1.3)\n", all_time * 1e3,
              all_time / off_time);
  print_passes(timings[2]);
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
