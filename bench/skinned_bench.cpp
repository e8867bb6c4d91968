// make bench: the per-frame cost of a skinned mesh against the same mesh
// rigid, in the watercolor look (docs/animation.md#skinned-character).
//
// A tube of 50 000 triangles (250 rings of 100 vertices, radius 0.3, 4 high)
// on a chain of five joints, each vertex blended between its two nearest
// joints; the clip bends every joint about Z by ±12° over 48 frames keyed at
// f/24 s (tests/support/skinned_tube.h). The rigid file has the same mesh
// without a skin and turns its node about Y instead. Both are rendered for 48
// frames at 480×360, 1 spp, with --look watercolor, each frame loaded,
// prepared and rendered exactly as `limner render --frames` does (files are
// not written). The skinned frames redo the skinning and the vertex normals
// and refit the ray-tracing structure of the previous frame; the watercolor
// preparation (curvature, direction field, LIC textures) is made once on the
// rest pose for both. Reports the mean of frames 2–48 for each
// and their ratio (the target is ≤ 1.5).
#include "../tests/support/skinned_tube.h"
#include "bench_timing.h"
#include "look/surface_preparation.h"
#include "render/renderer.h"
#include "scene/scene_loader.h"

#include <tbb/info.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <unistd.h>

namespace {

using namespace limner;
using bench::seconds_since;

constexpr int kRings = 251, kAround = 100, kFrames = testing::kTubeFrames;

std::filesystem::path write_tube(bool skinned) {
  const auto folder = std::filesystem::temp_directory_path() / ("limner-skinned-bench-" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  return testing::write_tube(folder / (skinned ? "skinned.gltf" : "rigid.gltf"), kRings, kAround, skinned);
}

struct Times {
  double first = 0.0, mean = 0.0, load = 0.0, prepare = 0.0, render = 0.0;
};

Times run(const std::filesystem::path& file) {
  const std::vector<std::string> overrides = {"render.width=480", "render.height=360", "render.spp=1",
                                              "camera={\"position\": [3, 2.5, 6], \"look_at\": [0, 2, 0]}"};
  const std::shared_ptr<JsonDocument> base = read_scene_document(file);
  PreparationCache cache;  // one for the sequence, as `limner render` has
  RenderSceneOptions scene_options;
  scene_options.cache = &cache;
  scene_options.look_override = "watercolor";
  Times times;
  for (int frame = 1; frame <= kFrames; ++frame) {
    auto start = bench::Clock::now();
    const SceneDesc scene = load_scene_document(std::make_shared<JsonDocument>(*base), overrides, double(frame));
    const double load = seconds_since(start);
    start = bench::Clock::now();
    cache.begin_render();
    const RenderScene render_scene(scene, scene_options);
    const double prepare = seconds_since(start);
    start = bench::Clock::now();
    const ImageBuffer image = render_image(render_scene, RenderOptions{});
    const double render = seconds_since(start);
    if (frame == 1) {
      times.first = load + prepare + render;
      continue;
    }
    const double share = 1.0 / double(kFrames - 1);
    times.load += load * share;
    times.prepare += prepare * share;
    times.render += render * share;
    times.mean += (load + prepare + render) * share;
  }
  return times;
}

}  // namespace

int main() {
  const Times rigid = run(write_tube(false));
  const Times skinned = run(write_tube(true));
  std::printf("skinned vs rigid: a 50000-triangle tube, watercolor, %d frames, 480x360, 1 spp, %d threads\n", kFrames,
              tbb::info::default_concurrency());
  for (const auto& [name, t] : {std::pair{"rigid  ", rigid}, std::pair{"skinned", skinned}})
    std::printf("  %s: first frame %7.1f ms; frames 2-%d mean %7.1f ms (load %.1f, prepare %.1f, render %.1f)\n", name,
                t.first * 1e3, kFrames, t.mean * 1e3, t.load * 1e3, t.prepare * 1e3, t.render * 1e3);
  std::printf("  skinned / rigid per frame: %.2f (target <= 1.5)\n", skinned.mean / rigid.mean);
  return 0;
}
