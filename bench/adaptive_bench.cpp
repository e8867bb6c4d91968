// make bench: adaptive antialiasing against uniform sampling (issue 16).
//
// For the demo (watercolor), the painterly still life and the textured
// helmet (examples/assets/helmet.gltf, its materials and textures), at
// 480×270: a 256-spp uniform reference, uniform 16 spp, and adaptive
// sampling at 16, 25 and 64 spp (default threshold). Arguments pick scenes
// by name (demo, still-life, helmet); none runs all three (about 10 CPU
// minutes: the references are 33 M samples each). Printed per render:
// camera rays, milliseconds, RMSE against the reference (linear RGBA) and
// SSIM of its luminance (8×8 windows, Wang et al. 2004's constants).
// Target: an adaptive render at least as good as uniform 16 spp on both
// metrics with >= 4x fewer camera rays. Measured here, never asserted.
#include "bench_timing.h"
#include "io/image_comparison.h"
#include "render/renderer.h"
#include "scene/scene_loader.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace {

using namespace limner;

struct Result {
  std::string name;
  uint64_t rays = 0;
  double milliseconds = 0.0, error = 0.0, similarity = 0.0;
};

void bench_scene(const std::string& label, const std::filesystem::path& file) {
  auto render = [&](const std::vector<std::string>& settings, RenderStats& stats) {
    std::vector<std::string> all = {"render.width=480", "render.height=270"};
    all.insert(all.end(), settings.begin(), settings.end());
    const SceneDesc scene = file.empty() ? load_scene_document(demo_scene_document(), all) : load_scene_file(file, all);
    const RenderScene prepared(scene);
    return render_image(prepared, RenderOptions{}, &stats);
  };
  RenderStats stats;
  const ImageBuffer reference = render({"render.spp=256", "render.adaptive=false"}, stats);
  std::vector<Result> results;
  auto measure = [&](const std::string& name, const std::vector<std::string>& settings) {
    RenderStats run;
    const auto start = bench::Clock::now();
    const ImageBuffer image = render(settings, run);
    results.push_back({name, run.camera_rays, bench::seconds_since(start) * 1e3, rgba_rmse(image, reference), luminance_ssim(image, reference)});
  };
  measure("uniform 16 spp", {"render.spp=16", "render.adaptive=false"});
  for (const int spp : {16, 25, 64}) measure("adaptive " + std::to_string(spp) + " spp", {"render.spp=" + std::to_string(spp)});
  std::printf("%s, 480x270, against a 256-spp uniform reference\n", label.c_str());
  std::fflush(stdout);
  std::printf("  %-18s %12s %10s %10s %8s %12s\n", "render", "camera rays", "ms", "RMSE", "SSIM", "rays vs u16");
  const Result& uniform = results.front();
  const Result* best = nullptr;
  for (const Result& r : results) {
    std::printf("  %-18s %12llu %10.0f %10.5f %8.5f %11.2fx\n", r.name.c_str(), (unsigned long long)r.rays,
                r.milliseconds, r.error, r.similarity, double(uniform.rays) / double(r.rays));
    if (&r != &uniform && r.error <= uniform.error && r.similarity >= uniform.similarity && (!best || r.rays < best->rays))
      best = &r;
  }
  if (best)
    std::printf("  at equal error: %s uses %.2fx fewer camera rays than uniform 16 spp (target >= 4)\n", best->name.c_str(),
                double(uniform.rays) / double(best->rays));
  else
    std::printf("  no adaptive render here is as good as uniform 16 spp on both metrics (target: >= 4x fewer rays)\n");
}

}  // namespace

int main(int argc, char** argv) {
  const std::string source = LIMNER_SOURCE_DIR;
  const std::vector<std::string> picked(argv + 1, argv + argc);
  auto wanted = [&](const char* name) { return picked.empty() || std::find(picked.begin(), picked.end(), name) != picked.end(); };
  if (wanted("demo")) bench_scene("demo (watercolor)", {});
  if (wanted("still-life")) bench_scene("examples/painterly/still-life.json", source + "/examples/painterly/still-life.json");
  if (wanted("helmet"))
    bench_scene("examples/assets/helmet-styles.json (textured glTF)", source + "/examples/assets/helmet-styles.json");
  std::fflush(stdout);
  return 0;
}
