// make bench: what materials cost a watercolor render (issue 11: material
// lookups ≤ 10% of a 1080p watercolor render of a textured model).
//
// The gallery's textured helmet (examples/assets/helmet.gltf: a 128×128 brick
// texture repeated 6×3, a red trim, a BLEND visor) at 1920×1080, 1 spp,
// watercolor with default settings, medians of 5 runs after a warm-up, in one process:
//   A  no materials: the look's named paints, no lookup, no inversion;
//   B  every material a constant colour (the textured one's mean): the
//      renderer's lookup of the factor and the look's closed-form inversion
//      of the base colour into K, S per shading point (material_paint.h);
//   C  the materials as the file has them: B plus the trilinear texture lookups.
// Printed: the lookups' share (C − B) / C and the inversion's (B − A) / C.
#include "bench_timing.h"
#include "render/renderer.h"
#include "scene/scene_loader.h"

#include <tbb/info.h>

#include <cstdio>

namespace {

using namespace limner;

double render_seconds(const SceneDesc& scene) {
  RenderSceneOptions options;
  options.look_override = "watercolor";
  const RenderScene render_scene(scene, options);
  return bench::median_seconds(5, [&] { render_image(render_scene, RenderOptions{}); });
}

}  // namespace

int main() {
  SceneDesc textured = load_scene_file(LIMNER_SOURCE_DIR "/examples/assets/helmet.gltf",
                                       {"render.width=1920", "render.height=1080", "render.spp=1"});
  SceneDesc constant = textured;
  SceneDesc none = textured;
  for (ObjectDesc& object : constant.objects) {
    if (!object.material) continue;
    auto flat = std::make_shared<Material>(*object.material);
    flat->base_color_texture.reset();
    if (object.material->base_color_texture) flat->base_color_factor = Vec4f(0.33f, 0.09f, 0.05f, 1.0f);
    object.material = flat;
  }
  for (ObjectDesc& object : none.objects) object.material = nullptr;
  std::printf("material lookups in a watercolor render: helmet.gltf, 1920x1080, 1 spp, %d threads\n",
              tbb::info::default_concurrency());
  const double a = render_seconds(none), b = render_seconds(constant), c = render_seconds(textured);
  std::printf("  A  no materials (named paints)       %7.1f ms\n", 1e3 * a);
  std::printf("  B  constant colours (inversion)      %7.1f ms\n", 1e3 * b);
  std::printf("  C  textured (lookups + inversion)    %7.1f ms\n", 1e3 * c);
  std::printf("  texture lookups (C - B) / C          %7.1f %%  (target <= 10%%)\n", 100.0 * (c - b) / c);
  std::printf("  inversion per sample (B - A) / C     %7.1f %%\n", 100.0 * (b - a) / c);
  std::printf("  all material work (C - A) / C        %7.1f %%\n", 100.0 * (c - a) / c);
  return 0;
}
