// make bench: `limner serve` — latency from a parameter change to the first
// preview image and to the fully refined one, on the demo scene, through the
// real HTTP server (in this process, on a loopback port) as the page does it:
// POST /api/scene with the edited document, then GET each level in turn.
//
// Edits, each repeated with alternating values so every one is a real change:
//   paint     a layer's paint (pigment only: the prepared surface is reused)
//   weight    a layer's k_diffuse from a slider
//   light     a light's intensity
//   orbit     the camera position (one mouse-drag step)
//   texture   a layer's LIC length (a texture-field change: that layer's LIC
//             texture is built again, the curvature and orientation are reused)
//   orient    the direction field's seed (a geometry change: orientation and
//             every layer's LIC texture are made again; only the subdivided
//             mesh, its curvature and its BVH are reused)
//   paint, no BVH cache   the paint edit again with the Embree BVH cache
//             emptied before each edit: what every edit cost before that
//             cache, when the teapot's BVH was built again each time
//   subdivision 4   the teapot's level set to 4 and 3 in turn, every cache
//             emptied before each edit, so each is a cold geometry edit:
//             subdivision, limit curvature, orientation, streamlines, Fast
//             LIC and the BVH made anew (issue 16's target: <= 1.5 s). Each
//             preview level is subdivided for its own size (render.dicing_rate):
//             the first image needs level 1, the full 640x480 one level 4
//   subdivision 4, whole   the same with render.dicing_rate 0: every level,
//             the first too, waits for the whole level-4 preparation (as
//             every level did before dicing)
// Baseline, in the same process: rendering the first level's image alone on
// the already prepared scene (no reload, no HTTP, no PNG), so the ratio shows
// what an edit costs beyond the pixels. Target: first image <= 100 ms.
#include "bench_timing.h"
#include "look/surface_preparation.h"
#include "render/render_scene.h"
#include "render/renderer.h"
#include "scene/scene_loader.h"
#include "serve/preview_levels.h"
#include "serve/preview_server.h"
#include "serve/preview_session.h"

#include <httplib.h>
#include <tbb/info.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>
#include <thread>
#include <vector>

namespace {

using namespace limner;
using bench::Clock;
using bench::median;
using OrderedJson = nlohmann::ordered_json;

double milliseconds_since(Clock::time_point start) { return 1e3 * bench::seconds_since(start); }

struct Latency {
  std::vector<double> first, full;
};

double maximum(const std::vector<double>& values) { return *std::max_element(values.begin(), values.end()); }

// One edit as the page makes it; returns false (and prints) on an HTTP failure.
bool measure_edit(httplib::Client& client, const OrderedJson& document, Latency& latency) {
  const auto start = Clock::now();
  const httplib::Result accepted = client.Post("/api/scene", OrderedJson{{"document", document}}.dump(), "application/json");
  if (!accepted || accepted->status != 200) {
    std::printf("  edit refused: %s\n", accepted ? accepted->body.c_str() : "no answer");
    return false;
  }
  const OrderedJson answer = OrderedJson::parse(accepted->body);
  const uint64_t generation = answer["generation"];
  const size_t levels = answer["levels"].size();
  for (size_t level = 0; level < levels; ++level) {
    const std::string path = "/api/preview?generation=" + std::to_string(generation) + "&level=" + std::to_string(level);
    const httplib::Result image = client.Get(path.c_str());
    if (!image || image->status != 200) {
      std::printf("  preview failed: %s\n", image ? image->body.c_str() : "no answer");
      return false;
    }
    if (level == 0) latency.first.push_back(milliseconds_since(start));
  }
  latency.full.push_back(milliseconds_since(start));
  return true;
}

}  // namespace

// Arguments name the edits to run (default: all), e.g. "subdivision 4".
int main(int argc, char** argv) {
  const std::vector<std::string> only(argv + 1, argv + argc);
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / "limner-serve-bench";
  std::filesystem::create_directories(folder);
  PreviewSession session(preview_source_for_demo(folder));
  PreviewServerOptions options;
  options.port = 0;
  PreviewServer server(session, options);
  const int port = server.bind();
  std::thread serving([&] { server.run(); });
  httplib::Client client("127.0.0.1", port);
  client.set_read_timeout(120, 0);

  const OrderedJson base = OrderedJson::parse(client.Get("/api/scene")->body)["document"];
  const OrderedJson levels = OrderedJson::parse(client.Get("/api/scene")->body)["levels"];
  std::printf("limner serve, demo scene (%d threads): levels", tbb::info::default_concurrency());
  for (const auto& level : levels)
    std::printf(" %dx%d@%d", level["width"].get<int>(), level["height"].get<int>(), level["spp"].get<int>());
  std::printf("\n");

  struct Edit {
    const char* name;
    std::function<void(OrderedJson&, int)> apply;
    bool empty_bvh_cache = false;
    bool cold = false;  // every cache emptied first: the subdivision, its preparation and BVH made anew
  };
  const Edit edits[] = {
      {"paint", [](OrderedJson& d, int i) { d["styles"]["watercolor"]["layers"][0]["paint"] = i % 2 ? "hansa_yellow" : "brilliant_orange"; }},
      {"weight", [](OrderedJson& d, int i) { d["styles"]["watercolor"]["layers"][0]["k_diffuse"] = 0.3 + 0.02 * i; }},
      {"light", [](OrderedJson& d, int i) { d["lights"][0]["intensity"] = 0.8 + 0.03 * i; }},
      {"orbit", [](OrderedJson& d, int i) {
         const double angle = 0.05 * i;
         d["camera"]["position"] = {2.3 * std::cos(angle) + 4.0 * std::sin(angle), 2.0, 4.0 * std::cos(angle) - 2.3 * std::sin(angle)};
       }},
      {"texture", [](OrderedJson& d, int i) { d["styles"]["watercolor"]["layers"][0]["texture"]["length"] = 0.2 + 0.01 * i; }},
      {"orient", [](OrderedJson& d, int i) { d["styles"]["watercolor"]["orientation"]["seed"] = 100 + i; }},
      {"paint, no BVH cache", [](OrderedJson& d, int i) { d["styles"]["watercolor"]["layers"][0]["paint"] = i % 2 ? "hansa_yellow" : "brilliant_orange"; }, true},
      {"subdivision 4", [](OrderedJson& d, int i) { d["objects"][0]["subdivision"] = i % 2 ? 3 : 4; }, false, true},
      {"subdivision 4, whole", [](OrderedJson& d, int i) {
         d["objects"][0]["subdivision"] = i % 2 ? 3 : 4;
         d["render"]["dicing_rate"] = 0;
       }, false, true},
  };
  // The baseline: level 0's pixels alone, on the prepared scene.
  const SceneDesc scene = load_demo_scene();
  const RenderScene prepared(scene);
  const std::vector<PreviewLevel> sizes = preview_levels(scene.render.width, scene.render.height, scene.render.spp, 640);
  RenderOptions render_options;
  render_options.width = sizes[0].width;
  render_options.height = sizes[0].height;
  render_options.spp = sizes[0].spp;
  std::vector<double> pixels_only;
  for (int i = 0; i < 21; ++i) {
    const auto start = Clock::now();
    render_image(prepared, render_options);
    pixels_only.push_back(milliseconds_since(start));
  }
  const double baseline = median(pixels_only);
  std::printf("  baseline: level 0 pixels alone (%dx%d, %d spp, prepared scene, no HTTP): %.2f ms median of 21\n",
              sizes[0].width, sizes[0].height, sizes[0].spp, baseline);

  const int runs = 11;
  std::printf("  %-20s %28s %10s %30s\n", "edit", "first image ms (median/max)", "/baseline", "fully refined ms (median/max)");
  double worst_first_median = 0.0;
  for (const Edit& edit : edits) {
    if (!only.empty() && std::find(only.begin(), only.end(), edit.name) == only.end()) continue;
    Latency latency;
    for (int i = 0; i <= (edit.cold ? 4 : runs); ++i) {
      OrderedJson document = base;
      edit.apply(document, i + 1);
      Latency* target = &latency;
      Latency warmup;
      if (i == 0) target = &warmup;  // the first edit of a kind warms its caches
      if (edit.cold && i % 2 == 0) target = &warmup;  // level 3: only the level-4 edits are reported
      if (edit.cold) session.preparation_cache().forget();
      else if (edit.empty_bvh_cache) session.preparation_cache().forget("bvh");
      if (!measure_edit(client, document, *target)) return 1;
    }
    std::printf("  %-20s %18.1f / %6.1f %10.1f %21.1f / %7.1f\n", edit.name, median(latency.first),
                maximum(latency.first), median(latency.first) / baseline, median(latency.full), maximum(latency.full));
    if (std::string(edit.name) != "orient" && !edit.empty_bvh_cache && !edit.cold) worst_first_median = std::max(worst_first_median, median(latency.first));
  }

  if (only.empty())
    std::printf("  slowest median first image of a look, light, camera or texture edit: %.1f ms (target <= 100 ms: %s)\n",
                worst_first_median, worst_first_median <= 100.0 ? "met" : "NOT met");
  server.stop();
  serving.join();
  std::filesystem::remove_all(folder);
  return 0;
}
