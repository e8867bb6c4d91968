// The light reaching a surface point from every light of the scene, with one
// shadow ray per non-ambient light. Shared by the renderer and the
// visibility-only baseline so both trace exactly the same rays.
#pragma once

#include "look/shading_point.h"
#include "render/render_scene.h"

#include <optional>
#include <vector>

namespace limner {

// Whether some object's material lets light through (glTF MASK or BLEND), so
// shadow rays must look at what they pass (once per render, not per ray).
bool has_see_through_materials(const RenderScene& scene);

// Fills `samples` (one per light, in scene order) for point P whose geometric
// normal, turned toward the viewer, is `Ng_facing`. With `see_through_shadows`
// a shadow ray passes MASK cut-outs and is dimmed by 1 − alpha at each BLEND
// surface; otherwise any surface blocks it. Returns the number of shadow rays traced.
int sample_lights(const RenderScene& scene, const Vec3f& P, const Vec3f& Ng_facing, std::vector<LightSample>& samples,
                  bool see_through_shadows = false);

// sample_lights' work for light `light_index` alone, but for the shadow ray:
// fills `sample` (visibility 1, or 0 where the light cannot reach P) and
// returns the shadow ray to trace, if the light needs one; the light is
// occluded (visibility 0) where any surface lies on it. So the shadow rays of
// many points can be traced together (render/ray_batch.h).
std::optional<RayQuery> sample_light_unshadowed(const RenderScene& scene, size_t light_index, const Vec3f& P,
                                                const Vec3f& Ng_facing, LightSample& sample);

}  // namespace limner
