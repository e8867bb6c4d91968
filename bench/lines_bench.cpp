// make bench: the line layer's cost. The teapot Loop-subdivided twice
// (101,120 triangles) at 1920×1080, 4 spp, phong: the render without lines
// against the line layer alone (extraction, visibility rays, strokes,
// compositing) in the same run, which should cost at most half the render;
// and line extraction (welding, edges, silhouettes, chaining) against
// building the mesh's BVH.
#include "bench_timing.h"
#include "lines/feature_edges.h"
#include "lines/feature_lines.h"
#include "lines/stroke_raster.h"
#include "render/embree_scene.h"
#include "render/renderer.h"
#include "render/scene_lines.h"
#include "scene/scene_loader.h"

#include <tbb/info.h>

#include <cstdio>

namespace {

using namespace limner;
using bench::median_seconds;

const char* kScene = R"({
  "render": {"width": 1920, "height": 1080, "spp": 4},
  "camera": {"position": [0, 1.4, 3.2], "look_at": [0, 0.45, 0], "fov": 30},
  "lights": [{"type": "directional", "direction": [-0.5, -1, -0.6]}, {"type": "ambient", "intensity": 0.3}],
  "objects": [{"mesh": "builtin:teapot", "subdivision": 2, "style": "s"}],
  "styles": {"s": {"look": "phong", LINES}}
})";

std::string scene_text(const std::string& lines) {
  std::string text = kScene;
  text.replace(text.find("LINES"), 5, lines);
  return text;
}

}  // namespace

int main() {
  const SceneDesc plain = load_scene_document(JsonDocument::parse_text(scene_text(R"("k_specular": 0.3)"), "bench.json"));
  const SceneDesc lined = load_scene_document(JsonDocument::parse_text(scene_text(R"("lines": {"width": 2, "hidden": {"style": "dashed"}})"), "bench.json"));
  const RenderScene plain_scene(plain);
  const RenderScene lined_scene(lined);
  const TriangleMesh& mesh = *lined_scene.objects().front().prepared.render_mesh;

  const double render = median_seconds(3, [&] { render_image(plain_scene, RenderOptions{}); });
  LineDrawingStats stats;
  size_t strokes = 0;
  const double lines = median_seconds(3, [&] {
    LineDrawing drawing = draw_scene_lines(lined_scene, lined_scene.camera(), 0, &stats);
    ImageBuffer film(1920, 1080, {"R", "G", "B", "A"});
    composite_line_drawing(drawing, film, LineCompositeOptions{});
    strokes = drawing.strokes.size();
  });
  const double with_lines = median_seconds(3, [&] { render_image(lined_scene, RenderOptions{}); });

  const double extraction = median_seconds(5, [&] {
    const FeatureEdges edges = build_feature_edges(mesh, 40.0f);
    LineView view;
    view.eye = lined_scene.camera().eye();
    extract_feature_lines(mesh, edges, view, EnabledLineTypes{});
  });
  const auto device = shared_embree_device();
  const double bvh = median_seconds(5, [&] { EmbreeMeshScene built(device, mesh); });

  std::printf("lines: teapot, %zu triangles, 1920x1080, 4 spp, %d threads\n", mesh.triangle_count(),
              tbb::info::default_concurrency());
  std::printf("  phong render, no lines:     %8.1f ms\n", render * 1e3);
  std::printf("  line layer alone:           %8.1f ms  (%zu strokes, %llu visibility rays)  ratio %.3f (goal <= 0.5)\n",
              lines * 1e3, strokes, (unsigned long long)stats.visibility_rays, lines / render);
  std::printf("  phong render with lines:    %8.1f ms  ratio %.3f\n", with_lines * 1e3, with_lines / render);
  std::printf("  line extraction:            %8.1f ms\n", extraction * 1e3);
  std::printf("  BVH build (one mesh):       %8.1f ms  extraction / BVH %.2f\n", bvh * 1e3, extraction / bvh);
  return 0;
}
