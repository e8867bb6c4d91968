// make bench: what materials cost a watercolor render (issue 11: material
// lookups ≤ 10% of a 1080p watercolor render of a textured model).
//
// The gallery's textured helmet (examples/assets/helmet.gltf: a 128×128 brick
// texture repeated 6×3, a red trim, a BLEND visor) at 1920×1080, 1 spp,
// watercolor with default settings, medians of 5 runs after a warm-up, in one process:
//   A  no materials: the look's named paints, no lookup, no inversion;
//   B  every material a constant colour (the textured one's mean), opaque: the
//      renderer's lookup of the factor and the look's closed-form inversion
//      of the base colour into K, S per shading point (material_paint.h);
//   C  the file's materials but opaque: B plus the trilinear texture lookups;
//   D  the file's materials as they are: C plus shading what the BLEND visor shows.
// Printed: the lookups' share (C − B) / C, the inversion's (B − A) / C, and
// the see-through visor's (D − C) / D.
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
  const SceneDesc file = load_scene_file(LIMNER_SOURCE_DIR "/examples/assets/helmet.gltf",
                                         {"render.width=1920", "render.height=1080", "render.spp=1"});
  SceneDesc textured = file, constant = file, none = file;
  for (ObjectDesc& object : textured.objects) {
    auto opaque = std::make_shared<Material>(*object.material);
    opaque->alpha_mode = AlphaMode::Opaque;
    object.material = opaque;
  }
  for (ObjectDesc& object : constant.objects) {
    auto flat = std::make_shared<Material>(*object.material);
    flat->alpha_mode = AlphaMode::Opaque;
    flat->base_color_texture.reset();
    if (object.material->base_color_texture) flat->base_color_factor = Vec4f(0.33f, 0.09f, 0.05f, 1.0f);
    object.material = flat;
  }
  for (ObjectDesc& object : none.objects) object.material = nullptr;
  std::printf("material lookups in a watercolor render: helmet.gltf, 1920x1080, 1 spp, %d threads\n",
              tbb::info::default_concurrency());
  const double a = render_seconds(none), b = render_seconds(constant), c = render_seconds(textured);
  const double d = render_seconds(file);
  std::printf("  A  no materials (named paints)       %7.1f ms\n", 1e3 * a);
  std::printf("  B  constant colours (inversion)      %7.1f ms\n", 1e3 * b);
  std::printf("  C  textured, opaque (B + lookups)    %7.1f ms\n", 1e3 * c);
  std::printf("  D  as in the file (C + BLEND visor)  %7.1f ms\n", 1e3 * d);
  std::printf("  texture lookups (C - B) / C          %7.1f %%  (target <= 10%%)\n", 100.0 * (c - b) / c);
  std::printf("  inversion per sample (B - A) / C     %7.1f %%\n", 100.0 * (b - a) / c);
  std::printf("  see-through visor (D - C) / D        %7.1f %%\n", 100.0 * (d - c) / d);
  return 0;
}
