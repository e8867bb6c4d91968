// The renderer's hook for feature lines (src/lines): every object whose look
// has a line style is extracted on its render mesh, seen from the camera,
// tested for visibility against the scene's Embree BVH, styled into strokes
// and, at the very end of render_image, composited over the finished film.
#pragma once

#include "lines/silhouette_distance.h"
#include "lines/stroke.h"
#include "render/render_scene.h"

#include <vector>

namespace limner {

// The AOVs the line layer fills: lines.alpha (coverage of all strokes) and
// lines.type (LineType of the most covering stroke, 0 = none).
std::vector<AovChannel> line_aov_channels();

// True when some object's look draws lines.
bool scene_has_lines(const RenderScene& scene);

// Time spent in the last draw_scene_lines, for the benchmark.
struct LineDrawingStats {
  double extraction_seconds = 0.0;  // welding, edges, silhouettes, chaining
  double visibility_seconds = 0.0;  // resampling and ray casting
  uint64_t visibility_rays = 0;
};

// The strokes of every object drawn with lines, seen by `camera`, in object order.
LineDrawing draw_scene_lines(const RenderScene& scene, const Camera& camera, int threads = 0,
                             LineDrawingStats* stats = nullptr);

// Per object, the film distance to its visible silhouette lines, for the
// objects whose look asks for it (Look::silhouette_reach_pixels() > 0;
// others get an empty field); an empty vector when no look asks.
std::vector<SilhouetteDistanceField> silhouette_distance_fields(const RenderScene& scene, const Camera& camera,
                                                                int threads = 0);

}  // namespace limner
