// make bench: limner against Blender on the same mesh, camera and image size.
//
// The built-in teapot is written as an OBJ file; limner renders it in its
// default watercolor (default quality: the scene defaults' samples, paper and
// media effects) and Blender 3.4 (Debian's `blender`, headless) imports the
// same OBJ and renders it with Cycles (CPU, 16 samples, no denoising) and
// with Workbench, from the same camera at the same size, with the same number
// of threads. Times: limner's scene preparation + render, in this process;
// Blender's `bpy.ops.render.render` alone, timed inside Blender (its start-up
// and import excluded), each the median of 3 runs after a warm-up; limner
// also from cold caches (its preparation, and the Fast LIC patches the render
// fills, paid in every run), the median of 3.
// Targets: watercolor >= 20x faster than Cycles 16 spp, and faster than Workbench.
// Without Blender the comparison is skipped. Speed is measured here, never asserted in tests.
#include "bench_timing.h"
#include "look/surface_preparation.h"
#include "render/renderer.h"
#include "scene/builtin_meshes.h"
#include "scene/scene_loader.h"

#include <tbb/info.h>

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

namespace {

using namespace limner;
namespace fs = std::filesystem;

constexpr int kWidth = 960, kHeight = 540;

void write_obj(const TriangleMesh& mesh, const fs::path& path) {
  std::ofstream out(path);
  for (const Vec3f& p : mesh.positions) out << "v " << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  for (const Vec3f& n : mesh.normals) out << "vn " << n.x() << ' ' << n.y() << ' ' << n.z() << '\n';
  for (const Vec3i& t : mesh.triangles) {
    out << 'f';
    for (int k = 0; k < 3; ++k) out << ' ' << t[k] + 1 << "//" << t[k] + 1;
    out << '\n';
  }
}

// Blender's side: OBJ import (Y up, as limner), the camera converted to Blender's
// Z-up world, and the timed renders; prints "RESULT name seconds".
const char* kBlenderScript = R"PY(
import bpy, statistics, sys, time
from mathutils import Vector
obj, threads, width, height = sys.argv[sys.argv.index("--") + 1:]
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.wm.obj_import(filepath=obj)
scene = bpy.context.scene
def blender(p):  # limner / OBJ Y up -> Blender Z up
    return Vector((p[0], -p[2], p[1]))
eye, target = blender((2.2, 1.6, 3.4)), blender((0.0, 0.3, 0.0))
camera = bpy.data.objects.new("camera", bpy.data.cameras.new("camera"))
scene.collection.objects.link(camera)
camera.location = eye
camera.rotation_euler = (target - eye).to_track_quat("-Z", "Y").to_euler()
camera.data.sensor_fit = "VERTICAL"
camera.data.angle_y = 0.6981317  # 40 degrees, limner's vertical fov
scene.camera = camera
sun = bpy.data.objects.new("sun", bpy.data.lights.new("sun", "SUN"))
scene.collection.objects.link(sun)
sun.rotation_euler = (0.6, 0.2, 0.8)
scene.render.resolution_x, scene.render.resolution_y, scene.render.resolution_percentage = int(width), int(height), 100
scene.render.threads_mode = "FIXED"
scene.render.threads = int(threads)
scene.render.filepath = "/dev/null"
def timed(label):
    bpy.ops.render.render()
    times = []
    for _ in range(3):
        start = time.perf_counter()
        bpy.ops.render.render()
        times.append(time.perf_counter() - start)
    print("RESULT", label, statistics.median(times), flush=True)
scene.render.engine = "CYCLES"
scene.cycles.device = "CPU"
scene.cycles.samples = 16
scene.cycles.use_adaptive_sampling = False
scene.cycles.use_denoising = False
timed("cycles")
scene.render.engine = "BLENDER_WORKBENCH"
timed("workbench")
)PY";

std::map<std::string, double> run_blender(const fs::path& folder, const fs::path& obj, int threads) {
  std::ofstream(folder / "bench.py") << kBlenderScript;
  const std::string command = "blender -b --factory-startup --python " + (folder / "bench.py").string() + " -- " +
                              obj.string() + " " + std::to_string(threads) + " " + std::to_string(kWidth) + " " +
                              std::to_string(kHeight) + " 2>&1";
  std::map<std::string, double> results;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return results;
  char line[4096];
  while (std::fgets(line, sizeof line, pipe)) {
    std::istringstream words(line);
    std::string tag, name;
    double value = 0.0;
    if (words >> tag >> name >> value && tag == "RESULT") results[name] = value;
  }
  pclose(pipe);
  return results;
}

}  // namespace

int main() {
  const fs::path folder = fs::temp_directory_path() / ("limner-blender-bench-" + std::to_string(::getpid()));
  fs::create_directories(folder);
  const std::shared_ptr<const TriangleMesh> teapot = builtin_mesh("teapot", {});
  const fs::path obj = folder / "teapot.obj";
  write_obj(*teapot, obj);
  const int threads = tbb::info::default_concurrency();

  std::ofstream(folder / "scene.json") << R"({
    "render": {"width": )" << kWidth << R"(, "height": )" << kHeight << R"(},
    "camera": {"position": [2.2, 1.6, 3.4], "look_at": [0, 0.3, 0], "fov": 40},
    "objects": [{"mesh": ")" << obj.string() << R"(", "style": "wash"}],
    "styles": {"wash": {"look": "watercolor"}}})";
  const SceneDesc scene = load_scene_file(folder / "scene.json", {});
  double prepare = 0.0;
  PreparationCache cache;  // kept between the runs, as `limner render` keeps it between frames
  RenderSceneOptions options;
  options.cache = &cache;
  auto render = [&] {
    const auto start = bench::Clock::now();
    cache.begin_render();
    const RenderScene render_scene(scene, options);
    prepare = bench::seconds_since(start);
    render_image(render_scene, RenderOptions{});
  };
  // Cold: every cache cleared, so the preparation and the Fast LIC patches
  // (filled as the render meets the coarse triangles) are all paid.
  double cold_prepare = 0.0;
  const double cold = bench::median_seconds(
      3,
      [&] {
        cache.forget();
        render();
        cold_prepare = prepare;
      },
      0);
  const double limner = bench::median_seconds(3, render);
  std::printf("limner watercolor against Blender 3.4 (built-in teapot, %zu triangles, %dx%d, %d threads)\n",
              teapot->triangle_count(), kWidth, kHeight, threads);
  std::printf("  limner watercolor (default quality, %d spp, prepare + render): %8.1f ms (of which prepare %.1f ms, last run)\n",
              scene.render.spp, limner * 1e3, prepare * 1e3);
  std::printf("  the same from cold caches (preparation, LIC patches):          %8.1f ms (of which prepare %.1f ms, last run)\n",
              cold * 1e3, cold_prepare * 1e3);
  if (std::system("command -v blender > /dev/null 2>&1") != 0) {
    std::printf("  Blender is not installed: the comparison is skipped\n");
    fs::remove_all(folder);
    return 0;
  }
  const std::map<std::string, double> blender = run_blender(folder, obj, threads);
  fs::remove_all(folder);
  if (!blender.count("cycles") || !blender.count("workbench")) {
    std::printf("  Blender did not report its times: the comparison is skipped\n");
    return 0;
  }
  const double cycles = blender.at("cycles"), workbench = blender.at("workbench");
  std::printf("  Blender Cycles, CPU, 16 samples, no denoising:                %8.1f ms   limner %.1fx faster (target >= 20), cold %.1fx\n",
              cycles * 1e3, cycles / limner, cycles / cold);
  std::printf("  Blender Workbench:                                             %8.1f ms   limner %.2fx as fast (target > 1), cold %.2fx\n",
              workbench * 1e3, workbench / limner, workbench / cold);
  return 0;
}
